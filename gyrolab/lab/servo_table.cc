#include "gyrolab/lab/servo_table.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "gyrolab/core/contracts.h"
#include "gyrolab/earth/earth_rate.h"

namespace gyrolab::lab {
namespace {
constexpr int kLatchedAngle = 9;  // xd = (R_sc column-major, φ₀)
}  // namespace

void ServoTableParameters::Validate() const {
  site.Validate();
  Require(rate_gain > 0 && std::isfinite(rate_gain), "servo table rate_gain",
          "must be > 0 rad/s per V");
  Require(integral_time_s >= 0 && std::isfinite(integral_time_s), "servo table integral_time_s",
          "must be >= 0 s (0: proportional servo)");
  Require(mounting_misalignment.allFinite() && mounting_misalignment.norm() < 0.1,
          "servo table mounting_misalignment", "must be finite and below 0.1 rad");
  Require(encoder_resolution >= 0 && std::isfinite(encoder_resolution),
          "servo table encoder_resolution", "must be >= 0 rad");
  Require(std::fabs(encoder_scale_error) < 0.1, "servo table encoder_scale_error",
          "must be below 0.1 in magnitude");
  Require(std::fabs(encoder_cyclic_error) < 0.1 && std::isfinite(encoder_cyclic_phase),
          "servo table encoder_cyclic_error", "must be below 0.1 rad, with a finite phase");
  Require(latch_period_ns > 0, "servo table latch_period_ns", "must be > 0");
}

ServoTableParameters ServoForGyro(const earth::Site& site, double gyro_gain_h_over_b,
                                  double pickoff_gradient, double bandwidth_hz) {
  Require(gyro_gain_h_over_b > 0 && pickoff_gradient > 0 && bandwidth_hz > 0, "ServoForGyro",
          "gyro gain, pickoff gradient and bandwidth must be > 0");
  // Loop: θ ≈ (H/B)∫(ω_in) dt, V = K_p θ, φ̇ = −G(V + z/T_i): |L(jω_c)| ≈ (H/B)K_p G/ω_c = 1.
  const double wc = 2.0 * std::numbers::pi * bandwidth_hz;
  ServoTableParameters p;
  p.site = site;
  p.rate_gain = wc / (gyro_gain_h_over_b * pickoff_gradient);
  p.integral_time_s = 5.0 / wc;
  return p;
}

ServoTable::ServoTable(std::string name, const ServoTableParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  R_n_stand_ = Eigen::AngleAxisd(p_.site.azimuth_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double angle = p_.mounting_misalignment.norm();
  misalignment_ =
      angle > 0 ? Eigen::AngleAxisd(angle, p_.mounting_misalignment / angle).toRotationMatrix()
                : Eigen::Matrix3d::Identity();
  w_ie_n_ = earth::EarthRateNed(p_.site.latitude_rad);
  f_n_ = Eigen::Vector3d(0.0, 0.0, -p_.site.LocalGravity());
  case_attitude_in_ = DeclareInputPort("case_attitude", 9, /*feedthrough=*/false);
  pickoff_voltage_in_ = DeclareInputPort("pickoff_voltage", 1, /*feedthrough=*/true);
  DeclareContinuousState(2);
  DeclareDiscreteState(10, p_.latch_period_ns);
  w_ib_c_out_ = DeclareOutputPort("w_ib_c", 3);
  f_ib_c_out_ = DeclareOutputPort("f_ib_c", 3);
  R_nc_out_ = DeclareOutputPort("R_nc", 9);
  table_angle_out_ = DeclareOutputPort("table_angle", 1);
  table_rate_out_ = DeclareOutputPort("table_rate", 1);
}

void ServoTable::SetInitialState(std::span<double> xc, std::span<double> xd) const {
  for (double& x : xc) x = 0.0;
  Eigen::Map<Eigen::Matrix3d>(xd.data()) = Eigen::Matrix3d::Identity();
  xd[kLatchedAngle] = 0.0;
}

double ServoTable::TableRate(const sim::BlockContext& c) const {
  const double v = c.scalar_input(pickoff_voltage_in_);
  const double integral = p_.integral_time_s > 0 ? c.xc()[1] / p_.integral_time_s : 0.0;
  return -p_.rate_gain * (v + integral);
}

double ServoTable::EncoderReading(double relative_angle) const {
  double reading = relative_angle * (1.0 + p_.encoder_scale_error) +
                   p_.encoder_cyclic_error * std::sin(relative_angle + p_.encoder_cyclic_phase);
  if (p_.encoder_resolution > 0) {
    reading = p_.encoder_resolution * std::round(reading / p_.encoder_resolution);
  }
  return reading;
}

void ServoTable::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const Eigen::Map<const Eigen::Matrix3d> R_sc(c.xd());
  const double relative = c.xc()[0] - c.xd()[kLatchedAngle];
  const double rate = TableRate(c);
  const Eigen::Matrix3d R_nc = R_n_stand_ * R_sc *
                               Eigen::AngleAxisd(relative, Eigen::Vector3d::UnitX()).matrix() *
                               misalignment_;
  // The table turns the case about its own axis (+IA before the misalignment δ).
  const Eigen::Vector3d table_axis_c = misalignment_.transpose() * Eigen::Vector3d::UnitX();
  Eigen::Map<Eigen::Vector3d>(out[w_ib_c_out_].data()) =
      R_nc.transpose() * w_ie_n_ + rate * table_axis_c;
  Eigen::Map<Eigen::Vector3d>(out[f_ib_c_out_].data()) = R_nc.transpose() * f_n_;
  Eigen::Map<Eigen::Matrix3d>(out[R_nc_out_].data()) = R_nc;
  out.scalar(table_angle_out_) = EncoderReading(relative);
  out.scalar(table_rate_out_) = rate;
}

void ServoTable::CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const {
  xdot[0] = TableRate(c);
  xdot[1] = c.scalar_input(pickoff_voltage_in_);
}

void ServoTable::DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                                RandomStream* /*random*/) const {
  const auto commanded = c.input(case_attitude_in_);
  bool changed = false;
  for (int i = 0; i < 9; ++i)
    changed = changed || commanded[static_cast<std::size_t>(i)] != c.xd()[i];
  for (int i = 0; i < 10; ++i) xd_next[static_cast<std::size_t>(i)] = c.xd()[i];
  if (!changed) return;
  for (int i = 0; i < 9; ++i)
    xd_next[static_cast<std::size_t>(i)] = commanded[static_cast<std::size_t>(i)];
  xd_next[kLatchedAngle] = c.xc()[0];
}

}  // namespace gyrolab::lab
