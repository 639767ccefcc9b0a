#pragma once
// Multi-position rate test reduction: the six-position test's least-squares generalisation to
// any number (>= 4) of positions with any case orientations. Derivation:
// docs/gyro/six-position-rate.md ("Least-squares form").
//
// Model (handbook eq 46 drift, captured so that K·J = ω_e·ia + drift):
//   J_k = s (ω_ie·ia_k) + s R + s U_s a_i,k + s U_i a_s,k + s S a_i,k a_s,k
// for segment k with case axes ia_k, sa_k = ia_k × oa_k (NED), specific force f = g·Up at rest
// (a_i = f·ia, a_s = f·sa, m/s²), earth rate ω_ie_n = ω_e (cos λ, 0, −sin λ) (rad/s), s = 1/K
// (A per rad/s). It is linear in x = (s, sR, sU_s, sU_i, sS); the position means J_k with
// uncertainties σ_k (batch means, MeanCurrentOfSegment) are fitted by weighted least squares
// (weights 1/σ_k²; column-pivoted QR on weighted, unit-norm columns) and transformed to
//   K = 1/s,  R = sR/s,  MU_IA = g·sU_i/s,  MU_SA = −g·sU_s/s,  S = sS/s
// with the covariance propagated through the Jacobian of that transformation. MU_IA, MU_SA
// are drifts at 1 local g with the signs of eq 47-52 (positive when +IA, +SA heavy); S is in
// rad/s per (m/s²)² and reported in deg/h/g² per standard g0 = 9.80665 m/s²
// (units::deg_per_h_per_g2).
//
// Terms not determined by the orientations are dropped in the order S, U_i, U_s (a term is
// kept when its column raises the rank of the columns kept before it, at a relative threshold
// of 1e-9), and listed in dropped_terms and the quality flags; K and R must be determined.
// For the six handbook positions a_i·a_s = 0 everywhere, so S drops out, and K, MU_IA, MU_SA
// equal the closed form's (eq 53-54) when the three restraints are equal.
//
// Not modelled: scale-factor non-linearity, misalignment, stand azimuth offset
// (site.azimuth_rad is not applied: segment orientations are taken as true NED).
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"
#include "gyrolab/reduction/common/segment_means.h"

namespace gyrolab::reduction {

struct MultiPositionRateOptions {
  // Readout channel holding the capture current, amperes.
  std::string current_channel = "torquer_current";
  // Batches per segment for the batch-means uncertainty of its mean current (>= 2).
  int batches = 10;
  // Fit the anisoelastic term S a_i a_s (dropped automatically, with a quality note, when the
  // orientations do not determine it).
  bool fit_anisoelastic = true;

  // Throws ParameterError when current_channel is empty or batches < 2.
  void Validate() const;
};

// Fit residual of one segment.
struct SegmentResidual {
  std::string label;
  int position = 0;
  double residual_A = 0.0;          // J_k − Ĵ_k, A
  double residual_rad_per_s = 0.0;  // K·(J_k − Ĵ_k): rate-equivalent residual, rad/s
  double normalized = 0.0;          // (J_k − Ĵ_k)/σ_k; NaN when the fit is unweighted
};

struct MultiPositionRateResult {
  Estimate K;      // torquer scale factor, rad/s per A
  Estimate R;      // restraint (non-g-sensitive drift), rad/s
  Estimate MU_IA;  // mass unbalance along IA, drift at 1 local g, rad/s; NaN when dropped
  Estimate MU_SA;  // mass unbalance along SA, drift at 1 local g, rad/s; NaN when dropped
  Estimate S;      // anisoelastic coefficient, rad/s per (m/s²)²; NaN when not fitted
  // Covariance of (K, R, MU_IA, MU_SA, S), SI; rows and columns of dropped terms are NaN.
  Eigen::Matrix<double, 5, 5> covariance = Eigen::Matrix<double, 5, 5>::Zero();
  double gravity_mps2 = 0.0;               // local g of the site (specific force at rest)
  std::vector<PositionMean> positions;     // one per segment, in record order
  std::vector<SegmentResidual> residuals;  // one per segment, in record order
  double chi_square = 0.0;                 // Σ ((J_k − Ĵ_k)/σ_k)²; NaN when unweighted
  int degrees_of_freedom = 0;              // segments − fitted parameters
  std::vector<std::string> dropped_terms;  // e.g. {"S"}
  std::vector<std::string> quality_flags;

  // K in deg/h/mA; R, MU_IA, MU_SA in deg/h; S in deg/h/g² (standard g0). Dropped terms omitted.
  Figures ToFigures() const;
  // Aligned table of the figures, the per-segment means and residuals (mA and deg/h), χ² and
  // degrees of freedom, and the quality flags.
  std::string Report() const;
};

// Weighted least-squares reduction of a rate test in any (>= 4) orientations (model above):
// every segment of `record` is used, with its orientation, mean current from
// options.current_channel (A) and the site's latitude and local gravity. When a position mean
// has zero or no uncertainty (noise-free data, single samples) the fit is unweighted and the
// covariance is scaled by χ²/dof of the residuals (flagged).
// Throws InputError when the record does not validate or lacks the channel; ReductionError when
// there are fewer than 4 segments, a segment has no samples, or K and R are not separable by
// the orientations (the earth-rate component along IA must take at least two values not
// explained by the other terms); ParameterError for bad options.
MultiPositionRateResult ReduceMultiPositionRateTest(const records::TestRecord& record,
                                                    const MultiPositionRateOptions& options = {});

}  // namespace gyrolab::reduction
