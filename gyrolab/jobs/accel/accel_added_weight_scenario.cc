// The added-weight scenario of an accelerometer (accel_added_weight_scenario.h).
#include "gyrolab/jobs/accel/accel_added_weight_scenario.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace u = gyrolab::units;

AccelAddedWeightScenario DefaultAccelAddedWeightScenario() {
  AccelAddedWeightScenario s;
  s.site = scenario::LabSite();
  s.simulator.step_ns = 1'000'000;
  return s;
}

AccelAddedWeightScenario ParseAccelAddedWeightScenario(std::string_view text,
                                                       const std::string& source) {
  return ParseAccelAddedWeightScenario(scenario::ParseScenarioDocument(text, source));
}

AccelAddedWeightScenario ParseAccelAddedWeightScenario(const scenario::ScenarioDocument& doc) {
  AccelAddedWeightScenario s = DefaultAccelAddedWeightScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, s.procedure, s.name, s.seed, s.site);
  scenario::ReadAccelerometer(top.Table("accelerometer"), s.accelerometer);
  // The rung-3 loop (500 Hz) needs 10 µs RK4 steps; rung 1 has no dynamics.
  s.simulator.step_ns = s.accelerometer.rung == 3 ? 10'000 : 1'000'000;

  scenario::TomlTableReader weights = top.Table("added_weight");
  if (weights.present()) {
    if (auto v = weights.Number("load_factor_error_ppm")) {
      if (!(std::fabs(*v) < 1e5)) weights.Fail("load_factor_error_ppm", "must be below 1e5 ppm");
      s.load_factor_error = (*v * u::ppm).si();
    }
    if (auto v = weights.Number("load_factor_sigma_ppm")) {
      if (!(*v >= 0 && *v < 1e5)) weights.Fail("load_factor_sigma_ppm", "must be in [0, 1e5) ppm");
      s.load_factor_sigma = (*v * u::ppm).si();
    }
    weights.Finish();
  }

  scenario::TomlTableReader test = top.Table("test");
  if (test.present()) {
    if (auto n = test.NumberArray("load_factors", s.test.load_factors)) {
      for (double x : *n) {
        if (!(x >= 1 && x <= 100)) {
          test.Fail("load_factors", "each load factor must be in [1, 100] (weights only add)");
        }
      }
      s.test.load_factors = *n;
    }
    if (auto a = test.NumberArray("dial_angles_deg")) {
      s.test.dial_angles_rad.clear();
      for (double x : *a) s.test.dial_angles_rad.push_back((x * u::deg).si());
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
    // K0..K3 need four distinct inputs n sin α.
    std::vector<double> inputs;
    for (double n : s.test.load_factors)
      for (double a : s.test.dial_angles_rad) inputs.push_back(std::round(1e9 * n * std::sin(a)));
    std::sort(inputs.begin(), inputs.end());
    if (std::unique(inputs.begin(), inputs.end()) - inputs.begin() < 4) {
      test.Fail("load_factors",
                "the positions give fewer than 4 distinct inputs n sin α: K0, K1, K2, K3 need 4 "
                "(add load factors or dial angles)");
    }
    const double range = s.accelerometer.parameters.CaptureRange() / u::g0.si();
    const double top_n = *std::max_element(s.test.load_factors.begin(), s.test.load_factors.end());
    if (std::isfinite(range) && top_n * s.site.LocalGravity() / u::g0.si() > range) {
      test.Fail("load_factors",
                fmt::format("a load factor of {:g} exceeds the accelerometer's capture range "
                            "{:.3g} g: lighten the weights or raise [accelerometer] "
                            "current_limit_mA",
                            top_n, range));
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
