#include "gyrolab/earth/radii.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"

namespace gyrolab::earth {

double RadiiOfCurvature::gaussian_mean_m() const {
  return std::sqrt(meridian_m * prime_vertical_m);
}

RadiiOfCurvature RadiiAt(double latitude_rad) {
  // Reject latitudes off the ellipsoid's range (the formulas would silently wrap).
  if (!(std::isfinite(latitude_rad) && std::fabs(latitude_rad) <= std::numbers::pi / 2)) {
    std::ostringstream value;
    value.precision(10);
    value << latitude_rad * units::kDegreesPerRadian;
    Require(false, "RadiiAt: latitude = " + value.str() + " deg", "must be within [-90, 90] deg");
  }
  const double a = kWgs84SemiMajorAxis;
  const double e2 = kWgs84EccentricitySquared;
  const double sin_lat = std::sin(latitude_rad);
  // w² = 1 − e² sin²λ, the common denominator of both radii.
  const double w2 = 1.0 - e2 * sin_lat * sin_lat;
  const double w = std::sqrt(w2);
  return RadiiOfCurvature{.meridian_m = a * (1.0 - e2) / (w2 * w), .prime_vertical_m = a / w};
}

}  // namespace gyrolab::earth
