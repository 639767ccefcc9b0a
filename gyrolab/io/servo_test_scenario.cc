#include "gyrolab/io/servo_test_scenario.h"

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/scenario_sections.h"
#include "gyrolab/io/toml_reader.h"

namespace gyrolab::io {

namespace u = gyrolab::units;

ServoTestScenario DefaultServoTestScenario() {
  ServoTestScenario s;
  s.gyro = instruments::NavigationGradeFloatedGyro();
  s.site = earth::Site::AtDegrees(40.88, -74.26, 100.0);
  s.table_errors.site = s.site;
  s.table_errors.rate_gain = 1.0;  // replaced by the tuning
  s.reduction.precise_angle_rad = (0.01 * u::deg).si();
  s.turn_on_bias_sigma = (0.002 * u::deg_per_h).si();
  s.simulator.step_ns = 1'000'000;
  return s;
}

namespace {

template <class T>
void Check(TomlTableReader& t, const std::string& section, const T& options) {
  try {
    options.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("") + "[" + section + "]: " + e.what());
  }
}

}  // namespace

ServoTestScenario ParseServoTestScenario(std::string_view text, const std::string& source) {
  const toml::table root = ParseToml(text, source);
  ServoTestScenario s = DefaultServoTestScenario();
  TomlTableReader top(&root, "", source);
  ScenarioHeader header{s.name, std::string(kServoTestProcedure), s.seed};
  ReadScenarioHeader(top.Table("scenario"), std::string(kServoTestProcedure), header);
  s.name = header.name;
  s.seed = header.seed;
  ReadSite(top.Table("site"), s.site);
  s.table_errors.site = s.site;
  ReadGyro(top.Table("gyro"), s.gyro);

  TomlTableReader table = top.Table("servo_table");
  if (table.present()) {
    ReadSi(table, "bandwidth_hz", u::Hz, s.servo_bandwidth_hz, Rule::kPositive);
    const char* keys[] = {"misalignment_ia_arcsec", "misalignment_oa_arcsec",
                          "misalignment_sa_arcsec"};
    for (int axis = 0; axis < 3; ++axis) {
      ReadSi(table, keys[axis], u::arcsec, s.table_errors.mounting_misalignment[axis]);
    }
    ReadSi(table, "encoder_resolution_arcsec", u::arcsec, s.table_errors.encoder_resolution,
           Rule::kNonNegative);
    if (auto v = table.Number("encoder_scale_error_ppm"))
      s.table_errors.encoder_scale_error = *v * 1e-6;
    ReadSi(table, "encoder_cyclic_error_arcsec", u::arcsec, s.table_errors.encoder_cyclic_error);
    ReadSi(table, "encoder_cyclic_phase_deg", u::deg, s.table_errors.encoder_cyclic_phase);
    table.Finish();
    Check(table, "servo_table", s.table_errors);
  }

  TomlTableReader procedure = top.Table("procedure");
  if (procedure.present()) {
    if (auto v = procedure.Integer("series")) {
      if (*v < 1 || *v > 9) procedure.Fail("series", "must be 1-9");
      s.procedure.series = static_cast<int>(*v);
    }
    ReadSi(procedure, "precise_angle_deg", u::deg, s.reduction.precise_angle_rad, Rule::kPositive);
    if (auto v = procedure.Integer("timings")) {
      if (*v < 1 || *v > 100) procedure.Fail("timings", "must be 1-100");
      s.reduction.timings = static_cast<int>(*v);
    }
    ReadSi(procedure, "settle_s", u::s, s.procedure.settle_s, Rule::kPositive);
    ReadSi(procedure, "cooling_s", u::s, s.procedure.cooling_s, Rule::kPositive);
    ReadSi(procedure, "sample_rate_hz", u::Hz, s.procedure.sample_rate_hz, Rule::kPositive);
    ReadSi(procedure, "turn_on_bias_sigma_deg_per_h", u::deg_per_h, s.turn_on_bias_sigma,
           Rule::kNonNegative);
    procedure.Finish();
    Check(procedure, "procedure", s.reduction);
  }
  ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::io
