// Normal gravity against GeographicLib's published value, Somigliana's closed form and the
// free-air gradient of WGS84 (NIMA TR8350.2 eq 4-1 and 4-3).
#include "gyrolab/earth/gravity.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"

namespace gyrolab::earth {
namespace {

constexpr double kRadPerDeg = units::kRadiansPerDegree;

// Somigliana's closed form with the WGS84 constants of TR8350.2 eq 4-1 and table 3.4.
double Somigliana(double latitude_rad) {
  constexpr double kGammaEquator = 9.7803253359;  // m/s²
  constexpr double kSomiglianaK = 0.00193185265241;
  constexpr double kE2 = 0.00669437999013;
  const double s2 = std::sin(latitude_rad) * std::sin(latitude_rad);
  return kGammaEquator * (1.0 + kSomiglianaK * s2) / std::sqrt(1.0 - kE2 * s2);
}

TEST(NormalGravity, At45DegreesOnTheEllipsoidIsGeographicLibsPublished9Point8061977694) {
  // GeographicLib documents SurfaceGravity(45) = 9.8061977694 m/s²; printed to 1e-10, so a
  // half-digit (5e-11) plus rounding of the degree→radian round trip.
  EXPECT_NEAR(NormalGravity(45.0 * kRadPerDeg, 0.0), 9.8061977694, 1e-10);
}

TEST(NormalGravity, OnTheEllipsoidEqualsSomiglianasClosedFormAtEveryLatitude) {
  // Both are exact for the level ellipsoid; the difference is the rounding of the published
  // γe (10 significant digits, ±5e-11 m/s²) and k; measured ≈ 4e-12 m/s².
  for (double latitude_deg = -90.0; latitude_deg <= 90.0; latitude_deg += 7.5) {
    const double latitude = latitude_deg * kRadPerDeg;
    EXPECT_NEAR(NormalGravity(latitude, 0.0), Somigliana(latitude), 1e-10) << latitude_deg;
  }
}

TEST(NormalGravity, AtEquatorAndPoleAreTheWgs84EquatorialAndPolarValues) {
  // TR8350.2 table 3.4: γe = 9.7803253359, γp = 9.8321849378 m/s² (printed to 1e-10).
  EXPECT_NEAR(NormalGravity(0.0, 0.0), 9.7803253359, 1e-10);
  EXPECT_NEAR(NormalGravity(std::numbers::pi / 2, 0.0), 9.8321849378, 1e-10);
  EXPECT_NEAR(NormalGravity(-std::numbers::pi / 2, 0.0), 9.8321849378, 1e-10);
}

TEST(NormalGravity, FallsWithHeightAsTheWgs84FreeAirSeries) {
  // TR8350.2 eq 4-3: γh = γ [1 − 2/a (1 + f + m − 2 f sin²λ) h + 3 h²/a²],
  // m = ω² a² b / GM. The series drops terms of order e⁴ h/a and (h/a)³: a few 1e-8·γ at
  // 1 km (≈1e-7 m/s²), hence 5e-7 m/s². The free-air gradient itself is ≈ 3.09e-3 m/s² per km.
  const double a = kWgs84SemiMajorAxis;
  const double f = kWgs84Flattening;
  const double b = a * (1.0 - f);
  const double gm = 3986004.418e8;  // m³/s², WGS84 GM
  const double m = kEarthRate * kEarthRate * a * a * b / gm;
  const double h = 1000.0;
  for (double latitude_deg : {0.0, 30.0, 45.0, 60.0, 80.0}) {
    const double latitude = latitude_deg * kRadPerDeg;
    const double s2 = std::sin(latitude) * std::sin(latitude);
    const double series = Somigliana(latitude) * (1.0 - 2.0 / a * (1.0 + f + m - 2.0 * f * s2) * h +
                                                  3.0 * h * h / (a * a));
    EXPECT_NEAR(NormalGravity(latitude, h), series, 5e-7) << latitude_deg;
  }
}

TEST(GravityNed, PointsDownWithTheNormalGravityMagnitudeOnTheEllipsoid) {
  for (double latitude_deg : {-60.0, 0.0, 12.5, 45.0, 89.0}) {
    const Eigen::Vector3d g_n = GravityNed(latitude_deg * kRadPerDeg, 0.0);
    // On the ellipsoid the normal field is normal to it: no horizontal part (round-off only).
    EXPECT_NEAR(g_n.x(), 0.0, 1e-14) << latitude_deg;
    EXPECT_EQ(g_n.y(), 0.0);
    EXPECT_NEAR(g_n.z(), Somigliana(latitude_deg * kRadPerDeg), 1e-10) << latitude_deg;
  }
}

TEST(GravityNed, HasASmallSouthwardComponentAboveTheEllipsoidInTheNorth) {
  // Above the ellipsoid the plumb line curves: GeographicLib gives γ_north ≈ −8.14e-6 m/s² at
  // 45° N, 1 km; mirror-symmetric in the south; zero at the equator and poles. Its size is of
  // order γ (h/a) f sin 2λ ≈ 9.8 · 1.6e-4 · 3.4e-3 = 5e-6 m/s², so test the order and sign.
  const Eigen::Vector3d north = GravityNed(45.0 * kRadPerDeg, 1000.0);
  const Eigen::Vector3d south = GravityNed(-45.0 * kRadPerDeg, 1000.0);
  EXPECT_LT(north.x(), -5e-6);
  EXPECT_GT(north.x(), -1.2e-5);
  EXPECT_NEAR(south.x(), -north.x(), 1e-15);
  EXPECT_NEAR(GravityNed(0.0, 1000.0).x(), 0.0, 1e-15);
  // The magnitude of the vector is NormalGravity (which differs from the down component by
  // γ_north²/(2γ) ≈ 3e-12 m/s² only).
  EXPECT_NEAR(north.norm(), NormalGravity(45.0 * kRadPerDeg, 1000.0), 1e-14);
  EXPECT_EQ(north.y(), 0.0);
}

TEST(NormalGravity, RejectsLatitudesOffTheEllipsoidAndNonFiniteInputs) {
  EXPECT_THROW(NormalGravity(95.0 * kRadPerDeg, 0.0), ParameterError);
  EXPECT_THROW(NormalGravity(std::nan(""), 0.0), ParameterError);
  EXPECT_THROW(GravityNed(0.0, std::nan("")), ParameterError);
  try {
    NormalGravity(-91.0 * kRadPerDeg, 0.0);
    FAIL() << "expected ParameterError";
  } catch (const ParameterError& e) {
    EXPECT_STREQ(e.what(), "NormalGravity: latitude = -91 deg: must be within [-90, 90] deg");
  }
}

}  // namespace
}  // namespace gyrolab::earth
