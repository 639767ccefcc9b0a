#pragma once
// Weighted least-squares fit of the standard second-order frequency response
//   R(jω) = S ω_n² / (ω_n² − ω² + 2jζω_n ω)
// (core/second_order.h) to complex response points R_k at ω_k with standard uncertainty σ_k
// of Re R_k and of Im R_k each: χ² = Σ |R_k − R(jω_k)|²/σ_k². A grid over ω_n (log-spaced on
// [ω_lo/3, 3 ω_hi]) and ζ (log-spaced on [0.05, 3]) with S solved linearly starts a
// Levenberg-Marquardt iteration on (S, ω_n, ζ). Shared by the rate-gyro frequency response
// (eq 27, frequency_response.h) and the captured accelerometer's (eq 89 with G = 1,
// accel/frequency_response.h).
#include <complex>
#include <vector>

#include <Eigen/Core>

namespace gyrolab::reduction {

struct ResponsePoint {
  double omega = 0.0;             // rad/s
  std::complex<double> response;  // R_k, any unit
  double sigma = 0.0;             // of Re R_k and of Im R_k, > 0
};

struct SecondOrderFit {
  Eigen::Vector3d parameters = Eigen::Vector3d::Zero();  // (S, ω_n rad/s, ζ)
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();      // JᵀWJ at the solution
  double chi_square = 0.0;
  std::complex<double> Model(double omega) const;
};

// Throws ReductionError when the iteration ends at a non-physical point (ω_n or ζ ≤ 0).
SecondOrderFit FitSecondOrderResponse(const std::vector<ResponsePoint>& points);

}  // namespace gyrolab::reduction
