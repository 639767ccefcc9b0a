// The oscillating table's case inputs against their closed forms.
#include "gyrolab/lab/oscillating_table.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/earth/earth_rate.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::lab {
namespace {

sim::Simulator Table(const OscillatingTableParameters& p) {
  sim::DiagramBuilder b("root");
  b.Add(std::make_shared<OscillatingTable>("table", p));
  for (const char* in : {"rate", "rate_ramp", "amplitude", "frequency"})
    b.ExportInput("table", in, in);
  sim::SimulatorOptions o;
  o.step_ns = 100'000;
  sim::Simulator s(b.Build(), o);
  for (const char* in : {"rate", "rate_ramp", "amplitude", "frequency"})
    s.context().FixInput(in, Eigen::VectorXd::Zero(1));
  return s;
}

Eigen::Vector3d Vec(std::span<const double> v) { return {v[0], v[1], v[2]}; }

TEST(OscillatingTable, SinusoidAboutIaPlusEarthRateThroughTheAttitude) {
  OscillatingTableParameters p;
  p.site = earth::Site::AtDegrees(40.88);
  const double lat = units::RadiansFromDegrees(40.88);
  sim::Simulator s = Table(p);
  const double a = 0.01, f = 7.0, w = 2 * kPi * f;
  s.context().FixInput("amplitude", Eigen::VectorXd::Constant(1, a));
  s.context().FixInput("frequency", Eigen::VectorXd::Constant(1, f));
  for (double t : {0.013, 0.05, 0.2711}) {
    s.AdvanceTo(SecondsToNs(t));
    const double phi = a * std::sin(w * t);
    // IA Up, OA N at φ = 0; a right-handed turn φ about Up turns OA from N toward W.
    const Eigen::Vector3d w_n = earth::EarthRateNed(lat);
    const Eigen::Vector3d oa_n(std::cos(phi), -std::sin(phi), 0);
    const Eigen::Vector3d ia_n(0, 0, -1);
    const Eigen::Vector3d sa_n = ia_n.cross(oa_n);
    const Eigen::Vector3d wc = Vec(s.Evaluate("table.w_ib_c"));
    EXPECT_NEAR(wc[0], w_n.dot(ia_n) + a * w * std::cos(w * t), 1e-12);
    EXPECT_NEAR(wc[1], w_n.dot(oa_n), 1e-15);
    EXPECT_NEAR(wc[2], w_n.dot(sa_n), 1e-15);
    const Eigen::Vector3d fc = Vec(s.Evaluate("table.f_ib_c"));
    EXPECT_NEAR(fc[0], p.site.LocalGravity(), 1e-12);  // g Up along IA
    EXPECT_NEAR(fc.tail<2>().norm(), 0.0, 1e-12);
    EXPECT_NEAR(s.Evaluate("table.encoder_angle")[0], phi, 1e-12);
    EXPECT_NEAR(s.Evaluate("table.rate")[0], a * w * std::cos(w * t), 1e-12);
  }
}

TEST(OscillatingTable, RateRampAmplitudeErrorWobbleAndEncoder) {
  OscillatingTableParameters p;
  p.site = earth::Site::AtDegrees(0.0);
  p.mount_ia = Eigen::Vector3d(1, 0, 0);  // IA N, OA Down: table axis horizontal
  p.mount_oa = Eigen::Vector3d(0, 0, 1);
  p.amplitude_error = 0.02;
  p.axis_wobble = Eigen::Vector3d(0, 0, 1e-3);  // axis tilted 1 mrad toward OA about SA
  p.encoder_resolution = 1e-4;
  sim::Simulator s = Table(p);
  const double r = 0.1, ramp = 0.05;
  s.context().FixInput("rate", Eigen::VectorXd::Constant(1, r));
  s.context().FixInput("rate_ramp", Eigen::VectorXd::Constant(1, ramp));
  const double t = 1.2345;
  s.AdvanceTo(SecondsToNs(t));
  const double rate = r + ramp * t;
  const double angle = r * t + 0.5 * ramp * t * t;
  const Eigen::Vector3d wc = Vec(s.Evaluate("table.w_ib_c"));
  // Axis Exp([δ×]) IA = (cos δ, sin δ, 0) for δ about SA; earth rate (≤ 7.3e-5) on top.
  EXPECT_NEAR(s.Evaluate("table.rate")[0], rate, 1e-12);
  EXPECT_NEAR(wc[0] - rate * std::cos(1e-3), 0.0, 1e-4);  // earth rate ≤ 7.3e-5
  EXPECT_NEAR(wc[1] - rate * std::sin(1e-3), 0.0, 1e-4);
  EXPECT_NEAR(s.Evaluate("table.encoder_angle")[0], 1e-4 * std::round(angle / 1e-4), 1e-15);
  // Amplitude error: commanded 0.01 rad gives 0.0102 rad.
  s.context().FixInput("rate", Eigen::VectorXd::Zero(1));
  s.context().FixInput("rate_ramp", Eigen::VectorXd::Zero(1));
  OscillatingTableParameters q = p;
  q.axis_wobble.setZero();
  q.encoder_resolution = 0;
  sim::Simulator s2 = Table(q);
  s2.context().FixInput("amplitude", Eigen::VectorXd::Constant(1, 0.01));
  s2.context().FixInput("frequency", Eigen::VectorXd::Constant(1, 1.0));
  s2.AdvanceTo(SecondsToNs(0.25));  // ψ = π/2: the peak
  EXPECT_NEAR(s2.Evaluate("table.encoder_angle")[0], 0.0102, 1e-12);
}

TEST(OscillatingTable, EarthRateFollowsTheTableAngle) {
  // IA N on a horizontal table axis: turning the case about IA by 90° moves the vertical
  // earth-rate component from SA to OA.
  OscillatingTableParameters p;
  p.site = earth::Site::AtDegrees(45.0);
  p.mount_ia = Eigen::Vector3d(1, 0, 0);
  p.mount_oa = Eigen::Vector3d(0, 0, 1);  // OA Down, SA = IA × OA = W
  sim::Simulator s = Table(p);
  const double r = kPi / 2 / 2.0;  // 90° in 2 s
  s.context().FixInput("rate", Eigen::VectorXd::Constant(1, r));
  s.AdvanceTo(SecondsToNs(2.0));
  s.context().FixInput("rate", Eigen::VectorXd::Zero(1));
  const Eigen::Vector3d wc = Vec(s.Evaluate("table.w_ib_c"));
  const double we = earth::kEarthRate, lat = kPi / 4;
  EXPECT_NEAR(wc[0], we * std::cos(lat), 1e-12);
  // +90° about N turns OA from Down to W and SA from W to Up: the vertical component
  // ω_e sin λ (Up) is now sensed by SA, and OA senses nothing.
  EXPECT_NEAR(wc[2], we * std::sin(lat), 1e-9 * we);
  EXPECT_NEAR(wc[1], 0.0, 1e-9 * we);
}

}  // namespace
}  // namespace gyrolab::lab
