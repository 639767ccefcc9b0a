#pragma once
// The Allan-variance family of NIST SP 1065 (W. J. Riley, "Handbook of Frequency Stability
// Analysis", 2008, §5.2) from phase data, with the conventions of Stable32 (Riley's reference
// program): its term counts "#", its τ of Thêo1 and its HTOTDEV at m = 1. Reproduces the
// Stable32 tables in ../shared/data/stable32 to their five printed digits
// (test/allan_deviations_test.cc).
//
// Symbols (every function below):
//   x[0..N−1]  phase samples, N points, any unit (s for clocks; rad for a gyro's angle = ∫rate)
//   τ0         sampling interval, s
//   m          averaging factor, τ = m·τ0 (Thêo1: τ = 0.75·m·τ0)
//   y          the frequency the deviation is expressed in: y_i = (x_{i+1} − x_i)/τ0. With x in
//              s, y is dimensionless fractional frequency; with x in rad, y is rate in rad/s.
//   σ          every deviation is in the unit of y, except TDEV and TTOTDEV: unit of x.
//   #          AllanPoint::terms, the number of terms Stable32 prints for the estimate.
// The formulas below are written 1-based as in SP 1065 (x_1..x_N); the code is 0-based.
//
// Cost (N phase points). ADEV, OADEV, MDEV, TDEV, HDEV, OHDEV, TOTDEV are O(N) per τ. All τ
// and statistics of one call share one fused pass over the data, in which τ whose m double
// (octave grids) are evaluated together so that the streams they share are loaded once: the τ
// with m < 2^14 in tiles of 4096 terms, every τ per tile; the τ with m ≥ 2^14 (multiples of
// 256) by columns i = s·W + k·m₀ of their chain, so that a small ring of copied cells holds
// every stream they read and x comes from memory once per chain instead of once per distinct
// offset. The partial sums are added exactly: the results are the same on any number of
// threads and whichever other τ share the call. TOTDEV's reflected ends are index arithmetic
// (no 3N copy). MDEV/TDEV/MTOTDEV/TTOTDEV read prefix sums of x built once per PhaseSeries
// (12 bytes per point, in anonymous memory or a scratch file: PhaseSeries' `storage`;
// building them, with the first touch of that memory, costs ~1.5-4 s at
// N = 1e8 on the project's machines: keep the PhaseSeries for repeated analyses). Measured
// (bench/allan_bench.cc, 1e8 rate samples, octave grid, median of 3, prepared PhaseSeries,
// 2-core AMD EPYC otherwise idle), one core / both cores: OADEV 0.43 / 0.24 s (5.8e9
// samples·τ/s on one core), ADEV 0.30 / 0.27 s, MDEV 0.74 / 0.39 s, TDEV 0.74 / 0.39 s,
// HDEV 0.32 / 0.30 s, OHDEV 0.77 / 0.38 s, TOTDEV 0.60 / 0.38 s; all seven in one call
// 2.5-2.9 / 1.5-1.6 s.
// MTOTDEV, TTOTDEV and HTOTDEV are O(N·m) per τ by definition (6m stencil terms for each of the
// N − 3m subsequences; mirror symmetry halves them, ~3.5e9 terms/s: N = 1e5, octave grid,
// 3.8 s), Thêo1 O(N·m/2) per τ (5.7e9 terms/s: N = 1e5, 0.65 s): use them on octave grids
// and N up to ~1e5..1e6.
//
// Not done here: confidence intervals and noise identification (confidence.h, noise_id.h),
// the bias corrections Stable32 applies to TOTDEV/MTOTDEV/TTOTDEV/HTOTDEV/Thêo1 when it knows
// the noise type (the deviations here are the raw estimators of SP 1065; each function says
// what Stable32 divides by, and the test reproduces those tables with it), gaps, dead time,
// frequency drift removal, MTIE and TIE-rms.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "gyrolab/core/memory.h"
#include "gyrolab/reduction/series/allan/statistic.h"

