#include "gyrolab/reduction/series/allan/noise_id.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "gyrolab/core/contracts.h"

namespace gyrolab::reduction::allan {
namespace {

using Method = NoiseIdentification::Method;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Fewest τ-intervals for the lag-1 autocorrelation method (Riley and Greenhall 2004; Stable32).
constexpr std::size_t kMinIntervalsAcf = 30;
// Fewest τ-intervals for the B1 ratio (K − 1 ≥ 2 degrees of freedom in s² and σ²_A).
constexpr std::size_t kMinIntervalsB1 = 3;
// δ below which the differencing stops (Riley and Greenhall 2004).
constexpr double kDeltaStop = 0.25;

bool IsHadamard(Statistic statistic) {
  return statistic == Statistic::kHdev || statistic == Statistic::kOhdev ||
         statistic == Statistic::kHtotdev;
}

// The series z of the lag-1 method, never stored (at m = 1 a copy would be as large as the
// record): the phase decimated by m, z_k = x[k·m], differenced d times, generated block by
// block. Each block repeats the in-place differencing z[k] = z[k+1] − z[k] of the d levels on
// its own values, so every z value is bit for bit what differencing a stored copy gives.
class DifferencedDecimation {
 public:
  DifferencedDecimation(std::span<const double> phase, std::size_t m, int d)
      : phase_(phase), m_(m), d_(static_cast<std::size_t>(d)) {}
  std::size_t size() const { return (phase_.size() - 1) / m_ + 1 - d_; }
  // Calls visit(z_k) for k = 0 … size() − 1 in order.
  template <typename Visit>
  void ForEach(Visit visit) const {
    constexpr std::size_t kBlock = 4096;
    double buffer[kBlock + 4];
    const std::size_t n = size();
    for (std::size_t k0 = 0; k0 < n; k0 += kBlock) {
      const std::size_t len = std::min(kBlock, n - k0);
      for (std::size_t j = 0; j < len + d_; ++j) buffer[j] = phase_[(k0 + j) * m_];
      for (std::size_t level = 1; level <= d_; ++level) {
        for (std::size_t j = 0; j + level < len + d_; ++j) {
          buffer[j] = buffer[j + 1] - buffer[j];
        }
      }
      for (std::size_t j = 0; j < len; ++j) visit(buffer[j]);
    }
  }

