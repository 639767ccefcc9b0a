#include "gyrolab/reduction/series/drift/autocorrelation.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <unsupported/Eigen/FFT>

#include <boost/math/special_functions/erf.hpp>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"

namespace gyrolab::reduction::drift {

std::vector<double> Autocorrelation(std::span<const double> record, std::size_t max_lag) {
  const std::size_t n = record.size();
  if (n < 2) throw InputError("autocorrelation needs at least two samples");
  Require(max_lag < n, "autocorrelation max_lag", "must be below the number of samples");
  double mean = 0.0;
  for (double x : record) mean += x;
  mean /= static_cast<double>(n);
  // Zero-pad to a power of two ≥ 2n so the circular correlation equals the linear one.
  std::size_t size = 1;
  while (size < 2 * n) size <<= 1;
  std::vector<double> padded(size, 0.0);
  for (std::size_t i = 0; i < n; ++i) padded[i] = record[i] - mean;
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, padded);
  for (auto& z : spectrum) z = std::norm(z);
  std::vector<double> correlation;
  fft.inv(correlation, spectrum);
  std::vector<double> psi(max_lag + 1);
  for (std::size_t k = 0; k <= max_lag; ++k) {
    psi[k] = correlation[k] / static_cast<double>(n - k);  // eq 65: 1/(n − k) Σ f_i f_{i+k}
  }
  return psi;
}

AutocorrelationStream::AutocorrelationStream(std::size_t samples, double mean, std::size_t max_lag,
                                             std::size_t block)
    : samples_(samples), max_lag_(max_lag), block_(block), mean_(mean) {
  if (samples < 2) throw InputError("autocorrelation needs at least two samples");
  Require(max_lag < samples, "autocorrelation max_lag", "must be below the number of samples");
  if (block_ == 0) {
    block_ = 4096;
    while (block_ < max_lag) block_ <<= 1;
  }
  Require(block_ >= max_lag && (block_ & (block_ - 1)) == 0, "autocorrelation block",
          "must be a power of two ≥ the largest lag");
  sum_.assign(2 * block_, {0.0, 0.0});
}

void AutocorrelationStream::Add(std::span<const double> chunk) {
  for (double x : chunk) pending_.push_back(x - mean_);
  peak_ = std::max(peak_, pending_.size());
  std::size_t done = 0;
  for (; done + block_ <= pending_.size(); done += block_) Transform(done);
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(done));
}

void AutocorrelationStream::Transform(std::size_t first) {
  // F_j of the block at pending_[first, first + B) (shorter at the end), zero-padded to 2B.
  const std::size_t count = std::min(block_, pending_.size() - first);
  padded_.assign(2 * block_, 0.0);
  std::copy_n(pending_.begin() + static_cast<long>(first), count, padded_.begin());
  fft_.fwd(current_, padded_);
  // The previous block against itself and this one (offset B: (−1)^m in a 2B transform).
  if (have_previous_) {
    for (std::size_t m = 0; m < sum_.size(); ++m) {
      const std::complex<double> next = m % 2 == 0 ? current_[m] : -current_[m];
      sum_[m] += std::conj(previous_[m]) * (previous_[m] + next);
    }
  }
  std::swap(previous_, current_);
  have_previous_ = true;
}

std::vector<double> AutocorrelationStream::Finish() {
  // The partial last block, then the last block against itself alone.
  if (!pending_.empty()) Transform(0);
  pending_.clear();
  if (have_previous_) {
    for (std::size_t m = 0; m < sum_.size(); ++m) sum_[m] += std::norm(previous_[m]);
  }
  std::vector<double> correlation;
  fft_.inv(correlation, sum_);
  std::vector<double> psi(max_lag_ + 1);
  for (std::size_t k = 0; k <= max_lag_; ++k) {
    psi[k] = correlation[k] / static_cast<double>(samples_ - k);  // eq 65: 1/(n − k) Σ f_i f_{i+k}
  }
  return psi;
}

