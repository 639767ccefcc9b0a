#pragma once
// Linear least squares: the solution x of min ‖y − A x‖², its covariance, the residuals and
// χ²/dof, for every reduction that fits a linear model.
//
// Weighted least squares (y_k with standard uncertainty σ_k) is the same problem with the rows
// of A and y divided by σ_k (or multiplied by w_k = 1/σ_k): the caller weights the rows, so that
// its own operation order is kept, and passes A_w, y_w. Then ‖y_w − A_w x‖² is χ².
//
// Covariance (Gauss-Markov theorem; Å. Björck, "Numerical Methods for Least Squares Problems",
// SIAM 1996, ch. 1): cov x = σ² (AᵀWA)⁻¹ with W = diag(1/σ_k²) absorbed into A_w:
//   - weighted fit with known σ_k: cov x = (A_wᵀ A_w)⁻¹           (Covariance(1.0)),
//   - unweighted fit, σ unknown:    cov x = s² (AᵀA)⁻¹, s² = RSS/(N − p), the a-posteriori
//     residual variance (Covariance(ResidualVariance())); a weighted fit whose χ²/dof exceeds 1
//     can be scaled the same way (Birge ratio).
//
// The factorisation is chosen by the caller (LeastSquaresMethod): each changes the last bits of
// x and of the covariance, and a reduction keeps the one its published results were made with.
#include <Eigen/Core>

namespace gyrolab::reduction {

enum class LeastSquaresMethod {
  // x = ColPivHouseholderQR(A).solve(y), rank-revealing QR of the design matrix (Eigen's
  // default threshold); (AᵀA)⁻¹ = (AᵀA).inverse() (partial-pivoting LU of the normal matrix).
  kQrWithNormalInverse,
  // Normal equations: x = LDLT(AᵀA).solve(Aᵀy); (AᵀA)⁻¹ = LDLT(AᵀA).solve(I).
  kNormalEquationsLdlt,
  // Columns scaled to unit norm, M = A D⁻¹ with D = diag ‖a_j‖ (the condition number of M is
  // that of the problem, not of the units of the columns): z = ColPivHouseholderQR(M).solve(y),
  // x = D⁻¹ z; (MᵀM)⁻¹ = P R⁻¹ R⁻ᵀ Pᵀ from the QR factors (AᵀA never formed); the covariance is
  // D⁻¹ (σ² (MᵀM)⁻¹) D⁻¹. Every column must be non-zero.
  kColumnScaledQr,
};

struct LinearLeastSquaresFit {
  LeastSquaresMethod method = LeastSquaresMethod::kColumnScaledQr;
  Eigen::VectorXd x;                   // solution, p entries
  Eigen::VectorXd residuals;           // y − A x of the system solved, N entries
  double residual_sum_of_squares = 0;  // ‖y − A x‖² (χ² when the rows are weighted by 1/σ)
  Eigen::Index degrees_of_freedom = 0;  // N − p
  // (AᵀA)⁻¹ for kQrWithNormalInverse and kNormalEquationsLdlt; (MᵀM)⁻¹ of the column-scaled
  // matrix for kColumnScaledQr (then column_norm holds D).
  Eigen::MatrixXd normal_inverse;
  Eigen::VectorXd column_norm;

  // RSS/(N − p) (χ²/dof of a weighted fit); NaN when N − p ≤ 0.
  double ResidualVariance() const;
  // σ² (AᵀA)⁻¹ with σ² = `variance`: variance·(AᵀA)⁻¹, or for kColumnScaledQr
  // D⁻¹ (variance·(MᵀM)⁻¹) D⁻¹.
  Eigen::MatrixXd Covariance(double variance) const;
};

// Solves min ‖y − A x‖² by `method` (above). A has N ≥ 1 rows and p ≥ 1 columns, y N entries
// (asserted). Rank deficiency is the caller's check (the QR methods give the basic solution,
// LDLT a meaningless one); the covariance of a rank-deficient A is not finite.
LinearLeastSquaresFit SolveLinearLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& y,
                                              LeastSquaresMethod method);

// x = ColPivHouseholderQR(A).solve(y) alone (the best straight line of a linearity test, a
// trend removed from a series): no covariance, no residuals.
Eigen::VectorXd SolveLeastSquaresByQr(const Eigen::MatrixXd& A, const Eigen::VectorXd& y);

}  // namespace gyrolab::reduction
