#include "gyrolab/procedures/catalog/accel_centrifuge.h"

#include <cmath>
#include <string>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"
#include "gyrolab/procedures/catalog/accel_linearity.h"

namespace gyrolab::procedures {

void AccelCentrifugeOptions::Validate() const {
  ValidateAccelTiming("accel-centrifuge", settle_s, record_s, sample_rate_hz);
  Require(!rates_rad_per_s.empty(), "accel-centrifuge rates", "give at least one arm rate");
  for (double w : rates_rad_per_s)
    Require(std::isfinite(w) && w > 0, "accel-centrifuge rates", "must be > 0 rad/s");
}

Procedure AccelCentrifugeTest(const AccelCentrifugeOptions& options) {
  options.Validate();
  Procedure p;
  p.name = "accel-centrifuge";
  int position = 0;
  for (double w : options.rates_rad_per_s) {
    ++position;
    const std::string label = "position " + std::to_string(position) + ": arm " +
                              std::to_string(units::DegreesFromRadians(w)) + " deg/s";
    p.steps.push_back({label, position, Command{"rate_command", {w}}});
    p.steps.push_back({label, position, Dwell{options.settle_s}});
    p.steps.push_back({label, position, Record{options.record_s, 1.0 / options.sample_rate_hz}});
  }
  p.Validate();
  return p;
}

}  // namespace gyrolab::procedures