LagChoice ChooseMaxLag(std::size_t samples, double sample_period_s, double requested_s) {
  if (std::isnan(requested_s)) return {std::min<std::size_t>(samples / 4, 100'000), false};
  if (!(requested_s > 0) || !std::isfinite(requested_s)) {
    throw InputError("--max-lag must be a positive number of seconds");
  }
  const double wanted = std::max(1.0, std::round(requested_s / sample_period_s));
  const std::size_t limit = samples / 2;
  if (wanted > static_cast<double>(limit)) return {limit, true};
  return {static_cast<std::size_t>(wanted), false};
}

AutocorrelationTime FitAutocorrelationTime(std::span<const double> psi, double sample_period_s,
                                           std::size_t record_length) {
  Require(sample_period_s > 0, "autocorrelation sample period", "must be > 0 s");
  Require(record_length >= psi.size(), "autocorrelation record length",
          "must be at least the number of lags");
  if (psi.size() < 3 || !(psi[0] > 0) || !(psi[1] > 0)) {
    throw ReductionError("autocorrelation has no positive variance at lag 0");
  }
  // Lag 0 also holds any white (uncorrelated) noise, so the fit starts at lag 1 and the
  // intercept is free; it stops where Ψ falls below e⁻² of Ψ(1).
  const double floor = psi.size() > 1 ? psi[1] * std::exp(-2.0) : psi[0];
  double sw = 0, swt = 0, swy = 0, swtt = 0, swty = 0;
  std::size_t used = 0;
  const std::size_t first = 1;
  for (std::size_t k = first; k < psi.size() && psi[k] > floor; ++k) {
    const double t = static_cast<double>(k) * sample_period_s;
    const double y = std::log(psi[k] / psi[0]);
    const double w = (psi[k] / psi[0]) * (psi[k] / psi[0]);
    sw += w;
    swt += w * t;
    swy += w * y;
    swtt += w * t * t;
    swty += w * t * y;
    ++used;
  }
  if (used < 3) {
    // Fewer than three lags above the floor: white or faster than the sampling.
    throw ReductionError("the autocorrelation falls below 1/e² of its peak within " +
                         std::to_string(used) +
                         " lags: the correlation time is not resolved "
                         "at this sample period (sample faster or the drift is white)");
  }
  const double det = sw * swtt - swt * swt;
  const double slope = (sw * swty - swt * swy) / det;
  const double intercept = (swtt * swy - swt * swty) / det;
  if (!(slope < 0)) throw ReductionError("the autocorrelation does not decay: no correlation time");
  // Residual scatter → slope variance.
  double chi2 = 0;
  for (std::size_t k = first; k < first + used; ++k) {
    const double t = static_cast<double>(k) * sample_period_s;
    const double r = std::log(psi[k] / psi[0]) - (intercept + slope * t);
    chi2 += (psi[k] / psi[0]) * (psi[k] / psi[0]) * r * r;
  }
  const double slope_var = chi2 / static_cast<double>(used - 2) * sw / det;
  AutocorrelationTime result;
  result.time_s = -1.0 / slope;
  result.lags_used = used;
  // The residual scatter understates the error: neighbouring lags of an estimated ACF are
  // strongly correlated. Bartlett's formula gives the ACF's relative error ≈ sqrt(2T_c/T) for
  // an exponential autocorrelation over a record of length T; T_c inherits about that.
  const double fit_sigma = std::sqrt(slope_var) / (slope * slope);
  const double record_s = static_cast<double>(record_length) * sample_period_s;
  const double bartlett = result.time_s * std::sqrt(2.0 * result.time_s / record_s);
  result.uncertainty_s = std::max(fit_sigma, bartlett);
  return result;
}

double HandbookBiasingTime(double correlation_time_s, double fraction) {
  Require(correlation_time_s > 0, "correlation time", "must be > 0 s");
  Require(fraction > 0 && fraction < 1, "biasing fraction", "must be between 0 and 1");
  return correlation_time_s * std::sqrt(2.0) * boost::math::erf_inv(fraction);
}

double GaussMarkovMeanSigma(double sigma, double correlation_time_s, double averaging_time_s) {
  Require(correlation_time_s > 0 && averaging_time_s > 0, "Gauss-Markov mean",
          "correlation and averaging times must be > 0 s");
  const double r = averaging_time_s / correlation_time_s;
  return sigma * std::sqrt(2.0 / (r * r) * (r - 1.0 + std::exp(-r)));
}

}  // namespace gyrolab::reduction::drift
