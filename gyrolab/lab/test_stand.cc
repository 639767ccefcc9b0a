#include "gyrolab/lab/test_stand.h"

#include <cmath>

#include <Eigen/Geometry>

#include "gyrolab/core/contracts.h"
#include "gyrolab/earth/earth_rate.h"

namespace gyrolab::lab {

void TestStandParameters::Validate() const {
  site.Validate();
  Require(mounting_misalignment.allFinite() && mounting_misalignment.norm() < 0.1,
          "test stand mounting_misalignment", "must be finite and below 0.1 rad");
}

TestStand::TestStand(std::string name, const TestStandParameters& parameters)
    : Block(std::move(name)) {
  parameters.Validate();
  const earth::Site& site = parameters.site;
  R_n_stand_ = Eigen::AngleAxisd(site.azimuth_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double angle = parameters.mounting_misalignment.norm();
  misalignment_ =
      angle > 0
          ? Eigen::AngleAxisd(angle, parameters.mounting_misalignment / angle).toRotationMatrix()
          : Eigen::Matrix3d::Identity();
  w_ie_n_ = earth::EarthRateNed(site.latitude_rad);
  f_n_ = Eigen::Vector3d(0.0, 0.0, -site.LocalGravity());
  case_attitude_in_ = DeclareInputPort("case_attitude", 9);
  DeclareTimeInvariantOutputs();
  w_ib_c_out_ = DeclareOutputPort("w_ib_c", 3);
  f_ib_c_out_ = DeclareOutputPort("f_ib_c", 3);
  R_nc_out_ = DeclareOutputPort("R_nc", 9);
}

void TestStand::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const Eigen::Map<const Eigen::Matrix3d> R_sc(c.input(case_attitude_in_).data());
  const Eigen::Matrix3d R_nc = R_n_stand_ * R_sc * misalignment_;
  Eigen::Map<Eigen::Vector3d>(out[w_ib_c_out_].data()) = R_nc.transpose() * w_ie_n_;
  Eigen::Map<Eigen::Vector3d>(out[f_ib_c_out_].data()) = R_nc.transpose() * f_n_;
  Eigen::Map<Eigen::Matrix3d>(out[R_nc_out_].data()) = R_nc;
}

Eigen::Matrix<double, 9, 1> TestStand::AttitudeCommand(const Eigen::Vector3d& ia,
                                                       const Eigen::Vector3d& oa) {
  Require(std::fabs(ia.norm() - 1.0) < 1e-9 && std::fabs(oa.norm() - 1.0) < 1e-9 &&
              std::fabs(ia.dot(oa)) < 1e-9,
          "test stand attitude command", "IA and OA must be orthogonal unit vectors");
  Eigen::Matrix3d R;
  R.col(0) = ia;
  R.col(1) = oa;
  R.col(2) = ia.cross(oa);
  return Eigen::Map<const Eigen::Matrix<double, 9, 1>>(R.data());
}

}  // namespace gyrolab::lab
