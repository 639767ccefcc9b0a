// Physics tests of the floated rate-integrating gyro against the handbook's closed forms.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/captured_gyro.h"
#include "gyrolab/instruments/gyro/float_dynamics.h"
#include "gyrolab/instruments/gyro/model_equation.h"
#include "gyrolab/instruments/gyro/model_equation_sampler.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::instruments {
namespace {

constexpr double kDegPerH = units::deg_per_h.si();

FloatedGyroParameters Quiet() {
  FloatedGyroParameters p = NavigationGradeFloatedGyro();
  p.angle_random_walk = 0.0;
  p.markov_sigma = 0.0;
  return p;
}

// Float alone with constant case inputs and a constant torquer torque.
std::shared_ptr<const sim::Diagram> OpenLoopFloat(const FloatedGyroParameters& p, double w_ia,
                                                  double torque = 0.0) {
  sim::DiagramBuilder b("open_loop");
  b.Add(std::make_shared<FloatDynamics>("float", p));
  b.Add(std::make_shared<blocks::Constant>("rate", Eigen::Vector3d(w_ia, 0, 0)));
  b.Add(std::make_shared<blocks::Constant>("force", Eigen::Vector3d::Zero()));
  b.Add(std::make_shared<blocks::Constant>("torque", Eigen::VectorXd::Constant(1, torque)));
  b.Add(std::make_shared<blocks::Constant>("noise", Eigen::VectorXd::Zero(1)));
  b.Connect("rate", "y", "float", "w_ib_c");
  b.Connect("force", "y", "float", "f_ib_c");
  b.Connect("torque", "y", "float", "torque");
  b.Connect("noise", "y", "float", "random_drift");
  b.ExportOutput("float", "theta", "theta");
  return b.Build();
}

TEST(SpinMotor, ThreePhaseSixPoleMotorRunsAt24000RpmOn400Cps) {
  SpinMotor m{.phases = 3, .poles = 6, .excitation_hz = 400.0, .wheel_inertia_kg_m2 = 1e-5};
  EXPECT_DOUBLE_EQ(m.SpeedRpm(), 24000.0);  // eq 42: (2·3/6)·400·60
  const double h400 = m.AngularMomentum();
  m.excitation_hz = 350.0;
  // Handbook p. 9: at 350 cps the angular momentum falls by 350/400.
  EXPECT_NEAR(m.AngularMomentum() / h400, 350.0 / 400.0, 1e-15);
}

TEST(FloatedGyro, PresetHasTheHandbookFigures) {
  const FloatedGyroParameters p = NavigationGradeFloatedGyro();
  EXPECT_NO_THROW(p.Validate());
  EXPECT_NEAR(p.AngularMomentum(), 1.0e6 * 1e-7, 1e-12);             // 1.0e6 g·cm²/s
  EXPECT_NEAR(p.RateScaleFactor() / (kDegPerH / 1e-3), 0.6, 1e-12);  // 0.6 °/h/mA
  EXPECT_NEAR(p.CharacteristicTime(), 2.5e-3, 1e-15);
  // Electrical spring sized for a 50 Hz captured loop: ω_n = sqrt(A K_p K_T / J).
  EXPECT_NEAR(std::sqrt(p.ElectricalSpring() / p.float_inertia), 2 * std::numbers::pi * 50, 1e-9);
}

TEST(FloatedGyro, RejectsNonPositiveFloatInertiaNamingTheField) {
  FloatedGyroParameters p = NavigationGradeFloatedGyro();
  p.float_inertia = 0.0;
  try {
    p.Validate();
    FAIL();
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("float_inertia"), std::string::npos) << e.what();
  }
}

