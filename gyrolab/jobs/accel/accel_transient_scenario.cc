// The transient-response scenario of an accelerometer (accel_transient_scenario.h).
#include "gyrolab/jobs/accel/accel_transient_scenario.h"

#include <algorithm>
#include <cmath>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/lab_site.h"
#include "gyrolab/scenario/sections.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {
namespace u = gyrolab::units;

double HoldTorque(const instruments::PendulousAccelParameters& p, double factor) {
  const double stiffness = p.ElectricalStiffness() + p.hinge_spring;
  const double restoring = std::min(
      p.EffectiveTorquerScaleFactor() * p.CurrentCapacity() + p.hinge_spring * p.stop_angle,
      stiffness * p.stop_angle);
  return factor * (restoring + p.Pendulosity() * u::g0.si());
}

AccelTransientScenario DefaultAccelTransientScenario() {
  AccelTransientScenario s;
  s.site = scenario::LabSite();
  s.accelerometer.rung = 3;
  s.simulator.step_ns = 10'000;  // the 500 Hz loop and its stops (ω_s = 10 ω_n) need 10 µs
  s.test.hold_torque = HoldTorque(s.accelerometer.parameters, s.hold_torque_factor);
  return s;
}

AccelTransientScenario ParseAccelTransientScenario(std::string_view text,
                                                   const std::string& source) {
  return ParseAccelTransientScenario(scenario::ParseScenarioDocument(text, source));
}

AccelTransientScenario ParseAccelTransientScenario(const scenario::ScenarioDocument& doc) {
  AccelTransientScenario s = DefaultAccelTransientScenario();
  scenario::TomlTableReader top = doc.Reader();
  scenario::ReadSharedSections(top, s.procedure, s.name, s.seed, s.site);
  scenario::TomlTableReader accel = top.Table("accelerometer");
  scenario::ReadAccelerometer(accel, s.accelerometer);
  if (s.accelerometer.rung != 3) {
    accel.Fail("rung",
               "must be 3 for the transient-response test: rung 1 (the model equation) has no "
               "dynamics to respond with");
  }

  scenario::TomlTableReader test = top.Table("test");
  std::string ia = "up";
  if (test.present()) {
    if (auto v = test.String("input")) {
      if (*v == "release") {
        s.test.input = procedures::TransientInput::kRelease;
      } else if (*v == "tilt-step") {
        s.test.input = procedures::TransientInput::kTiltStep;
      } else {
        test.Fail("input", "must be \"release\" (off the stops) or \"tilt-step\"");
      }
    }
    if (auto v = test.String("ia", ia)) {
      if (*v != "up" && *v != "down" && *v != "horizontal") {
        test.Fail("ia", "must be \"up\", \"down\" or \"horizontal\"");
      }
      ia = *v;
    }
    if (auto v = test.Number("hold_torque_factor", s.hold_torque_factor)) {
      if (!(std::fabs(*v) > 1.0 && std::fabs(*v) <= 100.0)) {
        test.Fail("hold_torque_factor",
                  "|factor| must be in (1, 100]: a smaller torque cannot hold the pendulum on its "
                  "stop against the loop");
      }
      s.hold_torque_factor = *v;
    }
    scenario::ReadSi(test, "settle_ms", u::ms, s.test.settle_s, scenario::Rule::kPositive);
    scenario::ReadSi(test, "hold_ms", u::ms, s.test.hold_s, scenario::Rule::kPositive);
    scenario::ReadSi(test, "response_ms", u::ms, s.test.response_s, scenario::Rule::kPositive);
    if (auto v = test.Number("sample_rate_hz", s.test.sample_rate_hz)) {
      if (!(*v >= 100 && *v <= 1e6)) test.Fail("sample_rate_hz", "must be 100 to 1e6 Hz");
      s.test.sample_rate_hz = *v;
    }
    if (auto v = test.Integer("repeats", s.test.repeats)) {
      if (*v < 1 || *v > 1000) test.Fail("repeats", "must be 1 to 1000");
      s.test.repeats = static_cast<int>(*v);
    }
    if (auto v = test.Number("settling_band_percent")) {
      if (!(*v > 0 && *v < 50)) test.Fail("settling_band_percent", "must be in (0, 50) %");
      s.settling_band = *v / 100.0;
    }
    test.Finish();
  }
  if (ia == "horizontal" && s.test.input == procedures::TransientInput::kTiltStep) {
    test.Fail("ia", "a tilt step starts from IA horizontal: choose \"up\" or \"down\"");
  }
  // IA up: PA north; IA down: PA south; IA horizontal (north): PA down. HA is west in all.
  if (ia == "up") s.test.orientation = {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, 0)};
  if (ia == "down") s.test.orientation = {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(-1, 0, 0)};
  if (ia == "horizontal") s.test.orientation = s.test.step_from;
  const auto& p = s.accelerometer.parameters;
  s.test.hold_torque = HoldTorque(p, s.hold_torque_factor);
  if (s.test.input == procedures::TransientInput::kTiltStep) s.test.hold_torque = 0.0;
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
