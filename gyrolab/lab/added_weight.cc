#include "gyrolab/lab/added_weight.h"

#include <cmath>
#include <string>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/rotation.h"
#include "gyrolab/earth/earth_rate.h"

namespace gyrolab::lab {

TableGeometry HingeAxisTiltGeometry() {
  TableGeometry g;
  g.axis_n = Eigen::Vector3d(-1, 0, 0);      // HA South
  g.zero_mark_n = Eigen::Vector3d(0, 1, 0);  // t_x East, t_y = t_z × t_x = Up
  g.case_ia_t = Eigen::Vector3d(1, 0, 0);    // IA East at 0°, Up at 90°
  g.case_oa_t = Eigen::Vector3d(0, 1, 0);    // PA Up at 0°
  return g;
}

void AddedWeightParameters::Validate() const {
  head.Validate();
  Require(std::isfinite(load_factor_error) && std::fabs(load_factor_error) < 0.1,
          "added-weight load_factor_error", "must be finite and below 0.1");
  Require(std::isfinite(max_load_factor) && max_load_factor >= 1, "added-weight max_load_factor",
          "must be >= 1");
}

AddedWeightRig::AddedWeightRig(std::string name, const AddedWeightParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  R_nt_ = p_.head.geometry.TableToNed();
  W_tc_ = p_.head.geometry.Wobble() * p_.head.geometry.CaseToTable();
  w_ie_n_ = earth::EarthRateNed(p_.head.site.latitude_rad);
  f_n_ = Eigen::Vector3d(0.0, 0.0, -p_.head.site.LocalGravity());
  dial_angle_in_ = DeclareInputPort(kDialAngle, 1);
  load_factor_in_ = DeclareInputPort(kLoadFactor, 1);
  DeclareTimeInvariantOutputs();
  w_ib_c_out_ = DeclareOutputPort("w_ib_c", 3);
  f_ib_c_out_ = DeclareOutputPort("f_ib_c", 3);
  R_nc_out_ = DeclareOutputPort("R_nc", 9);
  angle_out_ = DeclareOutputPort("angle", 1);
  load_factor_out_ = DeclareOutputPort("load_factor", 1);
}

void AddedWeightRig::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const double commanded = c.scalar_input(dial_angle_in_);
  const double n = c.scalar_input(load_factor_in_);
  if (!(n >= 1.0 && n <= p_.max_load_factor)) {
    throw ParameterError("added-weight rig '" + name() + "': load factor " + std::to_string(n) +
                         " outside [1, " + std::to_string(p_.max_load_factor) +
                         "]: the weights can only add to the pendulum");
  }
  const Eigen::Matrix3d R_nc = R_nt_ * Rz(p_.head.TrueAngle(commanded)) * W_tc_;
  Eigen::Map<Eigen::Vector3d>(out[w_ib_c_out_].data()) = R_nc.transpose() * w_ie_n_;
  Eigen::Map<Eigen::Vector3d>(out[f_ib_c_out_].data()) =
      n * (1.0 + p_.load_factor_error) * (R_nc.transpose() * f_n_);
  Eigen::Map<Eigen::Matrix3d>(out[R_nc_out_].data()) = R_nc;
  out.scalar(angle_out_) = commanded;
  out.scalar(load_factor_out_) = n;
}

}  // namespace gyrolab::lab
