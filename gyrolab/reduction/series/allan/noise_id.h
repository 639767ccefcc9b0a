#pragma once
// Power-law noise identification at one averaging factor: which exponent α of the
// fractional-frequency spectrum S_y(f) ∝ f^α dominates the record at τ = m·τ0, as Stable32
// does it before computing the equivalent degrees of freedom of a deviation (confidence.h).
//   α = 2 white PM, 1 flicker PM, 0 white FM, −1 flicker FM, −2 random-walk FM
//   (−3 flicker-walk FM and −4 random-run FM only for the Hadamard statistics).
//
// Two methods, chosen by the number K = ⌊(N − 1)/m⌋ of τ-intervals in the record:
//
// 1. Lag-1 autocorrelation (W. J. Riley and C. A. Greenhall, "Power law noise identification
//    using the lag 1 autocorrelation", Proc. 18th EFTF, 2004; NIST SP 1065, "Noise
//    identification"), for K ≥ 30: a. z = the phase decimated by m: z_k = x[k·m], k = 0 … K (K + 1
//    points, no averaging and
//       no overlap: the phase at τ spacing; differencing it once gives m·τ0 times the
//       non-overlapping τ-averages of the frequency).
//    b. r1 = [Σ_{k=0}^{n−2} (z_k − z̄)(z_{k+1} − z̄) / n] / [Σ_{k=0}^{n−1} (z_k − z̄)² / (n − 1)]
//       (n the length of z; the sample variance with n − 1 in the denominator, as Stable32:
//       with 1/n there the Stable32 tables are not reproduced at the rounding boundaries),
//       δ = r1 / (1 + r1).
//    c. While δ ≥ 0.25 and d < d_max: z ← first difference of z, d ← d + 1, repeat b.
//       d_max = 2 for the Allan and total statistics, 3 for the Hadamard ones.
//    d. p = −2(δ + d) is the estimated exponent of the spectrum of the phase, and
//       α̂ = p + 2; α = 2 − round(2δ) − 2d, limited to the statistic's range.
//
// 2. B1 ratio and R(n) (J. A. Barnes, "Tables of bias functions B1 and B2 for variances based
//    on finite samples of processes with power law spectral densities", NBS TN 375, 1969;
//    SP 1065, "Noise identification"), for 3 ≤ K < 30:
//    a. y_k = (x[(k+1)m] − x[k·m]) / m, k = 0 … K − 1: the non-overlapping τ-averages of the
//       frequency (in units of τ0; the scale cancels).
//    b. B1 = s² / σ²_A with s² = Σ (y_k − ȳ)² / (K − 1) the standard variance and
//       σ²_A = Σ (y_{k+1} − y_k)² / (2(K − 1)) the non-overlapping Allan variance of the y_k.
//    c. Its expectation for σ²_A ∝ τ^μ is
//         B1(K, μ) = K(1 − K^μ) / (2(K − 1)(1 − 2^μ)),  B1(K, 0) = K ln K / (2(K − 1) ln 2),
//       with μ = −α − 1 for α ≤ 0 and μ = −2 for both PM noises. μ is the candidate in
//       {1, 0, −1, −2} whose interval, bounded by the geometric means of adjacent B1(K, μ),
//       holds the measured B1; α = −μ − 1, and α̂ = −μ̂ − 1 with μ̂ the μ ∈ [−2, 1] for which
//       B1(K, μ) equals the measured ratio.
//    d. For μ = −2 the ratio R(n) = MVAR/AVAR at m (overlapping estimators on the phase x)
//       separates the PM noises: its expectation is 1/m for white PM and, for flicker PM with
//       the measurement bandwidth f_h = 1/(2τ0), 3.37 / (1.038 + 3 ln(π m)) (SP 1065, the AVAR
//       and MVAR responses to flicker PM). α = 2 below their geometric mean, else 1; α̂
//       interpolates ln R linearly between the two (2 at white PM, 1 at flicker PM). When the
//       record is too short for MVAR (N < 3m + 1) the PM noises are not separated and α = 1
//       (flicker PM, the smaller EDF) with α̂ = 1.
//
// For K < 3, or a record without variation, no identification is possible: method kNone,
// α = 0 (white FM) and α̂ = NaN.
//
// Not modelled: mixtures (the dominant term is found, not the levels), frequency drift (remove
// it first: it reads as random-walk FM), gaps. The B1 step reproduces Stable32 less well than
// the lag-1 step (Stable32 computes its B1 ratio differently; see the tests).
#include <span>

#include "gyrolab/reduction/series/allan/statistic.h"

namespace gyrolab::reduction::allan {

struct NoiseIdentification {
  enum class Method { kLag1Acf, kB1, kNone };

  int alpha = 0;              // identified α (integer)
  double alpha_estimate = 0;  // α̂ before rounding (NaN for kNone)
  Method method = Method::kNone;
  int differences = 0;  // d, the number of differences taken (kLag1Acf only)
};

// Identifies the dominant power-law noise of the phase record x[0..N−1] (any unit, uniform
// spacing τ0, no gaps) at averaging factor m for `statistic`, by the steps above. The
// statistic sets d_max (3 for kHdev, kOhdev, kHtotdev; 2 otherwise) and the range α is limited
// to (−4..2 for those three, −2..2 otherwise). Frequency data y[0..N−1] are identified by
// passing their phase x[0] = 0, x[k+1] = x[k] + y[k] (N + 1 points).
// Throws ParameterError when m < 1 or a sample is not finite.
NoiseIdentification IdentifyNoise(std::span<const double> phase, int m, Statistic statistic);

}  // namespace gyrolab::reduction::allan
