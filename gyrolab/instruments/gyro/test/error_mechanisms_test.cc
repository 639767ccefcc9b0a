// Error mechanisms of pp. 32-35 against their closed forms: anisoelastic torque from a rotor
// simulation against eq 73 (static) and the steady-state eq 74 (vibratory) at several angles,
// rectified drift from a coning simulation of the float against eq 77.
#include "gyrolab/instruments/gyro/error_mechanisms.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/float_dynamics.h"
#include "gyrolab/instruments/gyro/model_equation.h"
#include "gyrolab/instruments/gyro/model_equation_sampler.h"
#include "gyrolab/instruments/gyro/vibration_response.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::instruments {
namespace {

constexpr double kG = units::g0.si();
constexpr double kDegPerH = units::deg_per_h.si();

// A 100 g rotor on bearings of 2.0e7 N/m axial and 1.8e7 N/m radial (≈ 2.1 kHz).
AnisoelasticSuspension Bearings(double damping_ratio = 0.05) {
  AnisoelasticSuspension s;
  s.rotor_mass = 0.1;
  s.axial_stiffness = 2.0e7;
  s.radial_stiffness = 1.8e7;
  s.damping_ratio = damping_ratio;
  return s;
}

Eigen::Vector3d InPlane(double a, double theta) {  // load at θ from SA toward IA
  return {a * std::sin(theta), 0.0, a * std::cos(theta)};
}

TEST(Anisoelastic, StaticTorqueFromTheRotorSimulationIsEq73) {
  const AnisoelasticSuspension s = Bearings();
  PeriodicRun run;
  run.frequency_hz = 10.0;  // only sets the averaging window for a constant load
  run.settle_periods = 0;
  run.average_periods = 2;
  for (double deg : {0.0, 20.0, 45.0, 70.0, 90.0, 135.0}) {
    const double theta = units::RadiansFromDegrees(deg);
    const double sim = SimulateAnisoelasticTorque(
        s, [&](double) { return InPlane(3 * kG, theta); }, run);
    const double eq73 = Eq73Torque(s, 3 * kG, theta);
    EXPECT_NEAR(sim, eq73, 1e-9 * std::fabs(Eq73Torque(s, 3 * kG, kPi / 4)) + 1e-30) << deg;
    EXPECT_NEAR(StaticAnisoelasticTorque(s, 3 * kG * std::sin(theta), 3 * kG * std::cos(theta)),
                eq73, 1e-22);
  }
  // Maximal at 45°, zero at 0° and 90°, zero when K_x = K_y.
  EXPECT_GT(std::fabs(Eq73Torque(s, kG, kPi / 4)), std::fabs(Eq73Torque(s, kG, kPi / 5)));
  EXPECT_NEAR(Eq73Torque(s, kG, 0.0), 0.0, 1e-25);
  AnisoelasticSuspension iso = s;
  iso.radial_stiffness = iso.axial_stiffness;
  EXPECT_EQ(Eq73Torque(iso, kG, kPi / 4), 0.0);
}

TEST(Anisoelastic, CoefficientSGivesTheModelEquationDrift) {
  const AnisoelasticSuspension s = Bearings();
  FloatedGyroParameters p = NavigationGradeFloatedGyro();
  p.fixed_drift = p.mass_unbalance_ia = p.mass_unbalance_sa = 0.0;
  p.anisoelastic = AnisoelasticCoefficient(s, p.AngularMomentum());
  const double a_i = 2 * kG, a_s = -1.5 * kG;
  EXPECT_NEAR(SystematicDrift(p, a_i, a_s) * p.AngularMomentum(),
              StaticAnisoelasticTorque(s, a_i, a_s), 1e-20);
  // A high-quality gyro: S below 0.01 °/h/g² (p. 35); these bearings give ≈ 0.011.
  EXPECT_LT(std::fabs(p.anisoelastic) / (kDegPerH / (kG * kG)), 0.02);
}

TEST(Anisoelastic, VibratoryMeanTorqueFromTheSimulationMatchesEq74AtSeveralAngles) {
  const AnisoelasticSuspension s = Bearings(0.05);
  const double fn = std::sqrt(s.radial_stiffness / s.rotor_mass) / (2 * kPi);  // ≈ 2.1 kHz
  for (double f_hz : {50.0, 400.0, 0.6 * fn}) {
    for (double deg : {0.0, 30.0, 45.0, 60.0, 90.0}) {
      const double theta = units::RadiansFromDegrees(deg), w = 2 * kPi * f_hz, amp = 5 * kG;
      PeriodicRun run;
      run.frequency_hz = f_hz;
      run.settle_periods = static_cast<int>(f_hz / 10) + 20;  // ≫ 1/(ζ ω_n) = 2 ms
      run.average_periods = 20;
      const double sim = SimulateAnisoelasticTorque(
          s, [&](double t) { return InPlane(amp * std::cos(w * t), theta); }, run);
      const double eq74 = VibratoryAnisoelasticTorque(s, amp, w, theta);
      const double scale = std::fabs(VibratoryAnisoelasticTorque(s, amp, w, kPi / 4));
      EXPECT_NEAR(sim, eq74, 2e-3 * scale) << f_hz << " Hz " << deg << "°";
    }
  }
  // Far below resonance the mean is half the static eq 73 at the peak load (⟨cos²⟩ = ½).
  EXPECT_NEAR(VibratoryAnisoelasticTorque(Bearings(0.0), kG, 1e-3, kPi / 4),
              0.5 * Eq73Torque(s, kG, kPi / 4), 1e-9 * std::fabs(Eq73Torque(s, kG, kPi / 4)));
  AnisoelasticSuspension iso = Bearings(0.0);
  iso.radial_stiffness = iso.axial_stiffness;
  EXPECT_NEAR(VibratoryAnisoelasticTorque(iso, 5 * kG, 2 * kPi * 300, kPi / 4), 0.0, 1e-25);
}

FloatedGyroParameters QuietGyro() {
  FloatedGyroParameters p = NavigationGradeFloatedGyro();
  p.angle_random_walk = p.markov_sigma = 0.0;
  return p;
}

// Angular vibration φ_x sin Ωt about IA and φ_y sin(Ωt + ψ) about SA: rates φΩ cos(...).
struct Coning {
  double phi_x, phi_y, psi, omega;
  Eigen::Vector3d Rate(double t) const {
    return {phi_x * omega * std::cos(omega * t), 0.0, phi_y * omega * std::cos(omega * t + psi)};
  }
  Eigen::Vector3d Derivative(double) const { return Eigen::Vector3d::Zero(); }  // ω_oa = 0
};

TEST(Rectification, ConingFloatSimulationGivesEq77) {
  const FloatedGyroParameters p = QuietGyro();
  for (double f_hz : {5.0, 20.0, 40.0}) {
    for (double psi_deg : {0.0, 45.0, 90.0, 150.0}) {
      const Coning c{1e-4, 1e-4, units::RadiansFromDegrees(psi_deg), 2 * kPi * f_hz};
      PeriodicRun run;
      run.frequency_hz = f_hz;
      run.settle_periods = static_cast<int>(f_hz) + 10;  // loop transients decay in ≈ 0.1 s
      run.average_periods = 20;
      const ConingResponse r = SimulateConingFloat(
          p, GyroErrorMechanisms{}, [&](double t) { return c.Rate(t); },
          [&](double t) { return c.Derivative(t); }, run);
      const double eq77 =
          Eq77RectifiedRate(r.theta_peak, r.cross_rate_peak, r.theta_phase - r.cross_rate_phase);
      const double scale = 0.5 * r.theta_peak * r.cross_rate_peak;
      // The gyro indicates −⟨θ ω_sa⟩; neglected: ⟨ω_ia θ²⟩/2, third order in θ ≈ 1e-4 rad.
      EXPECT_NEAR(r.mean_indicated_rate, -eq77, 1e-3 * scale) << f_hz << " Hz " << psi_deg;
      EXPECT_NEAR(r.cross_rate_peak, c.phi_y * c.omega, 1e-9 * c.phi_y * c.omega);
      // And the linear closed form of the float's response (first order in θ).
      const double closed = ConingRectifiedRate(p, {c.phi_x * c.omega, 0.0},
                                                std::polar(c.phi_y * c.omega, c.psi), c.omega);
      EXPECT_NEAR(r.mean_indicated_rate, closed, 2e-3 * scale) << f_hz << " Hz " << psi_deg;
    }
  }
}

TEST(Rectification, NoCrossAxisVibrationNoRectifiedDrift) {
  const FloatedGyroParameters p = QuietGyro();
  const Coning c{1e-4, 0.0, 0.0, 2 * kPi * 20};
  PeriodicRun run;
  run.frequency_hz = 20;
  run.settle_periods = 30;
  run.average_periods = 20;
  const ConingResponse r = SimulateConingFloat(
      p, GyroErrorMechanisms{}, [&](double t) { return c.Rate(t); },
      [&](double t) { return c.Derivative(t); }, run);
  EXPECT_GT(r.theta_peak, 0.0);
  EXPECT_NEAR(r.mean_indicated_rate, 0.0, 1e-6 * kDegPerH);
}

TEST(FloatErrorTorque, TautWireFlexLeadPickoffAndFriction) {
  GyroErrorMechanisms m;
  m.taut_wire_bias = 2e-7;
  m.flex_lead_spring = 1e-6;
  m.pickoff_reaction_spring = 4e-6;
  m.pickoff_null_offset = 0.01;
  m.friction_torque = 5e-7;
  EXPECT_NEAR(FloatErrorTorque(m, 0.0, 0.0), 2e-7 + 4e-8, 1e-20);
  EXPECT_NEAR(FloatErrorTorque(m, 0.02, 0.0), 2e-7 - 2e-8 - 4e-8, 1e-20);
  // Coulomb friction opposes float motion with magnitude M_c once θ̇ ≫ θ̇_ε.
  EXPECT_NEAR(FloatErrorTorque(m, 0.0, 1.0) - FloatErrorTorque(m, 0.0, 0.0), -5e-7, 1e-15);
  EXPECT_NEAR(FloatErrorTorque(m, 0.0, -1.0) - FloatErrorTorque(m, 0.0, 0.0), 5e-7, 1e-15);
  // Taut-wire bias is directional: CW and CCW drifts, ±ω + M_tw/H, differ in magnitude.
  const double h = QuietGyro().AngularMomentum(), w = 1e-5;
  EXPECT_NEAR(std::fabs(w + 2e-7 / h) - std::fabs(-w + 2e-7 / h), 2 * 2e-7 / h, 1e-18);
  m.friction_rate_scale = 0.0;
  EXPECT_THROW(m.Validate(), ParameterError);
}

TEST(FloatErrorTorque, MechanismsInTheConingFloatShowAsDriftWithoutVibration) {
  GyroErrorMechanisms m;
  m.taut_wire_bias = (2.0 * 1e-7);  // 2 dyne·cm
  const FloatedGyroParameters p = QuietGyro();
  PeriodicRun run;
  run.frequency_hz = 10;
  run.settle_periods = 5;
  run.average_periods = 5;
  auto zero = [](double) { return Eigen::Vector3d::Zero().eval(); };
  const ConingResponse r = SimulateConingFloat(p, m, zero, zero, run);
  EXPECT_NEAR(r.mean_indicated_rate, -m.taut_wire_bias / p.AngularMomentum() * -1.0,
              1e-9 * m.taut_wire_bias / p.AngularMomentum());
}

TEST(FloatErrorTorque, RungTwoFloatCarriesTheMechanismsOfItsParameters) {
  // A rate gyro (spring K) with taut-wire bias, flex leads and pickoff reaction settles at
  // θ = (Hω + M_tw + K_po θ_0)/(K + K_fl + K_po); friction does not move the steady state.
  FloatedGyroParameters p = QuietGyro();
  p.fixed_drift = p.mass_unbalance_ia = p.mass_unbalance_sa = p.anisoelastic = 0.0;
  p.float_spring = 0.5;
  p.mechanisms.taut_wire_bias = 2e-6;
  p.mechanisms.flex_lead_spring = 0.01;
  p.mechanisms.pickoff_reaction_spring = 0.02;
  p.mechanisms.pickoff_null_offset = 1e-3;
  p.mechanisms.friction_torque = 1e-7;
  const double w = 1e-4;
  sim::DiagramBuilder b("open_loop");
  b.Add(std::make_shared<FloatDynamics>("float", p));
  b.Add(std::make_shared<blocks::Constant>("rate", Eigen::Vector3d(w, 0, 0)));
  b.Add(std::make_shared<blocks::Constant>("force", Eigen::Vector3d::Zero()));
  b.Add(std::make_shared<blocks::Constant>("torque", Eigen::VectorXd::Zero(1)));
  b.Add(std::make_shared<blocks::Constant>("noise", Eigen::VectorXd::Zero(1)));
  b.Connect("rate", "y", "float", "w_ib_c");
  b.Connect("force", "y", "float", "f_ib_c");
  b.Connect("torque", "y", "float", "torque");
  b.Connect("noise", "y", "float", "random_drift");
  b.ExportOutput("float", "theta", "theta");
  sim::Simulator sim(b.Build(), {.step_ns = 10'000});
  sim.AdvanceTo(1'000'000'000);
  const auto& m = p.mechanisms;
  const double expected = (p.AngularMomentum() * w + m.taut_wire_bias +
                           m.pickoff_reaction_spring * m.pickoff_null_offset) /
                          (p.float_spring + m.flex_lead_spring + m.pickoff_reaction_spring);
  EXPECT_NEAR(sim.context().continuous_state()[0] / expected, 1.0, 1e-8);
}

TEST(MassUnbalance, Eq66FromTheModelEquationUnderTiltAndGLoad) {
  // OA tilted from vertical by Θ in the plane of the rotor: gravity has a component along SA
  // (the rotor plane holds IA and SA; tilting toward SA), drift MU_IA·n g sin Θ.
  FloatedGyroParameters p = QuietGyro();
  p.fixed_drift = p.anisoelastic = p.mass_unbalance_sa = 0.0;
  const double omega_h = p.mass_unbalance_ia * kG;  // horizontal-OA drift at 1 g
  for (double n : {1.0, 5.0}) {
    for (double tilt_deg : {0.0, 10.0, 45.0, 90.0}) {
      const double tilt = units::RadiansFromDegrees(tilt_deg);
      const Eigen::Vector3d f(0.0, n * kG * std::cos(tilt), n * kG * std::sin(tilt));
      EXPECT_NEAR(SensedRate(p, Eigen::Vector3d::Zero(), f),
                  MassUnbalanceDriftEq66(omega_h, tilt, n), 1e-18);
    }
  }
}

TEST(TurnOnBias, EachTurnOnDrawsItsOwnConstantBias) {
  FloatedGyroParameters p = QuietGyro();
  p.turn_on_bias_sigma = 0.005 * kDegPerH;
  const double gain = p.AngularMomentum() / p.torquer_scale_factor;
  std::vector<double> zeros(4, 0.0), out(4);
  double sum = 0, sum2 = 0;
  const int runs = 400;
  for (int run = 0; run < runs; ++run) {
    ModelEquationSampler s(p, 0.01, 7, "gyro/run" + std::to_string(run));
    s.Sample(zeros, zeros, zeros, out);
    EXPECT_NEAR(out[0], gain * (p.fixed_drift + s.turn_on_bias()), 1e-15);
    EXPECT_EQ(out[0], out[3]);
    sum += s.turn_on_bias();
    sum2 += s.turn_on_bias() * s.turn_on_bias();
  }
  const double sigma = std::sqrt(sum2 / runs);
  EXPECT_NEAR(sigma, p.turn_on_bias_sigma, 3 * p.turn_on_bias_sigma / std::sqrt(2.0 * runs));
  // σ = 0 keeps today's sampler exactly.
  p.turn_on_bias_sigma = 0.0;
  ModelEquationSampler s(p, 0.01, 7);
  EXPECT_EQ(s.turn_on_bias(), 0.0);
}

}  // namespace
}  // namespace gyrolab::instruments
