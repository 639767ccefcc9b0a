#pragma once
// Autocorrelation of a drift record (handbook eq 65) and its autocorrelation time.
//
//   Ψ(τ_k) = 1/(n − k) · Σ_{i=1}^{n−k} f_i f_{i+k},  τ_k = k·Δt                    (eq 65)
// with f the record minus its mean (the handbook multiplies the drift readings themselves;
// removing the mean first makes Ψ(0) the variance and Ψ → 0 for a stationary drift, as in
// its figures 41-42). Computed for all lags at once by FFT (zero-padded to avoid wrap-around):
// O(n log n).
//
// Autocorrelation time: the T_c of Ψ(τ) ≈ A·exp(−τ/T_c) (first-order Gauss-Markov drift),
// fitted by least squares to ln Ψ from lag 1 (lag 0 also holds white noise) over the lags
// where Ψ > Ψ(1)/e² (where the estimate is still well above its noise), weighted by Ψ² (the
// inverse variance of ln Ψ for constant noise on Ψ). Its uncertainty is the larger of the
// fit's and Bartlett's T_c·sqrt(2T_c/T) for a record of length T.
//
// Averaging time for biasing (handbook p. 31): "68.3 % of random drift fluctuations is
// eliminated through averaging when drift is measured over one autocorrelation time … 95.4 % …
// two": the handbook's rule T = T_c·√2·erf⁻¹(p). The exact variance of a T-mean of a
// Gauss-Markov drift, σ²·2(T_c/T)²(T/T_c − 1 + e^{−T/T_c}), is given too.
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

#include <unsupported/Eigen/FFT>

namespace gyrolab::reduction::drift {

// Ψ(k·Δt) for k = 0 … max_lag (≤ n − 1).
std::vector<double> Autocorrelation(std::span<const double> record, std::size_t max_lag);

// Autocorrelation of a record that arrives in chunks (a file larger than memory): f = x − mean
// (`mean` the plain running sum / n of a first pass, as Autocorrelation computes it) in blocks
// of B ≥ max_lag samples, each transformed once, zero-padded to 2B: F_j. Lags k ≤ B of block j
// against itself and block j+1 (placed at offset B, a factor (−1)^m on bin m) are
//   c_j = IFFT(conj(F_j) · (F_j + (−1)^m F_{j+1})),
// and since the IFFT is linear the spectra are summed and inverted once at the end. Equal to
// Autocorrelation's Ψ to round-off (another summation order, not bit for bit). Resident: at
// most B + one chunk samples (resident_samples()) and three spectra of 2B bins, whatever n.
class AutocorrelationStream {
 public:
  // `block` B: a power of two ≥ max_lag; 0 = the smallest such ≥ 4096.
  AutocorrelationStream(std::size_t samples, double mean, std::size_t max_lag,
                        std::size_t block = 0);
  void Add(std::span<const double> chunk);
  std::vector<double> Finish();  // Ψ(k·Δt), k = 0 … max_lag, after all samples were added
  std::size_t resident_samples() const { return peak_; }

 private:
  void Transform(std::size_t count);  // F of pending_[0, count), then the pair with the previous

  std::size_t samples_, max_lag_, block_;
  double mean_;
  std::vector<double> pending_;  // f from the current block's start on
  std::vector<double> padded_;
  std::vector<std::complex<double>> previous_, current_, sum_;  // F_{j−1}, F_j, Σ
  bool have_previous_ = false;
  Eigen::FFT<double> fft_;
  std::size_t peak_ = 0;
};

// The largest lag to estimate Ψ to, in samples, for a record of `samples` samples every
// `sample_period_s`. Default (`requested_s` NaN): min(n/4, 1e5) (beyond a quarter of the
// record the estimate is mostly noise; 1e5 bounds the cost). Asked for: round(requested/Δt),
// at most n/2 (`capped` then true). The fit (below) needs lags to ≈ 2·T_c: a correlation time
// longer than half the largest lag is not resolved. Throws InputError for requested ≤ 0.
struct LagChoice {
  std::size_t lags = 0;
  bool capped = false;
};
LagChoice ChooseMaxLag(std::size_t samples, double sample_period_s, double requested_s);

struct AutocorrelationTime {
  double time_s = 0.0;
  double uncertainty_s = 0.0;  // from the fit's residual scatter
  std::size_t lags_used = 0;
};
// `record_length` is the number of samples Ψ was estimated from. Throws ReductionError when
// fewer than three lags lie above the floor (no resolvable correlation at this Δt).
AutocorrelationTime FitAutocorrelationTime(std::span<const double> psi, double sample_period_s,
                                           std::size_t record_length);

// Handbook p. 31: averaging time that removes `fraction` (0 < p < 1) of the random drift.
double HandbookBiasingTime(double correlation_time_s, double fraction);

// Standard deviation of the mean over `averaging_time_s` of a Gauss-Markov drift (σ, T_c).
double GaussMarkovMeanSigma(double sigma, double correlation_time_s, double averaging_time_s);

}  // namespace gyrolab::reduction::drift
