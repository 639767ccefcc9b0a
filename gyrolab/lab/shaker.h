#pragma once
// Shaker: a vibration fixture (lab/fixture.h contract) at a Site. The case is mounted on the
// shaker table in the commanded orientation R_sc (as on the TestStand, fixed, IA/OA/SA
// columns in the table's N, E, Down frame) and vibrated by a VibrationProfile:
//
//   f_ib_c(t) = R_ncᵀ (0, 0, −g_local) + a_vib(t)       a_vib in case axes
//   w_ib_c(t) = R_ncᵀ ω_ie_n + ω_vib(t)
//   R_nc      = Rz(site azimuth) · R_sc                  (the small angular vibration is left
//                                                         out of R_nc and of the gravity term)
// Input: case_attitude (9, R_sc column-major; TestStand::AttitudeCommand builds it).
// Outputs: w_ib_c (3), f_ib_c (3), R_nc (9), and table_acceleration (3): a_vib, the shaker's
// control accelerometer (exported by Mount as "<name>_table_acceleration").
#include "gyrolab/earth/site.h"
#include "gyrolab/lab/vibration_profile.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::lab {

class Shaker final : public sim::Block {
 public:
  Shaker(std::string name, const earth::Site& site, const VibrationProfileParameters& vibration);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  const VibrationProfile& profile() const { return profile_; }

 private:
  VibrationProfile profile_;
  Eigen::Matrix3d R_n_table_;
  Eigen::Vector3d w_ie_n_, f_n_;
  sim::InputPort case_attitude_in_;
  sim::OutputPort w_ib_c_out_, f_ib_c_out_, R_nc_out_, table_acceleration_out_;
};

}  // namespace gyrolab::lab
