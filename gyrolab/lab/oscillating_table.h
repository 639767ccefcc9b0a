#pragma once
// OscillatingTable: a single-axis angular-vibration table at a Site (the frequency-response
// analyser's drive of handbook p. 7), also able to hold a steady rate, step it and ramp it
// (step response, rate-switch tests). The unit under test is mounted with its case axes
// R_sc (columns IA, OA, SA in the stand frame N mark, E, Down at zero table angle) and the
// table axis along the case direction a_c (default +IA). The table angle is
//
//   φ(t) = φ_r(t) + A (1 + ε_A) sin ψ(t),   ψ̇ = 2π f,   φ̇_r = r + ρ(t),   ρ̇ = ramp
//
// with commands (root inputs, SI, size 1 each, in this order): rate r (rad/s), rate_ramp
// (rad/s²), amplitude A (rad), frequency f (Hz). The case inputs follow the fixture contract
// (lab/fixture.h):
//
//   R_nc  = Rz(site azimuth) · Rot(a_s, φ) · R_sc,    a_s = R_sc a_t,  a_t = Exp([δ×]) a_c
//   w_ib_c = R_ncᵀ ω_ie_n + φ̇ a_t               earth rate through the attitude + table rate
//   f_ib_c = R_ncᵀ (0, 0, −g_local)               (the case sits on the axis: no centripetal
//                                                 or tangential acceleration)
// Table errors (parameters, kept out of the readouts): amplitude error ε_A (the drive gives
// A(1+ε_A)), axis wobble δ (the rotation axis tilted from a_c by the small vector δ, rad,
// case axes). Readouts: encoder angle φ quantized to encoder_resolution (mid-tread), and the
// table rate φ̇ (a tachometer, exact).
// Outputs: w_ib_c (3), f_ib_c (3), R_nc (9), encoder_angle (rad), rate (rad/s).
// Not modelled: drive distortion (harmonics), table-axis angular acceleration coupling.
#include <Eigen/Core>

#include "gyrolab/earth/site.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::lab {

struct OscillatingTableParameters {
  earth::Site site;
  Eigen::Vector3d mount_ia = Eigen::Vector3d(0, 0, -1);        // IA Up (stand frame N, E, Down)
  Eigen::Vector3d mount_oa = Eigen::Vector3d(1, 0, 0);         // OA N
  Eigen::Vector3d table_axis_case = Eigen::Vector3d::UnitX();  // a_c, case axes (IA)
  double amplitude_error = 0.0;                                // ε_A, fraction
  Eigen::Vector3d axis_wobble = Eigen::Vector3d::Zero();       // δ, rad, case axes
  double encoder_resolution = 0.0;                             // rad per count (0: exact)
  void Validate() const;
};

class OscillatingTable final : public sim::Block {
 public:
  OscillatingTable(std::string name, const OscillatingTableParameters& parameters);

  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override;

  // The true table angle and rate for the state (ψ, φ_r, ρ) and the inputs.
  struct Motion {
    double angle = 0.0, rate = 0.0;
  };
  Motion TableMotion(const sim::BlockContext& c) const;

 private:
  OscillatingTableParameters p_;
  Eigen::Matrix3d R_n_stand_, R_sc_;
  Eigen::Vector3d axis_c_, axis_s_, w_ie_n_, f_n_;
  sim::InputPort rate_in_, rate_ramp_in_, amplitude_in_, frequency_in_;
  sim::OutputPort w_ib_c_out_, f_ib_c_out_, R_nc_out_, encoder_angle_out_, rate_out_;
};

}  // namespace gyrolab::lab
