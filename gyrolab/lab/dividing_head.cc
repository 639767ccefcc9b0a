#include "gyrolab/lab/dividing_head.h"

#include <cmath>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/rotation.h"
#include "gyrolab/earth/earth_rate.h"

namespace gyrolab::lab {

void DividingHeadParameters::Validate() const {
  site.Validate();
  geometry.Validate("dividing head");
  Require(std::isfinite(dial_error_offset) && std::fabs(dial_error_offset) < 0.01,
          "dividing head dial error offset", "must be finite and below 0.01 rad (2063 arcsec)");
  Require(std::isfinite(dial_eccentricity) && std::fabs(dial_eccentricity) < 0.01,
          "dividing head dial eccentricity", "must be finite and below 0.01 rad (2063 arcsec)");
  Require(std::isfinite(dial_eccentricity_phase), "dividing head dial eccentricity phase",
          "must be finite");
}

double DividingHeadParameters::TrueAngle(double commanded_rad) const {
  return commanded_rad + dial_error_offset +
         dial_eccentricity * std::sin(commanded_rad + dial_eccentricity_phase);
}

DividingHead::DividingHead(std::string name, const DividingHeadParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  R_nt_ = p_.geometry.TableToNed();
  W_tc_ = p_.geometry.Wobble() * p_.geometry.CaseToTable();
  w_ie_n_ = earth::EarthRateNed(p_.site.latitude_rad);
  f_n_ = Eigen::Vector3d(0.0, 0.0, -p_.site.LocalGravity());
  dial_angle_in_ = DeclareInputPort(kDialAngle, 1);
  DeclareTimeInvariantOutputs();
  w_ib_c_out_ = DeclareOutputPort("w_ib_c", 3);
  f_ib_c_out_ = DeclareOutputPort("f_ib_c", 3);
  R_nc_out_ = DeclareOutputPort("R_nc", 9);
  angle_out_ = DeclareOutputPort("angle", 1);
}

void DividingHead::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const double commanded = c.scalar_input(dial_angle_in_);
  const Eigen::Matrix3d R_nc = R_nt_ * Rz(p_.TrueAngle(commanded)) * W_tc_;
  Eigen::Map<Eigen::Vector3d>(out[w_ib_c_out_].data()) = R_nc.transpose() * w_ie_n_;
  Eigen::Map<Eigen::Vector3d>(out[f_ib_c_out_].data()) = R_nc.transpose() * f_n_;
  Eigen::Map<Eigen::Matrix3d>(out[R_nc_out_].data()) = R_nc;
  out.scalar(angle_out_) = commanded;
}

}  // namespace gyrolab::lab
