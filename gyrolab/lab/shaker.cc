#include "gyrolab/lab/shaker.h"

#include <Eigen/Geometry>

#include "gyrolab/earth/earth_rate.h"

namespace gyrolab::lab {

Shaker::Shaker(std::string name, const earth::Site& site,
               const VibrationProfileParameters& vibration)
    : Block(std::move(name)), profile_(vibration, this->name()) {
  site.Validate();
  R_n_table_ = Eigen::AngleAxisd(site.azimuth_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  w_ie_n_ = earth::EarthRateNed(site.latitude_rad);
  f_n_ = Eigen::Vector3d(0.0, 0.0, -site.LocalGravity());
  case_attitude_in_ = DeclareInputPort("case_attitude", 9);
  w_ib_c_out_ = DeclareOutputPort("w_ib_c", 3);
  f_ib_c_out_ = DeclareOutputPort("f_ib_c", 3);
  R_nc_out_ = DeclareOutputPort("R_nc", 9);
  table_acceleration_out_ = DeclareOutputPort("table_acceleration", 3);
}

void Shaker::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const Eigen::Map<const Eigen::Matrix3d> R_sc(c.input(case_attitude_in_).data());
  const Eigen::Matrix3d R_nc = R_n_table_ * R_sc;
  const double t = c.time_s();
  const Eigen::Vector3d a = profile_.Acceleration(t);
  Eigen::Map<Eigen::Vector3d>(out[w_ib_c_out_].data()) =
      R_nc.transpose() * w_ie_n_ + profile_.AngularRate(t);
  Eigen::Map<Eigen::Vector3d>(out[f_ib_c_out_].data()) = R_nc.transpose() * f_n_ + a;
  Eigen::Map<Eigen::Matrix3d>(out[R_nc_out_].data()) = R_nc;
  Eigen::Map<Eigen::Vector3d>(out[table_acceleration_out_].data()) = a;
}

}  // namespace gyrolab::lab
