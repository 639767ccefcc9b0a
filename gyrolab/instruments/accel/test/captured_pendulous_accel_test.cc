// Rung 3 of the accelerometer against closed forms: the steady state is rung 1 at every tilt,
// the frequency and step responses are the linearised loop (eq 88-89), and capture is lost
// when the amplifier saturates and the pendulum strikes its stops.
#include "gyrolab/instruments/accel/captured_pendulous_accel.h"

#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/model_equation_accel.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::instruments {
namespace {
namespace u = gyrolab::units;
const double g = u::g0.si();

PendulousAccelParameters Quiet(PendulousAccelParameters p) {
  p.velocity_random_walk = p.markov_sigma = 0.0;
  return p;
}

// The inertial preset with every error off and no limits: the linear loop of eq 89.
PendulousAccelParameters Linear() {
  PendulousAccelParameters p = Quiet(InertialAccel());
  p.bias = p.k2 = p.k3 = 0.0;
  p.axis_error = p.hinge_axis_error = 0.0;
  p.demagnetizing = p.threshold = 0.0;
  p.current_limit = p.saturation_voltage = 0.0;
  return p;
}

// The accelerometer driven by f(t) (a TimeFunction of size 3).
std::shared_ptr<const sim::Diagram> Driven(std::shared_ptr<const sim::Diagram> accel,
                                           blocks::TimeFunction::Function f) {
  sim::DiagramBuilder b("root");
  b.Add(std::move(accel));
  b.Add(std::make_shared<blocks::Constant>("rate", Eigen::Vector3d::Zero()));
  b.Add(std::make_shared<blocks::TimeFunction>("force", 3, std::move(f)));
  b.Connect("rate", "y", "accel", "w_ib_c");
  b.Connect("force", "y", "accel", "f_ib_c");
  b.ExportOutput("accel", "torquer_current", "current");
  b.ExportOutput("accel", "current_command", "command");
  b.ExportOutput("accel", "pendulum_angle", "angle");
  return b.Build();
}

blocks::TimeFunction::Function Constant(const Eigen::Vector3d& f) {
  return [f](double, std::span<double> y) {
    for (int i = 0; i < 3; ++i) y[static_cast<std::size_t>(i)] = f[i];
  };
}

TEST(CapturedPendulousAccel, SteadyStateIsRung1AtEveryTilt) {
  struct Case {
    PendulousAccelParameters p;
    double settle_s;
    TimeNs step_ns;
  };
  // Every error of the presets on (bias, γ, β, K2, K3, ε, threshold, temperature), noise off.
  PendulousAccelParameters inertial = Quiet(InertialAccel());
  inertial.temperature += 3.0;
  inertial.pickoff_null_offset = 2e-4;
  const Case cases[] = {{inertial, 0.05, 10'000}, {Quiet(VerticalReferenceAccel()), 10.0, 400'000}};
  for (const Case& c : cases) {
    // Not at 0°: there the vertical reference's input (bias + axis errors ≈ 4.9e-4 g) lies
    // inside its 5e-4 g threshold, where only the flexure restrains the heavily damped
    // pendulum (time constant D/K_h ≈ 350 s).
    for (double deg : {5.0, 37.0, 90.0, 200.0, 270.0}) {
      const double a = units::RadiansFromDegrees(deg);
      const Eigen::Vector3d f =
          g * Eigen::Vector3d(std::sin(a), std::cos(a) * 0.8, 0.6 * std::cos(a));
      sim::Simulator sim(Driven(BuildCapturedPendulousAccel(c.p), Constant(f)),
                         {.step_ns = c.step_ns});
      sim.AdvanceTo(SecondsToNs(c.settle_s));
      const StaticCapture expected = SolveStaticCapture(c.p, f);
      const double i = sim.Evaluate("current")[0];
      EXPECT_NEAR(i, expected.current, 1e-12 * c.p.ScaleFactor() * g) << c.p.name << " " << deg;
      EXPECT_NEAR(sim.Evaluate("angle")[0], expected.pendulum_angle, 1e-12) << deg;
    }
  }
}

TEST(CapturedPendulousAccel, TransferFunctionIsEq89WithoutDampingAndFlexure) {
  PendulousAccelParameters p = Linear();
  p.damping = 0.0;
  p.hinge_spring = 0.0;
  p.lead_time_1 = 1e-3;
  p.lag_time_1 = 2e-4;
  const TransferFunction loop = CapturedLoopTransferFunction(p);
  const TransferFunction gnet = LagLeadNetwork(p);
  const double qa = p.pickoff_gradient * p.amplifier_gain;
  for (double w : {10.0, 800.0, 3000.0, 2e4}) {
    const std::complex<double> s(0.0, w);
    const std::complex<double> gs = gnet.Evaluate(s);
    // Eq 89, I/a = Q A G/(s² + Q A G K_T/M) with M → J, times m l/J.
    const std::complex<double> eq89 =
        p.Pendulosity() / p.pendulum_inertia * qa * gs /
        (s * s + qa * gs * p.torquer_scale_factor / p.pendulum_inertia);
    EXPECT_LT(std::abs(loop.Evaluate(s) - eq89), 1e-12 * std::abs(eq89)) << w;
  }
  EXPECT_NEAR(CapturedLoopTransferFunction(Linear()).DcGain(), Linear().ScaleFactor(),
              1e-12 * Linear().ScaleFactor());
}

// Amplitude and phase of the current at frequency f_hz for f_i = a0 sin(ωt), fitted over whole
// periods after the transient, against the closed loop with the lag-lead network.
TEST(CapturedPendulousAccel, FrequencyResponseIsTheClosedLoopWithTheLagLeadNetwork) {
  PendulousAccelParameters p = Linear();
  p.lead_time_1 = 0.4e-3;  // G = (0.4 ms s + 1)/(0.1 ms s + 1)(0.02 ms s + 1)
  p.lag_time_1 = 0.1e-3;
  p.lag_time_2 = 0.02e-3;
  const TransferFunction loop = CapturedLoopTransferFunction(p);
  for (const auto& pole : loop.Poles()) ASSERT_LT(pole.real(), 0.0);
  const double a0 = 0.1 * g;
  for (double f_hz : {20.0, 300.0, 700.0, 1500.0}) {
    const double w = 2.0 * kPi * f_hz;
    sim::Simulator sim(Driven(BuildCapturedPendulousAccel(p),
                              [a0, w](double t, std::span<double> y) {
                                y[0] = a0 * std::sin(w * t);
                                y[1] = y[2] = 0.0;
                              }),
                       {.step_ns = 2'000});
    const double period = 1.0 / f_hz;
    const int settle_periods = static_cast<int>(std::ceil(0.02 / period));
    sim.AdvanceTo(SecondsToNs(settle_periods * period));
    // Project on sin and cos over 4 periods, 400 samples a period (trapezoid = exact for
    // harmonics on a uniform periodic grid).
    const int per = 400, periods = 4;
    double s_sum = 0.0, c_sum = 0.0;
    const double t0 = settle_periods * period;
    for (int k = 0; k < per * periods; ++k) {
      const double t = t0 + k * period / per;
      sim.AdvanceTo(SecondsToNs(t));
      const double i = sim.Evaluate("current")[0];
      const double tt = NsToSeconds(SecondsToNs(t));
      s_sum += i * std::sin(w * tt);
      c_sum += i * std::cos(w * tt);
    }
    const std::complex<double> measured(2.0 * s_sum / (per * periods) / a0,
                                        2.0 * c_sum / (per * periods) / a0);
    const std::complex<double> expected = loop.Evaluate(std::complex<double>(0.0, w));
    EXPECT_LT(std::abs(measured - expected), 2e-4 * std::abs(expected)) << f_hz;
  }
}

// G(s) in the dimensionless time t' = ω0 t: G'(σ) = G(ω0 σ). core's StepResponse realises G in
// controllable canonical form, whose coefficients span ~1e11 in seconds for this loop (an
// ill-conditioned exponential, ~1 % early error); in units of 1/ω_n they are of order one.
TransferFunction InScaledTime(const TransferFunction& tf, double w0) {
  auto scale = [w0](const Polynomial& p) {
    std::vector<double> c = p.coefficients();
    const int n = p.degree();
    for (int k = 0; k <= n; ++k) c[static_cast<std::size_t>(k)] *= std::pow(w0, n - k);
    return Polynomial(c);
  };
  return TransferFunction{.num = scale(tf.num), .den = scale(tf.den)};
}

TEST(CapturedPendulousAccel, StepResponseIsTheClosedLoopStep) {
  PendulousAccelParameters p = Linear();
  p.lead_time_1 = 0.4e-3;
  p.lag_time_1 = 0.1e-3;
  const double a0 = 0.5 * g;
  const double dt = 2e-5, t_end = 0.01;
  const double w0 = p.LoopNaturalFrequency();
  TimeResponse step =
      StepResponse(InScaledTime(CapturedLoopTransferFunction(p), w0), t_end * w0, dt * w0);
  for (double& t : step.t_s) t /= w0;
  sim::Simulator sim(Driven(BuildCapturedPendulousAccel(p), Constant({a0, 0, 0})),
                     {.step_ns = 1'000});
  const double final_value = a0 * p.ScaleFactor();
  for (std::size_t k = 1; k < step.t_s.size(); k += 7) {
    sim.AdvanceTo(SecondsToNs(step.t_s[k]));
    EXPECT_NEAR(sim.Evaluate("current")[0], a0 * step.y[k], 1e-6 * final_value) << step.t_s[k];
  }
  // The handbook's figures of the step (p. 63) are those of the transfer function.
  const StepMetrics m = AnalyseStep(step, p.ScaleFactor());
  EXPECT_GT(m.response_time_s, 0.0);
  EXPECT_LT(m.settling_time_s, 5e-3);
}

TEST(CapturedPendulousAccel, CaptureIsLostWhenTheAmplifierSaturates) {
  PendulousAccelParameters p = Quiet(InertialAccel());
  const double capacity = p.CurrentCapacity();
  // 20 g is captured; 35 g exceeds the 26.7 g range: the current clips at the limit and the
  // pendulum goes to its stop.
  {
    sim::Simulator sim(Driven(BuildCapturedPendulousAccel(p), Constant({20.0 * g, 0, 0})),
                       {.step_ns = 5'000});
    sim.AdvanceTo(SecondsToNs(0.05));
    EXPECT_LT(std::fabs(sim.Evaluate("command")[0]), capacity);
    EXPECT_LT(std::fabs(sim.Evaluate("angle")[0]), p.stop_angle);
  }
  sim::Simulator sim(Driven(BuildCapturedPendulousAccel(p), Constant({35.0 * g, 0, 0})),
                     {.step_ns = 5'000});
  sim.AdvanceTo(SecondsToNs(0.05));
  EXPECT_DOUBLE_EQ(sim.Evaluate("current")[0], capacity);
  EXPECT_GT(sim.Evaluate("command")[0], capacity);
  EXPECT_GT(sim.Evaluate("angle")[0], p.stop_angle);
  EXPECT_LT(sim.Evaluate("angle")[0], 1.1 * p.stop_angle);
}

TEST(CapturedPendulousAccel, BuildByRungGivesTheSamePorts) {
  const PendulousAccelParameters p = InertialAccel();
  for (int rung : {1, 3}) {
    const auto d = BuildPendulousAccel(p, rung);
    EXPECT_NO_THROW(d->OutputSignal("torquer_current")) << rung;
    EXPECT_NO_THROW(d->OutputSignal("pendulum_angle")) << rung;
    EXPECT_NO_THROW(d->OutputSignal("bias_noise")) << rung;
  }
  EXPECT_THROW(BuildPendulousAccel(p, 2), ParameterError);
}

}  // namespace
}  // namespace gyrolab::instruments
