// Rung 1 of the accelerometer against closed forms: eq 101, the tilt-test currents of
// pp. 56-58 (I = S sin(α + γ) + B), bias discrepancy from the demagnetizing effect, the
// threshold dead band, the first-order coefficients, and the diagram.
#include "gyrolab/instruments/accel/model_equation_accel.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/core/units.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::instruments {
namespace {
namespace u = gyrolab::units;
const double g = u::g0.si();

// The inertial preset with every error and noise off.
PendulousAccelParameters Ideal() {
  PendulousAccelParameters p = InertialAccel();
  p.bias = p.k2 = p.k3 = 0.0;
  p.axis_error = p.hinge_axis_error = 0.0;
  p.demagnetizing = p.threshold = 0.0;
  p.velocity_random_walk = p.markov_sigma = 0.0;
  return p;
}

// Case specific force on a dividing head turning about HA: α = 0 puts gravity along PA
// (mounting pads vertical), α = 90° along IA (+1 g).
Eigen::Vector3d Tilt(double alpha) {
  return g * Eigen::Vector3d(std::sin(alpha), std::cos(alpha), 0);
}

TEST(ModelEquationAccel, Eq101IsThePolynomial) {
  PendulousAccelParameters p = Ideal();
  p.bias = 1e-4;
  p.scale_factor_error = 2e-4;
  p.k2 = 3e-6;
  p.k3 = -4e-7;
  p.m0 = 5e-5;
  p.m1 = 6e-6;
  p.n0 = -7e-5;
  p.n1 = 8e-6;
  const double ai = 3.0, aj = -2.0, ak = 1.5;
  const double expected = 1e-4 + (1 + 2e-4) * ai + 3e-6 * ai * ai - 4e-7 * ai * ai * ai +
                          5e-5 * aj + 6e-6 * aj * ai - 7e-5 * ak + 8e-6 * ak * ai;
  EXPECT_DOUBLE_EQ(ModelEquation101(p, ai, aj, ak), expected);
  // The captured current indicates eq 101 on the input, up to the hang-off's cos θ (θ ≈ 1.5e-5
  // rad here: 1e-10 relative) — with the PA component through M0, M1 and the hang-off M1.
  const Eigen::Vector3d f(ai, 0.0, ak);
  EXPECT_NEAR(IndicatedAcceleration(p, f), ModelEquation101(p, ai, 0.0, ak), 1e-9 * ai);
}

TEST(ModelEquationAccel, StaticCaptureBalancesTheHingeTorques) {
  const PendulousAccelParameters p = InertialAccel();
  for (double alpha : {0.0, 0.4, 1.7, 3.0, 4.4, 5.9}) {
    const Eigen::Vector3d f = Tilt(alpha) + Eigen::Vector3d(0, 0, 0.3 * g);
    const StaticCapture s = SolveStaticCapture(p, f, 1e-5);
    const double lhs = p.hinge_spring * s.pendulum_angle + CoilTorque(p, s.current);
    const double rhs = p.Pendulosity() * SensedAcceleration(p, f, s.pendulum_angle, 1e-5);
    EXPECT_NEAR(lhs, rhs, 1e-14 * p.Pendulosity() * g) << alpha;
    EXPECT_EQ(s.current, DcLoopCurrent(p, s.pendulum_angle));
  }
}

TEST(ModelEquationAccel, TiltCurrentsAreTheHandbookCardinalPoints) {
  // I_α = S sin(α + γ) + B (p. 56), with the hang-off θ = b·E adding to γ (the two-cycle error
  // of p. 60): exactly I = S (B + g sin(α + γ + θ)), θ = I/(Q A).
  PendulousAccelParameters p = Ideal();
  p.bias = (50.0 * u::ug).si();
  p.axis_error = (20.0 * u::arcsec).si();
  const double s = p.ScaleFactor();
  for (double deg : {0.0, 30.0, 90.0, 135.0, 180.0, 270.0, 315.0}) {
    const double alpha = units::RadiansFromDegrees(deg);
    const StaticCapture c = SolveStaticCapture(p, Tilt(alpha));
    const double theta = c.current / (p.pickoff_gradient * p.amplifier_gain);
    EXPECT_NEAR(c.pendulum_angle, theta, 1e-16);
    EXPECT_NEAR(c.current, s * (p.bias + g * std::sin(alpha + p.axis_error + theta)), 1e-15) << deg;
    // To first order the handbook's form; the difference is the hang-off term.
    EXPECT_NEAR(c.current, s * (p.bias + g * std::sin(alpha + p.axis_error)),
                s * g * std::fabs(theta) * 1.01 + 1e-18)
        << deg;
  }
  // The four cardinal points give B and γ back (small-angle formulas of p. 57).
  auto i = [&](double deg) { return ForceCoilCurrent(p, Tilt(units::RadiansFromDegrees(deg))); };
  // The hang-off is the second-order residue: g (θ0 − θ180)/2 = g·(b g)·sin γ for the bias.
  const double residue = g * p.HangOffPerAcceleration() * g * std::sin(p.axis_error);
  EXPECT_NEAR((i(0) + i(180)) / (2 * s), p.bias, 1.01 * residue);
  EXPECT_NEAR((i(0) - i(180)) / (2 * s * g), std::sin(p.axis_error), 1e-8);
  EXPECT_NEAR((i(90) + i(270)) / (2 * s), p.bias, 1.01 * residue);
}

TEST(ModelEquationAccel, DemagnetizingGivesTheBiasDiscrepancy) {
  PendulousAccelParameters p = Ideal();
  p.bias = (40.0 * u::ug).si();
  p.demagnetizing = (30.0 * u::ppm_per_mA).si();
  const double s = p.ScaleFactor();
  auto i = [&](double deg) { return ForceCoilCurrent(p, Tilt(units::RadiansFromDegrees(deg))); };
  const double b1 = (i(0) + i(180)) / (2 * s);   // zero-g bias: true bias
  const double b2 = (i(90) + i(270)) / (2 * s);  // one-g bias: bias + demagnetizing
  EXPECT_NEAR(b1, p.bias, 1e-11);
  const double expected_bd = -p.demagnetizing * s * g * g;
  EXPECT_NEAR(b1 - b2, expected_bd, 1e-3 * std::fabs(expected_bd));
  EXPECT_NEAR(EffectiveCoefficients(p).k2 * g * g, -expected_bd, 1e-3 * std::fabs(expected_bd));
}

TEST(ModelEquationAccel, ThresholdIsADeadBandInTheIndicatedAcceleration) {
  PendulousAccelParameters p = Ideal();
  p.threshold = (2.0 * u::ug).si();
  for (double a : {0.5e-6 * g, -1.9e-6 * g}) {
    EXPECT_EQ(ForceCoilCurrent(p, Eigen::Vector3d(a, 0, 0)), 0.0) << a;
  }
  for (double a : {3e-6 * g, -5e-6 * g, 0.5 * g, -g}) {
    const double expected = a - std::copysign(p.threshold, a);
    EXPECT_NEAR(IndicatedAcceleration(p, Eigen::Vector3d(a, 0, 0)), expected,
                1e-12 * g + 2e-9 * std::fabs(a))
        << a;
  }
}

TEST(ModelEquationAccel, EffectiveCoefficientsPredictTheCurrentTo1e8G) {
  PendulousAccelParameters p = InertialAccel();
  p.threshold = 0.0;
  p.scale_factor_error = 150e-6;
  p.m0 = 20e-6;
  p.n1 = (3.0 * u::ug_per_g2).si();
  p.pickoff_null_offset = 1e-4;
  p.temperature = p.reference_temperature + 4.0;
  p.age = (0.5 * u::year).si();
  const AccelModelCoefficients c = EffectiveCoefficients(p);
  const Eigen::Vector3d directions[] = {{1, 0, 0},         {-1, 0, 0},    {0, 1, 0},
                                        {0, 0, -1},        {0.6, 0.8, 0}, {0.48, -0.6, 0.64},
                                        {-0.36, 0.48, 0.8}};
  for (const Eigen::Vector3d& d : directions) {
    const Eigen::Vector3d f = g * d;
    EXPECT_NEAR(IndicatedAcceleration(p, f), c.Evaluate(f), 1e-8 * g) << d.transpose();
  }
}

std::shared_ptr<const sim::Diagram> Driven(const PendulousAccelParameters& p,
                                           const Eigen::Vector3d& f) {
  sim::DiagramBuilder b("root");
  b.Add(BuildModelEquationAccel(p));
  b.Add(std::make_shared<blocks::Constant>("rate", Eigen::Vector3d(7e-5, 0, 0)));
  b.Add(std::make_shared<blocks::Constant>("force", f));
  b.Connect("rate", "y", "accel", "w_ib_c");
  b.Connect("force", "y", "accel", "f_ib_c");
  b.ExportOutput("accel", "torquer_current", "current");
  b.ExportOutput("accel", "pendulum_angle", "angle");
  b.ExportOutput("accel", "bias_noise", "noise");
  return b.Build();
}

TEST(ModelEquationAccel, DiagramIsTheStaticCaptureWithItsBiasNoise) {
  PendulousAccelParameters p = InertialAccel();
  const Eigen::Vector3d f = Tilt(0.7);
  {
    PendulousAccelParameters quiet = p;
    quiet.velocity_random_walk = quiet.markov_sigma = 0.0;
    sim::Simulator sim(Driven(quiet, f), {.step_ns = 1'000'000});
    sim.AdvanceTo(SecondsToNs(0.01));
    EXPECT_EQ(sim.Evaluate("current")[0], ForceCoilCurrent(quiet, f));
    EXPECT_EQ(sim.Evaluate("noise")[0], 0.0);
  }
  sim::Simulator sim(Driven(p, f), {.step_ns = 1'000'000}, 11);
  double sum = 0.0, sum_square = 0.0;
  const int n = 2000;
  for (int k = 1; k <= n; ++k) {
    sim.AdvanceTo(k * 1'000'000 + 500'000);
    const double noise = sim.Evaluate("noise")[0];
    const StaticCapture s = SolveStaticCapture(p, f, noise);
    EXPECT_EQ(sim.Evaluate("current")[0], s.current) << k;
    EXPECT_EQ(sim.Evaluate("angle")[0], s.pendulum_angle) << k;
    sum += noise;
    sum_square += noise * noise;
  }
  // White part: held σ = N/√Δt = 2 µg/√Hz · √1000 Hz ≈ 63 µg, dominating the 4.8 µg Markov term.
  const double mean = sum / n;
  const double sigma = std::sqrt(sum_square / n - mean * mean);
  const double expected =
      std::hypot(p.velocity_random_walk / std::sqrt(p.noise_period_s), p.markov_sigma);
  EXPECT_NEAR(sigma, expected, 0.1 * expected);
}

}  // namespace
}  // namespace gyrolab::instruments
