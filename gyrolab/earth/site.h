#pragma once
// A test site: where a lab (or a vehicle at rest) is on the WGS84 ellipsoid, the local
// gravity magnitude there, and the azimuth of the lab's reference (the test-stand or table
// north mark) from true north. All SI: radians, metres, m/s².
//
// Local-level frame n is NED (north, east, down); see docs/reference/frames.md.
#include <string>

namespace gyrolab::earth {

struct Site {
  double latitude_rad = 0.0;   // geodetic latitude, north positive, [-π/2, π/2]
  double longitude_rad = 0.0;  // east positive
  double height_m = 0.0;       // above the WGS84 ellipsoid
  double gravity_mps2 = 0.0;   // local g magnitude; 0 means "use WGS84 normal gravity"
  double azimuth_rad = 0.0;    // azimuth of the stand's north mark from true north, clockwise

  // Throws ParameterError when latitude is outside ±90°, height outside [-12 km, 100 km],
  // gravity negative or non-finite.
  void Validate() const;

  // Local gravity magnitude: gravity_mps2 when set, else WGS84 normal gravity at the site.
  double LocalGravity() const;

  // Site at geodetic latitude/longitude in degrees and height in metres, with normal gravity.
  static Site AtDegrees(double latitude_deg, double longitude_deg = 0.0, double height_m = 0.0);
};

}  // namespace gyrolab::earth
