// Generators of the inertial noise terms (declared in rate_noise.h).
#include "gyrolab/blocks/noise/rate_noise.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "gyrolab/blocks/noise/gauss_markov.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/random.h"

namespace gyrolab::blocks {
namespace {

void RequireFiniteNonNegativeRateNoise(double value, const std::string& what) {
  Require(std::isfinite(value) && value >= 0, what, "must be finite and >= 0");
}

void RequireRateNoiseSamplePeriod(double dt_s) {
  Require(std::isfinite(dt_s) && dt_s > 0, "noise simulation sample period",
          "must be finite and > 0 s");
}

}  // namespace

void AddWhiteRate(double N, double dt_s, RandomStream& random, std::span<double> rate) {
  RequireRateNoiseSamplePeriod(dt_s);
  // σ per sample = N/√Δt: the mean of a white rate of intensity N² over Δt.
  const double sigma = N / std::sqrt(dt_s);
  for (double& r : rate) r += sigma * random.Gaussian();
}

void AddRateRandomWalk(double K, double dt_s, RandomStream& random, std::span<double> rate) {
  RequireRateNoiseSamplePeriod(dt_s);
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
  RequireRateNoiseSamplePeriod(dt_s);
  const GaussMarkovMeanStep step =
      DiscretiseGaussMarkovWithMean(spec.sigma, spec.correlation_time_s, dt_s);
  double x = spec.sigma * random.Gaussian();  // stationary start
  for (double& r : rate) {
    const double w = random.Gaussian();
    const double w2 = random.Gaussian();
    r += step.mean_gain * x + step.l21 * w + step.l22 * w2;
    x = step.phi * x + step.l11 * w;
  }
}

void AddFlicker(const FlickerApproximation& flicker, double dt_s, RandomStream& random,
                std::span<double> rate) {
  AddWhiteRate(flicker.tail_angle_random_walk, dt_s, random, rate);
  for (const GaussMarkovSpec& c : flicker.components) AddGaussMarkov(c, dt_s, random, rate);
}

void AddRateRamp(double R, double dt_s, std::span<double> rate) {
  RequireRateNoiseSamplePeriod(dt_s);
  for (std::size_t k = 0; k < rate.size(); ++k) {
    rate[k] += R * (static_cast<double>(k) + 0.5) * dt_s;
  }
}

void AddSinusoid(const SinusoidSpec& spec, double dt_s, std::span<double> rate) {
  RequireRateNoiseSamplePeriod(dt_s);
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
  RequireRateNoiseSamplePeriod(dt_s);
  RequireFiniteNonNegativeRateNoise(Q, "quantization coefficient Q");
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
  RequireRateNoiseSamplePeriod(dt_s);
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

}  // namespace gyrolab::blocks
