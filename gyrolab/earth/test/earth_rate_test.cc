// Earth rate: the sidereal rate of the handbook, the NED vector, and the fig 34 / eq 58-59
// components against their closed forms and the handbook's p. 14 figures.
#include "gyrolab/earth/earth_rate.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <GeographicLib/Constants.hpp>
#include <GeographicLib/NormalGravity.hpp>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"

namespace gyrolab::earth {
namespace {

constexpr double kRadPerDeg = units::kRadiansPerDegree;
// (rad/s) → (°/h): 180/π degrees per radian, 3600 s per hour.
constexpr double kDegPerHourPerRadPerS = units::kDegreesPerRadian * units::hour.si();

TEST(EarthRate, IsTheHandbooksSiderealRate15Point0411DegreesPerHour) {
  // Handbook: 15.0411 °/h, printed to 1e-4 (±5e-5 °/h). 7.292115e-5 rad/s = 15.041067 °/h.
  EXPECT_NEAR(kEarthRate * kDegPerHourPerRadPerS, 15.0411, 5e-5);
  // Handbook: 1.00274 turns per 24 h (printed to ±5e-6 turn).
  EXPECT_NEAR(kEarthRate * 86400.0 / (2.0 * std::numbers::pi), 1.00274, 5e-6);
}

TEST(EarthRate, IsTheRateGeographicLibsWgs84NormalGravityUses) {
  EXPECT_EQ(kEarthRate, GeographicLib::Constants::WGS84_omega<double>());
  EXPECT_EQ(kEarthRate, GeographicLib::NormalGravity::WGS84().AngularVelocity());
}

TEST(EarthRateNed, IsNorthAtTheEquatorUpAtTheNorthPoleAndDownAtTheSouthPole) {
  // Exact to a few ulps of 7.3e-5 rad/s (cos(π/2) = 6e-17 is the only round-off).
  const Eigen::Vector3d equator = EarthRateNed(0.0);
  EXPECT_EQ(equator, Eigen::Vector3d(kEarthRate, 0.0, 0.0));
  const Eigen::Vector3d north_pole = EarthRateNed(std::numbers::pi / 2);
  EXPECT_NEAR(north_pole.x(), 0.0, 1e-20);
  EXPECT_EQ(north_pole.z(), -kEarthRate);
  EXPECT_EQ(EarthRateNed(-std::numbers::pi / 2).z(), kEarthRate);
}

TEST(EarthRateNed, HasMagnitudeOmegaEAndLiesInTheMeridianPlane) {
  // Norm of (cos, 0, −sin)·ω_e: 1 ulp-level round-off of sin² + cos².
  for (double latitude_deg = -90.0; latitude_deg <= 90.0; latitude_deg += 10.0) {
    const Eigen::Vector3d w_ie_n = EarthRateNed(latitude_deg * kRadPerDeg);
    EXPECT_NEAR(w_ie_n.norm(), kEarthRate, 1e-19) << latitude_deg;
    EXPECT_EQ(w_ie_n.y(), 0.0);
  }
}

TEST(EarthRateComponentsAt, EqualTheHandbookClosedFormsAtSeveralLatitudesAndHeadings) {
  // Independent evaluation of eq 58-59 / fig 34: round-off of a product of three doubles.
  for (double latitude_deg : {-60.0, -10.0, 0.0, 23.5, 40.9, 45.0, 70.0, 90.0}) {
    for (double heading_deg : {0.0, 30.0, 90.0, 135.0, 180.0, 250.0, 315.0, -45.0}) {
      const double lat = latitude_deg * kRadPerDeg;
      const double phi = heading_deg * kRadPerDeg;
      const EarthRateComponents c = EarthRateComponentsAt(lat, phi);
      EXPECT_NEAR(c.azimuth_rad_per_s, kEarthRate * std::sin(lat), 1e-19);
      EXPECT_NEAR(c.roll_rad_per_s, kEarthRate * std::cos(lat) * std::cos(phi), 1e-19);
      EXPECT_NEAR(c.pitch_rad_per_s, kEarthRate * std::cos(lat) * std::sin(phi), 1e-19);
    }
  }
}

TEST(EarthRateComponentsAt, AreAboutUpForwardAndLeftAxesOfTheHeading) {
  // The documented sign convention: azimuth about Up (0, 0, −1) in NED, roll about the heading
  // direction (cos φ, sin φ, 0), pitch about the axis 90° left of it (sin φ, −cos φ, 0).
  // (forward, left, up) is right-handed, so the three components are ω_ie in that triad and
  // their squares add up to ω_e². Tolerance: round-off of a 3-term dot product.
  for (double latitude_deg : {-45.0, 0.0, 41.9, 75.0}) {
    for (double heading_deg : {0.0, 60.0, 90.0, 200.0, 300.0}) {
      const double lat = latitude_deg * kRadPerDeg;
      const double phi = heading_deg * kRadPerDeg;
      const Eigen::Vector3d up(0.0, 0.0, -1.0);
      const Eigen::Vector3d forward(std::cos(phi), std::sin(phi), 0.0);
      const Eigen::Vector3d left(std::sin(phi), -std::cos(phi), 0.0);
      EXPECT_NEAR(forward.cross(left).dot(up), 1.0, 1e-15);
      const EarthRateComponents c = EarthRateComponentsAt(lat, phi);
      EXPECT_NEAR(c.azimuth_rad_per_s, EarthRateAlong(up, lat), 1e-19);
      EXPECT_NEAR(c.roll_rad_per_s, EarthRateAlong(forward, lat), 1e-19);
      EXPECT_NEAR(c.pitch_rad_per_s, EarthRateAlong(left, lat), 1e-19);
      EXPECT_NEAR(std::hypot(c.azimuth_rad_per_s, c.roll_rad_per_s, c.pitch_rad_per_s), kEarthRate,
                  1e-19);
    }
  }
}

TEST(EarthRateComponentsAt, HeadingEastPutsTheWholeHorizontalRateOnPitch) {
  const double lat = 40.0 * kRadPerDeg;
  const EarthRateComponents c = EarthRateComponentsAt(lat, std::numbers::pi / 2);
  // cos(π/2) = 6e-17: roll is round-off only.
  EXPECT_NEAR(c.roll_rad_per_s, 0.0, 1e-20);
  EXPECT_EQ(c.pitch_rad_per_s, kEarthRate * std::cos(lat));
}

TEST(EarthRateAlong, IsSinLatitudeUpCosLatitudeNorthAndZeroEast) {
  const double lat = 30.0 * kRadPerDeg;
  // Dot products with unit axes: exact up to round-off of one product.
  EXPECT_NEAR(EarthRateAlong(Eigen::Vector3d(0, 0, -1), lat), kEarthRate * 0.5, 1e-19);
  EXPECT_NEAR(EarthRateAlong(Eigen::Vector3d(1, 0, 0), lat), kEarthRate * std::sqrt(3.0) / 2,
              1e-19);
  EXPECT_EQ(EarthRateAlong(Eigen::Vector3d(0, 1, 0), lat), 0.0);
  // South is the negative of north.
  EXPECT_EQ(EarthRateAlong(Eigen::Vector3d(-1, 0, 0), lat),
            -EarthRateAlong(Eigen::Vector3d(1, 0, 0), lat));
}

// Azimuth/elevation axes: the six named directions, and ω_e(cos λ cos ε cos α + sin λ sin ε)
// (elevation up positive: IA up senses +ω_e sin λ) at an oblique axis.
TEST(AxisFromAzimuthElevation, GivesTheSixNamedDirectionsAndTheClosedForm) {
  const struct {
    double az, el;
    Eigen::Vector3d ned;
  } named[] = {{0, 0, {1, 0, 0}},    {90, 0, {0, 1, 0}},  {180, 0, {-1, 0, 0}},
               {270, 0, {0, -1, 0}}, {0, 90, {0, 0, -1}}, {0, -90, {0, 0, 1}}};
  for (const auto& d : named) {
    const Eigen::Vector3d a = AxisFromAzimuthElevation(d.az * kRadPerDeg, d.el * kRadPerDeg);
    EXPECT_LT((a - d.ned).norm(), 1e-15) << d.az << " " << d.el;
  }
  for (const double lat : {-60.0, 0.0, 40.88, 90.0}) {
    for (const double az : {30.0, 200.0}) {
      for (const double el : {10.0, -45.0}) {
        const double L = lat * kRadPerDeg, A = az * kRadPerDeg, E = el * kRadPerDeg;
        const double expected =
            kEarthRate * (std::cos(L) * std::cos(E) * std::cos(A) + std::sin(L) * std::sin(E));
        EXPECT_NEAR(EarthRateAlong(AxisFromAzimuthElevation(A, E), L), expected, 1e-19);
      }
    }
  }
  EXPECT_THROW(AxisFromAzimuthElevation(0, 91 * kRadPerDeg), ParameterError);
  EXPECT_THROW(AxisFromAzimuthElevation(std::nan(""), 0), ParameterError);
}

// Handbook p. 14 ("Formula derivations" of the six-position servo test) assumes
// 9.843 °/h vertical and 11.372 °/h horizontal north-south "at a latitude of 41.9° N". These do
// not reproduce at 41.9°: 15.0411 sin 41.9° = 10.045 °/h and 15.0411 cos 41.9° = 11.195 °/h.
// Both figures instead belong to one latitude, atan2(9.843, 11.372) = 40.878° N (the
// handbook's publisher is in Wayne, New Jersey, ≈ 40.9° N): the "41.9" is most likely a
// misprint of 40.9. Their root sum square is 15.040 °/h, i.e. they were computed with
// ω_e ≈ 15.04 °/h. The six-position rate test text quotes 9.846 °/h with IA up, also ≈ 40.9° N.
TEST(EarthRateComponentsAt, HandbookPage14FiguresDoNotReproduceAtThePrinted41Point9Degrees) {
  const EarthRateComponents c = EarthRateComponentsAt(41.9 * kRadPerDeg, 0.0);
  const double vertical = c.azimuth_rad_per_s * kDegPerHourPerRadPerS;
  const double north_south = c.roll_rad_per_s * kDegPerHourPerRadPerS;
  // The closed form at 41.9°: 10.0449 and 11.1953 °/h (to 1e-4 °/h).
  EXPECT_NEAR(vertical, 10.0449, 1e-4);
  EXPECT_NEAR(north_south, 11.1953, 1e-4);
  // The handbook's figures are 0.2 °/h away: far beyond their printed precision.
  EXPECT_GT(std::fabs(vertical - 9.843), 0.1);
  EXPECT_GT(std::fabs(north_south - 11.372), 0.1);
}

TEST(EarthRateComponentsAt, HandbookPage14FiguresReproduceAt40Point88DegreesNorth) {
  // The latitude that both figures share, and ω_e in °/h they imply.
  const double latitude = std::atan2(9.843, 11.372);
  EXPECT_NEAR(latitude / kRadPerDeg, 40.878, 1e-3);
  // RSS 15.0402 vs 15.0411 °/h: the handbook's arithmetic used ω_e ≈ 15.04 °/h; the 9e-4 °/h
  // gap exceeds the ±5e-4 print rounding only slightly, so allow 1.5e-3 °/h.
  EXPECT_NEAR(std::hypot(9.843, 11.372), 15.0411, 1.5e-3);
  // At that latitude the closed form with the WGS84 rate gives both figures within the same
  // 1e-3 °/h (0.6e-3 from the rate, 0.5e-3 print rounding).
  const EarthRateComponents c = EarthRateComponentsAt(latitude, 0.0);
  EXPECT_NEAR(c.azimuth_rad_per_s * kDegPerHourPerRadPerS, 9.843, 1e-3);
  EXPECT_NEAR(c.roll_rad_per_s * kDegPerHourPerRadPerS, 11.372, 1e-3);
  // The total at any latitude and heading is the sidereal 15.0411 °/h (print ±5e-5).
  EXPECT_NEAR(EarthRateNed(latitude).norm() * kDegPerHourPerRadPerS, 15.0411, 5e-5);
}

TEST(EarthRateComponentsAt, RejectsLatitudesOffTheEllipsoidAndNonFiniteHeadings) {
  EXPECT_THROW(EarthRateComponentsAt(2.0, 0.0), ParameterError);
  EXPECT_THROW(EarthRateComponentsAt(0.5, std::nan("")), ParameterError);
  EXPECT_THROW(EarthRateNed(-1.6), ParameterError);
  EXPECT_THROW(EarthRateAlong(Eigen::Vector3d::UnitX(), std::nan("")), ParameterError);
}

}  // namespace
}  // namespace gyrolab::earth
