// The pulse-rebalanced accelerometer: count × weight equals the integrated specific force
// within one pulse, the binary limit cycle at null, the ternary deadband, the pulse rate.
#include "gyrolab/instruments/accel/pulse_rebalanced_accel.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::instruments {
namespace {

// The accelerometer fed by root inputs "w" and "f"; RK4 at a tenth of the clock period.
sim::Simulator Rig(const PulseRebalancedAccelParameters& p, const Eigen::Vector3d& f) {
  sim::DiagramBuilder b("rig");
  auto accel = BuildPulseRebalancedAccel(p);
  b.Add(accel);
  b.ExportInput("accel", "w_ib_c", "w");
  b.ExportInput("accel", "f_ib_c", "f");
  for (const auto& port : accel->output_ports()) b.ExportOutput("accel", port.name, port.name);
  sim::SimulatorOptions o;
  o.step_ns = static_cast<TimeNs>(1e8 / p.clock_hz);
  sim::Simulator s(b.Build(), o, 1);
  s.context().FixInput("w", Eigen::Vector3d::Zero());
  s.context().FixInput("f", f);
  return s;
}

PulseRebalancedAccelParameters Ideal(PulseGating gating) {
  PulseRebalancedAccelParameters p;
  p.gating = gating;
  return p;
}

// The count lags ∫a_s by the stored velocity x(t_k), which the loop holds within one pulse
// weight plus one clock's increment |a_s|/f_c (below a second pulse while under capacity).
TEST(PulseRebalancedAccel, CountTimesWeightIsTheIntegratedForceWithinOnePulse) {
  for (PulseGating gating : {PulseGating::kBinary, PulseGating::kTernary}) {
    PulseRebalancedAccelParameters p = TypicalPulseRebalancedAccel();
    p.gating = gating;
    const Eigen::Vector3d f(37.3, 4.0, -9.8);  // 3.8 g along IA, capacity 10 g
    sim::Simulator s = Rig(p, f);
    const auto& count = s.AddLog("velocity", 1'000'000);
    const auto& sensed = s.AddLog("sensed_velocity", 1'000'000);
    const auto& fine = s.AddLog("fine_velocity", 1'000'000);
    s.AdvanceTo(2 * kNsPerSecond);
    for (std::size_t k = 0; k < count.samples(); ++k) {
      ASSERT_LE(std::fabs(count.values()[k] - sensed.values()[k]),
                p.pulse_weight + std::fabs(p.Sensed(f[0])) / p.clock_hz + 1e-12)
          << k;
      ASSERT_NEAR(fine.values()[k], sensed.values()[k], 1e-9);
    }
    // ∫ a_s over 2 s: a_s = eq 101 of f_IA.
    EXPECT_NEAR(sensed.values().back(), 2.0 * p.Sensed(f[0]), 1e-9);
    EXPECT_NEAR(s.Evaluate("ia_velocity")[0], 2.0 * f[0], 1e-9);
  }
}

TEST(PulseRebalancedAccel, BinaryLoopLimitCyclesAtNull) {
  const PulseRebalancedAccelParameters p = Ideal(PulseGating::kBinary);
  sim::Simulator s = Rig(p, Eigen::Vector3d::Zero());
  const TimeNs period = static_cast<TimeNs>(1e9 / p.clock_hz);
  const auto& current = s.AddLog("torquer_current", period);
  const auto& n = s.AddLog("pulse_count", period);
  s.AdvanceTo(100 * period);
  // A pulse every clock, + and − alternating (the pickoff returns to null within rounding after
  // each pair, so a polarity may repeat once), the count stays within one pulse of zero.
  int run = 1, sum = 0;
  for (std::size_t k = 0; k < current.samples(); ++k) {
    EXPECT_DOUBLE_EQ(std::fabs(current.values()[k]), p.pulse_current) << k;
    EXPECT_LE(std::fabs(n.values()[k]), 1.0) << k;
    sum += current.values()[k] > 0 ? 1 : -1;
    if (k > 0) run = current.values()[k] == current.values()[k - 1] ? run + 1 : 1;
    EXPECT_LE(run, 2) << k;
  }
  EXPECT_LE(std::abs(sum), 2);
}

TEST(PulseRebalancedAccel, TernaryLoopIsQuietAtNullAndPulsesAtTheInputRate) {
  const PulseRebalancedAccelParameters p = Ideal(PulseGating::kTernary);
  {
    sim::Simulator s = Rig(p, Eigen::Vector3d::Zero());
    s.AdvanceTo(kNsPerSecond / 10);
    EXPECT_EQ(s.Evaluate("pulse_count")[0], 0.0);
    EXPECT_EQ(s.Evaluate("torquer_current")[0], 0.0);
  }
  // Pulse rate N/T = a/w: 12 m/s² for 1 s → 240 ± 1 pulses of 5 cm/s.
  sim::Simulator s = Rig(p, Eigen::Vector3d(12.0, 0.0, 0.0));
  s.AdvanceTo(kNsPerSecond);
  EXPECT_NEAR(s.Evaluate("pulse_count")[0], 12.0 / p.pulse_weight, 1.0);
  EXPECT_LE(std::fabs(s.Evaluate("stored_velocity")[0]), p.pulse_weight + 12.0 / p.clock_hz);
}

TEST(PulseRebalancedAccel, BeyondCapacityTheStoredVelocityGrows) {
  const PulseRebalancedAccelParameters p = Ideal(PulseGating::kBinary);
  const double f = 1.5 * p.Capacity();
  sim::Simulator s = Rig(p, Eigen::Vector3d(f, 0.0, 0.0));
  s.AdvanceTo(kNsPerSecond / 10);
  // Every pulse positive: x = (f − w f_c)·t.
  // (the first pulse, gated at x = 0, is negative: 2w more)
  EXPECT_NEAR(s.Evaluate("stored_velocity")[0], (f - p.Capacity()) * 0.1, 2.5 * p.pulse_weight);
}

TEST(PulseRebalancedAccel, RejectsBadParameters) {
  PulseRebalancedAccelParameters p;
  p.pulse_weight = 0.0;
  EXPECT_THROW(p.Validate(), ParameterError);
  p = PulseRebalancedAccelParameters();
  p.deadband = p.pulse_weight;
  EXPECT_THROW(p.Validate(), ParameterError);
  p = PulseRebalancedAccelParameters();
  p.clock_hz = 3000.0;  // 333333.3 ns: not on the ns grid
  EXPECT_THROW(BuildPulseRebalancedAccel(p), ParameterError);
}

}  // namespace
}  // namespace gyrolab::instruments
