#pragma once
// RateTable: a single-axis rate table at a Site (IEEE Std 528/517 rate-table tests, handbook
// p. 6). The unit under test is mounted on the platter (lab/table_geometry.h); the table turns
// at the commanded rate with its own errors:
//
//   θ̇ = ((1 + ε_s) ω_cmd + ε_0) (1 + r sin θ)        rate scale error ε_s, offset ε_0,
//                                                     once-per-revolution rate ripple r
//   R_nc = Exp([δ×]) R_nt Rz(θ) W R_tc                 axis alignment δ, platter wobble W
//   w_ib_c = R_ncᵀ (ω_ie_n + θ̇ R_nt e_z)               earth rate + table rate, case axes
//   f_ib_c = R_ncᵀ (0, 0, −g_local)                    specific force (g·Up)
//
// (R_nt e_z here includes δ: the table turns about its true axis.) The encoder reads θ with
// `encoder_counts_per_rev` counts (0: ideal) and the table's rate readout is the true θ̇ the
// encoder sees — the table's rate error is what the commanded rate does not tell you.
// Input: rate_command (1, rad/s). Continuous state: θ (rad, unwrapped).
// Outputs: w_ib_c (3), f_ib_c (3), R_nc (9), angle (1, encoder reading, rad), rate (1, measured
// table rate, rad/s). Mounted as fixture "table", these are the readouts table_angle and
// table_rate.
#include <string>

#include <Eigen/Core>

#include "gyrolab/earth/site.h"
#include "gyrolab/lab/table_geometry.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::lab {

struct RateTableParameters {
  earth::Site site;
  TableGeometry geometry;
  double rate_scale_error = 0.0;        // ε_s, dimensionless
  double rate_offset = 0.0;             // ε_0, rad/s
  double rate_ripple = 0.0;             // r, fraction of the rate, once per revolution
  double encoder_counts_per_rev = 0.0;  // 0: ideal encoder
  double initial_angle_rad = 0.0;
  // The largest commanded |rate| the table drive reaches, rad/s.
  double max_rate = 10.0;
  void Validate() const;
  // The true table rate for a commanded rate, averaged over a revolution (ripple averages
  // out): (1 + ε_s) ω_cmd + ε_0.
  double MeanTrueRate(double commanded_rate) const {
    return (1.0 + rate_scale_error) * commanded_rate + rate_offset;
  }
};

class RateTable final : public sim::Block {
 public:
  RateTable(std::string name, const RateTableParameters& parameters);
  void SetInitialState(std::span<double> xc, std::span<double> xd) const override;
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xc_dot) const override;

  static constexpr const char* kRateCommand = "rate_command";

 private:
  double TrueRate(double angle, double command) const;

  RateTableParameters p_;
  Eigen::Matrix3d R_nt_, W_tc_;  // W · R_tc
  Eigen::Vector3d axis_n_, w_ie_n_, f_n_;
  sim::InputPort rate_command_in_;
  sim::OutputPort w_ib_c_out_, f_ib_c_out_, R_nc_out_, angle_out_, rate_out_;
};

}  // namespace gyrolab::lab
