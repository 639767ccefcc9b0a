#include "gyrolab/earth/earth_rate.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"

namespace gyrolab::earth {
namespace {

// Rejects latitudes off [−90°, 90°] (the formulas would silently wrap) and NaN.
void CheckLatitude(const char* function, double latitude_rad) {
  if (std::isfinite(latitude_rad) && std::fabs(latitude_rad) <= std::numbers::pi / 2) return;
  std::ostringstream value;
  value.precision(10);
  value << latitude_rad * units::kDegreesPerRadian;
  Require(false, std::string(function) + ": latitude = " + value.str() + " deg",
          "must be within [-90, 90] deg");
}

}  // namespace

Eigen::Vector3d EarthRateNed(double latitude_rad) {
  CheckLatitude("EarthRateNed", latitude_rad);
  // The polar axis resolved in NED: north component cos λ, down component −sin λ.
  return kEarthRate * Eigen::Vector3d(std::cos(latitude_rad), 0.0, -std::sin(latitude_rad));
}

EarthRateComponents EarthRateComponentsAt(double latitude_rad, double heading_rad) {
  CheckLatitude("EarthRateComponentsAt", latitude_rad);
  Require(std::isfinite(heading_rad), "EarthRateComponentsAt: heading", "must be finite");
  // Vertical part ω_e sin λ (eq 59), horizontal part ω_e cos λ split by heading (eq 58).
  const double horizontal = kEarthRate * std::cos(latitude_rad);
  return EarthRateComponents{.azimuth_rad_per_s = kEarthRate * std::sin(latitude_rad),
                             .roll_rad_per_s = horizontal * std::cos(heading_rad),
                             .pitch_rad_per_s = horizontal * std::sin(heading_rad)};
}

double EarthRateAlong(const Eigen::Vector3d& axis_n, double latitude_rad) {
  CheckLatitude("EarthRateAlong", latitude_rad);
  return EarthRateNed(latitude_rad).dot(axis_n);
}

Eigen::Vector3d AxisFromAzimuthElevation(double azimuth_rad, double elevation_rad) {
  if (!std::isfinite(azimuth_rad) || !std::isfinite(elevation_rad) ||
      std::fabs(elevation_rad) > std::numbers::pi / 2 * (1 + 1e-12)) {
    throw ParameterError("axis direction: azimuth must be finite and elevation within ±90°");
  }
  const double c = std::cos(elevation_rad);
  return {c * std::cos(azimuth_rad), c * std::sin(azimuth_rad), -std::sin(elevation_rad)};
}

}  // namespace gyrolab::earth
