// The loaded-beam threshold scenario of an accelerometer (accel_threshold_scenario.h).
#include "gyrolab/jobs/accel/accel_threshold_scenario.h"

#include <cmath>
#include <string>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/accel_parameters.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace u = gyrolab::units;
namespace {

std::vector<double> Kilograms(const std::vector<double>& grams) {
  std::vector<double> kg;
  for (double m : grams) kg.push_back((m * u::gram).si());
  return kg;
}

}  // namespace

AccelThresholdScenario DefaultAccelThresholdScenario() {
  AccelThresholdScenario s;
  s.site = scenario::LabSite();
  s.simulator.step_ns = 1'000'000;
  s.accelerometer.parameters = instruments::VerticalReferenceAccel();
  s.beam.length_m = 0.5;
  s.beam.flexural_rigidity = 100.0;
  s.trial_loads_kg = Kilograms({200, 160, 120, 100, 80, 60, 50, 40, 30, 20});
  s.sensitivity_loads_kg = s.trial_loads_kg;
  return s;
}

AccelThresholdScenario ParseAccelThresholdScenario(std::string_view text,
                                                   const std::string& source) {
  return ParseAccelThresholdScenario(scenario::ParseScenarioDocument(text, source));
}

AccelThresholdScenario ParseAccelThresholdScenario(const scenario::ScenarioDocument& doc) {
  AccelThresholdScenario s = DefaultAccelThresholdScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, s.procedure, s.name, s.seed, s.site);
  scenario::ReadAccelerometer(top.Table("accelerometer"), s.accelerometer);
  s.simulator.step_ns = s.accelerometer.rung == 3 ? 10'000 : 1'000'000;

  scenario::TomlTableReader beam = top.Table("beam");
  if (beam.present()) {
    scenario::ReadSi(beam, "length_m", u::m, s.beam.length_m, scenario::Rule::kPositive);
    if (auto v = beam.Number("flexural_rigidity_N_m2", s.beam.flexural_rigidity)) {
      if (!(*v > 0)) beam.Fail("flexural_rigidity_N_m2", "must be > 0 (E·I of the beam)");
      s.beam.flexural_rigidity = *v;
    }
    if (auto v = beam.Number("rigidity_error_ppm")) {
      if (!(std::fabs(*v) < 1e5)) beam.Fail("rigidity_error_ppm", "must be below 1e5 ppm");
      s.beam.rigidity_error = (*v * u::ppm).si();
    }
    if (auto v = beam.Number("sensitivity_base_tilt_deg")) {
      if (!(*v >= 0 && *v < 90)) {
        beam.Fail("sensitivity_base_tilt_deg",
                  "must be in [0, 90) deg (0: no sensitivity run; at 90° a tilt about HA gives "
                  "no first-order input)");
      }
      s.sensitivity_base_tilt_rad = (*v * u::deg).si();
    }
    beam.Finish();
  }

  scenario::TomlTableReader test = top.Table("test");
  if (test.present()) {
    for (const char* key : {"trial_loads_g", "sensitivity_loads_g"}) {
      if (auto loads = test.NumberArray(key)) {
        if (loads->empty()) test.Fail(key, "give at least one trial load");
        for (double m : *loads) {
          if (!(m > 0 && m <= 1e5)) test.Fail(key, "each trial load must be in (0, 1e5] g");
        }
        (std::string(key) == "trial_loads_g" ? s.trial_loads_kg : s.sensitivity_loads_kg) =
            Kilograms(*loads);
      }
    }
    if (auto v = test.Number("fraction", s.fraction)) {
      if (!(*v > 0 && *v < 1)) test.Fail("fraction", "must be in (0, 1) (IEEE: 0.5)");
      s.fraction = *v;
    }
    if (auto v = test.Number("settle_s", s.test.settle_s)) s.test.settle_s = *v;
    if (auto v = test.Number("record_s", s.test.record_s)) s.test.record_s = *v;
    if (auto v = test.Number("sample_rate_hz", s.test.sample_rate_hz)) s.test.sample_rate_hz = *v;
    if (auto v = test.Integer("batches", s.batches)) {
      if (*v < 2 || *v > 1000) test.Fail("batches", "must be 2 to 1000");
      s.batches = static_cast<int>(*v);
    }
    if (s.test.record_s * s.test.sample_rate_hz < 2.0 * s.batches) {
      test.Fail("record_s",
                "gives fewer than 2 samples per batch: raise record_s or lower batches");
    }
    s.test.loads_kg = procedures::AlternatingLoads(s.trial_loads_kg);
    try {
      s.test.Validate();
    } catch (const ParameterError& e) {
      throw ConfigError(test.Where("") + "[test]: " + e.what());
    }
    test.Finish();
  }
  s.test.loads_kg = procedures::AlternatingLoads(s.trial_loads_kg);
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
