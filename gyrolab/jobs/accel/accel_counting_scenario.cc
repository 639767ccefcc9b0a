#include "gyrolab/jobs/accel/accel_counting_scenario.h"

#include <cmath>
#include <numbers>

#include "gyrolab/core/error.h"
#include "gyrolab/core/time.h"
#include "gyrolab/scenario/accel_counting_sections.h"
#include "gyrolab/scenario/accel_dividing_head.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace {

using instruments::CountingAccelType;

// A step that resolves the mechanism: the VSA's sum servo (ω_s h ≈ 0.06 at 200 Hz), the PIGA's
// 20 Hz gimbal loop, the pulse loop's clock (its pendulum store is piecewise linear).
TimeNs DefaultStep(const instruments::CountingAccelParameters& p) {
  switch (p.type) {
    case CountingAccelType::kVibratingString:
      return 50'000;
    case CountingAccelType::kPiga:
      return 1'000'000;
    case CountingAccelType::kPulseRebalanced:
      break;
  }
  return SecondsToNs(1.0 / p.pulse.clock_hz);
}

}  // namespace

AccelCountingScenario DefaultAccelCountingScenario() {
  AccelCountingScenario s;
  s.site = scenario::LabSite();
  s.test.settle_s = 2.0;
  s.test.record_s = 20.0;
  s.simulator.step_ns = DefaultStep(s.accelerometer);
  return s;
}

AccelCountingScenario ParseAccelCountingScenario(std::string_view text, const std::string& source) {
  return ParseAccelCountingScenario(scenario::ParseScenarioDocument(text, source));
}

AccelCountingScenario ParseAccelCountingScenario(const scenario::ScenarioDocument& doc) {
  AccelCountingScenario s = DefaultAccelCountingScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, s.procedure, s.name, s.seed, s.site);
  scenario::ReadCountingAccelerometer(top.Table("accelerometer"), s.accelerometer);
  s.simulator.step_ns = DefaultStep(s.accelerometer);
  scenario::ReadAccelDividingHead(top.Table("dividing_head"), s.head, s.tilt_about_pa);

  scenario::TomlTableReader test = top.Table("test");
  if (test.present()) {
    if (auto step = test.Number("step_deg")) {
      // Symmetric positions in all four quadrants: the step divides 90°.
      const double n = 90.0 / *step;
      if (!(*step > 0 && *step <= 90) || std::fabs(n - std::round(n)) > 1e-9) {
        test.Fail("step_deg", "must divide 90 deg (e.g. 5, 10, 15, 30, 45, 90)");
      }
      s.test.angles_rad.clear();
      const int count = static_cast<int>(std::round(4 * n));
      for (int k = 0; k < count; ++k) {
        s.test.angles_rad.push_back(k * 2 * std::numbers::pi / count);
      }
    }
    if (auto v = test.Number("settle_s", s.test.settle_s)) s.test.settle_s = *v;
    if (auto v = test.Number("record_s", s.test.record_s)) s.test.record_s = *v;
    if (auto v = test.Number("sample_rate_hz", s.test.sample_rate_hz)) s.test.sample_rate_hz = *v;
    if (auto v = test.Integer("batches", s.batches)) {
      if (*v < 2 || *v > 1000) test.Fail("batches", "must be 2 to 1000");
      s.batches = static_cast<int>(*v);
    }
    // Each batch needs a first and a last count.
    if (s.test.record_s * s.test.sample_rate_hz < s.batches) {
      test.Fail("record_s", "gives fewer samples than batches: raise record_s or lower batches");
    }
    try {
      s.test.Validate();
    } catch (const ParameterError& e) {
      throw ConfigError(test.Where("") + "[test]: " + e.what());
    }
    test.Finish();
  }
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
