#include "gyrolab/lab/tumble_table.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::lab {
namespace {

struct Outputs {
  Eigen::Vector3d w, f;
  double angle = 0.0;
};

sim::Simulator TableSimulator(const TumbleTableParameters& p) {
  sim::DiagramBuilder b("root");
  b.Add(std::make_shared<TumbleTable>("tumble", p));
  b.ExportInput("tumble", "table_rate", "table_rate");
  b.ExportInput("tumble", "table_index", "table_index");
  return sim::Simulator(b.Build());
}

Outputs Read(sim::Simulator& sim) {
  const auto w = sim.Evaluate("tumble.w_ib_c");
  const auto f = sim.Evaluate("tumble.f_ib_c");
  return {Eigen::Vector3d(w[0], w[1], w[2]), Eigen::Vector3d(f[0], f[1], f[2]),
          sim.Evaluate("tumble.table_angle")[0]};
}

Outputs AtAngle(const TumbleTableParameters& p, double theta, double rate = 0.0) {
  sim::Simulator sim = TableSimulator(p);
  sim.context().FixInput("table_rate", Eigen::VectorXd::Constant(1, rate));
  sim.context().FixInput("table_index", Eigen::VectorXd::Constant(1, theta));
  return Read(sim);
}

TumbleTableParameters Table(TumbleAxis axis, double latitude_deg) {
  TumbleTableParameters p;
  p.site.latitude_rad = units::RadiansFromDegrees(latitude_deg);
  p.axis = axis;
  return p;
}

// Polar axis: earth rate all along OA; gravity g cos λ in the IA-SA plane, g sin λ along OA.
TEST(TumbleTable, PolarAxisClosedForms) {
  const TumbleTableParameters p = Table(TumbleAxis::kPolar, 40.88);
  const double lat = p.site.latitude_rad, g = p.site.LocalGravity(), we = earth::kEarthRate;
  for (double theta : {0.0, 0.3, 1.7, 3.0, 4.4, 6.0}) {
    const Outputs o = AtAngle(p, theta, 0.01);
    EXPECT_NEAR(o.w.x(), 0.0, 1e-18);
    EXPECT_NEAR(o.w.y(), we + 0.01, 1e-15);
    EXPECT_NEAR(o.w.z(), 0.0, 1e-18);
    EXPECT_NEAR(o.f.x(), g * std::cos(lat) * std::cos(theta), 1e-12);  // a_i
    EXPECT_NEAR(o.f.y(), g * std::sin(lat), 1e-12);                    // a_o
    EXPECT_NEAR(o.f.z(), g * std::cos(lat) * std::sin(theta), 1e-12);  // a_s
    EXPECT_DOUBLE_EQ(o.angle, theta);
  }
}

// Equatorial (east-west) axis: IA sweeps the meridian, ω_ia = ω_e sin(λ − θ).
TEST(TumbleTable, EquatorialAxisClosedForms) {
  const TumbleTableParameters p = Table(TumbleAxis::kEquatorial, -33.0);
  const double lat = p.site.latitude_rad, g = p.site.LocalGravity(), we = earth::kEarthRate;
  for (double theta : {0.0, 0.5, 2.1, 3.3, 5.0}) {
    const Outputs o = AtAngle(p, theta, -0.02);
    EXPECT_NEAR(o.w.x(), we * std::sin(lat - theta), 1e-18);
    EXPECT_NEAR(o.w.y(), -0.02, 1e-15);
    EXPECT_NEAR(o.w.z(), we * std::cos(lat - theta), 1e-18);
    EXPECT_NEAR(o.f.x(), g * std::cos(theta), 1e-12);
    EXPECT_NEAR(o.f.y(), 0.0, 1e-12);
    EXPECT_NEAR(o.f.z(), g * std::sin(theta), 1e-12);
  }
}

TEST(TumbleTable, ContinuousRotationIntegratesTheCommandedRate) {
  TumbleTableParameters p = Table(TumbleAxis::kEquatorial, 10.0);
  sim::Simulator sim = TableSimulator(p);
  const double rate = 2 * kPi / 60.0;
  sim.context().FixInput("table_rate", Eigen::VectorXd::Constant(1, rate));
  sim.context().FixInput("table_index", Eigen::VectorXd::Constant(1, 0.25));
  sim.AdvanceTo(15 * kNsPerSecond);
  EXPECT_NEAR(Read(sim).angle, 0.25 + rate * 15.0, 1e-12);
}

// Ripple: φ̇ = ω(1 + r sin θ) → the time of one revolution is 2π/(ω√(1 − r²)).
TEST(TumbleTable, RateRippleStretchesTheRevolution) {
  TumbleTableParameters p = Table(TumbleAxis::kPolar, 45.0);
  p.rate_ripple = 0.2;
  sim::Simulator sim = TableSimulator(p);
  const double rate = 2 * kPi / 10.0;
  sim.context().FixInput("table_rate", Eigen::VectorXd::Constant(1, rate));
  sim.context().FixInput("table_index", Eigen::VectorXd::Zero(1));
  const double period = 10.0 / std::sqrt(1.0 - 0.04);
  sim.AdvanceTo(SecondsToNs(period));
  EXPECT_NEAR(Read(sim).angle, 2 * kPi, 1e-6);
}

TEST(TumbleTable, EncoderErrorIsInTheReadoutOnly) {
  TumbleTableParameters p = Table(TumbleAxis::kPolar, 45.0);
  p.encoder_error = 1e-4;
  p.encoder_error_phase = 0.3;
  const Outputs o = AtAngle(p, 1.0);
  EXPECT_DOUBLE_EQ(o.angle, 1.0 + 1e-4 * std::sin(1.3));
  EXPECT_NEAR(o.f.x(), p.site.LocalGravity() * std::cos(p.site.latitude_rad) * std::cos(1.0),
              1e-12);
}

// A gyro mounted turned by δ about SA sees the OA rate (earth rate on the polar axis plus the
// table rate) on IA: (ω_e + ω_table) sin δ.
TEST(TumbleTable, MountingMisalignmentLeaksTableRateIntoTheInputAxis) {
  TumbleTableParameters p = Table(TumbleAxis::kPolar, 45.0);
  p.mounting_misalignment = Eigen::Vector3d(0.0, 0.0, 1e-3);
  const Outputs o = AtAngle(p, 0.0, 0.1);
  EXPECT_NEAR(o.w.x(), (earth::kEarthRate + 0.1) * std::sin(1e-3), 1e-15);
}

// Tilting the polar axis by α about East puts ω_e sin α into the IA-SA plane.
TEST(TumbleTable, AxisMisalignmentLeaksEarthRateIntoTheInputAxis) {
  TumbleTableParameters p = Table(TumbleAxis::kPolar, 45.0);
  p.axis_misalignment = Eigen::Vector3d(0.0, 2e-3, 0.0);
  const Eigen::Vector3d w0 = AtAngle(p, 0.0).w, w90 = AtAngle(p, kPi / 2).w;
  EXPECT_NEAR(std::hypot(w0.x(), w0.z()), earth::kEarthRate * std::sin(2e-3), 1e-15);
  EXPECT_NEAR(std::hypot(w90.x(), w90.z()), earth::kEarthRate * std::sin(2e-3), 1e-15);
}

TEST(TumbleTable, RejectsLargeErrors) {
  TumbleTableParameters p = Table(TumbleAxis::kPolar, 45.0);
  p.rate_ripple = 0.7;
  EXPECT_THROW(TumbleTable("t", p), ParameterError);
}

}  // namespace
}  // namespace gyrolab::lab
