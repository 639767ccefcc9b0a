#pragma once
// High-g tests (handbook p. 61, "Linearities to High g Inputs"): the precision centrifuge and
// the added-weight test, reduced by the eq 101 fit (model_fit.h) over inputs beyond 1 g.
// Derivation: docs/accelerometer/accelerometer-linearity.md ("High g").
//
// Centrifuge at rate ω, radius r, IA in the arm's radial plane: the case sees
//   f_c = ω² r u_c + g v_c        u_c: the direction towards the spin axis, v_c: Up, in case
//                                  axes (default mounting u_c = IA, v_c = PA: A_i = ω² r,
//                                  A_j = g; lab::CentrifugeParameters::CentrifugeMounting())
// with the input uncertainty σ_A/A = sqrt((σ_r/r)² + (2 σ_ω/ω)²) along u_c.
// Added weight n on a dividing head tilted to α about HA: f_c = n g (sin α, cos α, 0), with
// σ_A = |A_i| σ_n (σ_n: fractional uncertainty of the weights).
// The input uncertainty enters the fit as an effective current variance
//   σ_eff² = σ_I² + (K1 σ_Ai)²
// (K1 from a first, unweighted-in-input pass). With the default mounting A_j = g in every
// position, so M0 and M1 are not separable from K0 and K1 (ReductionError names them): the
// default terms are K0, K1, K2, K3; cross-coupling beyond 1 g needs a mounting with u_c
// having a PA or HA component (IA tilted on the arm), given through the points.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/reduction/accel/model_fit.h"

namespace gyrolab::reduction::accel {

struct HighGPoint {
  Eigen::Vector3d specific_force_c = Eigen::Vector3d::Zero();  // m/s², (IA, PA, HA)
  double input_uncertainty = 0.0;  // 1σ of the specific force along IA, m/s²
  double current_A = 0.0;
  double uncertainty_A = 0.0;
  std::string label;
};

struct CentrifugeMount {
  Eigen::Vector3d toward_axis_c = Eigen::Vector3d(1, 0, 0);  // u_c
  Eigen::Vector3d up_c = Eigen::Vector3d(0, 1, 0);           // v_c
};

// The specific force and its uncertainty for a centrifuge run. ParameterError when the radius
// is not > 0 ("centrifuge radius_m") or the mount vectors are not unit vectors.
HighGPoint CentrifugePoint(double rate_rad_per_s, double radius_m, double gravity_mps2,
                           double rate_sigma, double radius_sigma, const CentrifugeMount& mount,
                           double current_A, double uncertainty_A);
// The specific force and its uncertainty for an added-weight position (tilt about HA).
HighGPoint AddedWeightPoint(double load_factor, double dial_angle_rad, double gravity_mps2,
                            double load_factor_sigma, double current_A, double uncertainty_A);

struct HighGOptions {
  std::vector<ModelTerm> terms{ModelTerm::kK0, ModelTerm::kK1, ModelTerm::kK2, ModelTerm::kK3};
};

struct HighGResult {
  ModelFitResult fit;
  double max_input_mps2 = 0.0;  // largest |A_i| of the test
  // fit's figures plus max_input (g).
  Figures ToFigures() const;
  std::string Report() const;
};

// Throws as FitModelEquation.
HighGResult ReduceHighG(const std::vector<HighGPoint>& points, const HighGOptions& options = {});

}  // namespace gyrolab::reduction::accel
