// Schuler frequency and period against the handbook's 84.4 min (eq 81-84) and the closed form.
#include "gyrolab/earth/schuler.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/gravity.h"
#include "gyrolab/earth/radii.h"

namespace gyrolab::earth {
namespace {

constexpr double kRadPerDeg = units::kRadiansPerDegree;

TEST(SchulerPeriod, IsTheHandbooks84Point4MinutesAtSeaLevelAtEveryLatitude) {
  // The handbook's 84.4 min is a spherical-earth figure to 3 digits (±0.05 min); on the
  // ellipsoid the period runs from 84.42 min (equator) to 84.49 min (poles), so 0.1 min.
  for (double latitude_deg = -90.0; latitude_deg <= 90.0; latitude_deg += 15.0) {
    const double period_min = SchulerPeriod(latitude_deg * kRadPerDeg, 0.0) / 60.0;
    EXPECT_NEAR(period_min, 84.4, 0.1) << latitude_deg;
  }
  // Spherical check: 2π sqrt(6371 km / 9.80665 m/s²) = 84.41 min, the classic figure.
  EXPECT_NEAR(2.0 * std::numbers::pi * std::sqrt(6371.0e3 / 9.80665) / 60.0, 84.4, 0.05);
}

TEST(SchulerFrequency, IsSqrtOfNormalGravityOverGaussianMeanRadiusPlusHeight) {
  // Same expression evaluated from its parts: round-off only (ω_s ≈ 1.24e-3 rad/s).
  for (double latitude_deg : {0.0, 45.0, 89.0}) {
    for (double h : {0.0, 1000.0, 30000.0}) {
      const double lat = latitude_deg * kRadPerDeg;
      const double expected =
          std::sqrt(NormalGravity(lat, h) / (RadiiAt(lat).gaussian_mean_m() + h));
      EXPECT_NEAR(SchulerFrequency(lat, h), expected, 1e-17);
      EXPECT_NEAR(SchulerPeriod(lat, h) * SchulerFrequency(lat, h), 2.0 * std::numbers::pi, 1e-13);
    }
  }
}

TEST(SchulerPeriod, GrowsWithHeight) {
  // T ∝ sqrt(R/g) and both R grows and g falls with h: dT/T ≈ (1/2 + 1) h/R = 1.5 h/R, so
  // +0.0199 min per km at 45° (84.4547 → 84.4746 min). 1e-4 min covers the linearisation.
  const double lat = 45.0 * kRadPerDeg;
  const double t0 = SchulerPeriod(lat, 0.0) / 60.0;
  const double t1 = SchulerPeriod(lat, 1000.0) / 60.0;
  EXPECT_NEAR(t1 - t0, t0 * 1.5 * 1000.0 / RadiiAt(lat).gaussian_mean_m(), 1e-4);
}

TEST(SchulerFrequency, RejectsBadLatitudeAndHeightsBelowTheEarthsCentre) {
  EXPECT_THROW(SchulerFrequency(1.7, 0.0), ParameterError);
  EXPECT_THROW(SchulerFrequency(0.0, -7.0e6), ParameterError);
  EXPECT_THROW(SchulerPeriod(0.0, std::nan("")), ParameterError);
}

}  // namespace
}  // namespace gyrolab::earth
