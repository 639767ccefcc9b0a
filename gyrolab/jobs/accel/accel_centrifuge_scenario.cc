// The centrifuge scenario of an accelerometer (accel_centrifuge_scenario.h).
#include "gyrolab/jobs/accel/accel_centrifuge_scenario.h"

#include <cmath>
#include <string>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace u = gyrolab::units;
namespace {}  // namespace

std::vector<double> AccelCentrifugeScenario::Rates() const {
  std::vector<double> rates;
  for (double n : levels_g) rates.push_back(std::sqrt(n * u::g0.si() / centrifuge.radius_m));
  return rates;
}

AccelCentrifugeScenario DefaultAccelCentrifugeScenario() {
  AccelCentrifugeScenario s;
  s.site = scenario::LabSite();
  s.simulator.step_ns = 1'000'000;
  s.test.settle_s = 1.0;
  s.test.record_s = 10.0;
  return s;
}

AccelCentrifugeScenario ParseAccelCentrifugeScenario(std::string_view text,
                                                     const std::string& source) {
  return ParseAccelCentrifugeScenario(scenario::ParseScenarioDocument(text, source));
}

AccelCentrifugeScenario ParseAccelCentrifugeScenario(const scenario::ScenarioDocument& doc) {
  AccelCentrifugeScenario s = DefaultAccelCentrifugeScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, s.procedure, s.name, s.seed, s.site);
  scenario::ReadAccelerometer(top.Table("accelerometer"), s.accelerometer);
  // The rung-3 loop (500 Hz) needs 10 µs RK4 steps; rung 1 has no dynamics. [simulation]
  // step_us overrides either.
  s.simulator.step_ns = s.accelerometer.rung == 3 ? 10'000 : 1'000'000;

  scenario::TomlTableReader arm = top.Table("centrifuge");
  if (arm.present()) {
    if (auto r = arm.Number("radius_m", s.centrifuge.radius_m)) {
      if (!(*r > 0 && *r <= 100)) {
        arm.Fail("radius_m",
                 "[centrifuge] radius_m must be > 0 (and <= 100) m: the distance from the spin "
                 "axis to the accelerometer's proof mass");
      }
      s.centrifuge.radius_m = *r;
    }
    if (auto v = arm.Number("radius_error_m", s.centrifuge.radius_error_m)) {
      if (!(std::fabs(*v) < 0.1 * s.centrifuge.radius_m)) {
        arm.Fail("radius_error_m", "must be below a tenth of radius_m");
      }
      s.centrifuge.radius_error_m = *v;
    }
    if (auto v = arm.Number("rate_scale_error_ppm")) {
      if (!(std::fabs(*v) < 1e5)) arm.Fail("rate_scale_error_ppm", "must be below 1e5 ppm");
      s.centrifuge.rate_scale_error = (*v * u::ppm).si();
    }
    scenario::ReadSi(arm, "rate_offset_deg_per_s", u::deg_per_s, s.centrifuge.rate_offset);
    scenario::ReadSi(arm, "radius_sigma_m", u::m, s.radius_sigma_m, scenario::Rule::kNonNegative);
    scenario::ReadSi(arm, "rate_sigma_deg_per_s", u::deg_per_s, s.rate_sigma,
                     scenario::Rule::kNonNegative);
    arm.Finish();
  }

  scenario::TomlTableReader test = top.Table("test");
  if (test.present()) {
    if (auto levels = test.NumberArray("levels_g", s.levels_g)) {
      if (levels->size() < 4) {
        test.Fail("levels_g", "needs 4 or more levels to fit K0, K1, K2, K3");
      }
      for (double n : *levels) {
        if (!(n > 0 && n <= 1000)) test.Fail("levels_g", "each level must be in (0, 1000] g");
      }
      s.levels_g = *levels;
    }
    scenario::ReadDwellTiming(test, s.test.settle_s, s.test.record_s, s.test.sample_rate_hz,
                              s.batches);
    test.Finish();
  }
  const double capture_range = s.accelerometer.parameters.CaptureRange();
  for (double n : s.levels_g) {
    if (std::isfinite(capture_range) && n * u::g0.si() > capture_range) {
      test.Fail("levels_g", "a level of " + std::to_string(n) +
                                " g exceeds the accelerometer's capture range of " +
                                std::to_string(capture_range / u::g0.si()) +
                                " g: lower the levels or raise [accelerometer] current_limit_mA");
    }
  }
  s.test.rates_rad_per_s = s.Rates();
  for (double w : s.test.rates_rad_per_s) {
    if (!(w <= s.centrifuge.max_rate)) {
      test.Fail("levels_g",
                "needs an arm rate above the centrifuge's 100 rad/s: lower the "
                "levels or lengthen radius_m");
    }
  }
  scenario::ValidateAt(test, "[test]", s.test);
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
