// The accelerometer presets carry the handbook's table p. 55, and Validate names the field.
#include "gyrolab/instruments/accel/accel_parameters.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"

namespace gyrolab::instruments {
namespace {
namespace u = gyrolab::units;

std::string ErrorOf(const PendulousAccelParameters& p) {
  try {
    p.Validate();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(AccelParameters, InertialPresetHasTheTableFigures) {
  const PendulousAccelParameters p = InertialAccel();
  EXPECT_EQ(ErrorOf(p), "");
  EXPECT_NEAR(p.ScaleFactorMilliampPerG(), 1.5, 1e-12);
  EXPECT_NEAR(p.StiffnessRatio(), 5000.0, 1e-6);
  EXPECT_NEAR(p.LoopNaturalFrequency(), 2.0 * std::numbers::pi * 500.0, 1e-9);
  EXPECT_NEAR(p.LoopDampingRatio(), 0.7, 1e-12);
  // Cross-axis error 0.005 % per g from the hang-off.
  EXPECT_NEAR(p.HangOffPerAcceleration() * u::g0.si(), 5e-5, 1e-15);
  // Range ±25 g inside the 40 mA current limit; dynamic range 8e7 with the threshold.
  EXPECT_GT(p.CaptureRange() / u::g0.si(), 25.0);
  EXPECT_NEAR(p.CurrentCapacity(), 0.040, 1e-15);
  EXPECT_NEAR(25.0 * u::g0.si() / p.threshold, 8.3e7, 0.1e7);
  // Zero uncertainty: bias + axis error ≈ 10 arcsec of tilt.
  const double zero = (p.bias + u::g0.si() * std::sin(p.axis_error)) / u::g0.si();
  EXPECT_NEAR(zero / u::arcsec.si(), 10.0, 0.5);
  EXPECT_LT(p.bias, (1e-4 * u::g0).si());
  EXPECT_LT(p.hinge_axis_error, (0.05 * u::mrad).si());
}

TEST(AccelParameters, VerticalReferencePresetHasTheTableFigures) {
  const PendulousAccelParameters p = VerticalReferenceAccel();
  EXPECT_EQ(ErrorOf(p), "");
  EXPECT_NEAR(p.LoopNaturalFrequency() / (2.0 * std::numbers::pi), 9.0, 1e-12);
  EXPECT_NEAR(p.LoopDampingRatio(), 5.0, 1e-12);
  EXPECT_NEAR(p.StiffnessRatio(), 2000.0, 1e-6);
  EXPECT_NEAR(p.ScaleFactorMilliampPerG(), 1.0, 1e-12);
  EXPECT_NEAR(p.HangOffPerAcceleration() * u::g0.si(), 0.01, 1e-15);  // 1 % cross-axis
  EXPECT_NEAR(p.CaptureRange() / u::g0.si(), 1.5, 1e-9);
  EXPECT_NEAR(p.threshold / u::g0.si(), 5e-4, 1e-18);
  const double zero = (p.bias + u::g0.si() * std::sin(p.axis_error)) / u::g0.si();
  EXPECT_NEAR(zero / u::arcsec.si(), 100.0, 2.0);
}

TEST(AccelParameters, ScaleFactorIsTheStaticBalanceWithTheFlexure) {
  PendulousAccelParameters p = InertialAccel();
  // K_h θ + K_T i = m l a, i = Q A θ.
  const double a = 3.0;
  const double i = p.ScaleFactor() * a;
  const double theta = i / (p.pickoff_gradient * p.amplifier_gain);
  EXPECT_NEAR(p.hinge_spring * theta + p.torquer_scale_factor * i, p.Pendulosity() * a,
              1e-15 * p.Pendulosity() * a);
  // A stiffer loop moves S toward m l/K_T (the handbook's 0.01 % per 10 % of gain, p. 58).
  const double s0 = p.ScaleFactor();
  p.amplifier_gain *= 1.1;
  EXPECT_GT(p.ScaleFactor(), s0);
  EXPECT_NEAR(p.ScaleFactor() / s0 - 1.0, (1.0 / 5000.0) * (1.0 - 1.0 / 1.1), 1e-7);
}

TEST(AccelParameters, OperatingPointChangesBiasAndScale) {
  PendulousAccelParameters p = InertialAccel();
  p.temperature = p.reference_temperature + 10.0;
  p.age = (1.0 * u::year).si();
  EXPECT_NEAR(p.OperatingBias(), p.bias + 10.0 * p.bias_temperature_coefficient, 1e-18);
  EXPECT_NEAR(p.torquer_scale_factor / p.EffectiveTorquerScaleFactor(),
              (1.0 + 10.0 * 5e-6) * (1.0 + 400e-6), 1e-15);
}

TEST(AccelParameters, ValidateNamesTheFieldAndTheRule) {
  PendulousAccelParameters p = InertialAccel();
  p.pendulous_mass = -1.0;
  EXPECT_NE(ErrorOf(p).find("pendulous_mass m = -1 kg: must be finite and > 0"), std::string::npos)
      << ErrorOf(p);
  p = InertialAccel();
  p.lead_time_1 = 1e-3;
  EXPECT_NE(ErrorOf(p).find("lead_time_1"), std::string::npos);
  p.lag_time_1 = 2e-3;
  EXPECT_EQ(ErrorOf(p), "");
  p = InertialAccel();
  p.saturation_voltage = 5.0;
  p.coil_resistance = 0.0;
  EXPECT_NE(ErrorOf(p).find("coil_resistance"), std::string::npos);
  p = InertialAccel();
  p.hinge_spring = 0.0;
  EXPECT_NE(ErrorOf(p).find("threshold"), std::string::npos);
  p.threshold = 0.0;
  EXPECT_EQ(ErrorOf(p), "");
  p = InertialAccel();
  p.noise_period_s = std::nan("");
  EXPECT_NE(ErrorOf(p).find("noise_period"), std::string::npos);
  p = InertialAccel();
  p.axis_error = 0.2;
  EXPECT_NE(ErrorOf(p).find("axis_error"), std::string::npos);
}

}  // namespace
}  // namespace gyrolab::instruments
