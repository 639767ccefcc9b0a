// The vibrating-string accelerometer against eq 90-94 (and eq 94's non-linearity without the
// sum servo, against the exact string frequencies) and the PIGA against eq 99-100 and its
// servo's second-order response.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/second_order.h"
#include "gyrolab/instruments/accel/piga.h"
#include "gyrolab/instruments/accel/vibrating_string_accel.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::instruments {
namespace {

sim::Simulator Rig(const std::shared_ptr<const sim::Diagram>& accel, const Eigen::Vector3d& w,
                   const Eigen::Vector3d& f, TimeNs step_ns) {
  sim::DiagramBuilder b("rig");
  b.Add(accel);
  b.ExportInput(accel->name(), "w_ib_c", "w");
  b.ExportInput(accel->name(), "f_ib_c", "f");
  for (const auto& port : accel->output_ports()) {
    b.ExportOutput(accel->name(), port.name, port.name);
  }
  sim::SimulatorOptions o;
  o.step_ns = step_ns;
  sim::Simulator s(b.Build(), o, 1);
  s.context().FixInput("w", w);
  s.context().FixInput("f", f);
  return s;
}

TEST(VibratingStringAccel, StringFrequenciesFollowEq90To92) {
  const VibratingStringAccelParameters p;
  const double a = 49.0, k = 4 * p.mass_per_length * p.length * p.length;
  double f1 = 0, f2 = 0;
  p.Frequencies(a, p.RestTension(), f1, f2);
  EXPECT_NEAR(f1 * f1, (p.RestTension() + p.proof_mass * a / 2) / k, 1e-6);
  EXPECT_NEAR(f1 * f1 - f2 * f2, p.proof_mass * a / k, 1e-6);  // eq 92
  EXPECT_NEAR(f1 - f2, p.Eq94Difference(a, f1 + f2), 1e-9);    // eq 93-94 with the actual sum
}

TEST(VibratingStringAccel, WithTheSumServoEq94IsExactAndCyclesGiveVelocity) {
  const VibratingStringAccelParameters p;
  const double a = 60.0;
  sim::Simulator s =
      Rig(BuildVibratingStringAccel(p), Eigen::Vector3d::Zero(), Eigen::Vector3d(a, 0, 0), 20'000);
  s.AdvanceTo(kNsPerSecond / 10);  // 20 servo time constants
  const double f1 = s.Evaluate("f1")[0], f2 = s.Evaluate("f2")[0];
  EXPECT_NEAR(f1 + f2, p.SumFrequency(), 1e-6);
  EXPECT_NEAR(s.Evaluate("frequency_difference")[0], p.Eq94Difference(a, p.SumFrequency()), 1e-6);
  // V from the cycle difference: ∫a dt, less the servo's transient (its sum error integrates
  // into both phases equally and cancels in the difference only to first order in a).
  const double v = s.Evaluate("velocity")[0];
  EXPECT_NEAR(v, a * 0.1, 1e-3 * a * 0.1);
  EXPECT_NEAR(s.Evaluate("cycle_difference")[0], v / p.VelocityPerCycle(), 1.0);
}

TEST(VibratingStringAccel, WithoutTheServoEq94IsAFirstOrderApproximation) {
  VibratingStringAccelParameters p;
  p.servo_bandwidth_hz = 0.0;
  const double f0 = p.rest_frequency_hz;
  auto relative_nonlinearity = [&](double a) {
    sim::Simulator s = Rig(BuildVibratingStringAccel(p), Eigen::Vector3d::Zero(),
                           Eigen::Vector3d(a, 0, 0), 100'000);
    s.AdvanceTo(kNsPerSecond / 100);
    const double diff = s.Evaluate("frequency_difference")[0];
    const double x = p.proof_mass * a / (2 * p.RestTension());
    EXPECT_NEAR(diff, f0 * (std::sqrt(1 + x) - std::sqrt(1 - x)), 1e-9 * f0);
    const double linear = p.Eq94Difference(a, p.SumFrequency());
    // f₀(√(1+x) − √(1−x)) = f₀(x + x³/8 + 7x⁵/128 ...): relative excess x²/8.
    EXPECT_NEAR(diff / linear - 1.0, x * x / 8, 0.01 * x * x / 8 + 1e-12);
    return diff / linear - 1.0;
  };
  const double e1 = relative_nonlinearity(30.0), e2 = relative_nonlinearity(60.0);
  EXPECT_NEAR(e2 / e1, 4.0, 0.02);  // grows as a²
}

TEST(Piga, GimbalRateIsEq99AndTheAngleMeasuresVelocityByEq100) {
  const PigaParameters p;
  const double a = 25.0;
  sim::Simulator s = Rig(BuildPiga(p), Eigen::Vector3d::Zero(), Eigen::Vector3d(a, 0, 0), 50'000);
  const auto& rate = s.AddLog("gimbal_rate", 1'000'000);
  s.AdvanceTo(kNsPerSecond / 2);
  const double wn = 2 * std::numbers::pi * p.servo_bandwidth_hz, zeta = p.servo_damping_ratio;
  for (std::size_t k = 0; k < rate.samples(); ++k) {
    const double t = NsToSeconds(rate.times_ns()[k]);
    ASSERT_NEAR(rate.values()[k],
                p.AnglePerVelocity() * a * second_order::StepResponse(zeta, wn, t),
                1e-6 * p.AnglePerVelocity() * a)
        << t;
  }
  const double t = 0.5;
  EXPECT_NEAR(s.Evaluate("gimbal_rate")[0], p.pendulosity * a / p.angular_momentum,
              1e-6 * p.AnglePerVelocity() * a);  // eq 99
  // eq 100 with the float's store: Θ = (m·l/H)·V − (B/H)·θ, exactly.
  const double theta = s.Evaluate("float_angle")[0];
  EXPECT_NEAR(s.Evaluate("gimbal_angle")[0],
              p.AnglePerVelocity() * a * t - p.float_damping / p.angular_momentum * theta, 1e-9);
  // The readout (H/(m·l))·Θ: V less the float's bounded store (B/(m·l))·θ.
  EXPECT_NEAR(s.Evaluate("velocity")[0], a * t - p.float_damping / p.pendulosity * theta,
              1e-9 * a * t);
}

TEST(Piga, CaseRateAboutIaIsSensedAsAGyro) {
  const PigaParameters p;
  const double w = 1e-3;
  sim::Simulator s = Rig(BuildPiga(p), Eigen::Vector3d(w, 0, 0), Eigen::Vector3d::Zero(), 50'000);
  s.AdvanceTo(kNsPerSecond);
  // The servo holds the gimbal inertially fixed: ω = −ω_IA.
  EXPECT_NEAR(s.Evaluate("gimbal_rate")[0], -w, 1e-9);
}

TEST(AccelTypes, RejectBadParameters) {
  PigaParameters p;
  p.angular_momentum = 0;
  EXPECT_THROW(p.Validate(), ParameterError);
  VibratingStringAccelParameters v;
  v.length = -1;
  EXPECT_THROW(v.Validate(), ParameterError);
}

}  // namespace
}  // namespace gyrolab::instruments
