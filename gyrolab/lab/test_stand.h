#pragma once
// TestStand: a fixed stand at a Site that holds an instrument case in a commanded orientation
// and feeds it the inputs a case fixed to the earth receives (handbook eq 58-59, fig 34):
//
//   R_nc  = Rz(site azimuth) · R_sc,cmd · Exp([δ×])      true case-to-NED rotation
//   w_ib_c = R_ncᵀ ω_ie_n,   ω_ie_n = ω_e (cos λ, 0, −sin λ)     earth rate in case axes
//   f_ib_c = R_ncᵀ (0, 0, −g_local)                               specific force (g·Up)
//
// R_sc,cmd maps case components to the stand's local frame (its N mark, E, Down); its columns
// are the commanded IA, OA, SA directions. δ is the stand's mounting misalignment (a small
// rotation vector in case axes, rad): the stand's own error, kept in truth.
// Input: case_attitude (9, R_sc column-major). Outputs: w_ib_c (3), f_ib_c (3), R_nc (9).
// Not modelled: stand tilt drift, vibration (later fixtures: lab/shaker).
#include <Eigen/Core>

#include "gyrolab/earth/site.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::lab {

struct TestStandParameters {
  earth::Site site;
  Eigen::Vector3d mounting_misalignment = Eigen::Vector3d::Zero();  // δ, rad
  void Validate() const;
};

class TestStand final : public sim::Block {
 public:
  TestStand(std::string name, const TestStandParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

  // Column-major R_sc from commanded IA and OA directions in the stand frame (SA = IA × OA).
  static Eigen::Matrix<double, 9, 1> AttitudeCommand(const Eigen::Vector3d& ia,
                                                     const Eigen::Vector3d& oa);

 private:
  Eigen::Matrix3d R_n_stand_;
  Eigen::Matrix3d misalignment_;
  Eigen::Vector3d w_ie_n_;
  Eigen::Vector3d f_n_;
  sim::InputPort case_attitude_in_;
  sim::OutputPort w_ib_c_out_, f_ib_c_out_, R_nc_out_;
};

}  // namespace gyrolab::lab
