// WGS84 radii of curvature against the closed forms and the published polar and equatorial
// values (NIMA TR8350.2 table 3.3).
#include "gyrolab/earth/radii.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"

namespace gyrolab::earth {
namespace {

constexpr double kRadPerDeg = units::kRadiansPerDegree;

// WGS84 defining values written out, independent of GeographicLib.
constexpr double kA = 6378137.0;            // m
constexpr double kF = 1.0 / 298.257223563;  // flattening
constexpr double kE2 = kF * (2.0 - kF);     // first eccentricity squared

TEST(Wgs84Constants, AreTheDefiningValues) {
  EXPECT_EQ(kWgs84SemiMajorAxis, 6378137.0);
  // 1/298.257223563 computed two ways: one ulp apart at most.
  EXPECT_NEAR(kWgs84Flattening, kF, 1e-18);
  // TR8350.2 table 3.3: e² = 6.69437999014e-3 (printed to 1e-14).
  EXPECT_NEAR(kWgs84EccentricitySquared, 6.69437999014e-3, 1e-14);
}

TEST(RadiiAt, EqualClosedFormsMeridianAndPrimeVerticalAtEveryLatitude) {
  // Same formula evaluated independently: a few ulps of 6.4e6 m (1 ulp = 9.3e-10 m).
  for (double latitude_deg = -90.0; latitude_deg <= 90.0; latitude_deg += 5.0) {
    const double s2 = std::pow(std::sin(latitude_deg * kRadPerDeg), 2);
    const double meridian = kA * (1.0 - kE2) / std::pow(1.0 - kE2 * s2, 1.5);
    const double prime_vertical = kA / std::sqrt(1.0 - kE2 * s2);
    const RadiiOfCurvature radii = RadiiAt(latitude_deg * kRadPerDeg);
    EXPECT_NEAR(radii.meridian_m, meridian, 1e-8) << latitude_deg;
    EXPECT_NEAR(radii.prime_vertical_m, prime_vertical, 1e-8) << latitude_deg;
    EXPECT_NEAR(radii.gaussian_mean_m(), std::sqrt(meridian * prime_vertical), 1e-8);
    // M ≤ N everywhere, equal only at the poles.
    EXPECT_LE(radii.meridian_m, radii.prime_vertical_m + 1e-8) << latitude_deg;
  }
}

TEST(RadiiAt, AtTheEquatorAreBSquaredOverAAndA) {
  // b = 6356752.3142 m (TR8350.2 table 3.3, printed to 1e-4 m): M(0) = b²/a, N(0) = a.
  const double b = 6356752.3142;
  const RadiiOfCurvature radii = RadiiAt(0.0);
  EXPECT_NEAR(radii.meridian_m, b * b / kA, 2e-4);
  EXPECT_EQ(radii.prime_vertical_m, kA);
  // R_G(0) = sqrt(b²/a · a) = b.
  EXPECT_NEAR(radii.gaussian_mean_m(), b, 1e-4);
}

TEST(RadiiAt, AtThePolesBothAreThePolarRadiusOfCurvature6399593Point6259) {
  // TR8350.2 table 3.3: polar radius of curvature c = a²/b = 6399593.6259 m (printed to
  // 1e-4 m; the exact value is 6399593.62576 m).
  for (double latitude : {std::numbers::pi / 2, -std::numbers::pi / 2}) {
    const RadiiOfCurvature radii = RadiiAt(latitude);
    EXPECT_NEAR(radii.meridian_m, 6399593.6259, 2e-4);
    EXPECT_NEAR(radii.prime_vertical_m, 6399593.6259, 2e-4);
  }
}

TEST(RadiiAt, RejectsLatitudesOffTheEllipsoid) {
  EXPECT_THROW(RadiiAt(1.6), ParameterError);
  EXPECT_THROW(RadiiAt(std::nan("")), ParameterError);
}

}  // namespace
}  // namespace gyrolab::earth
