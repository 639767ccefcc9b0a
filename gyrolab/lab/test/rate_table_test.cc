#include "gyrolab/lab/rate_table.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/rotation.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::lab {
namespace {

struct TableState {
  Eigen::Vector3d w, f;
  double angle = 0, rate = 0;
};

// Runs the table for `t_s` seconds at `command` rad/s and reads its outputs.
TableState RunTable(const RateTableParameters& p, double command, double t_s) {
  sim::DiagramBuilder b("root");
  b.Add(std::make_shared<RateTable>("table", p));
  b.ExportInput("table", RateTable::kRateCommand, "rate");
  sim::SimulatorOptions options;
  options.step_ns = 1'000'000;
  sim::Simulator sim(b.Build(), options);
  sim.context().FixInput("rate", Eigen::VectorXd::Constant(1, command));
  sim.AdvanceTo(SecondsToNs(t_s));
  const auto w = sim.Evaluate("table.w_ib_c");
  const auto f = sim.Evaluate("table.f_ib_c");
  return {Eigen::Vector3d(w[0], w[1], w[2]), Eigen::Vector3d(f[0], f[1], f[2]),
          sim.Evaluate("table.angle")[0], sim.Evaluate("table.rate")[0]};
}

TEST(RateTable, VerticalAxisAddsTheTableRateToTheVerticalEarthRate) {
  // Axis Up, IA along the axis, OA at the zero mark (N at θ = 0), SA = IA × OA (W at θ = 0).
  // IA: ω + ω_e sin λ; OA = cos θ N + sin θ W sees ω_e cos λ cos θ; SA = −sin θ N + cos θ W
  // sees −ω_e cos λ sin θ; specific force g along +IA.
  RateTableParameters p;
  p.site = earth::Site::AtDegrees(40.88);
  const double lat = p.site.latitude_rad, we = earth::kEarthRate, g = p.site.LocalGravity();
  const double omega = 0.1;  // rad/s
  const double t = 7.0;
  const TableState s = RunTable(p, omega, t);
  const double th = omega * t;
  EXPECT_NEAR(s.angle, th, 1e-12);
  EXPECT_NEAR(s.rate, omega, 1e-15);
  EXPECT_NEAR(s.w[0], omega + we * std::sin(lat), 1e-15);
  EXPECT_NEAR(s.w[1], we * std::cos(lat) * std::cos(th), 1e-15);
  EXPECT_NEAR(s.w[2], -we * std::cos(lat) * std::sin(th), 1e-15);
  EXPECT_NEAR(s.f[0], g, 1e-12);
  EXPECT_NEAR(s.f.tail<2>().norm(), 0.0, 1e-12);
}

TEST(RateTable, CounterClockwiseAndRateErrorsScaleAndOffsetTheTrueRate) {
  RateTableParameters p;
  p.site = earth::Site::AtDegrees(10.0);
  p.rate_scale_error = 200e-6;
  p.rate_offset = 1e-5;
  const double omega = -0.2;  // CCW seen from above the axis
  const TableState s = RunTable(p, omega, 3.0);
  const double truth = (1 + 200e-6) * omega + 1e-5;
  EXPECT_NEAR(s.rate, truth, 1e-15);
  EXPECT_NEAR(s.angle, truth * 3.0, 1e-12);
  EXPECT_NEAR(s.w[0], truth + earth::kEarthRate * std::sin(p.site.latitude_rad), 1e-15);
}

TEST(RateTable, PolarAxisSeesTheWholeEarthRateAndNoHorizontalRate) {
  // Axis polar: IA parallel to the earth's axis senses ω + ω_e; OA and SA none.
  RateTableParameters p;
  p.site = earth::Site::AtDegrees(40.88);
  p.geometry.axis_n = PolarAxisNed(p.site.latitude_rad);
  const TableState s = RunTable(p, 0.05, 5.0);
  EXPECT_NEAR(s.w[0], 0.05 + earth::kEarthRate, 1e-15);
  EXPECT_NEAR(s.w.tail<2>().norm(), 0.0, 1e-15);
  // Gravity: IA makes angle 90° − λ with Up: a_IA = g sin λ.
  EXPECT_NEAR(s.f[0], p.site.LocalGravity() * std::sin(p.site.latitude_rad), 1e-12);
}

TEST(RateTable, RippleIntegratesToTheClosedFormAngle) {
  // θ̇ = ω (1 + r sin θ): dt = dθ / (ω (1 + r sin θ)); over one revolution
  // T = 2π / (ω √(1 − r²)), so the mean rate is ω √(1 − r²).
  RateTableParameters p;
  p.site = earth::Site::AtDegrees(0.0);
  p.rate_ripple = 0.1;
  const double omega = 1.0;
  const double period = 2 * kPi / (omega * std::sqrt(1 - 0.01));
  sim::DiagramBuilder b("root");
  b.Add(std::make_shared<RateTable>("table", p));
  b.ExportInput("table", RateTable::kRateCommand, "rate");
  sim::SimulatorOptions options;
  options.step_ns = 100'000;
  sim::Simulator sim(b.Build(), options);
  sim.context().FixInput("rate", Eigen::VectorXd::Constant(1, omega));
  sim.AdvanceTo(SecondsToNs(period));
  EXPECT_NEAR(sim.Evaluate("table.angle")[0], 2 * kPi, 1e-6);
}

TEST(RateTable, WobbleAndAxisAlignmentTiltTheInputAxis) {
  // A wobble β about the table x axis tilts IA by β: IA senses ω cos β (+ earth rate), SA
  // senses the table rate ω sin β (W = Rx(β) maps case SA (table y) to cos β y + sin β z).
  RateTableParameters p;
  p.site = earth::Site::AtDegrees(0.0);  // equator: vertical earth rate 0
  const double beta = 1e-3;
  p.geometry.wobble_rad = beta;
  const double omega = 0.3;
  const TableState s = RunTable(p, omega, 0.0);
  EXPECT_NEAR(s.w[0], omega * std::cos(beta), 1e-15);
  EXPECT_NEAR(s.w[2], omega * std::sin(beta) + 0.0, 1e-12);
  // Gravity tilt: a_SA = g sin β in magnitude.
  EXPECT_NEAR(std::fabs(s.f[2]), p.site.LocalGravity() * std::sin(beta), 1e-12);
  // An axis alignment error δ about E tilts the axis from Up toward S (Ry(δ)·Up = (−sin δ, 0,
  // −cos δ)): at the equator, where ω_e points north, IA picks up −ω_e sin δ; the table still
  // turns about its (tilted) axis, so the table rate stays whole on IA.
  RateTableParameters q;
  q.site = earth::Site::AtDegrees(0.0);
  q.geometry.alignment_error = Eigen::Vector3d(0.0, 1e-3, 0.0);
  const TableState t = RunTable(q, omega, 0.0);
  EXPECT_NEAR(t.w[0], omega - earth::kEarthRate * std::sin(1e-3), 1e-15);
}

TEST(RateTable, EncoderQuantisesTheAngleReadout) {
  RateTableParameters p;
  p.site = earth::Site::AtDegrees(45.0);
  p.encoder_counts_per_rev = 3600;  // 0.1° counts
  const TableState s = RunTable(p, 0.00123, 10.0);
  const double count = 2 * kPi / 3600;
  EXPECT_NEAR(s.angle, std::floor(0.0123 / count) * count, 1e-12);
}

TEST(RateTable, RejectsBadParameters) {
  RateTableParameters p;
  p.rate_scale_error = 0.5;
  EXPECT_THROW(RateTable("table", p), ParameterError);
  RateTableParameters q;
  q.geometry.zero_mark_n = q.geometry.axis_n;
  EXPECT_THROW(RateTable("table", q), ParameterError);
}

Eigen::Vector3d HeadRate(const DividingHeadParameters& p, double dial, Eigen::Vector3d* f) {
  sim::DiagramBuilder b("root");
  b.Add(std::make_shared<DividingHead>("head", p));
  b.ExportInput("head", DividingHead::kDialAngle, "dial");
  sim::Simulator sim(b.Build());
  sim.context().FixInput("dial", Eigen::VectorXd::Constant(1, dial));
  const auto w = sim.Evaluate("head.w_ib_c");
  const auto a = sim.Evaluate("head.f_ib_c");
  *f = Eigen::Vector3d(a[0], a[1], a[2]);
  return {w[0], w[1], w[2]};
}

TEST(DividingHead, HorizontalEastWestAxisTurnsTheCaseThroughGravityAndEarthRate) {
  // Axis E, zero mark N (R_nt: z = E, x = N, y = E × N = Up), IA at the zero mark, OA along
  // the axis: at dial φ, IA = cos φ N + sin φ Up.
  DividingHeadParameters p;
  p.site = earth::Site::AtDegrees(40.88);
  p.geometry.axis_n = Eigen::Vector3d(0, 1, 0);
  p.geometry.case_ia_t = Eigen::Vector3d(1, 0, 0);
  p.geometry.case_oa_t = Eigen::Vector3d(0, 0, 1);
  const double lat = p.site.latitude_rad, we = earth::kEarthRate, g = p.site.LocalGravity();
  for (double phi : {0.0, 0.3, kPi / 2, 2.0, -1.0}) {
    Eigen::Vector3d f;
    const Eigen::Vector3d w = HeadRate(p, phi, &f);
    // IA = cos φ N + sin φ Up: ω·IA = ω_e (cos λ cos φ + sin λ sin φ) = ω_e cos(λ − φ).
    EXPECT_NEAR(w[0], we * std::cos(lat - phi), 1e-15) << phi;
    EXPECT_NEAR(w[1], 0.0, 1e-15);                       // OA east: no earth rate
    EXPECT_NEAR(f[0], g * std::sin(phi), 1e-12) << phi;  // f = g Up
  }
}

TEST(DividingHead, DialErrorRotatesTheCaseByTheOffsetAndEccentricity) {
  DividingHeadParameters p;
  p.site = earth::Site::AtDegrees(40.88);
  p.geometry.axis_n = Eigen::Vector3d(0, 1, 0);
  p.geometry.case_ia_t = Eigen::Vector3d(1, 0, 0);
  p.geometry.case_oa_t = Eigen::Vector3d(0, 0, 1);
  const double e0 = 10 * kPi / (180 * 3600), e1 = 5 * kPi / (180 * 3600), psi = 0.4;
  p.dial_error_offset = e0;
  p.dial_eccentricity = e1;
  p.dial_eccentricity_phase = psi;
  const double phi = 1.1;
  Eigen::Vector3d f;
  HeadRate(p, phi, &f);
  const double true_phi = phi + e0 + e1 * std::sin(phi + psi);
  EXPECT_NEAR(f[0], p.site.LocalGravity() * std::sin(true_phi), 1e-13);
  EXPECT_NEAR(p.TrueAngle(phi), true_phi, 1e-16);
}

}  // namespace
}  // namespace gyrolab::lab