namespace gyrolab::reduction::allan {

// One point of a stability curve.
struct AllanPoint {
  int m = 0;               // averaging factor
  double tau_s = 0;        // averaging time τ = m·τ0 (Thêo1: 0.75·m·τ0), s
  double deviation = 0;    // σ(τ), unit of y (TDEV, TTOTDEV: unit of x)
  std::int64_t terms = 0;  // Stable32's "#" (see TermCount)
};

// Stable32's term count "#" of `statistic` at averaging factor m for N = n_phase phase points;
// 0 when the statistic is not defined there (m < 1, too few points, odd m for Thêo1):
//   ADEV floor((N−1)/m) − 1   OADEV N − 2m        MDEV, TDEV, MTOTDEV, TTOTDEV N − 3m + 1
//   HDEV floor((N−1)/m) − 2   OHDEV, HTOTDEV N − 3m   TOTDEV N − 2 (1 ≤ m ≤ N − 1)
//   Thêo1 (N − m)·m/2 (m even, 2 ≤ m ≤ N − 1)
std::int64_t TermCount(Statistic statistic, std::size_t n_phase, int m);

// ---------------------------------------------------------------------------------------------
// One function per statistic. Each validates its input (throws ParameterError naming the
// value and the rule: τ0 ≤ 0 or not finite, N < 2, a non-finite x[i], an m with
// TermCount(...) = 0) and returns one AllanPoint per entry of m, in the order given. To drop
// the τ a statistic does not allow instead, select m with tau_grid.h first.

// ADEV, non-overlapping Allan deviation (SP 1065 eq 7), K = floor((N−1)/m) − 1 terms:
//   σ²(τ) = 1/(2 K τ²) Σ_{k=0}^{K−1} (x_{1+(k+2)m} − 2 x_{1+(k+1)m} + x_{1+km})²
std::vector<AllanPoint> Adev(std::span<const double> x, double tau0_s, std::span<const int> m);

// OADEV, overlapping Allan deviation (SP 1065 eq 11), N − 2m terms:
//   σ²(τ) = 1/(2 (N − 2m) τ²) Σ_{i=1}^{N−2m} (x_{i+2m} − 2 x_{i+m} + x_i)²
std::vector<AllanPoint> Oadev(std::span<const double> x, double tau0_s, std::span<const int> m);

// MDEV, modified Allan deviation (SP 1065 eq 14), N − 3m + 1 terms:
//   σ²(τ) = 1/(2 m² τ² (N − 3m + 1)) Σ_{j=1}^{N−3m+1} ( Σ_{i=j}^{j+m−1} (x_{i+2m} − 2x_{i+m} + x_i)
//   )²
// evaluated as the third difference P_{j+3m} − 3P_{j+2m} + 3P_{j+m} − P_j of the prefix sums
// P_k = Σ_{i<k} x_i (compensated, ~80 bits), O(N) per τ.
std::vector<AllanPoint> Mdev(std::span<const double> x, double tau0_s, std::span<const int> m);

// TDEV, time deviation (SP 1065 eq 15), unit of x, terms as MDEV:
//   σ_x(τ) = τ/√3 · σ_MDEV(τ)
std::vector<AllanPoint> Tdev(std::span<const double> x, double tau0_s, std::span<const int> m);

// HDEV, non-overlapping Hadamard deviation (SP 1065 eq 18), K = floor((N−1)/m) − 2 terms:
//   σ²(τ) = 1/(6 K τ²) Σ_{k=0}^{K−1} (x_{1+(k+3)m} − 3x_{1+(k+2)m} + 3x_{1+(k+1)m} − x_{1+km})²
std::vector<AllanPoint> Hdev(std::span<const double> x, double tau0_s, std::span<const int> m);

// OHDEV, overlapping Hadamard deviation (SP 1065 eq 20), N − 3m terms:
//   σ²(τ) = 1/(6 τ² (N − 3m)) Σ_{i=1}^{N−3m} (x_{i+3m} − 3x_{i+2m} + 3x_{i+m} − x_i)²
std::vector<AllanPoint> Ohdev(std::span<const double> x, double tau0_s, std::span<const int> m);

// TOTDEV, total deviation (SP 1065 eq 25), N − 2 terms for every m (1 ≤ m ≤ N − 1):
//   σ²(τ) = 1/(2 τ² (N − 2)) Σ_{i=2}^{N−1} (x*_{i−m} − 2x*_i + x*_{i+m})²
// with x* the phase extended by inverted reflection at both ends,
//   x*_{1−j} = 2x_1 − x_{1+j},  x*_{N+j} = 2x_N − x_{N−j}  (j = 1..N − 2),
// done by index arithmetic (no 3N copy): the centre is OADEV's sum, the ends O(m). Raw
// estimator: where Stable32 identifies flicker or random-walk FM it divides the variance by
// B = 1 − a·τ/T, a = 1/(3 ln 2) (α = −1) or 3/4 (α = −2), T = (N − 1)·τ0.
std::vector<AllanPoint> Totdev(std::span<const double> x, double tau0_s, std::span<const int> m);

// MTOTDEV, modified total deviation (SP 1065 eq 27), N − 3m + 1 terms:
//   σ²(τ) = 1/(2 τ² (N − 3m + 1)) Σ_{n=1}^{N−3m+1} (1/6m) Σ_{i=n−3m}^{n+3m−1} z_i(m)²
// For each 3m-point phase subsequence x_n..x_{n+3m−1}: remove the linear trend fitted by the
// means of its first and last halves (floor(3m/2) points each, centres ceil(3m/2) apart),
// extend it to 9m points by uninverted even reflection (mirror copies before and after), and
// take the 6m second differences z_i of m-point averages of the extension. Raw estimator: no
// bias correction, as Stable32's octave and decade results; its all-τ results divide the
// variance by B(α) = 0.94, 0.83, 0.73, 0.70, 0.69 for α = 2 … −2 (verified on PHASE.DAT in the
// test). O(m) per subsequence, O(N·m) per τ.
std::vector<AllanPoint> Mtotdev(std::span<const double> x, double tau0_s, std::span<const int> m);

// TTOTDEV, time total deviation (SP 1065 eq 28 with τ², not τ³), unit of x, terms as MTOTDEV:
//   σ_x(τ) = τ/√3 · σ_MTOTDEV(τ)
std::vector<AllanPoint> Ttotdev(std::span<const double> x, double tau0_s, std::span<const int> m);

// HTOTDEV, Hadamard total deviation (SP 1065 eq 29), on the N − 1 frequencies
// y_i = (x_{i+1} − x_i)/τ0, N − 3m terms:
//   σ²(τ) = 1/(6 (N − 3m)) Σ_{n=1}^{N−3m} (1/6m) Σ_{i=n−3m}^{n+3m−1} H_i(m)²
// For each 3m-point frequency subsequence: remove the linear trend fitted by half averages,
// extend to 9m points by uninverted even reflection, H_i = ȳ_i − 2ȳ_{i+m} + ȳ_{i+2m} the 6m
// second differences of m-point frequency averages. At m = 1 Stable32 reports OHDEV instead
// ("for best consistency"), and so does this function. Raw estimator, no bias correction
// (Stable32's "_nobias" results; its bias-corrected ones divide the variance at m ≥ 2 by
// B(α) = 0.995, 0.851, 0.771, 0.717, 0.679 for α = 0 … −4). O(N·m) per τ.
std::vector<AllanPoint> Htotdev(std::span<const double> x, double tau0_s, std::span<const int> m);

// Thêo1 (SP 1065 eq 30), m even (SP 1065 and Stable32 use 10 ≤ m ≤ N − 1; 2 ≤ m is
// accepted), τ = 0.75·m·τ0, (N − m)·m/2 terms:
//   σ²(τ) = 1/(0.75 (N − m) (m τ0)²) Σ_{i=1}^{N−m} Σ_{δ=0}^{m/2−1} 1/(m/2 − δ)
//           · [(x_i − x_{i−δ+m/2}) + (x_{i+m} − x_{i+δ+m/2})]²
// Raw estimator, no bias correction: Stable32's Thêo1 with α = 0 (white FM, bias 1); with
// α = 1 Stable32 prints σ/1.288 (variance ratio 1.6590 on PHASE.DAT at every m).
// O(N·m/2) per τ, cache-blocked.
std::vector<AllanPoint> Theo1(std::span<const double> x, double tau0_s, std::span<const int> m);

// Any of the above by its enum.
std::vector<AllanPoint> Compute(Statistic statistic, std::span<const double> x, double tau0_s,
                                std::span<const int> m);

// Phase from frequency: x_0 = 0, x_{k+1} = x_k + y_k·τ0 (N frequencies give N + 1 phase
// points), summed with Neumaier compensation so x keeps its digits for N = 1e9. The same
// integration turns a gyro's rate samples (rad/s) into angle (rad) = ∫ rate dt. Throws
// ParameterError for τ0 ≤ 0 or not finite, or a non-finite y[k].
std::vector<double> PhaseFromFrequency(std::span<const double> y, double tau0_s);

// ---------------------------------------------------------------------------------------------
// Several statistics of one record: validated once, the prefix sums built once (on first use,
// thread-safe) and shared, and every O(N) statistic at every τ of one call computed in one
// fused pass over the data.

// One statistic at a list of averaging factors.
struct AllanRequest {
  Statistic statistic = Statistic::kOadev;
  std::vector<int> m;
};

class PhaseSeries {
 public:
  // Keeps a view of x (not a copy): x must outlive the PhaseSeries. Throws ParameterError for
  // τ0 ≤ 0 or not finite, N < 2, or a non-finite x[i] (naming i). `storage` is where the prefix
  // sums live (12 bytes per point): anonymous memory by default; a scratch-file mapping for a
  // record larger than memory (x itself may be a mapped file too: io/streamed_input.h). The
  // results are the same, bit for bit.
  PhaseSeries(std::span<const double> x, double tau0_s, ArrayStorage storage = {});
  ~PhaseSeries();
  PhaseSeries(PhaseSeries&&) noexcept;
  PhaseSeries& operator=(PhaseSeries&&) noexcept;
  PhaseSeries(const PhaseSeries&) = delete;
  PhaseSeries& operator=(const PhaseSeries&) = delete;

  std::size_t size() const { return x_.size(); }
  double tau0_s() const { return tau0_s_; }
  std::span<const double> phase() const { return x_; }

  // One statistic (as the free functions above).
  std::vector<AllanPoint> Compute(Statistic statistic, std::span<const int> m) const;
  // Several: one result per request, in order. Throws ParameterError, before computing
  // anything, for an m whose TermCount is 0.
  std::vector<std::vector<AllanPoint>> Compute(std::span<const AllanRequest> requests) const;

 private:
  struct Cache;
  std::span<const double> x_;
  double tau0_s_ = 0;
  std::unique_ptr<Cache> cache_;
};

}  // namespace gyrolab::reduction::allan
