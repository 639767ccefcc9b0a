// The [accelerometer] scenario section: presets, keys in engineering units, strict errors.
#include "gyrolab/scenario/accel_sections.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::scenario {
namespace {
namespace u = gyrolab::units;

AccelerometerSection Read(const std::string& text) {
  const toml::table root = ParseToml(text, "a.toml");
  AccelerometerSection section;
  ReadAccelerometer(TomlTableReader(root["accelerometer"].as_table(), "accelerometer", "a.toml"),
                    section);
  return section;
}

std::string ErrorOf(const std::string& text) {
  try {
    Read(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(AccelSections, AbsentSectionKeepsTheInertialDefault) {
  const AccelerometerSection s = Read("[scenario]\nname = \"x\"\n");
  EXPECT_EQ(s.rung, 1);
  EXPECT_EQ(s.parameters.name, instruments::InertialAccel().name);
}

TEST(AccelSections, PresetsAndRung) {
  const AccelerometerSection v =
      Read("[accelerometer]\npreset = \"vertical-reference\"\nrung = 3\n");
  EXPECT_EQ(v.rung, 3);
  EXPECT_EQ(v.parameters.name, instruments::VerticalReferenceAccel().name);
  EXPECT_EQ(v.parameters.threshold, instruments::VerticalReferenceAccel().threshold);
  const AccelerometerSection i = Read("[accelerometer]\npreset = \"inertial\"\n");
  EXPECT_EQ(i.parameters.bias, instruments::InertialAccel().bias);
}

TEST(AccelSections, KeysAreInEngineeringUnits) {
  const AccelerometerSection s = Read(
      "[accelerometer]\n"
      "bias_ug = 75\nscale_factor_error_ppm = 120\nk2_ug_per_g2 = 8\nk3_ug_per_g3 = -2\n"
      "m0_ug_per_g = 15\nm1_ug_per_g2 = 4\nn0_ug_per_g = -9\nn1_ug_per_g2 = 3\n"
      "axis_error_arcsec = 12\nhinge_axis_error_mrad = 0.03\nthreshold_ug = 0.5\n"
      "demagnetizing_ppm_per_mA = 10\nlead_time_1_ms = 0.4\nlag_time_1_ms = 0.1\n"
      "temperature_K = 350\nbias_tc_ug_per_K = 3\nscale_factor_tc_ppm_per_K = 7\n"
      "magnet_ageing_ppm_per_year = 300\nage_days = 30\n"
      "velocity_random_walk_ug_per_sqrt_hz = 4\nmarkov_sigma_ug = 6\n"
      "markov_correlation_time_s = 100\nnoise_period_ms = 2\ncurrent_limit_mA = 30\n");
  const auto& p = s.parameters;
  const double g = u::g0.si();
  auto near = [](double a, double b) { return std::fabs(a - b) <= 1e-12 * std::fabs(b); };
  EXPECT_TRUE(near(p.bias, 75e-6 * g));
  EXPECT_TRUE(near(p.scale_factor_error, 120e-6));
  EXPECT_TRUE(near(p.k2, 8e-6 / g));
  EXPECT_TRUE(near(p.k3, -2e-6 / (g * g)));
  EXPECT_TRUE(near(p.m0, 15e-6));
  EXPECT_TRUE(near(p.m1, 4e-6 / g));
  EXPECT_TRUE(near(p.n0, -9e-6));
  EXPECT_TRUE(near(p.n1, 3e-6 / g));
  EXPECT_TRUE(near(p.axis_error, 12.0 * u::arcsec.si()));
  EXPECT_TRUE(near(p.hinge_axis_error, 3e-5));
  EXPECT_TRUE(near(p.threshold, 0.5e-6 * g));
  EXPECT_TRUE(near(p.demagnetizing, 10e-6 / 1e-3));
  EXPECT_TRUE(near(p.lead_time_1, 4e-4));
  EXPECT_TRUE(near(p.lag_time_1, 1e-4));
  EXPECT_TRUE(near(p.temperature, 350.0));
  EXPECT_TRUE(near(p.bias_temperature_coefficient, 3e-6 * g));
  EXPECT_TRUE(near(p.scale_factor_temperature_coefficient, 7e-6));
  EXPECT_TRUE(near(p.magnet_ageing_rate, 300e-6 / (365.25 * 86400.0)));
  EXPECT_TRUE(near(p.age, 30.0 * 86400.0));
  EXPECT_TRUE(near(p.velocity_random_walk, 4e-6 * g));
  EXPECT_TRUE(near(p.markov_sigma, 6e-6 * g));
  EXPECT_TRUE(near(p.markov_correlation_time, 100.0));
  EXPECT_TRUE(near(p.noise_period_s, 2e-3));
  EXPECT_TRUE(near(p.current_limit, 0.030));
}

TEST(AccelSections, DerivedKeysSetScaleFactorAndBiasDiscrepancy) {
  const auto base = instruments::InertialAccel();
  const AccelerometerSection s =
      Read("[accelerometer]\nscale_factor_mA_per_g = 2.5\nbias_discrepancy_ug = -30\n");
  const auto& p = s.parameters;
  EXPECT_NEAR(p.ScaleFactorMilliampPerG(), 2.5, 1e-12);
  // The loop dynamics stay.
  EXPECT_NEAR(p.ElectricalStiffness(), base.ElectricalStiffness(),
              1e-12 * base.ElectricalStiffness());
  EXPECT_NEAR(p.LoopNaturalFrequency(), base.LoopNaturalFrequency(), 1e-9);
  // B1 − B2 = −ε S g² = −30 µg.
  const double g = u::g0.si();
  EXPECT_NEAR(-p.demagnetizing * p.ScaleFactor() * g * g, -30e-6 * g, 1e-15);
}

TEST(AccelSections, BadKeysAndValuesAreErrorsAtTheirLine) {
  std::string e = ErrorOf("[accelerometer]\npreset = \"inertial\"\nbias_mg = 1\n");
  EXPECT_NE(e.find("a.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("accelerometer.bias_mg"), std::string::npos) << e;
  e = ErrorOf("[accelerometer]\npreset = \"navigation\"\n");
  EXPECT_NE(e.find("a.toml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("known: inertial, vertical-reference"), std::string::npos) << e;
  e = ErrorOf("[accelerometer]\nrung = 2\n");
  EXPECT_NE(e.find("accelerometer.rung: must be 1"), std::string::npos) << e;
  e = ErrorOf("[accelerometer]\npendulous_mass_g = 0\n");
  EXPECT_NE(e.find("pendulous_mass_g: must be > 0"), std::string::npos) << e;
  e = ErrorOf("[accelerometer]\nbias_ug = \"small\"\n");
  EXPECT_NE(e.find("bias_ug: must be a number"), std::string::npos) << e;
  e = ErrorOf("[accelerometer]\ndemagnetizing_ppm_per_mA = 1\nbias_discrepancy_ug = 5\n");
  EXPECT_NE(e.find("not both"), std::string::npos) << e;
  // A value every key allows but the parameters reject: the section and the rule.
  e = ErrorOf("[accelerometer]\nlead_time_1_ms = 1\n");
  EXPECT_NE(e.find("[accelerometer]"), std::string::npos) << e;
  EXPECT_NE(e.find("lead_time_1"), std::string::npos) << e;
  e = ErrorOf("[accelerometer]\naxis_error_arcsec = 1e6\n");
  EXPECT_NE(e.find("axis_error"), std::string::npos) << e;
}

}  // namespace
}  // namespace gyrolab::scenario
