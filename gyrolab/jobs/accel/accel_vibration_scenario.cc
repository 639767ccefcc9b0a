// The shaker scenario of an accelerometer (accel_vibration_scenario.h).
#include "gyrolab/jobs/accel/accel_vibration_scenario.h"

#include <cmath>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace u = gyrolab::units;

AccelVibrationScenario DefaultAccelVibrationScenario() {
  AccelVibrationScenario s;
  s.site = scenario::LabSite();
  s.accelerometer.rung = 3;
  s.accelerometer.parameters.markov_sigma = 0.0;
  s.simulator.step_ns = 10'000;
  return s;
}

AccelVibrationScenario ParseAccelVibrationScenario(std::string_view text,
                                                   const std::string& source) {
  return ParseAccelVibrationScenario(scenario::ParseScenarioDocument(text, source));
}

AccelVibrationScenario ParseAccelVibrationScenario(const scenario::ScenarioDocument& doc) {
  AccelVibrationScenario s = DefaultAccelVibrationScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, s.procedure, s.name, s.seed, s.site);
  scenario::TomlTableReader accel = top.Table("accelerometer");
  scenario::ReadAccelerometer(accel, s.accelerometer);
  if (s.accelerometer.rung != 3) {
    accel.Fail("rung",
               "must be 3 for the vibration test: the captured loop's dynamics (the pendulum's "
               "angle oscillation, the coil current's) are what rectifies");
  }

  scenario::TomlTableReader test = top.Table("test");
  if (test.present()) {
    if (auto v = test.NumberArray("angles_deg")) {
      s.test.angles_rad.clear();
      for (double a : *v) {
        if (!(std::fabs(a) <= 180)) test.Fail("angles_deg", "each angle must be within ±180°");
        s.test.angles_rad.push_back((a * u::deg).si());
      }
    }
    if (auto v = test.NumberArray("frequencies_hz", s.test.frequencies_hz)) {
      if (v->empty()) test.Fail("frequencies_hz", "needs at least one frequency");
      for (double f : *v) {
        if (!(f > 0 && f <= 1e5)) test.Fail("frequencies_hz", "each must be in (0, 1e5] Hz");
      }
      s.test.frequencies_hz = *v;
    }
    if (auto v = test.NumberArray("amplitudes_g")) {
      if (v->empty()) test.Fail("amplitudes_g", "needs at least one amplitude");
      s.test.amplitudes_mps2.clear();
      for (double a : *v) {
        if (!(a > 0 && a <= 100)) test.Fail("amplitudes_g", "each must be in (0, 100] g peak");
        s.test.amplitudes_mps2.push_back((a * u::g0).si());
      }
    }
    if (auto v = test.Boolean("cross_axis", s.test.cross_axis)) s.test.cross_axis = *v;
    scenario::ReadSi(test, "settle_s", u::s, s.test.settle_s, scenario::Rule::kPositive);
    scenario::ReadSi(test, "record_s", u::s, s.test.record_s, scenario::Rule::kPositive);
    if (auto v = test.Number("sample_rate_hz", s.test.sample_rate_hz)) {
      if (!(*v > 0)) test.Fail("sample_rate_hz", "must be > 0");
      s.test.sample_rate_hz = *v;
    }
    if (auto v = test.Integer("batches", s.batches)) {
      if (*v < 2 || *v > 1000) test.Fail("batches", "must be 2 to 1000");
      s.batches = static_cast<int>(*v);
    }
    for (double f : s.test.frequencies_hz) {
      const double cycles = f * s.test.record_s;
      if (std::fabs(cycles - std::round(cycles)) > 1e-6 * std::max(1.0, cycles)) {
        test.Fail("record_s", "must hold a whole number of cycles of every frequency (" +
                                  std::to_string(f) + " Hz gives " + std::to_string(cycles) +
                                  "): the mean current rectifies over whole cycles only");
      }
    }
    for (double f : s.test.frequencies_hz) {
      if (!(s.test.sample_rate_hz > 4 * f)) {
        test.Fail("sample_rate_hz",
                  "must exceed 4 × the highest frequency (" + std::to_string(f) + " Hz)");
      }
    }
    test.Finish();
  }
  const double capture = s.accelerometer.parameters.CaptureRange();
  for (double a : s.test.amplitudes_mps2) {
    if (std::isfinite(capture) && a + s.site.LocalGravity() > capture) {
      test.Fail("amplitudes_g", "an amplitude of " + std::to_string(a / u::g0.si()) +
                                    " g on the 1 g input exceeds the capture range of " +
                                    std::to_string(capture / u::g0.si()) + " g");
    }
  }
  try {
    s.test.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(test.Where("") + "[test]: " + e.what());
  }
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
