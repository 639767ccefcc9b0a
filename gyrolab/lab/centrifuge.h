#pragma once
// Centrifuge: a precision centrifuge at a Site (handbook p. 54 and p. 61, "Linearities to High
// g Inputs"). The unit under test rides on the arm at radius r from the spin axis; the arm
// turns at the commanded rate with the machine's errors:
//
//   θ̇ = (1 + ε_s) ω_cmd + ε_0                     rate scale error ε_s, offset ε_0
//   R_nc = R_nt Rz(θ) W R_tc                         (lab/table_geometry.h)
//   p_n = (r + δr) R_nt Rz(θ) e_x                    position of the proof mass, radius error δr
//   a_n = −θ̇² p_n                                   centripetal acceleration (steady rate)
//   f_ib_c = R_ncᵀ (a_n + (0, 0, −g_local)),  w_ib_c = R_ncᵀ (ω_ie_n + θ̇ R_nt e_z)
//
// The default mounting puts IA along −e_x (pointing at the spin axis, so the centripetal
// input reads positive: A_i = +ω² r), PA along the spin axis (Up) and HA = IA × PA
// tangential; with a vertical axis gravity is then along PA. Neglected: the tangential
// acceleration while the rate changes (rate steps are instantaneous), Coriolis and the
// earth-rate centripetal terms (ω_e² r < 1e-8 g). Input: rate_command (1, rad/s). Continuous
// state: θ. Outputs: w_ib_c (3), f_ib_c (3), R_nc (9), angle (1, rad), rate (1, the rate the
// lab sets: ω_cmd), radius (1, the nominal radius r): the readouts "<name>_rate" and
// "<name>_radius" carry what the lab believes; δr, ε_s and ε_0 are truth.
#include <span>
#include <string>

#include <Eigen/Core>

#include "gyrolab/earth/site.h"
#include "gyrolab/lab/table_geometry.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::lab {

struct CentrifugeParameters {
  earth::Site site;
  TableGeometry geometry = CentrifugeMounting();
  double radius_m = 1.0;          // r, nominal, m (> 0)
  double radius_error_m = 0.0;    // δr, m
  double rate_scale_error = 0.0;  // ε_s
  double rate_offset = 0.0;       // ε_0, rad/s
  double max_rate = 100.0;        // rad/s
  // Throws ParameterError naming the key ("centrifuge radius_m" ...).
  void Validate() const;
  double TrueRate(double commanded) const {
    return (1.0 + rate_scale_error) * commanded + rate_offset;
  }
  // The specific force in case axes the lab computes from the nominal radius and the commanded
  // rate (no machine errors), m/s².
  Eigen::Vector3d NominalSpecificForce(double commanded_rate) const;
  // The same with the machine's errors (truth).
  Eigen::Vector3d TrueSpecificForce(double commanded_rate) const;

  // IA towards the axis, PA up the axis, HA tangential (see above).
  static TableGeometry CentrifugeMounting();
};

// Centripetal acceleration ω² r, m/s².
inline double CentripetalAcceleration(double rate_rad_per_s, double radius_m) {
  return rate_rad_per_s * rate_rad_per_s * radius_m;
}

class Centrifuge final : public sim::Block {
 public:
  Centrifuge(std::string name, const CentrifugeParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xc_dot) const override;

  static constexpr const char* kRateCommand = "rate_command";

 private:
  CentrifugeParameters p_;
  Eigen::Matrix3d R_nt_, W_tc_;
  Eigen::Vector3d axis_n_, w_ie_n_, f_n_;
  sim::InputPort rate_command_in_;
  sim::OutputPort w_ib_c_out_, f_ib_c_out_, R_nc_out_, angle_out_, rate_out_, radius_out_;
};

}  // namespace gyrolab::lab
