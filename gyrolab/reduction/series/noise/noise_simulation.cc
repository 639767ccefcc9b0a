// Generators of the inertial noise terms (declared in noise_simulation.h).
#include "gyrolab/reduction/series/noise/noise_simulation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/random.h"
#include "gyrolab/reduction/series/noise/noise_model.h"

namespace gyrolab::reduction::noise {
namespace {

// Below this Δt/T_c the closed form of h(a) cancels and its series is used.
constexpr double kMarkovSeriesLimit = 1.0;
// Series terms are summed until they fall below this fraction of the running sum.
constexpr double kMarkovSeriesTolerance = 1e-17;
// Ratio of successive correlation times of the flicker approximation: two octaves keep the
// ripple of its Allan-variance floor at ±0.07 % (one octave: < 1e-6, three: ±1.1 %) for half
// the cost of one octave.
constexpr double kFlickerRatio = 4.0;

void RequireFiniteNonNegative(double value, const std::string& what) {
  Require(std::isfinite(value) && value >= 0, what, "must be finite and >= 0");
}

void RequireSamplePeriod(double dt_s) {
  Require(std::isfinite(dt_s) && dt_s > 0, "noise simulation sample period",
          "must be finite and > 0 s");
}

// h(a) = a − 2(1 − e^{−a}) + (1 − e^{−2a})/2 = ∫₀^a (1 − e^{−v})² dv.
double IntegratedMarkovH(double a) {
  if (a > kMarkovSeriesLimit) return a + 2.0 * std::expm1(-a) - 0.5 * std::expm1(-2.0 * a);
  // Σ_{n≥3} (−1)^n (2 − 2^{n−1}) aⁿ/n!.
  double power = a * a / 2.0;  // aⁿ/n! at n = 2
  double two_n1 = 2.0;         // 2^{n−1} at n = 2
  double sum = 0.0;
  for (int n = 3; n < 60; ++n) {
    power *= a / n;
    two_n1 *= 2.0;
    const double term = ((n % 2 == 0) ? 1.0 : -1.0) * (2.0 - two_n1) * power;
    sum += term;
    if (std::abs(term) < kMarkovSeriesTolerance * std::abs(sum)) break;
  }
  return sum;
}

}  // namespace

void NoiseSpec::Validate() const {
  RequireFiniteNonNegative(quantization, "NoiseSpec.quantization");
  RequireFiniteNonNegative(angle_random_walk, "NoiseSpec.angle_random_walk");
  RequireFiniteNonNegative(bias_instability, "NoiseSpec.bias_instability");
  RequireFiniteNonNegative(rate_random_walk, "NoiseSpec.rate_random_walk");
  Require(std::isfinite(rate_ramp), "NoiseSpec.rate_ramp", "must be finite");
  for (const GaussMarkovSpec& gm : gauss_markov) {
    RequireFiniteNonNegative(gm.sigma, "NoiseSpec.gauss_markov.sigma");
    Require(std::isfinite(gm.correlation_time_s) && gm.correlation_time_s > 0,
            "NoiseSpec.gauss_markov.correlation_time_s = " + std::to_string(gm.correlation_time_s),
            "must be finite and > 0 s");
  }
  for (const SinusoidSpec& s : sinusoids) {
    Require(std::isfinite(s.amplitude), "NoiseSpec.sinusoids.amplitude", "must be finite");
    Require(std::isfinite(s.phase_rad), "NoiseSpec.sinusoids.phase_rad", "must be finite");
    Require(std::isfinite(s.frequency_hz) && s.frequency_hz > 0,
            "NoiseSpec.sinusoids.frequency_hz = " + std::to_string(s.frequency_hz),
            "must be finite and > 0 Hz");
  }
  RequireFiniteNonNegative(flicker_min_correlation_time_s,
                           "NoiseSpec.flicker_min_correlation_time_s");
  RequireFiniteNonNegative(flicker_max_correlation_time_s,
                           "NoiseSpec.flicker_max_correlation_time_s");
  if (flicker_min_correlation_time_s > 0 && flicker_max_correlation_time_s > 0) {
    Require(flicker_max_correlation_time_s > flicker_min_correlation_time_s,
            "NoiseSpec.flicker_max_correlation_time_s", "must be > flicker_min_correlation_time_s");
  }
}

FlickerApproximation ApproximateFlicker(double B, double min_correlation_time_s,
                                        double max_correlation_time_s) {
  RequireFiniteNonNegative(B, "flicker bias instability B");
  Require(std::isfinite(min_correlation_time_s) && min_correlation_time_s > 0 &&
              std::isfinite(max_correlation_time_s) &&
              max_correlation_time_s > min_correlation_time_s,
          "flicker band [" + std::to_string(min_correlation_time_s) + ", " +
              std::to_string(max_correlation_time_s) + "] s",
          "must satisfy 0 < min < max");
  // One component per factor kRatio from T_min until T_max is reached, each σ² = B² ln r/π.
  const auto count = static_cast<int>(std::ceil(
      std::log(max_correlation_time_s / min_correlation_time_s) / std::log(kFlickerRatio) - 1e-12));
  const double variance = B * B * std::log(kFlickerRatio) / std::numbers::pi;
  FlickerApproximation flicker;
  double t = min_correlation_time_s;
  for (int i = 0; i <= count; ++i, t *= kFlickerRatio) {
    flicker.components.push_back({std::sqrt(variance), t});
  }
  // The left-out components T_min/r, T_min/r², … are white for τ ≫ T: Σ 2σ²T = 2σ²T_min/(r−1).
  flicker.tail_angle_random_walk =
      std::sqrt(2.0 * variance * min_correlation_time_s / (kFlickerRatio - 1.0));
  return flicker;
}

double FlickerApproximationAvar(const FlickerApproximation& flicker, double tau_s) {
  double avar = AngleRandomWalkAvar(flicker.tail_angle_random_walk, tau_s);
  for (const GaussMarkovSpec& c : flicker.components) {
    avar += GaussMarkovAvar(c.sigma, c.correlation_time_s, tau_s);
  }
  return avar;
}

void AddWhiteRate(double N, double dt_s, RandomStream& random, std::span<double> rate) {
  RequireSamplePeriod(dt_s);
  // σ per sample = N/√Δt: the mean of a white rate of intensity N² over Δt.
  const double sigma = N / std::sqrt(dt_s);
  for (double& r : rate) r += sigma * random.Gaussian();
}

void AddRateRandomWalk(double K, double dt_s, RandomStream& random, std::span<double> rate) {
  RequireSamplePeriod(dt_s);
  const double step = K * std::sqrt(dt_s);
  const double kMeanOfIncrement = 0.5;                        // cov(ΔW, mean)/var(ΔW)
  const double kMeanResidual = 1.0 / (2.0 * std::sqrt(3.0));  // √(1/3 − 1/4)
  double omega = 0.0;                                         // ω(t_k)
  for (double& r : rate) {
    const double w = random.Gaussian();
    const double w2 = random.Gaussian();
    // Interval mean of the Wiener path, then its end point.
    r += omega + step * (kMeanOfIncrement * w + kMeanResidual * w2);
    omega += step * w;
  }
}

void AddGaussMarkov(const GaussMarkovSpec& spec, double dt_s, RandomStream& random,
                    std::span<double> rate) {
  RequireSamplePeriod(dt_s);
  Require(spec.correlation_time_s > 0 && std::isfinite(spec.correlation_time_s),
          "Gauss-Markov correlation time", "must be finite and > 0 s");
  const double sigma2 = spec.sigma * spec.sigma;
  const double a = dt_s / spec.correlation_time_s;
  const double phi = std::exp(-a);
  const double one_minus_phi = -std::expm1(-a);
  const double one_minus_phi2 = -std::expm1(-2.0 * a);
  // Covariance of the state innovation u and of the interval-mean innovation v (header).
  const double var_u = sigma2 * one_minus_phi2;
  const double var_v = 2.0 * sigma2 * IntegratedMarkovH(a) / (a * a);
  const double cov_uv = sigma2 * one_minus_phi * one_minus_phi / a;
  // Cholesky factor of [[var_u, cov], [cov, var_v]].
  const double l11 = std::sqrt(var_u);
  const double l21 = l11 > 0 ? cov_uv / l11 : 0.0;
  const double l22 = std::sqrt(std::max(0.0, var_v - l21 * l21));
  const double mean_gain = one_minus_phi / a;  // E[ω̄_k | x_k] = x_k (1 − φ)/a
  double x = spec.sigma * random.Gaussian();   // stationary start
  for (double& r : rate) {
    const double w = random.Gaussian();
    const double w2 = random.Gaussian();
    r += mean_gain * x + l21 * w + l22 * w2;
    x = phi * x + l11 * w;
  }
}

void AddFlicker(const FlickerApproximation& flicker, double dt_s, RandomStream& random,
                std::span<double> rate) {
  AddWhiteRate(flicker.tail_angle_random_walk, dt_s, random, rate);
  for (const GaussMarkovSpec& c : flicker.components) AddGaussMarkov(c, dt_s, random, rate);
}

void AddRateRamp(double R, double dt_s, std::span<double> rate) {
  RequireSamplePeriod(dt_s);
  for (std::size_t k = 0; k < rate.size(); ++k) {
    rate[k] += R * (static_cast<double>(k) + 0.5) * dt_s;
  }
}

void AddSinusoid(const SinusoidSpec& spec, double dt_s, std::span<double> rate) {
  RequireSamplePeriod(dt_s);
  const double x = std::numbers::pi * spec.frequency_hz * dt_s;
  // Interval mean of Ω0 sin(2π f0 t + φ): the mid-interval value times sin x / x.
  const double gain = spec.amplitude * std::sin(x) / x;
  const double omega = 2.0 * std::numbers::pi * spec.frequency_hz;
  for (std::size_t k = 0; k < rate.size(); ++k) {
    const double t_mid = (static_cast<double>(k) + 0.5) * dt_s;
    rate[k] += gain * std::sin(omega * t_mid + spec.phase_rad);
  }
}

void QuantizeAngle(double Q, bool dither, double dt_s, RandomStream& random,
                   std::span<double> rate) {
  RequireSamplePeriod(dt_s);
  RequireFiniteNonNegative(Q, "quantization coefficient Q");
  if (Q == 0) return;
  const long double q = std::sqrt(12.0L) * static_cast<long double>(Q);
  // Without dither a fixed random phase of the rounding grid, with dither a new one per sample.
  const long double grid_phase = dither ? 0.0L : q * static_cast<long double>(random.Uniform());
  auto quantized = [&](long double theta) {
    const long double d = dither ? q * (static_cast<long double>(random.Uniform()) - 0.5L) : 0.0L;
    return q * std::round((theta + d + grid_phase) / q) - d - grid_phase;
  };
  long double theta = 0.0L;  // θ_k, the true cumulative angle
  long double previous = quantized(theta);
  for (double& r : rate) {
    theta += static_cast<long double>(r) * static_cast<long double>(dt_s);
    const long double current = quantized(theta);
    r = static_cast<double>((current - previous) / static_cast<long double>(dt_s));
    previous = current;
  }
}

std::vector<double> SimulateRateNoise(const NoiseSpec& spec, std::size_t n, double dt_s,
                                      std::uint64_t seed) {
  spec.Validate();
  RequireSamplePeriod(dt_s);
  Require(n > 0, "noise simulation sample count", "must be > 0");
  std::vector<double> rate(n, 0.0);
  // Each term from its own stream, so that terms do not change each other's samples.
  if (spec.angle_random_walk > 0) {
    RandomStream random(seed, "noise/angle_random_walk");
    AddWhiteRate(spec.angle_random_walk, dt_s, random, rate);
  }
  if (spec.bias_instability > 0) {
    const double t_min =
        spec.flicker_min_correlation_time_s > 0 ? spec.flicker_min_correlation_time_s : dt_s / 16.0;
    const double t_max = spec.flicker_max_correlation_time_s > 0
                             ? spec.flicker_max_correlation_time_s
                             : 4.0 * static_cast<double>(n) * dt_s;
    RandomStream random(seed, "noise/bias_instability");
    AddFlicker(ApproximateFlicker(spec.bias_instability, t_min, std::max(t_max, 2.0 * t_min)), dt_s,
               random, rate);
  }
  if (spec.rate_random_walk > 0) {
    RandomStream random(seed, "noise/rate_random_walk");
    AddRateRandomWalk(spec.rate_random_walk, dt_s, random, rate);
  }
  if (spec.rate_ramp != 0) AddRateRamp(spec.rate_ramp, dt_s, rate);
  for (std::size_t i = 0; i < spec.gauss_markov.size(); ++i) {
    RandomStream random(seed, "noise/gauss_markov/" + std::to_string(i));
    AddGaussMarkov(spec.gauss_markov[i], dt_s, random, rate);
  }
  for (const SinusoidSpec& s : spec.sinusoids) AddSinusoid(s, dt_s, rate);
  if (spec.quantization > 0) {
    RandomStream random(seed, "noise/quantization");
    QuantizeAngle(spec.quantization, spec.quantization_dither, dt_s, random, rate);
  }
  return rate;
}

}  // namespace gyrolab::reduction::noise
