#include "gyrolab/earth/gravity.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include <GeographicLib/NormalGravity.hpp>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"

namespace gyrolab::earth {
namespace {

// Degrees per radian, for GeographicLib's degree arguments and for messages (core/units.h is
// not used here, see the earth module's dependency note in earth_constants.h).

std::string Format(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

// Latitude and height checks shared by both entry points.
void CheckPoint(const char* function, double latitude_rad, double height_m) {
  const double latitude_deg = latitude_rad * units::kDegreesPerRadian;
  Require(std::isfinite(latitude_rad) && std::fabs(latitude_rad) <= std::numbers::pi / 2,
          std::string(function) + ": latitude = " + Format(latitude_deg) + " deg",
          "must be within [-90, 90] deg");
  Require(std::isfinite(height_m), std::string(function) + ": height = " + Format(height_m) + " m",
          "must be finite");
}

}  // namespace

double NormalGravity(double latitude_rad, double height_m) {
  CheckPoint("NormalGravity", latitude_rad, height_m);
  return GravityNed(latitude_rad, height_m).norm();
}

Eigen::Vector3d GravityNed(double latitude_rad, double height_m) {
  CheckPoint("GravityNed", latitude_rad, height_m);
  // GeographicLib resolves γ in the local east-north-up frame at (λ, h): γ_y north, γ_z up.
  double gamma_north = 0.0;
  double gamma_up = 0.0;
  GeographicLib::NormalGravity::WGS84().Gravity(latitude_rad * units::kDegreesPerRadian, height_m,
                                                gamma_north, gamma_up);
  // ENU → NED: north stays, down = −up.
  return Eigen::Vector3d(gamma_north, 0.0, -gamma_up);
}

}  // namespace gyrolab::earth
