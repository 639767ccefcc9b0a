// Dividing-head accelerometer scenarios (accel_tilt_scenario.h).
#include "gyrolab/jobs/accel/accel_tilt_scenario.h"

#include <cmath>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/accel_dividing_head.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace u = gyrolab::units;

AccelTiltScenario DefaultAccelTiltScenario(bool acceptance) {
  AccelTiltScenario s;
  s.site = scenario::LabSite();
  s.simulator.step_ns = 1'000'000;  // rung 1 has no dynamics: 1 ms steps
  if (acceptance) {
    s.name = "acceptance test of an inertial-grade accelerometer on the dividing head";
    s.procedure = "accel-acceptance";
    s.cold_starts = 5;
    s.soak_temperatures_K = {334.0, 344.0, 354.0};
    s.continuous_stretches = 5;
    // The handbook's acceptance figures (pp. 56-59), in the figures' units.
    s.limits = {BuiltInLimit("tilt.B1", -1e-4, 1e-4), BuiltInLimit("tilt.B2", -1e-4, 1e-4),
                BuiltInLimit("tilt.BD", -1e-4, 1e-4), BuiltInLimit("hinge.beta_mrad", -0.05, 0.05),
                BuiltInLimit("day_to_day.zero_uncertainty_mrad", std::nullopt, 0.1)};
  }
  return s;
}

AccelTiltScenario ParseAccelTiltScenario(std::string_view text, const std::string& source,
                                         bool acceptance) {
  return ParseAccelTiltScenario(scenario::ParseScenarioDocument(text, source), acceptance);
}

AccelTiltScenario ParseAccelTiltScenario(const scenario::ScenarioDocument& doc, bool acceptance) {
  const toml::table& root = doc.root;
  AccelTiltScenario s = DefaultAccelTiltScenario(acceptance);
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, s.procedure, s.name, s.seed, s.site);
  scenario::ReadAccelerometer(top.Table("accelerometer"), s.accelerometer);
  // The rung-3 loop (500 Hz) needs 10 µs RK4 steps; rung 1 has no dynamics. [simulation]
  // step_us overrides either.
  s.simulator.step_ns = s.accelerometer.rung == 3 ? 10'000 : 1'000'000;

  scenario::ReadAccelDividingHead(top.Table("dividing_head"), s.head, s.tilt_about_pa);

  scenario::TomlTableReader test = top.Table("test");
  if (test.present()) {
    if (auto v = test.Number("settle_s", s.dial.settle_s)) s.dial.settle_s = *v;
    if (auto v = test.Number("record_s", s.dial.record_s)) s.dial.record_s = *v;
    if (auto v = test.Number("sample_rate_hz", s.dial.sample_rate_hz)) s.dial.sample_rate_hz = *v;
    if (auto v = test.Integer("batches", s.batches)) {
      if (*v < 2 || *v > 1000) test.Fail("batches", "must be 2 to 1000");
      s.batches = static_cast<int>(*v);
    }
    if (auto v = test.Boolean("hinge", s.hinge)) s.hinge = *v;
    if (auto v = test.Integer("cold_starts", s.cold_starts)) {
      if (*v < 1 || *v > 1000) test.Fail("cold_starts", "must be 1 to 1000");
      s.cold_starts = static_cast<int>(*v);
    }
    if (auto v = test.NumberArray("soak_temperatures_K", s.soak_temperatures_K)) {
      for (double t : *v) {
        if (!(t > 0 && t < 1000)) test.Fail("soak_temperatures_K", "must be in (0, 1000) K");
      }
      if (v->size() == 1)
        test.Fail("soak_temperatures_K", "needs 2 or more temperatures (or none)");
      s.soak_temperatures_K = *v;
    }
    if (auto v = test.Integer("continuous_stretches", s.continuous_stretches)) {
      if (*v != 0 && (*v < 2 || *v > 10000)) {
        test.Fail("continuous_stretches", "must be 0 (no continuous run) or 2 to 10000");
      }
      s.continuous_stretches = static_cast<int>(*v);
    }
    scenario::ReadSi(test, "step_deg", u::deg, s.step_rad);
    try {
      s.dial.Validate();
    } catch (const ParameterError& e) {
      throw ConfigError(test.Where("") + "[test]: " + e.what());
    }
    test.Finish();
  }
  scenario::ReadSimulator(top.Table("simulation"), s.simulator);

  if (auto limits = ReadLimits(root, top)) {
    if (!acceptance) {
      throw ConfigError(top.Table("limits").Where("") +
                        "[limits]: only an accel-acceptance scenario judges limits; set "
                        "[scenario] procedure = \"accel-acceptance\" or remove the table");
    }
    s.limits = std::move(*limits);
  }
  top.Finish();
  return s;
}

}  // namespace gyrolab::jobs
