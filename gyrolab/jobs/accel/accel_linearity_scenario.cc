// Linearity and centrifuge scenarios of an accelerometer (accel_linearity_scenario.h).
#include "gyrolab/jobs/accel/accel_linearity_scenario.h"

#include <cmath>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/accel_dividing_head.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace u = gyrolab::units;
namespace {}  // namespace

AccelLinearityScenario DefaultAccelLinearityScenario() {
  AccelLinearityScenario s;
  s.site = scenario::LabSite();
  s.simulator.step_ns = 1'000'000;  // rung 1 has no dynamics: 1 ms steps
  s.test.settle_s = 1.0;
  s.test.record_s = 10.0;
  return s;
}

AccelLinearityScenario ParseAccelLinearityScenario(std::string_view text,
                                                   const std::string& source) {
  return ParseAccelLinearityScenario(scenario::ParseScenarioDocument(text, source));
}

AccelLinearityScenario ParseAccelLinearityScenario(const scenario::ScenarioDocument& doc) {
  AccelLinearityScenario s = DefaultAccelLinearityScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, s.procedure, s.name, s.seed, s.site);
  scenario::ReadAccelerometer(top.Table("accelerometer"), s.accelerometer);
  // The rung-3 loop (500 Hz) needs 10 µs RK4 steps; rung 1 has no dynamics. [simulation]
  // step_us overrides either.
  s.simulator.step_ns = s.accelerometer.rung == 3 ? 10'000 : 1'000'000;

  scenario::ReadAccelDividingHead(top.Table("dividing_head"), s.head, s.tilt_about_pa);

  scenario::TomlTableReader test = top.Table("test");
  if (test.present()) {
    if (auto step = test.Number("step_deg")) {
      // The reduction needs the cardinal angles 0, 90, 180, 270°: the step must divide 90°.
      const double n = 90.0 / *step;
      if (!(*step > 0 && *step <= 90) || std::fabs(n - std::round(n)) > 1e-9) {
        test.Fail("step_deg", "must divide 90 deg (e.g. 5, 10, 15, 30, 45, 90)");
      }
      s.test.angles_rad.clear();
      const int count = static_cast<int>(std::round(4 * n));
      for (int k = 0; k < count; ++k) s.test.angles_rad.push_back(k * 2 * kPi / count);
    }
    scenario::ReadDwellTiming(test, s.test.settle_s, s.test.record_s, s.test.sample_rate_hz,
                              s.batches);
    scenario::ValidateAt(test, "[test]", s.test);
    test.Finish();
  }
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
