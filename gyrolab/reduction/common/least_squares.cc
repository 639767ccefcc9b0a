// Linear least squares (declared in least_squares.h).
#include "gyrolab/reduction/common/least_squares.h"

#include <Eigen/Dense>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"

namespace gyrolab::reduction {

double LinearLeastSquaresFit::ResidualVariance() const {
  return degrees_of_freedom > 0 ? residual_sum_of_squares / static_cast<double>(degrees_of_freedom)
                                : kNaN;
}

Eigen::MatrixXd LinearLeastSquaresFit::Covariance(double variance) const {
  if (method != LeastSquaresMethod::kColumnScaledQr) return variance * normal_inverse;
  // Scale first, then undo the column scaling: D⁻¹ (σ² (MᵀM)⁻¹) D⁻¹.
  const Eigen::MatrixXd scaled = normal_inverse * variance;
  return column_norm.cwiseInverse().asDiagonal() * scaled * column_norm.cwiseInverse().asDiagonal();
}

LinearLeastSquaresFit SolveLinearLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& y,
                                              LeastSquaresMethod method) {
  GYROLAB_ASSERT(A.rows() >= 1 && A.cols() >= 1 && y.size() == A.rows());
  const Eigen::Index p = A.cols();
  LinearLeastSquaresFit fit;
  fit.method = method;
  switch (method) {
    case LeastSquaresMethod::kQrWithNormalInverse: {
      const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
      fit.x = qr.solve(y);
      fit.normal_inverse = (A.transpose() * A).inverse();
      break;
    }
    case LeastSquaresMethod::kNormalEquationsLdlt: {
      const Eigen::MatrixXd normal = A.transpose() * A;
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
      fit.x = ldlt.solve(A.transpose() * y);
      fit.normal_inverse = ldlt.solve(Eigen::MatrixXd::Identity(p, p));
      break;
    }
    case LeastSquaresMethod::kColumnScaledQr: {
      // M = A D⁻¹, unit-norm columns.
      fit.column_norm.resize(p);
      Eigen::MatrixXd scaled(A.rows(), p);
      for (Eigen::Index c = 0; c < p; ++c) {
        fit.column_norm[c] = A.col(c).norm();
        scaled.col(c) = A.col(c) / fit.column_norm[c];
      }
      const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(scaled);
      const Eigen::VectorXd z = qr.solve(y);
      // (MᵀM)⁻¹ = P R⁻¹ R⁻ᵀ Pᵀ from the QR factors.
      const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
      const Eigen::MatrixXd R_inverse =
          R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
      const Eigen::MatrixXd P = qr.colsPermutation();
      fit.normal_inverse = P * R_inverse * R_inverse.transpose() * P.transpose();
      fit.x = z.cwiseQuotient(fit.column_norm);
      break;
    }
  }
  // Residuals of the system solved.
  fit.residuals = y - A * fit.x;
  fit.residual_sum_of_squares = fit.residuals.squaredNorm();
  fit.degrees_of_freedom = A.rows() - p;
  return fit;
}

Eigen::VectorXd SolveLeastSquaresByQr(const Eigen::MatrixXd& A, const Eigen::VectorXd& y) {
  return A.colPivHouseholderQr().solve(y);
}

}  // namespace gyrolab::reduction
