#pragma once
// TumbleTable: the rotary table of the tumble test (IEEE Std 517 practice). The gyro is mounted
// with its output axis OA along the table axis; the table turns the case about OA through the
// table angle θ, so IA and SA sweep the plane normal to the axis (docs/gyro/tumble-test.md):
//
//   R_nc(θ) = Exp([α×]) · R_n0 · Ry(θ) · Exp([δ×])        case-to-NED rotation
//   w_ib_c  = R_ncᵀ ω_ie_n + Exp([δ×])ᵀ (0, θ̇, 0)          earth rate + table rate about OA
//   f_ib_c  = R_ncᵀ (0, 0, −g)                              one g up
//
// R_n0 has the columns IA0, OA0, SA0 (NED) at θ = 0:
//   polar       OA0 = (cos λ, 0, −sin λ) the north polar axis (parallel to ω_ie),
//               IA0 = (−sin λ, 0, −cos λ) the upward normal in the meridian, SA0 = West;
//   equatorial  OA0 = East (table axis horizontal east-west), IA0 = Up, SA0 = North.
// Ry(θ) turns about case OA, right-handed: IA(θ) = cos θ IA0 − sin θ SA0.
// α is the table axis misalignment (rotation vector in NED, rad) and δ the gyro's mounting
// misalignment on the table (rotation vector in case axes, rad): the table's own errors.
//
// Motion: θ = table_index + φ, φ̇ = table_rate·(1 + ripple·sin θ) — continuous rotation at the
// commanded rate (CW: rate < 0, CCW: rate > 0 about +OA) with a once-per-revolution rate
// ripple, or equal steps through the table_index input with the rate at zero.
// Readout: table_angle = θ + e·sin(θ + ψ) (encoder eccentricity e, phase ψ), rad, cumulative
// (not wrapped). Centripetal acceleration (≪ 1 µg at the test rates) is not modelled.
// Inputs: table_rate (rad/s), table_index (rad). Outputs: w_ib_c (3), f_ib_c (3), R_nc (9),
// table_angle (1).
#include <Eigen/Core>

#include "gyrolab/earth/site.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::lab {

enum class TumbleAxis { kPolar, kEquatorial };

struct TumbleTableParameters {
  earth::Site site;
  TumbleAxis axis = TumbleAxis::kPolar;
  Eigen::Vector3d axis_misalignment = Eigen::Vector3d::Zero();      // α, NED, rad
  Eigen::Vector3d mounting_misalignment = Eigen::Vector3d::Zero();  // δ, case axes, rad
  double rate_ripple = 0.0;          // fractional rate error amplitude, once per revolution
  double encoder_error = 0.0;        // e, rad
  double encoder_error_phase = 0.0;  // ψ, rad
  void Validate() const;
};

class TumbleTable final : public sim::Block {
 public:
  TumbleTable(std::string name, const TumbleTableParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override;

  // R_n0 of the nominal table (no misalignment) at latitude λ: columns IA0, OA0, SA0.
  static Eigen::Matrix3d NominalAttitude(TumbleAxis axis, double latitude_rad);

 private:
  Eigen::Matrix3d R_n0_;
  Eigen::Matrix3d mount_;
  Eigen::Vector3d w_ie_n_;
  Eigen::Vector3d f_n_;
  double ripple_, encoder_error_, encoder_phase_;
  sim::InputPort table_rate_in_, table_index_in_;
  sim::OutputPort w_ib_c_out_, f_ib_c_out_, R_nc_out_, table_angle_out_;
};

}  // namespace gyrolab::lab
