#include "gyrolab/jobs/gyro/rate_gyro_mass_unbalance_scenario.h"

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/jobs/gyro/dynamic_test_scenario.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

void ReadProcedure(scenario::TomlTableReader t, procedures::RateGyroRotationOptions& o) {
  if (!t.present()) return;
  if (auto v = t.Integer("positions", o.positions)) {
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
  s.stand.site = scenario::LabSite();
  s.simulator.step_ns = 100'000;
  s.procedure.positions = 4;  // IA N, Up, S, Down: a record CSV can hold it
  return s;
}

RateGyroMassUnbalanceScenario ParseRateGyroMassUnbalanceScenario(std::string_view text,
                                                                 const std::string& source) {
  return ParseRateGyroMassUnbalanceScenario(scenario::ParseScenarioDocument(text, source));
}

RateGyroMassUnbalanceScenario ParseRateGyroMassUnbalanceScenario(
    const scenario::ScenarioDocument& doc) {
  RateGyroMassUnbalanceScenario s = DefaultRateGyroMassUnbalanceScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, "rate-gyro-mass-unbalance", s.name, s.seed, s.stand.site);
  ReadRateGyro(top.Table("rate_gyro"), s.gyro);
  ReadProcedure(top.Table("procedure"), s.procedure);
  ReadReduction(top.Table("reduction"), s.sensitivity);
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
