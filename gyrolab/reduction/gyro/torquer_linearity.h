#pragma once
// Torquer linearity by the servo-table method (handbook p. 11): the gyro on a servo table, its
// torquer fed from a lab supply at the null current i₀ and at i₀ ± Δ_k; the table turns so the
// float rests, and its rate measures the torque:
//   S(i) = −φ̇ = S₀ − K (i + k3 i³),  S₀ = E_R + drift,  K = K_T/H (torquer scale factor)
// (the torquer applies −K_T(i + k3 i³) about OA: docs/reference/frames.md).
//
// Per segment (one current level): the mean supply current i_k and the table rate S_k, the
// least-squares slope of the table angle against time (negated). Over the levels:
//   cubic fit      S_k = S₀ − K i_k − c i_k³  → K, k3 = c/K, with covariance σ̂²(AᵀA)⁻¹
//                  (σ̂ from the fit residuals; exact with noise off)
//   linearity      best straight line S = a − K_bsl i; nonlinearity = max |residual| over the
//                  full-scale rate K_bsl·max|i − i₀|, in ppm
//   asymmetry      K₊ = mean over k of (S(i₀) − S(i₀+Δ_k))/Δ_k, K₋ = mean of
//                  (S(i₀−Δ_k) − S(i₀))/Δ_k; asymmetry = (K₊ − K₋)/K̄ in ppm (a cubic gives
//                  6 k3 i₀ Δ² in the numerator; zero at i₀ = 0)
//   pair factors   K_k = (S(i₀−Δ_k) − S(i₀+Δ_k))/(2Δ_k) = K(1 + k3(3i₀² + Δ_k²))
// The null level i₀ is the first segment; every other level must pair as i₀ ± Δ.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction {

struct TorquerLinearityOptions {
  std::string angle_channel = "table_angle_rad";
  std::string current_channel = "torquer_current";
  // Relative tolerance for pairing i₀ + Δ with i₀ − Δ (of the largest step).
  double pairing_tolerance = 0.01;
  void Validate() const;
};

struct TorquerLevel {
  int segment = 0;
  std::string label;
  double current_A = 0;         // mean supply current
  double table_rate = 0;        // S, rad/s
  double rate_uncertainty = 0;  // LS slope standard error, rad/s (white-residual assumption)
};

struct TorquerPair {
  double step_A = 0;            // Δ
  double up_rate_change = 0;    // S(i₀) − S(i₀+Δ), rad/s
  double down_rate_change = 0;  // S(i₀−Δ) − S(i₀), rad/s
  double scale_factor = 0;      // K_k, rad/s per A
};

struct TorquerLinearityResult {
  Estimate K;                        // rad/s per A (cubic fit)
  Estimate k3;                       // 1/A²
  Estimate null_rate;                // S₀, rad/s (table rate at zero current)
  double K_bsl = 0;                  // best-straight-line scale factor, rad/s per A
  double nonlinearity = 0;           // max BSL residual / full scale (dimensionless)
  double asymmetry = 0;              // (K₊ − K₋)/K̄
  double asymmetry_uncertainty = 0;  // 1σ from the fit's residual variance (independent levels)
  double null_current_A = 0;
  std::vector<TorquerLevel> levels;
  std::vector<TorquerPair> pairs;
  std::vector<std::string> quality_flags;

  // K (deg/h/mA), k3 (1/A^2), null_rate (deg/h), K_bsl (deg/h/mA), nonlinearity (ppm),
  // asymmetry (ppm).
  Figures ToFigures() const;
  std::string Report() const;
};

// Throws InputError for missing channels or times; ReductionError for fewer than three levels,
// a level without pairs (i₀ ± Δ), a level whose current varies by more than the pairing
// tolerance, or a segment with fewer than 3 samples; ParameterError for bad options.
TorquerLinearityResult ReduceTorquerLinearity(const records::TestRecord& record,
                                              const TorquerLinearityOptions& options = {});

}  // namespace gyrolab::reduction
