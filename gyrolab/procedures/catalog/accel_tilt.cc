// Dividing-head procedures of an accelerometer (accel_tilt.h).
#include "gyrolab/procedures/catalog/accel_tilt.h"

#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"
#include "gyrolab/lab/dividing_head.h"

namespace gyrolab::procedures {
namespace {

void AddPosition(Procedure& p, int position, double angle_rad, const DialTestOptions& o) {
  const std::string label =
      fmt::format("position {}: dial {:g}°", position, units::DegreesFromRadians(angle_rad));
  p.steps.push_back({label, position, Command{lab::DividingHead::kDialAngle, {angle_rad}}});
  p.steps.push_back({label + " settle", position, Dwell{o.settle_s}});
  p.steps.push_back({label, position, Record{o.record_s, 1.0 / o.sample_rate_hz}});
}

}  // namespace

void DialTestOptions::Validate() const {
  Require(settle_s > 0 && std::isfinite(settle_s),
          fmt::format("dial test settle_s = {:g}", settle_s), "must be > 0 s");
  Require(record_s > 0 && std::isfinite(record_s),
          fmt::format("dial test record_s = {:g}", record_s), "must be > 0 s");
  Require(sample_rate_hz > 0 && std::isfinite(sample_rate_hz),
          fmt::format("dial test sample_rate_hz = {:g}", sample_rate_hz), "must be > 0 Hz");
}

Procedure DialSequence(const std::string& name, const std::vector<double>& angles_rad,
                       const DialTestOptions& options) {
  options.Validate();
  Require(!angles_rad.empty(), "dial sequence '" + name + "'", "needs at least one angle");
  Procedure p{name, {}};
  int position = 0;
  for (double a : angles_rad) AddPosition(p, ++position, a, options);
  p.Validate();
  return p;
}

Procedure FourPointTiltTest(const DialTestOptions& options, int repeats) {
  Require(repeats >= 1 && repeats <= 1000, fmt::format("four-point tilt repeats = {}", repeats),
          "must be 1 to 1000");
  std::vector<double> angles;
  for (int k = 0; k < repeats; ++k) {
    for (double a : {0.0, kPi / 2, kPi, 3 * kPi / 2}) angles.push_back(a);
  }
  return DialSequence("accel-four-point-tilt", angles, options);
}

Procedure HingeAxisTest(const DialTestOptions& options) {
  return DialSequence("accel-hinge-axis", {0.0, kPi}, options);
}

void ContinuousZeroOptions::Validate() const {
  dial.Validate();
  Require(stretches >= 2 && stretches <= 10000,
          fmt::format("continuous zero run stretches = {}", stretches), "must be 2 to 10000");
  Require(std::isfinite(step_rad) && std::fabs(step_rad) < 2 * kPi,
          fmt::format("continuous zero run step_rad = {:g}", step_rad),
          "must be finite and below one turn");
  Require(step_s > 0 && std::isfinite(step_s),
          fmt::format("continuous zero run step_s = {:g}", step_s), "must be > 0 s");
}

Procedure ContinuousZeroRun(const ContinuousZeroOptions& options) {
  options.Validate();
  Procedure p{"accel-continuous-zero", {}};
  const DialTestOptions& o = options.dial;
  for (int k = 1; k <= options.stretches; ++k) {
    if (k > 1) {
      const std::string label = fmt::format("step disturbance {}", k - 1);
      p.steps.push_back({label, k, Command{lab::DividingHead::kDialAngle, {options.step_rad}}});
      p.steps.push_back({label, k, Dwell{options.step_s}});
    }
    const std::string label = fmt::format("stretch {}: dial 0°", k);
    p.steps.push_back({label, k, Command{lab::DividingHead::kDialAngle, {0.0}}});
    p.steps.push_back({label + " settle", k, Dwell{o.settle_s}});
    p.steps.push_back({label, k, Record{o.record_s, 1.0 / o.sample_rate_hz}});
  }
  p.Validate();
  return p;
}

}  // namespace gyrolab::procedures