TEST(FloatDynamics, OpenLoopOutputIntegratesInputRateWithTimeConstantJOverB) {
  const FloatedGyroParameters p = Quiet();
  const double w = units::RadiansFromDegrees(10.0) / units::min.si();  // 10 °/min
  sim::Simulator sim(OpenLoopFloat(p, w), {.step_ns = 10'000});
  const double J = p.float_inertia, B = p.float_damping, H = p.AngularMomentum();
  // Systematic drift adds to the input (no specific force: only R).
  const double omega = w + p.fixed_drift;
  for (double t : {1e-3, 2.5e-3, 1e-2, 5e-2}) {
    sim.AdvanceTo(SecondsToNs(t));
    // Eq 39 integrated: θ(t) = (H/B) ω [t − (J/B)(1 − e^{−tB/J})].
    const double expected = H / B * omega * (t - J / B * (1.0 - std::exp(-t * B / J)));
    // RK4 at h = 10 µs = τ/250: relative error ~ (h/τ)⁴ ≈ 3e-10.
    EXPECT_NEAR(sim.context().continuous_state()[0] / expected, 1.0, 1e-8) << "t = " << t;
  }
  // Long-run: θ̇ → (H/B) ω (eq 40).
  sim.AdvanceTo(SecondsToNs(0.1));
  EXPECT_NEAR(sim.context().continuous_state()[1] / (H / B * omega), 1.0, 1e-12);
}

TEST(FloatDynamics, StopsLimitTheFloatAngle) {
  FloatedGyroParameters p = Quiet();
  sim::Simulator sim(OpenLoopFloat(p, units::RadiansFromDegrees(1.0)), {.step_ns = 10'000});
  sim.AdvanceTo(SecondsToNs(1.0));
  const double theta = sim.context().continuous_state()[0];
  // Without stops θ would be (H/B)·1°/s·1 s = 12.5°; the stop holds it at 2° plus the
  // contact deflection H ω / K_stop.
  const double contact = p.AngularMomentum() * units::kRadiansPerDegree /
                         (p.float_inertia * std::pow(2 * std::numbers::pi * 200.0, 2));
  EXPECT_NEAR(theta, p.stop_angle + contact, 1e-6);
}

TEST(FloatDynamics, WithASpringItIsARateGyroWithSteadyStateHOverK) {
  FloatedGyroParameters p = Quiet();
  p.float_spring = 0.5;  // N·m/rad
  p.fixed_drift = 0.0;
  const double w = 0.01;  // rad/s
  sim::Simulator sim(OpenLoopFloat(p, w), {.step_ns = 10'000});
  sim.AdvanceTo(SecondsToNs(1.0));
  // Eq 31: θ = (H/K) φ̇.
  EXPECT_NEAR(sim.context().continuous_state()[0] / (p.AngularMomentum() / p.float_spring * w), 1.0,
              1e-10);
}

TEST(CapturedGyro, ClosedLoopEqualsTheRateGyroWithSpringAKpKt) {
  // Eq 43-45: with G(s) = 1 the captured loop is eq 27 with K = A·K_p·K_T.
  FloatedGyroParameters p = Quiet();
  p.compensation_lead_s = 0.0;
  p.compensation_lag_s = 0.0;
  p.current_limit = 0.0;
  p.fixed_drift = 0.0;
  p.mass_unbalance_ia = p.mass_unbalance_sa = p.anisoelastic = 0.0;
  const double w = 0.002;
  FloatedGyroParameters spring = p;
  spring.float_spring = p.ElectricalSpring();

  sim::DiagramBuilder b("root");
  b.Add(BuildCapturedFloatedGyro(p, "gyro"));
  b.Add(std::make_shared<blocks::Constant>("rate", Eigen::Vector3d(w, 0, 0)));
  b.Add(std::make_shared<blocks::Constant>("force", Eigen::Vector3d::Zero()));
  b.Connect("rate", "y", "gyro", "w_ib_c");
  b.Connect("force", "y", "gyro", "f_ib_c");
  b.ExportOutput("gyro", "float_angle", "theta");
  sim::Simulator captured(b.Build(), {.step_ns = 10'000});
  sim::Simulator rate_gyro(OpenLoopFloat(spring, w), {.step_ns = 10'000});
  for (double t : {1e-3, 3e-3, 1e-2, 3e-2, 0.2}) {
    captured.AdvanceTo(SecondsToNs(t));
    rate_gyro.AdvanceTo(SecondsToNs(t));
    // Same ODE integrated by the same RK4 steps: agreement to rounding.
    EXPECT_NEAR(captured.Evaluate("theta")[0], rate_gyro.Evaluate("theta")[0],
                1e-12 * std::fabs(rate_gyro.Evaluate("theta")[0]) + 1e-18)
        << "t = " << t;
  }
  // Steady state θ = H ω / K (eq 31) and natural frequency sqrt(K/J) (eq 33) set the loop.
  EXPECT_NEAR(captured.Evaluate("theta")[0] / (p.AngularMomentum() * w / p.ElectricalSpring()), 1.0,
              1e-9);
}

TEST(CapturedGyro, SteadyStateCurrentEqualsTheModelEquation) {
  // Rung 3 settled = rung 1 for the same coefficients, in several orientations and with a
  // cubic torquer non-linearity.
  FloatedGyroParameters p = Quiet();
  p.torquer_cubic_nonlinearity = 0.5;  // 1/A²: 0.5 % at 100 mA
  const Eigen::Vector3d cases[][2] = {
      {Eigen::Vector3d(7.0e-5, 1e-5, -3e-5), Eigen::Vector3d(0, 0, 9.8)},
      {Eigen::Vector3d(-4.0e-5, 0, 2e-5), Eigen::Vector3d(9.8, 0, 0)},
      {Eigen::Vector3d(1.0e-3, 0, 0), Eigen::Vector3d(5.0, 2.0, 7.0)}};
  for (const auto& inputs : cases) {
    sim::DiagramBuilder b("root");
    b.Add(BuildCapturedFloatedGyro(p, "gyro"));
    b.Add(std::make_shared<blocks::Constant>("rate", inputs[0]));
    b.Add(std::make_shared<blocks::Constant>("force", inputs[1]));
    b.Connect("rate", "y", "gyro", "w_ib_c");
    b.Connect("force", "y", "gyro", "f_ib_c");
    b.ExportOutput("gyro", "torquer_current", "current");
    sim::Simulator sim(b.Build(), {.step_ns = 100'000});
    sim.AdvanceTo(SecondsToNs(2.0));
    const double expected = CaptureCurrent(p, SensedRate(p, inputs[0], inputs[1]));
    // The loop's slowest pole decays as e^{-ζω_n t}; after 2 s only rounding remains.
    EXPECT_NEAR(sim.Evaluate("current")[0] / expected, 1.0, 1e-9);
  }
}

TEST(CapturedGyro, CurrentLimitSaturatesBeyondTheCaptureRange) {
  FloatedGyroParameters p = Quiet();
  // 0.4 A limit ≈ 240 °/h; command 1000 °/h.
  const double w = 1000.0 * kDegPerH;
  sim::DiagramBuilder b("root");
  b.Add(BuildCapturedFloatedGyro(p, "gyro"));
  b.Add(std::make_shared<blocks::Constant>("rate", Eigen::Vector3d(w, 0, 0)));
  b.Add(std::make_shared<blocks::Constant>("force", Eigen::Vector3d::Zero()));
  b.Connect("rate", "y", "gyro", "w_ib_c");
  b.Connect("force", "y", "gyro", "f_ib_c");
  b.ExportOutput("gyro", "torquer_current", "current");
  b.ExportOutput("gyro", "float_angle", "theta");
  sim::Simulator sim(b.Build(), {.step_ns = 100'000});
  sim.AdvanceTo(SecondsToNs(20.0));
  EXPECT_DOUBLE_EQ(sim.Evaluate("current")[0], p.current_limit);
  EXPECT_GT(sim.Evaluate("theta")[0], p.stop_angle);  // pressed against the stop
}

TEST(ModelEquation, DriftFollowsEquation46InEveryOrientation) {
  const FloatedGyroParameters p = NavigationGradeFloatedGyro();
  const double g = units::g0.si();
  // SA up (a_s = +g): R + MU_IA; IA up (a_i = +g): R − MU_SA (handbook eq 48, 49).
  EXPECT_NEAR(SystematicDrift(p, 0, g), p.fixed_drift + p.mass_unbalance_ia * g, 1e-20);
  EXPECT_NEAR(SystematicDrift(p, g, 0), p.fixed_drift - p.mass_unbalance_sa * g, 1e-20);
  EXPECT_NEAR(SystematicDrift(p, g / std::sqrt(2), g / std::sqrt(2)),
              p.fixed_drift + (p.mass_unbalance_ia - p.mass_unbalance_sa) * g / std::sqrt(2) +
                  p.anisoelastic * g * g / 2,
              1e-20);
}

TEST(ModelEquation, LinearCaptureCurrentIsRateOverK) {
  FloatedGyroParameters p = NavigationGradeFloatedGyro();
  const double rate = 15.0 * kDegPerH;
  EXPECT_NEAR(CaptureCurrent(p, rate) * p.RateScaleFactor() / rate, 1.0, 1e-15);
  std::vector<double> w{rate, -rate}, ai{0, 9.8}, as{9.8, 0}, out(2);
  CaptureCurrents(p, w, ai, as, out);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(out[static_cast<std::size_t>(k)],
                CaptureCurrent(p, w[static_cast<std::size_t>(k)] +
                                      SystematicDrift(p, ai[static_cast<std::size_t>(k)],
                                                      as[static_cast<std::size_t>(k)])),
                1e-14 * std::fabs(out[static_cast<std::size_t>(k)]));  // summation order only
  }
}

}  // namespace
}  // namespace gyrolab::instruments

namespace gyrolab::instruments {
namespace {

TEST(FloatDynamics, LightlyDampedSpringFloatRingsAtItsDampedNaturalFrequency) {
  // Eq 32-33: the rate gyro oscillates at sqrt(K/J − (B/2J)²) ≈ sqrt(K/J).
  FloatedGyroParameters p = Quiet();
  p.float_damping = 2e-4;  // ζ = B / (2 sqrt(K J)) = 0.07 with K = 0.1, J = 2e-5
  p.float_spring = 0.1;
  p.fixed_drift = 0.0;
  sim::Simulator sim(OpenLoopFloat(p, 1e-3), {.step_ns = 10'000});
  auto& log = sim.AddLog("theta", 100'000);
  sim.AdvanceTo(SecondsToNs(1.0));
  const auto theta = log.Component(0);
  const double steady = p.AngularMomentum() * 1e-3 / p.float_spring;
  // Upward crossings of the steady value, linearly interpolated.
  std::vector<double> crossings;
  for (std::size_t k = 1; k < theta.size(); ++k) {
    if (theta[k - 1] < steady && theta[k] >= steady) {
      const double f = (steady - theta[k - 1]) / (theta[k] - theta[k - 1]);
      crossings.push_back(1e-4 * (static_cast<double>(k - 1) + f));
    }
  }
  ASSERT_GE(crossings.size(), 4u);
  const double period =
      (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double J = p.float_inertia, B = p.float_damping, K = p.float_spring;
  const double wd = std::sqrt(K / J - std::pow(B / (2 * J), 2));
  // Linear interpolation of crossings sampled every 100 µs on an 89 ms period: the crossing
  // error is second order in ω·Δt (≈ 7e-3), about 1e-5 of the period; allow 1e-4.
  EXPECT_NEAR(period, 2 * std::numbers::pi / wd, 1e-4 * period);
}

TEST(ModelEquationSampler, MeanCurrentHasTheArwAndMarkovVariance) {
  FloatedGyroParameters p = NavigationGradeFloatedGyro();
  p.markov_sigma = 0.0;
  const double dt = 0.01;
  const std::size_t n = 100'000, block = 100;  // means over τ = 1 s
  ModelEquationSampler sampler(p, dt, 3);
  std::vector<double> w(n, 0.0), ai(n, 0.0), as(n, 0.0), i(n);
  sampler.Sample(w, ai, as, i);
  const double gain = p.AngularMomentum() / p.torquer_scale_factor;
  std::vector<double> means;
  for (std::size_t k = 0; k + block <= n; k += block) {
    double sum = 0;
    for (std::size_t j = k; j < k + block; ++j) sum += i[j];
    means.push_back(sum / static_cast<double>(block) / gain - p.fixed_drift);
  }
  double var = 0;
  for (double m : means) var += m * m;
  var /= static_cast<double>(means.size());
  // σ of a 1 s mean = N/√1 s; 1000 means: relative σ of the std ≈ 2.2 %, allow 4σ.
  EXPECT_NEAR(std::sqrt(var) / p.angle_random_walk, 1.0, 0.09);

  // Same seed, same samples; different seed, different samples.
  ModelEquationSampler again(p, dt, 3), other(p, dt, 4);
  std::vector<double> i2(n), i3(n);
  again.Sample(w, ai, as, i2);
  other.Sample(w, ai, as, i3);
  EXPECT_EQ(i, i2);
  EXPECT_NE(i, i3);
}

}  // namespace
}  // namespace gyrolab::instruments
