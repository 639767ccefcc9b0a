// Noise coefficients (declared in noise_spec.h).
#include "gyrolab/core/noise_spec.h"

#include <cmath>
#include <numbers>
#include <string>

#include "gyrolab/core/contracts.h"

namespace gyrolab {
namespace {

// Ratio of successive correlation times of the flicker approximation: two octaves keep the
// ripple of its Allan-variance floor at ±0.07 % (one octave: < 1e-6, three: ±1.1 %) for half
// the cost of one octave.
constexpr double kFlickerRatio = 4.0;

void RequireFiniteNonNegativeNoiseCoefficient(double value, const std::string& what) {
  Require(std::isfinite(value) && value >= 0, what, "must be finite and >= 0");
}

}  // namespace

void NoiseSpec::Validate() const {
  RequireFiniteNonNegativeNoiseCoefficient(quantization, "NoiseSpec.quantization");
  RequireFiniteNonNegativeNoiseCoefficient(angle_random_walk, "NoiseSpec.angle_random_walk");
  RequireFiniteNonNegativeNoiseCoefficient(bias_instability, "NoiseSpec.bias_instability");
  RequireFiniteNonNegativeNoiseCoefficient(rate_random_walk, "NoiseSpec.rate_random_walk");
  Require(std::isfinite(rate_ramp), "NoiseSpec.rate_ramp", "must be finite");
  for (const GaussMarkovSpec& gm : gauss_markov) {
    RequireFiniteNonNegativeNoiseCoefficient(gm.sigma, "NoiseSpec.gauss_markov.sigma");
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
  RequireFiniteNonNegativeNoiseCoefficient(flicker_min_correlation_time_s,
                                           "NoiseSpec.flicker_min_correlation_time_s");
  RequireFiniteNonNegativeNoiseCoefficient(flicker_max_correlation_time_s,
                                           "NoiseSpec.flicker_max_correlation_time_s");
  if (flicker_min_correlation_time_s > 0 && flicker_max_correlation_time_s > 0) {
    Require(flicker_max_correlation_time_s > flicker_min_correlation_time_s,
            "NoiseSpec.flicker_max_correlation_time_s", "must be > flicker_min_correlation_time_s");
  }
}

FlickerApproximation ApproximateFlicker(double B, double min_correlation_time_s,
                                        double max_correlation_time_s) {
  RequireFiniteNonNegativeNoiseCoefficient(B, "flicker bias instability B");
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

}  // namespace gyrolab
