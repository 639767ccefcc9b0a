#pragma once
// Equivalent degrees of freedom (EDF) and χ² confidence intervals of the Allan-family
// deviations.
//
// A variance estimate σ̂² of a power-law noise process is modelled as σ² · χ²_ν / ν with ν the
// equivalent degrees of freedom, ν = 2 E[σ̂²]² / Var[σ̂²] (NIST SP 1065, Riley 2008,
// "Confidence intervals"). The interval that holds the true σ with probability p is then
//   σ_min = σ̂ · √(ν / χ²((1 + p)/2, ν)),   σ_max = σ̂ · √(ν / χ²((1 − p)/2, ν))
// with χ²(P, ν) the χ² quantile of lower-tail probability P.
//
// Sources of the EDF formulas (which one applies is listed at EquivalentDegreesOfFreedom):
//  [GR]  C. A. Greenhall and W. J. Riley, "Uncertainty of stability variances based on finite
//        differences", Proc. 35th PTTI Meeting (2003), §3: the combined EDF algorithm for the
//        unmodified and modified, overlapped and non-overlapped Allan (d = 2) and Hadamard
//        (d = 3) variances of a pure power-law process, equations (7)–(10) and Tables 1–3.
//  [SP]  W. J. Riley, NIST SP 1065 "Handbook of Frequency Stability Analysis" (2008), "Confidence
//  intervals":
//        Table 5 (simple ADEV formulas), the TOTVAR, MTOT/TTOT, HTOT and Thêo1 EDF tables.
//  [S32] W. J. Riley, Stable32 1.60 (Hamilton Technical Services), its printed MTOTDEV and
//        TTOTDEV bounds (see MtotEdf).
//  [HT]  D. A. Howe et al., "A total estimator of the Hadamard function used for GPS
//        operations", Proc. 32nd PTTI (2000), Table: HTOTVAR EDF coefficients b0, b1.
//
// α is the exponent of the fractional-frequency power spectrum S_y(f) ∝ f^α: 2 white PM,
// 1 flicker PM, 0 white FM, −1 flicker FM, −2 random-walk FM, −3 flicker-walk FM, −4
// random-run FM. m is the averaging factor (τ = m·τ0) and n_phase the number of phase points
// x[0..n_phase−1] of the record (N frequency points give N + 1 phase points).
//
// Not modelled: mixtures of noise types (the EDF is that of the single dominant α), dead time,
// gaps, drift; the bias corrections of the total variances (they scale σ̂, not ν).
#include <cstddef>

#include "gyrolab/reduction/series/allan/statistic.h"

