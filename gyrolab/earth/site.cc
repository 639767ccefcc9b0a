// Site (declared in site.h): validation, local gravity and construction from degrees.
#include "gyrolab/earth/site.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/gravity.h"

namespace gyrolab::earth {
namespace {

// Degree ↔ radian for the degree-valued constructor and messages (local on purpose: the
// earth module does not depend on core/units.h yet).

// Height range of a valid site: the deepest mine shafts to the edge of space, m.
constexpr double kMinHeightM = -12'000.0;
constexpr double kMaxHeightM = 100'000.0;

// "site.<field> = <value> <unit>" for the start of a ParameterError message.
std::string Field(const char* field, double value, const char* unit) {
  std::ostringstream out;
  out.precision(10);
  out << "site." << field << " = " << value << ' ' << unit;
  return out.str();
}

}  // namespace

void Site::Validate() const {
  // Geodetic latitude within the ellipsoid's range (NaN fails every comparison).
  const double latitude_deg = latitude_rad * units::kDegreesPerRadian;
  Require(std::fabs(latitude_rad) <= std::numbers::pi / 2, Field("latitude", latitude_deg, "deg"),
          "must be within [-90, 90] deg");
  // Longitude and azimuth: any finite angle.
  Require(std::isfinite(longitude_rad),
          Field("longitude", longitude_rad * units::kDegreesPerRadian, "deg"), "must be finite");
  Require(std::isfinite(azimuth_rad),
          Field("azimuth", azimuth_rad * units::kDegreesPerRadian, "deg"), "must be finite");
  // Height within a range where a lab or a vehicle at rest can be.
  Require(height_m >= kMinHeightM && height_m <= kMaxHeightM, Field("height", height_m, "m"),
          "must be within [-12000, 100000] m");
  // Gravity: 0 selects normal gravity, otherwise a measured positive magnitude.
  Require(std::isfinite(gravity_mps2) && gravity_mps2 >= 0.0,
          Field("gravity", gravity_mps2, "m/s^2"),
          "must be finite and >= 0 m/s^2 (0 selects WGS84 normal gravity)");
}

double Site::LocalGravity() const {
  // A measured g wins; 0 means "use the WGS84 normal gravity at the site".
  if (gravity_mps2 > 0.0) return gravity_mps2;
  return NormalGravity(latitude_rad, height_m);
}

Site Site::AtDegrees(double latitude_deg, double longitude_deg, double height_m) {
  Site site;
  site.latitude_rad = latitude_deg * units::kRadiansPerDegree;
  site.longitude_rad = longitude_deg * units::kRadiansPerDegree;
  site.height_m = height_m;
  // gravity_mps2 stays 0: LocalGravity() then gives WGS84 normal gravity at the site.
  site.Validate();
  return site;
}

}  // namespace gyrolab::earth
