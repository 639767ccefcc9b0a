#include "gyrolab/lab/centrifuge.h"

#include <cmath>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/rotation.h"
#include "gyrolab/earth/earth_rate.h"

namespace gyrolab::lab {
namespace {

// f_c = R_ncᵀ (−ω² (r) R_nt Rz(θ) e_x + g_n) at θ = 0 (the arm angle only turns the case
// about the axis; with the mounting fixed on the arm f_c does not depend on θ).
Eigen::Vector3d SpecificForce(const CentrifugeParameters& p, double rate, double radius) {
  const Eigen::Matrix3d R_nt = p.geometry.TableToNed();
  const Eigen::Matrix3d R_nc = R_nt * p.geometry.Wobble() * p.geometry.CaseToTable();
  const Eigen::Vector3d f_n = -CentripetalAcceleration(rate, radius) * R_nt.col(0) +
                              Eigen::Vector3d(0.0, 0.0, -p.site.LocalGravity());
  return R_nc.transpose() * f_n;
}

}  // namespace

TableGeometry CentrifugeParameters::CentrifugeMounting() {
  TableGeometry g;
  g.case_ia_t = Eigen::Vector3d(-1, 0, 0);  // IA at the spin axis
  g.case_oa_t = Eigen::Vector3d(0, 0, 1);   // PA up the axis; HA = IA × PA tangential
  return g;
}

void CentrifugeParameters::Validate() const {
  site.Validate();
  geometry.Validate("centrifuge");
  Require(std::isfinite(radius_m) && radius_m > 0, "centrifuge radius_m",
          "must be > 0: the distance from the spin axis to the accelerometer's proof mass, m");
  Require(std::isfinite(radius_error_m) && std::fabs(radius_error_m) < 0.1 * radius_m,
          "centrifuge radius_error_m", "must be finite and below 10 % of radius_m");
  Require(std::isfinite(rate_scale_error) && std::fabs(rate_scale_error) < 0.1,
          "centrifuge rate_scale_error", "must be finite and below 0.1");
  Require(std::isfinite(rate_offset), "centrifuge rate_offset", "must be finite");
  Require(std::isfinite(max_rate) && max_rate > 0, "centrifuge max_rate", "must be > 0");
}

Eigen::Vector3d CentrifugeParameters::NominalSpecificForce(double commanded_rate) const {
  return SpecificForce(*this, commanded_rate, radius_m);
}

Eigen::Vector3d CentrifugeParameters::TrueSpecificForce(double commanded_rate) const {
  return SpecificForce(*this, TrueRate(commanded_rate), radius_m + radius_error_m);
}

Centrifuge::Centrifuge(std::string name, const CentrifugeParameters& parameters)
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
  radius_out_ = DeclareOutputPort("radius", 1);
}

void Centrifuge::CalcDerivatives(const sim::BlockContext& c, std::span<double> xc_dot) const {
  xc_dot[0] = p_.TrueRate(c.scalar_input(rate_command_in_));
}

void Centrifuge::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const double angle = c.xc()[0];
  const double command = c.scalar_input(rate_command_in_);
  const double rate = p_.TrueRate(command);
  const Eigen::Matrix3d R_na = R_nt_ * Rz(angle);
  const Eigen::Matrix3d R_nc = R_na * W_tc_;
  const Eigen::Vector3d a_n =
      -CentripetalAcceleration(rate, p_.radius_m + p_.radius_error_m) * R_na.col(0);
  Eigen::Map<Eigen::Vector3d>(out[w_ib_c_out_].data()) =
      R_nc.transpose() * (w_ie_n_ + rate * axis_n_);
  Eigen::Map<Eigen::Vector3d>(out[f_ib_c_out_].data()) = R_nc.transpose() * (a_n + f_n_);
  Eigen::Map<Eigen::Matrix3d>(out[R_nc_out_].data()) = R_nc;
  out.scalar(angle_out_) = angle;
  out.scalar(rate_out_) = command;
  out.scalar(radius_out_) = p_.radius_m;
}

}  // namespace gyrolab::lab