 private:
  std::span<const double> phase_;
  std::size_t m_;
  std::size_t d_;
};

// Lag-1 autocorrelation with Stable32's normalization: lag-1 autocovariance over n, divided by
// the sample variance over n − 1. NaN for a series without variation. Each sum runs in index
// order (mean; then covariance and variance side by side, each its own accumulator).
double Lag1Autocorrelation(const DifferencedDecimation& z) {
  const auto n = static_cast<double>(z.size());
  double mean = 0.0;
  z.ForEach([&](double v) { mean += v; });
  mean /= n;
  double covariance = 0.0;
  double variance = 0.0;
  bool first = true;
  double previous = 0.0;
  z.ForEach([&](double v) {
    const double centred = v - mean;
    if (!first) covariance += previous * centred;
    variance += centred * centred;
    previous = centred;
    first = false;
  });
  if (!(variance > 0.0)) return kNan;
  return (covariance / n) / (variance / (n - 1.0));
}

// B1(K, μ) of Barnes (1969) for K samples and σ²_A ∝ τ^μ.
double B1Expected(double K, double mu) {
  if (mu == 0.0) return K * std::log(K) / (2.0 * (K - 1.0) * std::numbers::ln2);
  return K * (1.0 - std::pow(K, mu)) / (2.0 * (K - 1.0) * (1.0 - std::pow(2.0, mu)));
}

// Overlapping Allan variance of phase x at m, in units where τ0 = 1 (scale cancels in R(n)).
double OverlappingAvar(std::span<const double> x, std::size_t m) {
  double sum = 0.0;
  std::size_t terms = 0;
  for (std::size_t i = 0; i + 2 * m < x.size(); ++i, ++terms) {
    const double d = x[i + 2 * m] - 2.0 * x[i + m] + x[i];
    sum += d * d;
  }
  const auto md = static_cast<double>(m);
  return sum / (2.0 * static_cast<double>(terms) * md * md);
}

// Modified Allan variance of phase x at m (SP 1065 eq 14), same units; needs N ≥ 3m + 1.
double ModifiedAvar(std::span<const double> x, std::size_t m) {
  // Running sum over i of the second differences x[j+i+2m] − 2x[j+i+m] + x[j+i], i = 0 … m−1.
  const std::size_t terms = x.size() - 3 * m + 1;
  double window = 0.0;
  for (std::size_t i = 0; i < m; ++i) window += x[i + 2 * m] - 2.0 * x[i + m] + x[i];
  double sum = window * window;
  for (std::size_t j = 1; j < terms; ++j) {
    const std::size_t in = j + m - 1;
    const std::size_t out = j - 1;
    window +=
        (x[in + 2 * m] - 2.0 * x[in + m] + x[in]) - (x[out + 2 * m] - 2.0 * x[out + m] + x[out]);
    sum += window * window;
  }
  const auto md = static_cast<double>(m);
  return sum / (2.0 * static_cast<double>(terms) * md * md * md * md);
}

NoiseIdentification Lag1AcfIdentification(std::span<const double> phase, std::size_t m, int d_max,
                                          int alpha_min) {
  int d = 0;
  while (true) {
    // Step a (and c): the phase decimated by m (phase at τ spacing, no averaging, no overlap),
    // differenced d times. Step b: lag-1 autocorrelation r1 and δ = r1/(1 + r1).
    const double r1 = Lag1Autocorrelation(DifferencedDecimation(phase, m, d));
    if (std::isnan(r1)) return NoiseIdentification{0, kNan, Method::kNone, d};
    const double delta = r1 / (1.0 + r1);
    // Step c: stop when the differenced series is stationary enough or d reaches d_max.
    if (delta < kDeltaStop || d >= d_max) {
      // Step d: α̂ = p + 2 with p = −2(δ + d), α = 2 − round(2δ) − 2d.
      const double estimate = -2.0 * (delta + d) + 2.0;
      const int alpha = 2 - static_cast<int>(std::lround(2.0 * delta)) - 2 * d;
      return NoiseIdentification{std::clamp(alpha, alpha_min, 2), estimate, Method::kLag1Acf, d};
    }
    ++d;
  }
}

NoiseIdentification B1Identification(std::span<const double> phase, std::size_t m) {
  // Step a: non-overlapping τ-averages of the frequency, y_k = (x[(k+1)m] − x[km]) / m.
  const std::size_t K = (phase.size() - 1) / m;
  const auto md = static_cast<double>(m);
  std::vector<double> y(K);
  for (std::size_t k = 0; k < K; ++k) y[k] = (phase[(k + 1) * m] - phase[k * m]) / md;

  // Step b: standard variance over non-overlapping Allan variance of the same K averages.
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(K);
  double standard = 0.0;
  for (double v : y) standard += (v - mean) * (v - mean);
  standard /= static_cast<double>(K - 1);
  double allan = 0.0;
  for (std::size_t k = 0; k + 1 < K; ++k) allan += (y[k + 1] - y[k]) * (y[k + 1] - y[k]);
  allan /= 2.0 * static_cast<double>(K - 1);
  if (!(allan > 0.0)) return NoiseIdentification{0, kNan, Method::kNone, 0};
  const double b1 = standard / allan;

  // Step c: the μ interval (geometric-mean boundaries) holding B1, and μ̂ by bisection.
  const auto Kd = static_cast<double>(K);
  static constexpr std::array<int, 4> kMu = {1, 0, -1, -2};
  int mu = -2;
  for (std::size_t i = 0; i + 1 < kMu.size(); ++i) {
    const double boundary = std::sqrt(B1Expected(Kd, kMu[i]) * B1Expected(Kd, kMu[i + 1]));
    if (b1 > boundary) {
      mu = kMu[i];
      break;
    }
  }
  double lo = -2.0;
  double hi = 1.0;
  if (b1 <= B1Expected(Kd, lo)) {
    hi = lo;
  } else if (b1 >= B1Expected(Kd, hi)) {
    lo = hi;
  } else {
    for (int iteration = 0; iteration < 60; ++iteration) {
      const double mid = 0.5 * (lo + hi);
      (B1Expected(Kd, mid) < b1 ? lo : hi) = mid;
    }
  }
  const double mu_hat = 0.5 * (lo + hi);
  if (mu > -2) return NoiseIdentification{-mu - 1, -mu_hat - 1.0, Method::kB1, 0};

  // Step d: R(n) = MVAR/AVAR separates white PM (1/m) from flicker PM.
  if (phase.size() < 3 * m + 1) return NoiseIdentification{1, 1.0, Method::kB1, 0};
  const double r = ModifiedAvar(phase, m) / OverlappingAvar(phase, m);
  const double r_white = 1.0 / md;
  const double r_flicker = 3.37 / (1.038 + 3.0 * std::log(std::numbers::pi * md));
  const int alpha = r < std::sqrt(r_white * r_flicker) ? 2 : 1;
  const double estimate = 2.0 - std::log(r / r_white) / std::log(r_flicker / r_white);
  return NoiseIdentification{alpha, estimate, Method::kB1, 0};
}

}  // namespace

NoiseIdentification IdentifyNoise(std::span<const double> phase, int m, Statistic statistic) {
  Require(m >= 1, "IdentifyNoise: m = " + std::to_string(m), "must be >= 1");
  // The message is built only for the sample that fails (one string per sample cost more than
  // the identification itself).
  for (std::size_t i = 0; i < phase.size(); ++i) {
    if (!std::isfinite(phase[i])) {
      Require(false, "IdentifyNoise: phase[" + std::to_string(i) + "]", "must be finite");
    }
  }
  const auto mu = static_cast<std::size_t>(m);
  const std::size_t intervals = phase.empty() ? 0 : (phase.size() - 1) / mu;
  const int d_max = IsHadamard(statistic) ? 3 : 2;
  const int alpha_min = IsHadamard(statistic) ? -4 : -2;

  if (intervals >= kMinIntervalsAcf) return Lag1AcfIdentification(phase, mu, d_max, alpha_min);
  if (intervals >= kMinIntervalsB1) return B1Identification(phase, mu);
  return NoiseIdentification{0, kNan, Method::kNone, 0};
}

}  // namespace gyrolab::reduction::allan
