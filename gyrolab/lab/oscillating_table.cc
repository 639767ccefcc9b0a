#include "gyrolab/lab/oscillating_table.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "gyrolab/core/contracts.h"
#include "gyrolab/earth/earth_rate.h"

namespace gyrolab::lab {

void OscillatingTableParameters::Validate() const {
  site.Validate();
  Require(std::fabs(mount_ia.norm() - 1.0) < 1e-9 && std::fabs(mount_oa.norm() - 1.0) < 1e-9 &&
              std::fabs(mount_ia.dot(mount_oa)) < 1e-9,
          "oscillating table mount_ia, mount_oa", "must be orthogonal unit vectors");
  Require(std::fabs(table_axis_case.norm() - 1.0) < 1e-9, "oscillating table table_axis_case",
          "must be a unit vector in case axes");
  Require(std::isfinite(amplitude_error) && std::fabs(amplitude_error) < 0.5,
          "oscillating table amplitude_error", "must be within ±50 %");
  Require(axis_wobble.allFinite() && axis_wobble.norm() < 0.1, "oscillating table axis_wobble",
          "must be finite and below 0.1 rad");
  Require(std::isfinite(encoder_resolution) && encoder_resolution >= 0,
          "oscillating table encoder_resolution", "must be >= 0 rad");
}

OscillatingTable::OscillatingTable(std::string name, const OscillatingTableParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  R_n_stand_ = Eigen::AngleAxisd(p_.site.azimuth_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  R_sc_.col(0) = p_.mount_ia;
  R_sc_.col(1) = p_.mount_oa;
  R_sc_.col(2) = p_.mount_ia.cross(p_.mount_oa);
  const double tilt = p_.axis_wobble.norm();
  const Eigen::Matrix3d wobble =
      tilt > 0 ? Eigen::AngleAxisd(tilt, p_.axis_wobble / tilt).toRotationMatrix()
               : Eigen::Matrix3d::Identity();
  axis_c_ = wobble * p_.table_axis_case;
  axis_s_ = R_sc_ * axis_c_;
  w_ie_n_ = earth::EarthRateNed(p_.site.latitude_rad);
  f_n_ = Eigen::Vector3d(0.0, 0.0, -p_.site.LocalGravity());
  rate_in_ = DeclareInputPort("rate", 1, /*feedthrough=*/true);
  rate_ramp_in_ = DeclareInputPort("rate_ramp", 1, false);
  amplitude_in_ = DeclareInputPort("amplitude", 1, true);
  frequency_in_ = DeclareInputPort("frequency", 1, true);
  DeclareTimeInvariantOutputs();
  w_ib_c_out_ = DeclareOutputPort("w_ib_c", 3);
  f_ib_c_out_ = DeclareOutputPort("f_ib_c", 3);
  R_nc_out_ = DeclareOutputPort("R_nc", 9);
  encoder_angle_out_ = DeclareOutputPort("encoder_angle");
  rate_out_ = DeclareOutputPort("rate");
  DeclareContinuousState(3);  // ψ, φ_r, ρ
}

OscillatingTable::Motion OscillatingTable::TableMotion(const sim::BlockContext& c) const {
  const double psi = c.xc()[0], phi_r = c.xc()[1], rho = c.xc()[2];
  const double a = c.scalar_input(amplitude_in_) * (1.0 + p_.amplitude_error);
  const double w = 2.0 * std::numbers::pi * c.scalar_input(frequency_in_);
  return {phi_r + a * std::sin(psi), c.scalar_input(rate_in_) + rho + a * w * std::cos(psi)};
}

void OscillatingTable::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const Motion m = TableMotion(c);
  const Eigen::Matrix3d R_nc =
      R_n_stand_ * Eigen::AngleAxisd(m.angle, axis_s_).toRotationMatrix() * R_sc_;
  Eigen::Map<Eigen::Vector3d>(out[w_ib_c_out_].data()) =
      R_nc.transpose() * w_ie_n_ + m.rate * axis_c_;
  Eigen::Map<Eigen::Vector3d>(out[f_ib_c_out_].data()) = R_nc.transpose() * f_n_;
  Eigen::Map<Eigen::Matrix3d>(out[R_nc_out_].data()) = R_nc;
  const double q = p_.encoder_resolution;
  out.scalar(encoder_angle_out_) = q > 0 ? q * std::round(m.angle / q) : m.angle;
  out.scalar(rate_out_) = m.rate;
}

void OscillatingTable::CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const {
  xdot[0] = 2.0 * std::numbers::pi * c.scalar_input(frequency_in_);
  xdot[1] = c.scalar_input(rate_in_) + c.xc()[2];
  xdot[2] = c.scalar_input(rate_ramp_in_);
}

}  // namespace gyrolab::lab
