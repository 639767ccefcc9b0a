#pragma once
// DividingHead: a rotary tilt table (dividing head) at a Site that holds the case at a
// commanded dial angle about an axis of any orientation (handbook p. 15 multi-position tests,
// IEEE Std 517 tumble-test positions):
//
//   φ = φ_cmd + e_0 + e_1 sin(φ_cmd + ψ)              dial error: offset e_0, eccentricity e_1
//   R_nc = Exp([δ×]) R_nt Rz(φ) W R_tc                 (lab/table_geometry.h)
//   w_ib_c = R_ncᵀ ω_ie_n,  f_ib_c = R_ncᵀ (0, 0, −g_local)
//
// Input: dial_angle (1, commanded, rad). Outputs: w_ib_c (3), f_ib_c (3), R_nc (9), angle (1,
// the dial reading = the commanded angle; the dial error is truth, not a readout).
#include <string>

#include <Eigen/Core>

#include "gyrolab/earth/site.h"
#include "gyrolab/lab/table_geometry.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::lab {

struct DividingHeadParameters {
  earth::Site site;
  TableGeometry geometry;
  double dial_error_offset = 0.0;        // e_0, rad
  double dial_eccentricity = 0.0;        // e_1, rad
  double dial_eccentricity_phase = 0.0;  // ψ, rad
  void Validate() const;
  // True angle φ for a commanded dial angle.
  double TrueAngle(double commanded_rad) const;
};

class DividingHead final : public sim::Block {
 public:
  DividingHead(std::string name, const DividingHeadParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

  static constexpr const char* kDialAngle = "dial_angle";

 private:
  DividingHeadParameters p_;
  Eigen::Matrix3d R_nt_, W_tc_;
  Eigen::Vector3d w_ie_n_, f_n_;
  sim::InputPort dial_angle_in_;
  sim::OutputPort w_ib_c_out_, f_ib_c_out_, R_nc_out_, angle_out_;
};

}  // namespace gyrolab::lab
