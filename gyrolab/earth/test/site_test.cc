// Site: validation messages, local gravity selection, construction from degrees.
#include "gyrolab/earth/site.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/gravity.h"

namespace gyrolab::earth {
namespace {

constexpr double kRadPerDeg = units::kRadiansPerDegree;

// The ParameterError message thrown by `site.Validate()`, or "" when it does not throw.
std::string ValidationMessage(const Site& site) {
  try {
    site.Validate();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(Site, AtDegreesConvertsToRadiansAndUsesNormalGravity) {
  const Site site = Site::AtDegrees(45.0, -75.5, 120.0);
  // One multiplication by π/180: exact to an ulp.
  EXPECT_DOUBLE_EQ(site.latitude_rad, std::numbers::pi / 4);
  EXPECT_DOUBLE_EQ(site.longitude_rad, -75.5 * kRadPerDeg);
  EXPECT_EQ(site.height_m, 120.0);
  EXPECT_EQ(site.gravity_mps2, 0.0);
  EXPECT_EQ(site.azimuth_rad, 0.0);
  EXPECT_EQ(site.LocalGravity(), NormalGravity(site.latitude_rad, 120.0));
}

TEST(Site, LocalGravityIsTheMeasuredValueWhenSet) {
  Site site = Site::AtDegrees(40.9);
  site.gravity_mps2 = 9.80277;
  EXPECT_EQ(site.LocalGravity(), 9.80277);
}

TEST(Site, DefaultSiteIsValidAndOnTheEquator) {
  const Site site;
  EXPECT_EQ(ValidationMessage(site), "");
  // γe printed to 1e-10 m/s².
  EXPECT_NEAR(site.LocalGravity(), 9.7803253359, 1e-10);
}

TEST(Site, AcceptsThePolesAndTheEdgesOfTheHeightRange) {
  EXPECT_NO_THROW(Site::AtDegrees(90.0));
  EXPECT_NO_THROW(Site::AtDegrees(-90.0));
  EXPECT_NO_THROW(Site::AtDegrees(0.0, 0.0, -12000.0));
  EXPECT_NO_THROW(Site::AtDegrees(0.0, 0.0, 100000.0));
}

TEST(Site, ValidateNamesTheFieldTheValueWithUnitAndTheRule) {
  EXPECT_THROW(Site::AtDegrees(95.0), ParameterError);
  Site site;
  site.latitude_rad = 95.0 * kRadPerDeg;
  EXPECT_EQ(ValidationMessage(site), "site.latitude = 95 deg: must be within [-90, 90] deg");
  site = Site{};
  site.latitude_rad = std::nan("");
  EXPECT_EQ(ValidationMessage(site), "site.latitude = nan deg: must be within [-90, 90] deg");
  site = Site{};
  site.height_m = 150000.0;
  EXPECT_EQ(ValidationMessage(site), "site.height = 150000 m: must be within [-12000, 100000] m");
  site = Site{};
  site.gravity_mps2 = -9.8;
  EXPECT_EQ(ValidationMessage(site),
            "site.gravity = -9.8 m/s^2: must be finite and >= 0 m/s^2 (0 selects WGS84 normal "
            "gravity)");
  site = Site{};
  site.gravity_mps2 = INFINITY;
  EXPECT_EQ(ValidationMessage(site),
            "site.gravity = inf m/s^2: must be finite and >= 0 m/s^2 (0 selects WGS84 normal "
            "gravity)");
  site = Site{};
  site.longitude_rad = NAN;
  EXPECT_EQ(ValidationMessage(site), "site.longitude = nan deg: must be finite");
  site = Site{};
  site.azimuth_rad = -INFINITY;
  EXPECT_EQ(ValidationMessage(site), "site.azimuth = -inf deg: must be finite");
}

}  // namespace
}  // namespace gyrolab::earth