namespace gyrolab::reduction::allan {

// Which branch of [GR] §3 to use. kFull is the paper's main procedure (§3.6: exact sums while
// the sum has at most J_max = 100 terms, the large-N forms of Tables 1–3 beyond); kSimple is
// its simplified version (§3.5: the truncated sum of eq (10) with J = min(M, (d + 1)·S) for
// every N, exact for pure power-law noise but with a cost growing with S = m).
enum class GreenhallVersion { kFull, kSimple };

// Equivalent degrees of freedom of a d-th difference variance by Greenhall's algorithm [GR].
//   d: 2 Allan, 3 Hadamard (1 the first-difference variance); requires α + 2d > 1.
//   modified: filter factor F = 1 (modified variances, d-th differences of m-averaged phase)
//             instead of F = m (unmodified).
//   overlapping: stride factor S = m (estimator stride τ0) instead of S = 1 (stride τ).
// With L = m/F + m·d phase points per term, M = 1 + ⌊S·(N − L)/m⌋ terms, J = min(M, (d+1)S)
// and r = M/S:
//   sw(t) = −|t|, t² ln|t|, |t|³, −t⁴ ln|t|, −|t|⁵, t⁶ ln|t|, |t|⁷ for α = 2 … −4      (7)
//   sx(t) = F²[2 sw(t) − sw(t − 1/F) − sw(t + 1/F)],  sx = sw(t; α + 2) for F = ∞      (8)
//   sz(t) = Σ_{k=−d..d} (−1)^k C(2d, d − k) sx(t + k)                                   (9)
//   BasicSum(J, M, S) = sz²(0) + 2 Σ_{j=1}^{J−1} (1 − j/M) sz²(j/S) + (1 − J/M) sz²(J/S) (10)
//   1/ν = BasicSum / (M sz²(0))                                                        (13)
// and in the full version four cases (modified; unmodified α ≤ 0; α = 1; α = 2) that switch
// to 1/ν = (a0 − a1/r)/r (Tables 1, 2; for α = 1 divided by (b0 + b1 ln m)², Table 3) when
// J > J_max, and for α = 2 unmodified to the closed form
//   1/ν = (1/M)[1 + 2 Σ_{k=1}^{K−1} (1 − k/r) C(2d, d−k)²/C(2d, d)²],  K = ⌈r⌉ ≤ d,
//   1/ν = (1/M)[C(4d, 2d)/C(2d, d)² − (d/2)/r]  otherwise.
// Throws ParameterError for d ∉ {1, 2, 3}, α ∉ [−4, 2], α + 2d ≤ 1, m < 1 or N < L.
double GreenhallEdf(int alpha, int d, int m, bool modified, bool overlapping, std::size_t n_phase,
                    GreenhallVersion version = GreenhallVersion::kFull);

// EDF of the overlapping Allan variance by the simple empirical formulas of SP 1065 Table 5
// (Howe, Allan and Barnes 1981; Stein 1985), with N = n_phase:
//   white PM   (α = 2):  ν = (N + 1)(N − 2m) / (2(N − m))
//   flicker PM (α = 1):  ν = exp(√(ln((N − 1)/(2m)) · ln((2m + 1)(N − 1)/4)))
//   white FM   (α = 0):  ν = [3(N − 1)/(2m) − 2(N − 2)/N] · 4m²/(4m² + 5)
//   flicker FM (α = −1): ν = 2(N − 2)/(2.3N − 4.9) for m = 1, 5N²/(4m(N + 3m)) for m ≥ 2
//   RW FM      (α = −2): ν = (N − 2)/(m(N − 3)²) · [(N − 1)² − 3m(N − 1) + 4m²]
// A documented alternative to GreenhallEdf(α, 2, m, false, true, N), within ~20 % of it;
// Stable32 still uses it where the total-variance tables have no entry (see below).
// Throws ParameterError for α ∉ [−2, 2], m < 1 or N < 2m + 2 (no Allan term).
double SimpleAllanEdf(int alpha, int m, std::size_t n_phase);

// The two conventions for the EDF of MTOTDEV and TTOTDEV (the other statistics have one).
//   kSp1065    SP 1065's empirical line ν = b·N/m − c (Howe's simulations). The default: a
//              Monte Carlo of the estimator itself (white FM, N = 1001, in the tests) gives
//              its EDF within 5 % of this line at m = 4 … 32.
//   kStable32  what Stable32 1.60 prints [S32]. Its bounds on PHASE.DAT are reproduced to
//              ≤ 7e-4 with it (every MTOTDEV and TTOTDEV row with bounds, α = 0 and 1), but it
//              is not an EDF of the estimator: the same Monte Carlo finds Stable32's ν 15 % low
//              at m = 4 (the MDEV EDF ignores the extension's extra averaging) and 23–26 % high
//              at m = 10 … 32 (intervals too narrow). Use it to compare with Stable32.
// [S32] is not published. Found by inverting Stable32 1.60's χ² bounds on PHASE.DAT
// (N = 1001) to the implied ν per row: the rows m ≤ 8 equal the MDEV EDF to 5e-5 once
// Stable32's χ² approximation above ν = 100 is applied, m = 10 does not (allantools' own,
// skipped, Stable32 comparison switches at m = 10 too); the m ≥ 10 rows lie on a line in N/m
// (8 rows α = 0, 4 rows α = 1, residuals ≤ 3e-4 in ν) far from SP 1065's. Not known: its
// dependence on N (one record) and the other α; for α ∉ {0, 1} at m ≥ 10 this convention
// falls back to SP 1065's line.
enum class MtotEdf { kSp1065, kStable32 };

// Equivalent degrees of freedom of `statistic` at averaging factor m on n_phase = N phase
// points with dominant noise α:
//   kAdev          GreenhallEdf(α, d = 2, F = m, S = 1)
//   kOadev         GreenhallEdf(α, d = 2, F = m, S = m)
//   kMdev, kTdev   GreenhallEdf(α, d = 2, F = 1, S = m)
//   kHdev          GreenhallEdf(α, d = 3, F = m, S = 1)
//   kOhdev         GreenhallEdf(α, d = 3, F = m, S = m)
//   kTotdev   [SP] TOTVAR: ν = b·N/m − c with (b, c) = (1.50, 0) white FM, (1.17, 0.22)
//             flicker FM, (0.93, 0.36) RW FM; for the PM noises, which the table does not
//             cover, SimpleAllanEdf (as Stable32, whose bounds this reproduces to 3e-4; for
//             flicker PM at N/m < 10 Stable32's EDF runs 2–5 % higher).
//   kMtotdev, kTtotdev  by `mtot` (TTOT uses MTOT's EDF in both conventions):
//     MtotEdf::kSp1065  [SP] MTOTVAR: ν = b·N/m − c with (b, c) = (1.90, 2.1) white PM,
//             (1.20, 1.40) flicker PM, (1.10, 1.2) white FM, (0.85, 0.50) flicker FM,
//             (0.75, 0.31) RW FM.
//     MtotEdf::kStable32  [S32] what Stable32 1.60 prints: GreenhallEdf(α, 2, m, F = 1, S = m)
//             (the MDEV EDF) for m < 10; for m ≥ 10 ν = b·N/m − c with (b, c) = (1.332, 1.89)
//             white FM and (1.733, 2.99) flicker PM, and SP 1065's line for the other α.
//   kHtotdev  [HT]/[SP]: ν = (N/m) / (b0 + b1·m/N) with (b0, b1) = (0.559, 1.004) white FM,
//             (0.868, 1.140) flicker FM, (0.938, 1.696) RW FM, (0.974, 2.554) flicker-walk FM,
//             (1.276, 3.149) random-run FM, valid for m ≥ 16. For m < 16 and for the PM noises
//             Stable32's observed choice: SimpleAllanEdf (α ≥ −2), the OHDEV EDF (α < −2).
//   kTheo1    [SP] Thêo1 (Howe and Peppler 2003), m the Thêo1 averaging factor (even),
//             τ = 0.75·m in units of τ0:
//     white PM   ν = [0.86(N + 1)(N − 4τ/3)/(N − τ)] · τ/(τ + 1.14)
//     flicker PM ν = [(4.798N² − 6.374Nτ + 12.387τ)/(√(τ + 36.6)(N − τ))] · τ/(τ + 0.3)
//     white FM   ν = [(4.1N + 0.8)/τ − (3.1N + 6.5)/N] · τ^1.5/(τ^1.5 + 5.2)
//     flicker FM ν = [(2N² − 1.3Nτ − 3.5τ)/(Nτ)] · τ³/(τ³ + 2.3)
//     RW FM      ν = [(4.4N − 2)/(2.9τ)] · [(4.4N − 1)² − 8.6τ(4.4N − 1) + 11.4τ²]/(4.4N − 3)²
//             (12.387τ and 3.5τ are linear in τ as printed in SP 1065; the RW FM form turns
//             negative beyond τ ≈ 0.63·N).
// Throws ParameterError when α is outside the statistic's range (−2..2; −4..2 for kHdev,
// kOhdev and kHtotdev), m < 1 (m < 2 or odd for kTheo1), or the record is too short (ν ≤ 0).
double EquivalentDegreesOfFreedom(Statistic statistic, int alpha, int m, std::size_t n_phase,
                                  MtotEdf mtot = MtotEdf::kSp1065);

// A two-sided confidence interval [lower, upper] of a deviation.
struct Interval {
  double lower = 0;  // σ_min, in the unit of the deviation
  double upper = 0;  // σ_max
};

// χ² interval of the true deviation at probability `confidence` (default 0.683, Stable32's
// "1σ" confidence factor) from the estimate `deviation` with `edf` equivalent degrees of
// freedom (SP 1065, "Confidence intervals"):
//   lower = σ̂ √(ν / χ²((1 + p)/2, ν)),   upper = σ̂ √(ν / χ²((1 − p)/2, ν)).
// The χ² quantiles are Boost.Math's (boost::math::chi_squared_distribution, any real ν > 0).
// Throws ParameterError unless deviation ≥ 0 is finite, edf > 0 is finite and
// 0 < confidence < 1.
Interval ChiSquareInterval(double deviation, double edf, double confidence = 0.683);

}  // namespace gyrolab::reduction::allan
