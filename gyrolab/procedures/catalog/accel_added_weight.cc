#include "gyrolab/procedures/catalog/accel_added_weight.h"

#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"
#include "gyrolab/lab/added_weight.h"
#include "gyrolab/procedures/catalog/accel_linearity.h"

namespace gyrolab::procedures {

void AccelAddedWeightOptions::Validate() const {
  ValidateAccelTiming("accel-added-weight", settle_s, record_s, sample_rate_hz);
  Require(!load_factors.empty() && !dial_angles_rad.empty(), "accel-added-weight positions",
          "give at least one load factor and one dial angle");
  for (double n : load_factors) {
    Require(std::isfinite(n) && n >= 1.0, fmt::format("accel-added-weight load factor {:g}", n),
            "must be >= 1 (weights only add to the pendulum)");
  }
  for (double a : dial_angles_rad) {
    Require(std::isfinite(a), "accel-added-weight dial angle", "must be finite");
  }
}

Procedure AccelAddedWeightTest(const AccelAddedWeightOptions& options) {
  options.Validate();
  Procedure p;
  p.name = "accel-added-weight";
  int position = 0;
  for (double a : options.dial_angles_rad) {
    for (double n : options.load_factors) {
      ++position;
      const std::string label = fmt::format("position {}: dial {:g} deg, load factor {:g}",
                                            position, units::DegreesFromRadians(a), n);
      p.steps.push_back({label, position, Command{lab::AddedWeightRig::kDialAngle, {a}}});
      p.steps.push_back({label, position, Command{lab::AddedWeightRig::kLoadFactor, {n}}});
      p.steps.push_back({label, position, Dwell{options.settle_s}});
      p.steps.push_back({label, position, Record{options.record_s, 1.0 / options.sample_rate_hz}});
    }
  }
  p.Validate();
  return p;
}

}  // namespace gyrolab::procedures
