// Shaker and vibration profile against closed forms: sine, PSD synthesis (rms, determinism),
// angular vibration, and the static inputs of the fixture (as a test stand at rest).
#include "gyrolab/lab/shaker.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/lab/test_stand.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::lab {
namespace {

constexpr double kG0 = units::g0.si();

TEST(VibrationProfile, SineAlongAnInclinedDirection) {
  VibrationProfileParameters p;
  const double theta = units::RadiansFromDegrees(30);
  p.direction = {std::sin(theta), 0.0, std::cos(theta)};
  p.sine_amplitude = 5 * kG0;
  p.sine_frequency_hz = 100;
  const VibrationProfile v(p);
  const Eigen::Vector3d a = v.Acceleration(0.0025);  // quarter period: peak
  EXPECT_NEAR(a[0], 5 * kG0 * std::sin(theta), 1e-12);
  EXPECT_NEAR(a[2], 5 * kG0 * std::cos(theta), 1e-12);
  EXPECT_NEAR(a[1], 0.0, 1e-15);
  EXPECT_NEAR(v.AngularRate(0.1).norm(), 0.0, 0.0);
}

TEST(VibrationProfile, RandomPartHasThePsdsMeanSquareAndIsDeterministic) {
  VibrationProfileParameters p;
  p.psd = {{20.0, 0.01}, {2000.0, 0.01}};  // flat 0.01 g²/Hz: 1.407 g rms
  p.random_resolution_hz = 10.0;
  p.seed = 4;
  const VibrationProfile v(p);
  const double expected = std::sqrt(0.01 * (2000 - 20)) * kG0;
  EXPECT_NEAR(v.RandomRms(), expected, 1e-9 * expected);
  // Mean square over the common period 2/Δf = 0.2 s, sampled finely enough: exact.
  const int n = 4000;  // > 2 × 2000 Hz × 0.2 s: the discrete mean square is exact
  double ms = 0;
  for (int k = 0; k < n; ++k) ms += v.Acceleration(0.2 * k / n).squaredNorm();
  EXPECT_NEAR(std::sqrt(ms / n), expected, 1e-6 * expected);
  const VibrationProfile same(p), other([&] {
    auto q = p;
    q.seed = 5;
    return q;
  }());
  EXPECT_EQ(same.Acceleration(0.0123), v.Acceleration(0.0123));
  EXPECT_NE(other.Acceleration(0.0123), v.Acceleration(0.0123));
  // Log-log interpolation: a +6 dB/octave ramp doubles the level per octave.
  const std::vector<PsdPoint> ramp = {{100.0, 0.01}, {400.0, 0.04}};
  EXPECT_NEAR(VibrationProfile::PsdAt(ramp, 200.0), 0.02, 1e-15);
  EXPECT_EQ(VibrationProfile::PsdAt(ramp, 50.0), 0.0);
}

TEST(VibrationProfile, AngularVibrationRateAndItsDerivative) {
  VibrationProfileParameters p;
  p.angular_amplitude = {1e-4, 0.0, 2e-4};
  p.angular_phase = {0.0, 0.0, kPi / 2};
  p.angular_frequency_hz = 20;
  const VibrationProfile v(p);
  const double w = 2 * kPi * 20;
  EXPECT_NEAR(v.AngularRate(0.0)[0], 1e-4 * w, 1e-15);
  EXPECT_NEAR(v.AngularRate(0.0)[2], 0.0, 1e-15);
  const double h = 1e-7, t = 0.013;
  const Eigen::Vector3d numeric = (v.AngularRate(t + h) - v.AngularRate(t - h)) / (2 * h);
  EXPECT_NEAR((numeric - v.AngularAcceleration(t)).norm(), 0.0, 1e-6 * w * w * 2e-4);
}

TEST(VibrationProfile, BadParametersAreNamed) {
  VibrationProfileParameters p;
  p.sine_amplitude = 1.0;  // no frequency
  EXPECT_THROW(VibrationProfile{p}, ParameterError);
  VibrationProfileParameters q;
  q.psd = {{100.0, 0.01}, {50.0, 0.01}};
  EXPECT_THROW(VibrationProfile{q}, ParameterError);
}

TEST(Shaker, AtRestFeedsWhatTheTestStandFeeds) {
  const earth::Site site = earth::Site::AtDegrees(40.88);
  VibrationProfileParameters quiet;
  sim::DiagramBuilder b("root");
  b.Add(std::make_shared<Shaker>("shaker", site, quiet));
  b.ExportInput("shaker", "case_attitude", "attitude");
  sim::Simulator sim(b.Build());
  const Eigen::Vector3d up(0, 0, -1), north(1, 0, 0);
  sim.context().FixInput("attitude", TestStand::AttitudeCommand(up, north));
  const auto w = sim.Evaluate("shaker.w_ib_c");
  const auto f = sim.Evaluate("shaker.f_ib_c");
  const double lat = units::RadiansFromDegrees(40.88);
  EXPECT_NEAR(w[0], earth::kEarthRate * std::sin(lat), 1e-18);
  EXPECT_NEAR(w[1], earth::kEarthRate * std::cos(lat), 1e-18);
  EXPECT_NEAR(f[0], site.LocalGravity(), 1e-12);
  EXPECT_NEAR(sim.Evaluate("shaker.table_acceleration")[0], 0.0, 0.0);
}

}  // namespace
}  // namespace gyrolab::lab
