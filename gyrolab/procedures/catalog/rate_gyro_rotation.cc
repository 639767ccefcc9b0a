#include "gyrolab/procedures/catalog/rate_gyro_rotation.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"

namespace gyrolab::procedures {

void RateGyroRotationOptions::Validate() const {
  Require(positions >= 3 && positions <= 360, "rate-gyro rotation positions", "must be 3 to 360");
  for (double v : {settle_s, record_s, sample_rate_hz}) {
    Require(std::isfinite(v) && v > 0, "rate-gyro rotation times", "must be finite and > 0");
  }
}

Procedure RateGyroRotationTest(const RateGyroRotationOptions& o) {
  o.Validate();
  Procedure p{"rate-gyro-mass-unbalance", {}};
  const double dt = 1.0 / o.sample_rate_hz;
  for (int k = 0; k < o.positions; ++k) {
    // IA = N turned by α about E (OA): (cos α, 0, −sin α) in NED, α = 360° k / positions.
    const double alpha = 2.0 * std::numbers::pi * k / o.positions;
    records::GyroOrientation orientation;
    orientation.ia_n = Eigen::Vector3d(std::cos(alpha), 0.0, -std::sin(alpha));
    orientation.oa_n = Eigen::Vector3d(0.0, 1.0, 0.0);
    const std::string label =
        fmt::format("IA {:g}° from N toward Up, OA E", units::DegreesFromRadians(alpha));
    p.steps.push_back({label, k + 1, MoveTo{orientation}});
    p.steps.push_back({label + " settle", k + 1, Dwell{o.settle_s}});
    p.steps.push_back(
        {label, k + 1, Record{std::ceil(o.record_s * o.sample_rate_hz - 1e-9) * dt, dt}});
  }
  p.Validate();
  return p;
}

}  // namespace gyrolab::procedures
