#include "gyrolab/lab/servo_table.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/lab/test_stand.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::lab {
namespace {

constexpr double kLatitudeDeg = 40.88;

ServoTableParameters Table() {
  ServoTableParameters p;
  p.site = earth::Site::AtDegrees(kLatitudeDeg);
  p.rate_gain = 0.02;
  p.integral_time_s = 0.8;
  return p;
}

std::shared_ptr<const sim::Diagram> TableWithConstantPickoff(const ServoTableParameters& p,
                                                             double volts) {
  sim::DiagramBuilder b("root");
  b.Add(std::make_shared<ServoTable>("table", p));
  b.Add(std::make_shared<blocks::Constant>("pickoff", Eigen::VectorXd::Constant(1, volts)));
  b.Connect("pickoff", "y", "table", "pickoff_voltage");
  b.ExportInput("table", "case_attitude", "attitude");
  return b.Build();
}

TEST(ServoTable, PiServoTurnsTheTableAsTheClosedForm) {
  // Constant pickoff V: φ̇ = −G(V + V t/T_i), φ(t) = −G V (t + t²/(2 T_i)).
  const ServoTableParameters p = Table();
  const double v = 1e-3;
  sim::SimulatorOptions options;
  options.step_ns = 10'000'000;
  sim::Simulator sim(TableWithConstantPickoff(p, v), options);
  const Eigen::Vector3d Up(0, 0, -1), N(1, 0, 0);
  sim.context().FixInput("attitude", TestStand::AttitudeCommand(Up, N));
  const double t = 3.0;
  sim.AdvanceTo(SecondsToNs(t));
  const double phi = -p.rate_gain * v * (t + t * t / (2 * p.integral_time_s));
  EXPECT_NEAR(sim.Evaluate("table.table_angle")[0], phi, 1e-12);
  const double rate = -p.rate_gain * v * (1 + t / p.integral_time_s);
  EXPECT_NEAR(sim.Evaluate("table.table_rate")[0], rate, 1e-14);
  // IA up: the table axis is vertical, so IA senses ω_e sin λ plus the table rate and the
  // specific force stays along +IA whatever the table angle.
  const double lat = units::RadiansFromDegrees(kLatitudeDeg);
  const auto w = sim.Evaluate("table.w_ib_c");
  const auto f = sim.Evaluate("table.f_ib_c");
  EXPECT_NEAR(w[0], earth::kEarthRate * std::sin(lat) + rate, 1e-15);
  EXPECT_NEAR(f[0], p.site.LocalGravity(), 1e-12);
  EXPECT_NEAR(f[2], 0.0, 1e-12);
}

TEST(ServoTable, HorizontalAxisTurnsGravityThroughSpinAndOutputAxes) {
  // IA North, SA Up (OA West): at table angle φ about IA, f = g·Up in case axes is
  // (0, g sin φ, g cos φ) — SA sees g cos φ; IA keeps ω_e cos λ.
  const ServoTableParameters p = Table();
  const double v = 1e-2;
  sim::SimulatorOptions options;
  options.step_ns = 10'000'000;
  sim::Simulator sim(TableWithConstantPickoff(p, v), options);
  const Eigen::Vector3d N(1, 0, 0), W(0, -1, 0);
  sim.context().FixInput("attitude", TestStand::AttitudeCommand(N, W));
  sim.AdvanceTo(SecondsToNs(20.0));
  const double phi = sim.Evaluate("table.table_angle")[0];
  ASSERT_LT(phi, -0.05);
  const double g = p.site.LocalGravity();
  const auto f = sim.Evaluate("table.f_ib_c");
  EXPECT_NEAR(f[0], 0.0, 1e-12);
  EXPECT_NEAR(f[1], g * std::sin(phi), 1e-12);
  EXPECT_NEAR(f[2], g * std::cos(phi), 1e-12);
  const double lat = units::RadiansFromDegrees(kLatitudeDeg);
  EXPECT_NEAR(sim.Evaluate("table.w_ib_c")[0],
              earth::kEarthRate * std::cos(lat) + sim.Evaluate("table.table_rate")[0], 1e-15);
}

TEST(ServoTable, NewPositionLatchesTheTableAngleAsItsZero) {
  const ServoTableParameters p = Table();
  sim::SimulatorOptions options;
  options.step_ns = 10'000'000;
  sim::Simulator sim(TableWithConstantPickoff(p, 1e-3), options);
  const Eigen::Vector3d Up(0, 0, -1), Down(0, 0, 1), N(1, 0, 0);
  sim.context().FixInput("attitude", TestStand::AttitudeCommand(Up, N));
  sim.AdvanceTo(SecondsToNs(2.0));
  ASSERT_LT(sim.Evaluate("table.table_angle")[0], -1e-5);
  sim.context().FixInput("attitude", TestStand::AttitudeCommand(Down, N));
  sim.AdvanceTo(SecondsToNs(2.0) + p.latch_period_ns);
  // Within one latch period of the move the encoder restarts near zero, and IA is down.
  EXPECT_LT(std::fabs(sim.Evaluate("table.table_angle")[0]), 1e-4);
  EXPECT_NEAR(sim.Evaluate("table.f_ib_c")[0], -p.site.LocalGravity(), 1e-6);
}

TEST(ServoTable, EncoderErrorsAndResolution) {
  ServoTableParameters p = Table();
  p.encoder_scale_error = 1e-4;
  p.encoder_cyclic_error = 2e-6;
  p.encoder_cyclic_phase = 0.3;
  p.encoder_resolution = 1e-6;
  const ServoTable table("table", p);
  const double a = 0.0123456;
  const double exact = a * (1 + 1e-4) + 2e-6 * std::sin(a + 0.3);
  EXPECT_NEAR(table.EncoderReading(a), exact, 0.5e-6 + 1e-15);
  EXPECT_NEAR(std::remainder(table.EncoderReading(a), 1e-6), 0.0, 1e-12);
}

TEST(ServoTable, RejectsBadParameters) {
  ServoTableParameters p = Table();
  p.rate_gain = 0.0;
  EXPECT_THROW(ServoTable("table", p), ParameterError);
  p = Table();
  p.integral_time_s = -1.0;
  EXPECT_THROW(ServoTable("table", p), ParameterError);
}

}  // namespace
}  // namespace gyrolab::lab
