#include "gyrolab/lab/rate_table.h"

#include <cmath>
#include <numbers>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/rotation.h"
#include "gyrolab/earth/earth_rate.h"

namespace gyrolab::lab {

void RateTableParameters::Validate() const {
  site.Validate();
  geometry.Validate("rate table");
  Require(std::isfinite(rate_scale_error) && std::fabs(rate_scale_error) < 0.1,
          "rate table rate scale error", "must be finite and below 0.1 (10 %)");
  Require(std::isfinite(rate_offset), "rate table rate offset", "must be finite");
  Require(std::isfinite(rate_ripple) && std::fabs(rate_ripple) < 0.5, "rate table rate ripple",
          "must be finite and below 0.5 of the rate");
  Require(std::isfinite(encoder_counts_per_rev) && encoder_counts_per_rev >= 0,
          "rate table encoder counts per revolution", "must be >= 0 (0: ideal encoder)");
  Require(std::isfinite(initial_angle_rad), "rate table initial angle", "must be finite");
  Require(std::isfinite(max_rate) && max_rate > 0, "rate table max rate", "must be > 0");
}

RateTable::RateTable(std::string name, const RateTableParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  R_nt_ = p_.geometry.TableToNed();
  W_tc_ = p_.geometry.Wobble() * p_.geometry.CaseToTable();
  axis_n_ = R_nt_.col(2);
  w_ie_n_ = earth::EarthRateNed(p_.site.latitude_rad);
  f_n_ = Eigen::Vector3d(0.0, 0.0, -p_.site.LocalGravity());
  rate_command_in_ = DeclareInputPort(kRateCommand, 1);
  DeclareContinuousState(1);
  DeclareTimeInvariantOutputs();
  w_ib_c_out_ = DeclareOutputPort("w_ib_c", 3);
  f_ib_c_out_ = DeclareOutputPort("f_ib_c", 3);
  R_nc_out_ = DeclareOutputPort("R_nc", 9);
  angle_out_ = DeclareOutputPort("angle", 1);
  rate_out_ = DeclareOutputPort("rate", 1);
}

void RateTable::SetInitialState(std::span<double> xc, std::span<double> /*xd*/) const {
  xc[0] = p_.initial_angle_rad;
}

double RateTable::TrueRate(double angle, double command) const {
  return p_.MeanTrueRate(command) * (1.0 + p_.rate_ripple * std::sin(angle));
}

void RateTable::CalcDerivatives(const sim::BlockContext& c, std::span<double> xc_dot) const {
  xc_dot[0] = TrueRate(c.xc()[0], c.scalar_input(rate_command_in_));
}

void RateTable::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const double angle = c.xc()[0];
  const double rate = TrueRate(angle, c.scalar_input(rate_command_in_));
  const Eigen::Matrix3d R_nc = R_nt_ * Rz(angle) * W_tc_;
  Eigen::Map<Eigen::Vector3d>(out[w_ib_c_out_].data()) =
      R_nc.transpose() * (w_ie_n_ + rate * axis_n_);
  Eigen::Map<Eigen::Vector3d>(out[f_ib_c_out_].data()) = R_nc.transpose() * f_n_;
  Eigen::Map<Eigen::Matrix3d>(out[R_nc_out_].data()) = R_nc;
  double reading = angle;
  if (p_.encoder_counts_per_rev > 0) {
    const double count = 2.0 * std::numbers::pi / p_.encoder_counts_per_rev;
    reading = std::floor(angle / count) * count;
  }
  out.scalar(angle_out_) = reading;
  out.scalar(rate_out_) = rate;
}

}  // namespace gyrolab::lab
