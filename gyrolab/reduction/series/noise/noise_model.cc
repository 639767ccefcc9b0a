// Allan variance of the inertial noise terms (declared in noise_model.h; IEEE 952 Annex C).
#include "gyrolab/reduction/series/noise/noise_model.h"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "gyrolab/core/contracts.h"

namespace gyrolab::reduction::noise {
namespace {

// Series terms are summed until they fall below this fraction of the running sum (a few ulp).
constexpr double kSeriesTolerance = 1e-17;
// Below this argument the closed forms of the flicker and Gauss-Markov variances lose digits
// to cancellation and their power series (which converge quickly there) are used instead.
constexpr double kSeriesLimit = 1.0;

void RequirePositiveTau(double tau_s) {
  Require(tau_s > 0 && std::isfinite(tau_s), "noise model τ", "must be finite and > 0 s");
}

// ∫₀^x sin⁴u/u³ du by its power series: sin⁴u = (3 − 4 cos 2u + cos 4u)/8 gives
// Σ_{k≥2} (−1)^k [(4x)^{2k} − 4 (2x)^{2k}] / (8 (2k)! x² (2k − 2)).
double FlickerIntegralSeries(double x) {
  double a = 1.0, b = 1.0;  // (4x)^{2k}/(2k)! and (2x)^{2k}/(2k)!, starting at k = 0
  double sum = 0.0;
  for (int k = 1; k < 60; ++k) {
    const double n = 2.0 * k;
    a *= 16.0 * x * x / ((n - 1.0) * n);
    b *= 4.0 * x * x / ((n - 1.0) * n);
    if (k == 1) continue;  // the k = 1 term vanishes identically
    const double term = ((k % 2 == 0) ? 1.0 : -1.0) * (a - 4.0 * b) / (8.0 * x * x * (n - 2.0));
    sum += term;
    if (std::abs(term) < kSeriesTolerance * std::abs(sum)) break;
  }
  return sum;
}

// The bracket 1 − (3 − 4e^{−a} + e^{−2a})/(2a) of the Gauss-Markov variance, a = τ/T_c.
double GaussMarkovBracket(double a) {
  if (a > kSeriesLimit) return 1.0 - (3.0 - 4.0 * std::exp(-a) + std::exp(-2.0 * a)) / (2.0 * a);
  // Σ_{n≥3} (−1)^{n+1} (2^n − 4) a^{n−1} / (2 n!).
  double power = a / 2.0;  // a^{n−1}/n! at n = 2
  double two_n = 4.0;      // 2^n at n = 2
  double sum = 0.0;
  for (int n = 3; n < 60; ++n) {
    power *= a / n;
    two_n *= 2.0;
    const double term = ((n % 2 == 1) ? 1.0 : -1.0) * (two_n - 4.0) * power / 2.0;
    sum += term;
    if (std::abs(term) < kSeriesTolerance * std::abs(sum)) break;
  }
  return sum;
}

}  // namespace

std::string_view NoiseTermKey(NoiseTerm term) {
  switch (term) {
    case NoiseTerm::kQuantization:
      return "quantization";
    case NoiseTerm::kAngleRandomWalk:
      return "angle_random_walk";
    case NoiseTerm::kBiasInstability:
      return "bias_instability";
    case NoiseTerm::kRateRandomWalk:
      return "rate_random_walk";
    case NoiseTerm::kRateRamp:
      return "rate_ramp";
    case NoiseTerm::kGaussMarkov:
      return "gauss_markov";
    case NoiseTerm::kSinusoid:
      return "sinusoid";
  }
  return "unknown";
}

double QuantizationAvar(double Q, double tau_s) {
  RequirePositiveTau(tau_s);
  return 3.0 * Q * Q / (tau_s * tau_s);
}

double AngleRandomWalkAvar(double N, double tau_s) {
  RequirePositiveTau(tau_s);
  return N * N / tau_s;
}

double BiasInstabilityAvar(double B) { return kBiasInstabilityAvarFactor * B * B; }

double FlickerAvar(double B, double cutoff_hz, double tau_s) {
  RequirePositiveTau(tau_s);
  Require(cutoff_hz > 0 && std::isfinite(cutoff_hz), "flicker cut-off frequency",
          "must be finite and > 0 Hz");
  const double x = std::numbers::pi * cutoff_hz * tau_s;
  // (2B²/π) ∫₀^x sin⁴u/u³ du: the series where the closed form cancels, IEEE 952 C.1.3 above.
  double integral = 0.0;
  if (x <= kSeriesLimit) {
    integral = FlickerIntegralSeries(x);
  } else {
    const double s = std::sin(x), c = std::cos(x);
    integral = std::numbers::ln2 - s * s * s / (2.0 * x * x) * (s + 4.0 * x * c) +
               CosineIntegral(2.0 * x) - CosineIntegral(4.0 * x);
  }
  return 2.0 * B * B / std::numbers::pi * integral;
}

double RateRandomWalkAvar(double K, double tau_s) {
  RequirePositiveTau(tau_s);
  return K * K * tau_s / 3.0;
}

double RateRampAvar(double R, double tau_s) {
  RequirePositiveTau(tau_s);
  return R * R * tau_s * tau_s / 2.0;
}

double GaussMarkovAvar(double sigma, double correlation_time_s, double tau_s) {
  RequirePositiveTau(tau_s);
  Require(correlation_time_s > 0 && std::isfinite(correlation_time_s),
          "Gauss-Markov correlation time", "must be finite and > 0 s");
  const double a = tau_s / correlation_time_s;
  // 2 σ² T_c/τ · bracket(τ/T_c) = (q_c T_c)²/τ · bracket with q_c² = 2σ²/T_c.
  return 2.0 * sigma * sigma / a * GaussMarkovBracket(a);
}

double SinusoidAvar(double amplitude, double frequency_hz, double tau_s) {
  RequirePositiveTau(tau_s);
  Require(frequency_hz > 0 && std::isfinite(frequency_hz), "sinusoid frequency",
          "must be finite and > 0 Hz");
  const double x = std::numbers::pi * frequency_hz * tau_s;
  const double s = std::sin(x);
  const double ratio = s * s / x;
  return amplitude * amplitude * ratio * ratio;
}

double NoiseTermBasis(NoiseTerm term, double tau_s, double shape) {
  switch (term) {
    case NoiseTerm::kQuantization:
      return QuantizationAvar(1.0, tau_s);
    case NoiseTerm::kAngleRandomWalk:
      return AngleRandomWalkAvar(1.0, tau_s);
    case NoiseTerm::kBiasInstability:
      return BiasInstabilityAvar(1.0);
    case NoiseTerm::kRateRandomWalk:
      return RateRandomWalkAvar(1.0, tau_s);
    case NoiseTerm::kRateRamp:
      return RateRampAvar(1.0, tau_s);
    case NoiseTerm::kGaussMarkov:
      return GaussMarkovAvar(1.0, shape, tau_s);
    case NoiseTerm::kSinusoid:
      return SinusoidAvar(1.0, shape, tau_s);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double CosineIntegral(double x) {
  Require(x > 0 && std::isfinite(x), "cosine integral argument", "must be finite and > 0");
  constexpr double kEulerGamma = std::numbers::egamma;
  if (x <= 2.0) {
    // Ci(x) = γ + ln x + Σ_{k≥1} (−x²)^k / (2k (2k)!)   (A&S 5.2.16).
    double power = 1.0;  // (−x²)^k/(2k)!
    double sum = 0.0;
    for (int k = 1; k < 40; ++k) {
      power *= -x * x / ((2.0 * k - 1.0) * (2.0 * k));
      const double term = power / (2.0 * k);
      sum += term;
      if (std::abs(term) < kSeriesTolerance) break;
    }
    return kEulerGamma + std::log(x) + sum;
  }
  // E1(ix) = e^{−ix} · 1/(1 + ix − 1²/(3 + ix − 2²/(5 + ix − …))), modified Lentz; Ci = −Re E1.
  using Complex = std::complex<double>;
  constexpr double kTiny = 1e-300;
  constexpr double kEpsilon = 1e-16;
  Complex b(1.0, x);
  Complex c = 1.0 / kTiny;
  Complex d = 1.0 / b;
  Complex h = d;
  for (int i = 2; i < 1000; ++i) {
    const double a = -static_cast<double>((i - 1) * (i - 1));
    b += 2.0;
    d = 1.0 / (a * d + b);
    c = b + a / c;
    const Complex del = c * d;
    h *= del;
    if (std::abs(del.real() - 1.0) + std::abs(del.imag()) < kEpsilon) break;
  }
  h *= Complex(std::cos(x), -std::sin(x));
  return -h.real();
}

double FlickerApproximationAvar(const FlickerApproximation& flicker, double tau_s) {
  double avar = AngleRandomWalkAvar(flicker.tail_angle_random_walk, tau_s);
  for (const GaussMarkovSpec& c : flicker.components) {
    avar += GaussMarkovAvar(c.sigma, c.correlation_time_s, tau_s);
  }
  return avar;
}

}  // namespace gyrolab::reduction::noise
