#include "gyrolab/procedures/catalog/torquer_linearity.h"

#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/records/servo_positions.h"

namespace gyrolab::procedures {

void TorquerLinearityOptions::Validate() const {
  Require(std::isfinite(null_current_A), "torquer linearity null_current", "must be finite");
  Require(!steps_A.empty(), "torquer linearity steps", "needs at least one current step");
  for (double step : steps_A) {
    Require(step > 0 && std::isfinite(step), "torquer linearity steps",
            "every current step must be > 0 A");
  }
  Require(settle_s > 0 && record_s > 0 && sample_rate_hz > 0 && std::isfinite(settle_s) &&
              std::isfinite(record_s) && std::isfinite(sample_rate_hz),
          "torquer linearity settle_s, record_s, sample_rate_hz", "must be > 0");
}

TorquerLinearityOptions DefaultTorquerLinearityOptions() {
  TorquerLinearityOptions o;
  o.orientation = records::ServoPositionOrientation(1);
  return o;
}

Procedure TorquerLinearityTest(const TorquerLinearityOptions& options) {
  options.Validate();
  Procedure p{"torquer-linearity", {}};
  const double period = 1.0 / options.sample_rate_hz;
  const double record_s = std::ceil(options.record_s / period - 1e-9) * period;
  p.steps.push_back({"turn on", 0, Command{"turn_on_bias", {0.0}}});
  p.steps.push_back({"position", 0, MoveTo{options.orientation}});
  int level = 0;
  auto add_level = [&](double current, const std::string& what) {
    ++level;
    const std::string label = fmt::format("level {}: {} ({:.6g} mA)", level, what, current * 1e3);
    p.steps.push_back({label, level, Command{"torquer_current_command", {current}}});
    p.steps.push_back({label + " settle", level, Dwell{options.settle_s}});
    p.steps.push_back({label, level, Record{record_s, period}});
  };
  const double i0 = options.null_current_A;
  add_level(i0, "null current");
  for (double step : options.steps_A) {
    add_level(i0 + step, fmt::format("increased by {:.6g} mA", step * 1e3));
    add_level(i0 - step, fmt::format("decreased by {:.6g} mA", step * 1e3));
  }
  p.Validate();
  return p;
}

}  // namespace gyrolab::procedures
