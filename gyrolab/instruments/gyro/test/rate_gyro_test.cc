// The spring-restrained rate gyro and the rate switch against the closed forms of handbook
// eq 27-33 (core/second_order.h).
#include "gyrolab/instruments/gyro/rate_gyro.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/second_order.h"
#include "gyrolab/core/units.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::instruments {
namespace {

namespace u = gyrolab::units;

RateGyroParameters Ideal(double zeta) {
  RateGyroParameters p = TypicalRateGyro();
  p.damping = 2.0 * zeta * std::sqrt(p.gimbal_inertia * p.spring);
  p.friction_torque = 0.0;
  p.mass_unbalance_ia = p.mass_unbalance_sa = 0.0;
  p.pickoff_nonlinearity = 0.0;
  p.pickoff_noise_density = 0.0;
  return p;
}

// The gyro diagram fed by root inputs "w" and "f".
sim::Simulator Rig(const std::shared_ptr<const sim::Diagram>& gyro) {
  sim::DiagramBuilder b("rig");
  b.Add(gyro);
  b.ExportInput(gyro->name(), "w_ib_c", "w");
  b.ExportInput(gyro->name(), "f_ib_c", "f");
  sim::SimulatorOptions o;
  o.step_ns = 20'000;  // 20 µs RK4
  sim::Simulator s(b.Build(), o, 1);
  s.context().FixInput("w", Eigen::Vector3d::Zero());
  s.context().FixInput("f", Eigen::Vector3d::Zero());
  return s;
}

class StepResponse : public ::testing::TestWithParam<double> {};

// Rate step ω at t = 0: θ(t) = (H/K) ω y(t) for ζ under, at and over critical (eq 29-31).
TEST_P(StepResponse, FollowsTheClosedFormOfEq29) {
  const double zeta = GetParam();
  const RateGyroParameters p = Ideal(zeta);
  sim::Simulator s = Rig(BuildRateGyro(p));
  const double w = (20.0 * u::deg_per_s).si();
  s.context().FixInput("w", Eigen::Vector3d(w, 0, 0));
  auto& log = s.AddLog("gyro/gimbal.theta", 200'000);
  s.AdvanceTo(SecondsToNs(0.2));
  const double theta_ss = p.AngleSensitivity() * w;
  double worst = 0.0;
  for (std::size_t k = 0; k < log.samples(); ++k) {
    const double t = NsToSeconds(log.times_ns()[k]);
    const double expect = theta_ss * second_order::StepResponse(zeta, p.NaturalFrequency(), t);
    worst = std::max(worst, std::fabs(log.sample(k)[0] - expect));
  }
  EXPECT_LT(worst, 1e-9 * theta_ss);
  s.AdvanceTo(SecondsToNs(1.5));  // settled for every ζ here (e^{−ζω_n t} < 1e-10)
  // Steady state θ = H ω / K (eq 31) and V = K_p θ.
  EXPECT_NEAR(s.Evaluate("gyro/gimbal.theta")[0], theta_ss, 1e-6 * theta_ss);
  EXPECT_NEAR(s.Evaluate("gyro/pickoff.voltage")[0], p.VoltageSensitivity() * w,
              1e-6 * p.VoltageSensitivity() * w);
}

INSTANTIATE_TEST_SUITE_P(DampingRegimes, StepResponse, ::testing::Values(0.2, 0.7, 1.0, 1.8));

// Eq 32 as printed is the answer to an angle step φ (a rate impulse φ δ(t)) about IA:
// θ(t) = (H/K) φ ω_n²/ω_d e^{−Bt/2J} sin ω_d t, with ω_d = √(K/J − (B/2J)²).
TEST(RateGyro, AngleStepReproducesEq32) {
  const RateGyroParameters p = Ideal(0.3);
  sim::Simulator s = Rig(BuildRateGyro(p));
  const double phi = (0.05 * u::deg).si();  // peak 1.1°: inside the stops
  const double pulse = 1e-4;                // a 100 µs rate pulse of area φ
  s.context().FixInput("w", Eigen::Vector3d(phi / pulse, 0, 0));
  s.AdvanceTo(SecondsToNs(pulse));
  s.context().FixInput("w", Eigen::Vector3d::Zero());
  const double J = p.gimbal_inertia, B = p.damping, K = p.spring;
  const double wd = std::sqrt(K / J - (B / (2 * J)) * (B / (2 * J)));
  for (double t : {0.004, 0.011, 0.023, 0.05}) {
    s.AdvanceTo(SecondsToNs(t));
    const double tc = t - pulse / 2;  // the pulse acts at its centre to second order
    const double eq32 = p.AngleSensitivity() * phi /
                        std::sqrt(J / K - (B / (2 * K)) * (B / (2 * K))) *
                        std::exp(-B / (2 * J) * tc) * std::sin(wd * tc);
    EXPECT_NEAR(s.Evaluate("gyro/gimbal.theta")[0], eq32,
                1e-3 * p.AngleSensitivity() * phi * p.NaturalFrequency())
        << "t = " << t;
  }
}

TEST(RateGyro, StopsLimitTheAngleAndPickoffIsNonLinear) {
  RateGyroParameters p = TypicalRateGyro();
  p.pickoff_noise_density = 0.0;
  sim::Simulator s = Rig(BuildRateGyro(p));
  s.context().FixInput("w", Eigen::Vector3d((200.0 * u::deg_per_s).si(), 0, 0));
  s.AdvanceTo(SecondsToNs(0.3));
  const double theta = s.Evaluate("gyro/gimbal.theta")[0];
  EXPECT_GT(theta, p.stop_angle);
  // The stop contact (J (2π·200 Hz)²) gives way by (Hω − Kθ_stop)/K_stop: 0.2° here.
  EXPECT_LT(theta, 1.1 * p.stop_angle);
  // 4.5 V/deg with +0.25 % at 3°.
  const double v3 = RatePickoff::Voltage(p, (3.0 * u::deg).si());
  EXPECT_NEAR(v3, 4.5 * 3.0 * 1.0025, 1e-12);
}

// Coulomb friction: a rate below M_f/H does not move the gimbal; a rate above it settles
// within the friction band |Kθ − Hω| ≤ M_f.
TEST(RateGyro, FrictionThresholdHoldsTheGimbalBelowMfOverH) {
  RateGyroParameters p = Ideal(0.5);
  p.friction_torque = p.AngularMomentum() * (0.05 * u::deg_per_s).si();
  sim::Simulator s = Rig(BuildRateGyro(p));
  s.context().FixInput("w", Eigen::Vector3d(0.8 * p.FrictionThreshold(), 0, 0));
  s.AdvanceTo(SecondsToNs(0.3));
  EXPECT_LT(std::fabs(s.Evaluate("gyro/gimbal.theta")[0]), 1e-8);
  const double w = 3.0 * p.FrictionThreshold();
  s.context().FixInput("w", Eigen::Vector3d(w, 0, 0));
  s.AdvanceTo(SecondsToNs(0.8));
  const double theta = s.Evaluate("gyro/gimbal.theta")[0];
  EXPECT_GT(theta, 0.0);
  EXPECT_LE(std::fabs(p.spring * theta - p.AngularMomentum() * w), 1.0001 * p.friction_torque);
}

// Mass unbalance: specific force along IA torques like a rate −mu_sa·a_i (U_s = −mu_sa).
TEST(RateGyro, MassUnbalanceActsLikeARate) {
  RateGyroParameters p = Ideal(0.5);
  p.mass_unbalance_sa = (0.3 * u::deg_per_s / u::g0).si();
  p.mass_unbalance_ia = (0.5 * u::deg_per_s / u::g0).si();
  sim::Simulator s = Rig(BuildRateGyro(p));
  s.context().FixInput("f", Eigen::Vector3d(9.8, 0, -9.8));
  s.AdvanceTo(SecondsToNs(0.5));
  const double expect = p.AngleSensitivity() * 9.8 * (-p.mass_unbalance_sa - p.mass_unbalance_ia);
  EXPECT_NEAR(s.Evaluate("gyro/gimbal.theta")[0], expect, 1e-6 * std::fabs(expect));
}

TEST(RateSwitch, ClosesAtTheSetRateAndOpensWithHysteresis) {
  RateSwitchParameters p = TypicalRateSwitch();
  p.gimbal.friction_torque = 0.0;
  sim::Simulator s = Rig(BuildRateSwitch(p));
  // Just below the close rate: never closes. Approached in two steps, because a step from
  // rest overshoots by M_p = 9.5 % at ζ = 0.6 and would close the contact dynamically.
  s.context().FixInput("w", Eigen::Vector3d(0.9 * p.close_rate, 0, 0));
  s.AdvanceTo(SecondsToNs(1.0));
  EXPECT_EQ(s.Evaluate("switch/contact.contact")[0], 0.0);
  s.context().FixInput("w", Eigen::Vector3d(0.97 * p.close_rate, 0, 0));
  s.AdvanceTo(SecondsToNs(2.0));
  EXPECT_EQ(s.Evaluate("switch/contact.contact")[0], 0.0);
  // Above: closes, carrying the load current.
  s.context().FixInput("w", Eigen::Vector3d(1.05 * p.close_rate, 0, 0));
  s.AdvanceTo(SecondsToNs(4.0));
  EXPECT_EQ(s.Evaluate("switch/contact.contact")[0], 1.0);
  EXPECT_EQ(s.Evaluate("switch/contact.contact_current")[0], p.load_current_A);
  // Between open and close rate: stays closed (hysteresis); below the open rate: opens.
  s.context().FixInput("w", Eigen::Vector3d(0.5 * (p.open_rate + p.close_rate), 0, 0));
  s.AdvanceTo(SecondsToNs(6.0));
  EXPECT_EQ(s.Evaluate("switch/contact.contact")[0], 1.0);
  s.context().FixInput("w", Eigen::Vector3d(0.9 * p.open_rate, 0, 0));
  s.AdvanceTo(SecondsToNs(8.0));
  EXPECT_EQ(s.Evaluate("switch/contact.contact")[0], 0.0);
}

TEST(RateSwitch, RefusesALoadAboveTheContactRating) {
  RateSwitchParameters p = TypicalRateSwitch();
  p.load_current_A = 0.6;
  EXPECT_THROW(p.Validate(), ParameterError);
  p.load_current_A = 0.1;
  p.open_rate = p.close_rate;
  EXPECT_THROW(p.Validate(), ParameterError);
}

}  // namespace
}  // namespace gyrolab::instruments
