#include "gyrolab/jobs/gyro/rate_gyro_mass_unbalance_scenario.h"

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/jobs/gyro/dynamic_test_scenario.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

void ReadProcedure(scenario::TomlTableReader t, procedures::RateGyroRotationOptions& o) {
  if (!t.present()) return;
  if (auto v = t.Integer("positions")) {
    if (*v < 3 || *v > 360) t.Fail("positions", "must be from 3 to 360 (equal steps over 360°)");
    o.positions = static_cast<int>(*v);
  }
  scenario::ReadSi(t, "settle_s", u::s, o.settle_s, scenario::Rule::kPositive);
  scenario::ReadSi(t, "record_s", u::s, o.record_s, scenario::Rule::kPositive);
  scenario::ReadSi(t, "sample_rate_hz", u::Hz, o.sample_rate_hz, scenario::Rule::kPositive);
  t.Finish();
  try {
    o.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("") + "[procedure]: " + e.what());
  }
}

void ReadReduction(scenario::TomlTableReader t, double& sensitivity) {
  if (!t.present()) return;
  scenario::ReadSi(t, "sensitivity_V_per_deg_per_s", u::V / u::deg_per_s, sensitivity,
                   scenario::Rule::kPositive);
  t.Finish();
}

}  // namespace

RateGyroMassUnbalanceScenario DefaultRateGyroMassUnbalanceScenario() {
  RateGyroMassUnbalanceScenario s;
  s.gyro = instruments::TypicalRateGyro();
  s.stand.site = earth::Site::AtDegrees(40.88, -74.26, 100.0);
  s.simulator.step_ns = 100'000;
  s.procedure.positions = 4;  // IA N, Up, S, Down: a record CSV can hold it
  return s;
}

RateGyroMassUnbalanceScenario ParseRateGyroMassUnbalanceScenario(std::string_view text,
                                                                 const std::string& source) {
  const toml::table root = scenario::ParseToml(text, source);
  RateGyroMassUnbalanceScenario s = DefaultRateGyroMassUnbalanceScenario();
  scenario::TomlTableReader top(&root, "", source);
  scenario::ScenarioHeader header{s.name, "rate-gyro-mass-unbalance", s.seed};
  scenario::ReadScenarioHeader(top.Table("scenario"), "rate-gyro-mass-unbalance", header);
  s.name = header.name;
  s.seed = header.seed;
  scenario::ReadSite(top.Table("site"), s.stand.site);
  ReadRateGyro(top.Table("rate_gyro"), s.gyro);
  ReadProcedure(top.Table("procedure"), s.procedure);
  ReadReduction(top.Table("reduction"), s.sensitivity);
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
