#include "gyrolab/lab/tumble_table.h"

#include <cmath>

#include <Eigen/Geometry>

#include "gyrolab/core/contracts.h"
#include "gyrolab/earth/earth_rate.h"

namespace gyrolab::lab {
namespace {

Eigen::Matrix3d Exp(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  return angle > 0 ? Eigen::AngleAxisd(angle, v / angle).toRotationMatrix()
                   : Eigen::Matrix3d::Identity();
}

}  // namespace

void TumbleTableParameters::Validate() const {
  site.Validate();
  Require(axis_misalignment.allFinite() && axis_misalignment.norm() < 0.1,
          "tumble table axis_misalignment", "must be finite and below 0.1 rad");
  Require(mounting_misalignment.allFinite() && mounting_misalignment.norm() < 0.1,
          "tumble table mounting_misalignment", "must be finite and below 0.1 rad");
  Require(std::isfinite(rate_ripple) && std::fabs(rate_ripple) < 0.5, "tumble table rate_ripple",
          "must be finite and |ripple| < 0.5");
  Require(std::isfinite(encoder_error) && std::fabs(encoder_error) < 0.01,
          "tumble table encoder_error", "must be finite and below 0.01 rad");
  Require(std::isfinite(encoder_error_phase), "tumble table encoder_error_phase", "must be finite");
}

Eigen::Matrix3d TumbleTable::NominalAttitude(TumbleAxis axis, double latitude_rad) {
  Eigen::Matrix3d R;
  if (axis == TumbleAxis::kPolar) {
    const double s = std::sin(latitude_rad), c = std::cos(latitude_rad);
    R.col(0) = Eigen::Vector3d(-s, 0.0, -c);  // IA0: upward normal to the polar axis
    R.col(1) = Eigen::Vector3d(c, 0.0, -s);   // OA0: north polar axis
  } else {
    R.col(0) = Eigen::Vector3d(0.0, 0.0, -1.0);  // IA0: Up
    R.col(1) = Eigen::Vector3d(0.0, 1.0, 0.0);   // OA0: East
  }
  R.col(2) = R.col(0).cross(R.col(1));  // SA0 = IA0 × OA0
  return R;
}

TumbleTable::TumbleTable(std::string name, const TumbleTableParameters& parameters)
    : Block(std::move(name)) {
  parameters.Validate();
  R_n0_ = Exp(parameters.axis_misalignment) *
          NominalAttitude(parameters.axis, parameters.site.latitude_rad);
  mount_ = Exp(parameters.mounting_misalignment);
  w_ie_n_ = earth::EarthRateNed(parameters.site.latitude_rad);
  f_n_ = Eigen::Vector3d(0.0, 0.0, -parameters.site.LocalGravity());
  ripple_ = parameters.rate_ripple;
  encoder_error_ = parameters.encoder_error;
  encoder_phase_ = parameters.encoder_error_phase;
  table_rate_in_ = DeclareInputPort("table_rate", 1);
  table_index_in_ = DeclareInputPort("table_index", 1);
  DeclareContinuousState(1);
  DeclareTimeInvariantOutputs();
  w_ib_c_out_ = DeclareOutputPort("w_ib_c", 3);
  f_ib_c_out_ = DeclareOutputPort("f_ib_c", 3);
  R_nc_out_ = DeclareOutputPort("R_nc", 9);
  table_angle_out_ = DeclareOutputPort("table_angle", 1);
}

void TumbleTable::CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const {
  const double theta = c.scalar_input(table_index_in_) + c.xc()[0];
  xdot[0] = c.scalar_input(table_rate_in_) * (1.0 + ripple_ * std::sin(theta));
}

void TumbleTable::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const double theta = c.scalar_input(table_index_in_) + c.xc()[0];
  const double rate = c.scalar_input(table_rate_in_) * (1.0 + ripple_ * std::sin(theta));
  const double ct = std::cos(theta), st = std::sin(theta);
  Eigen::Matrix3d Ry;
  Ry << ct, 0.0, st, 0.0, 1.0, 0.0, -st, 0.0, ct;
  const Eigen::Matrix3d R_nc = R_n0_ * Ry * mount_;
  Eigen::Map<Eigen::Vector3d>(out[w_ib_c_out_].data()) =
      R_nc.transpose() * w_ie_n_ + mount_.transpose() * Eigen::Vector3d(0.0, rate, 0.0);
  Eigen::Map<Eigen::Vector3d>(out[f_ib_c_out_].data()) = R_nc.transpose() * f_n_;
  Eigen::Map<Eigen::Matrix3d>(out[R_nc_out_].data()) = R_nc;
  out.scalar(table_angle_out_) = theta + encoder_error_ * std::sin(theta + encoder_phase_);
}

}  // namespace gyrolab::lab
