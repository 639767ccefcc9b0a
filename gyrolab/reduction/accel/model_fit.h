#pragma once
// Least-squares fit of the accelerometer model equation (handbook eq 101, p. 54) over N
// positions. Derivation: docs/accelerometer/accelerometer-linearity.md ("Model-equation fit").
//
// Eq 101 in acceleration form, case axes IA, PA, HA (A_i, A_j, A_k the specific-force
// components, m/s²): the indicated acceleration is
//   a = K0 + A_i + K2 A_i² + K3 A_i³ + M0 A_j + M1 A_i A_j + N0 A_k + N1 A_i A_k
// and the force-coil current I = K1 a (K1 the scale factor, A per m/s²; the handbook's ΔK1
// is the departure of K1 from its nominal value). I is linear in
//   c = K1 (K0, 1, K2, K3, M0, M1, N0, N1)
// so the position currents I_k (with standard uncertainties σ_k) are fitted by weighted least
// squares (weights 1/σ_k², column-pivoted QR of the weighted, unit-norm columns) and mapped back
//   K1 = c_1,  K0 = c_0/c_1,  K2 = c_2/c_1, ...
// with the covariance propagated through the Jacobian of that map. M0, N0 are the IA
// misalignments towards PA and HA (rad); M1, N1 the cross-coupling coefficients (1/(m/s²)).
//
// Observability: every requested coefficient must raise the rank of the columns before it
// (relative threshold 1e-9); otherwise ReductionError names it, says which positions would
// determine it, and that it can be left out of `terms`.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/figure.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction::accel {

// The coefficients of eq 101, in the order of the fit's parameter vector.
enum class ModelTerm { kK0 = 0, kK1, kK2, kK3, kM0, kM1, kN0, kN1 };
inline constexpr int kModelTermCount = 8;
// "K0", "K1", ... ; ParseModelTerm throws ParameterError for an unknown name.
std::string ModelTermName(ModelTerm term);
ModelTerm ParseModelTerm(const std::string& name);
std::vector<ModelTerm> AllModelTerms();

// One position: specific force in case axes (A_i, A_j, A_k), m/s², and the measured current.
struct ModelFitPoint {
  Eigen::Vector3d specific_force_c = Eigen::Vector3d::Zero();  // m/s², (IA, PA, HA)
  double current_A = 0.0;
  double uncertainty_A = 0.0;  // 1σ of current_A; 0 (or NaN) for all points: unweighted fit
  std::string label;
};

struct ModelFitOptions {
  // Coefficients fitted; K1 is always fitted (added when missing). The others are zero.
  std::vector<ModelTerm> terms = AllModelTerms();
};

// A generic weighted linear least-squares fit y = X p (used by the model fit, the linearity
// harmonics and the high-g reductions). Weights 1/σ²; when every σ is 0 or NaN the fit is
// unweighted and the covariance is scaled by s² = RSS/(N − p) (flagged by `unweighted`).
struct LinearFit {
  Eigen::VectorXd parameters;
  Eigen::MatrixXd covariance;
  Eigen::VectorXd residuals;  // y − X p
  double chi_square = 0.0;    // Σ (r/σ)²; RSS when unweighted
  int degrees_of_freedom = 0;
  bool unweighted = false;
};
// Weighted by 1/σ; unweighted (σ from the residuals) when no σ exceeds 1e-9 of the largest
// |y| (a noise-free record's round-off). Throws ReductionError naming `names[j]` (and `where`)
// when column j does not raise the rank of the columns before it, when there are fewer rows
// than columns, or when some points have a σ and others none.
LinearFit FitLinear(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                    const Eigen::VectorXd& sigma, const std::vector<std::string>& names,
                    const std::string& where, const std::string& how_to_fix);

struct ModelFitResult {
  // Indexed by ModelTerm; terms not fitted have value 0 and NaN uncertainty.
  Estimate K0;                   // bias, m/s²
  Estimate K1;                   // scale factor, A per m/s²
  Estimate K2;                   // second-order non-linearity, 1/(m/s²)
  Estimate K3;                   // third-order non-linearity, 1/(m/s²)²
  Estimate M0;                   // IA misalignment towards PA, rad
  Estimate M1;                   // cross-coupling A_i·A_j, 1/(m/s²)
  Estimate N0;                   // IA misalignment towards HA, rad
  Estimate N1;                   // cross-coupling A_i·A_k, 1/(m/s²)
  std::vector<ModelTerm> terms;  // fitted, in ModelTerm order
  Eigen::Matrix<double, kModelTermCount, kModelTermCount> covariance;  // SI; NaN rows unfitted
  std::vector<double> residuals_A;  // I_k − Î_k per point, in input order
  double residual_sigma_A = 0.0;    // sqrt(RSS/(N − p)), A; NaN when N = p
  double chi_square = 0.0;
  int degrees_of_freedom = 0;
  std::vector<std::string> quality_flags;

  const Estimate& Coefficient(ModelTerm term) const;
  Estimate& Coefficient(ModelTerm term);
  // K1 in mA/g; K0 in µg; K2, M1, N1 in µg/g²; K3 in µg/g³; M0, N0 in µrad (all per g0).
  Figures ToFigures() const;
  std::string Report() const;
};

// Throws ReductionError when the points do not determine a requested coefficient (above),
// there are fewer points than coefficients, or K1 comes out zero; ParameterError for
// non-finite inputs.
ModelFitResult FitModelEquation(const std::vector<ModelFitPoint>& points,
                                const ModelFitOptions& options = {});

// The current eq 101 predicts for coefficients `c` (SI, indexed by ModelTerm) at specific force f.
double ModelEquationCurrent(const Eigen::Matrix<double, kModelTermCount, 1>& c,
                            const Eigen::Vector3d& f);

}  // namespace gyrolab::reduction::accel
