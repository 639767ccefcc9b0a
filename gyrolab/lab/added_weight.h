#pragma once
// AddedWeightRig: the "added weight" high-g test (handbook p. 61). Known weights attached to
// the pendulum multiply its pendulosity by n = (m + w)/m, so on a tilt table every specific-
// force torque on the pendulum is n times that of the bare pendulum: the rig emulates an
// input of n times the specific force of the dividing-head position,
//
//   n_true = n_cmd (1 + ε_n)                weights known to a fractional error ε_n
//   R_nc as lab::DividingHead (dial angle, lab/dividing_head.h)
//   f_ib_c = n_true R_ncᵀ (0, 0, −g_local),  w_ib_c = R_ncᵀ ω_ie_n
//
// (the bias and the case rate are not multiplied: only the pendulum's inertial reaction).
// Inputs: dial_angle (1, rad), load_factor (1, n_cmd ≥ 1). Outputs: w_ib_c (3), f_ib_c (3,
// emulated), R_nc (9), angle (1, dial reading), load_factor (1, n_cmd: what the lab believes).
// HingeAxisTiltGeometry(): the dividing-head geometry of the accelerometer tilt tests, axis
// horizontal along HA (South), zero mark East: at dial angle α the case sees
// f_c = g (sin α, cos α, 0) in (IA, PA, HA): α = 0 IA horizontal and PA up, α = 90° IA up.
#include <string>

#include <Eigen/Core>

#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::lab {

TableGeometry HingeAxisTiltGeometry();

struct AddedWeightParameters {
  DividingHeadParameters head;
  double load_factor_error = 0.0;  // ε_n, fraction
  double max_load_factor = 100.0;
  void Validate() const;
};

class AddedWeightRig final : public sim::Block {
 public:
  AddedWeightRig(std::string name, const AddedWeightParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

  static constexpr const char* kDialAngle = "dial_angle";
  static constexpr const char* kLoadFactor = "load_factor";

 private:
  AddedWeightParameters p_;
  Eigen::Matrix3d R_nt_, W_tc_;
  Eigen::Vector3d w_ie_n_, f_n_;
  sim::InputPort dial_angle_in_, load_factor_in_;
  sim::OutputPort w_ib_c_out_, f_ib_c_out_, R_nc_out_, angle_out_, load_factor_out_;
};

}  // namespace gyrolab::lab
