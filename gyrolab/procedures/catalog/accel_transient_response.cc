#include "gyrolab/procedures/catalog/accel_transient_response.h"

#include <cmath>
#include <string>

#include "gyrolab/core/contracts.h"

namespace gyrolab::procedures {
namespace {

void RequireFinitePositive(double v, const char* what) {
  Require(std::isfinite(v) && v > 0, what, "must be finite and > 0");
}

}  // namespace

void AccelTransientOptions::Validate() const {
  RequireFinitePositive(settle_s, "transient-response test settle_s");
  RequireFinitePositive(hold_s, "transient-response test hold_s");
  RequireFinitePositive(response_s, "transient-response test response_s");
  RequireFinitePositive(sample_rate_hz, "transient-response test sample_rate_hz");
  Require(hold_s * sample_rate_hz >= 2.0 - 1e-9, "transient-response test hold_s",
          "must hold at least 2 samples before the release");
  Require(repeats >= 1 && repeats <= 1000, "transient-response test repeats", "must be 1 to 1000");
  if (input == TransientInput::kRelease) {
    Require(std::isfinite(hold_torque) && hold_torque != 0.0, "transient-response test hold_torque",
            "must be finite and non-zero for a release");
  }
}

Procedure AccelTransientResponseTest(const AccelTransientOptions& o) {
  o.Validate();
  const double dt = 1.0 / o.sample_rate_hz;
  // A whole number of samples covering at least `seconds`.
  auto whole = [&](double seconds) { return std::ceil(seconds / dt - 1e-9) * dt; };
  Procedure p{"accel-transient-response", {}};
  const bool release = o.input == TransientInput::kRelease;
  p.steps.push_back({"test torque off", 0, Command{"test_torque", {0.0}}});
  if (release) p.steps.push_back({"case at the test orientation", 0, MoveTo{o.orientation}});
  for (int k = 1; k <= o.repeats; ++k) {
    const std::string n = "repeat " + std::to_string(k);
    if (release) {
      p.steps.push_back({n + ": test torque on", k, Command{"test_torque", {o.hold_torque}}});
    } else {
      p.steps.push_back({n + ": tilt back", k, MoveTo{o.step_from}});
    }
    p.steps.push_back({n + ": settle", k, Dwell{o.settle_s}});
    p.steps.push_back({n + (release ? ": on the stop" : ": before the step"), 2 * k - 1,
                       Record{whole(o.hold_s), dt}});
    if (release) {
      p.steps.push_back({n + ": release", k, Command{"test_torque", {0.0}}});
    } else {
      p.steps.push_back({n + ": tilt step", k, MoveTo{o.orientation}});
    }
    p.steps.push_back({n + (release ? ": released" : ": after the step"), 2 * k,
                       Record{whole(o.response_s), dt}});
  }
  p.Validate();
  return p;
}

}  // namespace gyrolab::procedures
