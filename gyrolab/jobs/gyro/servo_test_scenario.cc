#include "gyrolab/jobs/gyro/servo_test_scenario.h"

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {

namespace u = gyrolab::units;

ServoTestScenario DefaultServoTestScenario() {
  ServoTestScenario s;
  s.gyro = instruments::NavigationGradeFloatedGyro();
  s.site = scenario::LabSite();
  s.table_errors.site = s.site;
  s.table_errors.rate_gain = 1.0;  // replaced by the tuning
  s.reduction.precise_angle_rad = (0.01 * u::deg).si();
  s.turn_on_bias_sigma = (0.002 * u::deg_per_h).si();
  s.simulator.step_ns = 1'000'000;
  return s;
}

namespace {

template <class T>
void Check(scenario::TomlTableReader& t, const std::string& section, const T& options) {
  try {
    options.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("") + "[" + section + "]: " + e.what());
  }
}

}  // namespace

ServoTestScenario ParseServoTestScenario(std::string_view text, const std::string& source) {
  return ParseServoTestScenario(scenario::ParseScenarioDocument(text, source));
}

ServoTestScenario ParseServoTestScenario(const scenario::ScenarioDocument& doc) {
  ServoTestScenario s = DefaultServoTestScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, std::string(kServoTestProcedure), s.name, s.seed, s.site);
  s.table_errors.site = s.site;
  scenario::ReadGyro(top.Table("gyro"), s.gyro);

  scenario::TomlTableReader table = top.Table("servo_table");
  if (table.present()) {
    scenario::ReadSi(table, "bandwidth_hz", u::Hz, s.servo_bandwidth_hz, scenario::Rule::kPositive);
    const char* keys[] = {"misalignment_ia_arcsec", "misalignment_oa_arcsec",
                          "misalignment_sa_arcsec"};
    for (int axis = 0; axis < 3; ++axis) {
      scenario::ReadSi(table, keys[axis], u::arcsec, s.table_errors.mounting_misalignment[axis]);
    }
    scenario::ReadSi(table, "encoder_resolution_arcsec", u::arcsec,
                     s.table_errors.encoder_resolution, scenario::Rule::kNonNegative);
    if (auto v = table.Number("encoder_scale_error_ppm"))
      s.table_errors.encoder_scale_error = *v * 1e-6;
    scenario::ReadSi(table, "encoder_cyclic_error_arcsec", u::arcsec,
                     s.table_errors.encoder_cyclic_error);
    scenario::ReadSi(table, "encoder_cyclic_phase_deg", u::deg,
                     s.table_errors.encoder_cyclic_phase);
    table.Finish();
    Check(table, "servo_table", s.table_errors);
  }

  scenario::TomlTableReader procedure = top.Table("procedure");
  if (procedure.present()) {
    if (auto v = procedure.Integer("series", s.procedure.series)) {
      if (*v < 1 || *v > 9) procedure.Fail("series", "must be 1-9");
      s.procedure.series = static_cast<int>(*v);
    }
    scenario::ReadSi(procedure, "precise_angle_deg", u::deg, s.reduction.precise_angle_rad,
                     scenario::Rule::kPositive);
    if (auto v = procedure.Integer("timings", s.reduction.timings)) {
      if (*v < 1 || *v > 100) procedure.Fail("timings", "must be 1-100");
      s.reduction.timings = static_cast<int>(*v);
    }
    scenario::ReadSi(procedure, "settle_s", u::s, s.procedure.settle_s, scenario::Rule::kPositive);
    scenario::ReadSi(procedure, "cooling_s", u::s, s.procedure.cooling_s,
                     scenario::Rule::kPositive);
    scenario::ReadSi(procedure, "sample_rate_hz", u::Hz, s.procedure.sample_rate_hz,
                     scenario::Rule::kPositive);
    scenario::ReadSi(procedure, "turn_on_bias_sigma_deg_per_h", u::deg_per_h, s.turn_on_bias_sigma,
                     scenario::Rule::kNonNegative);
    procedure.Finish();
    Check(procedure, "procedure", s.reduction);
  }
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
