// The stated uncertainty of a fitted sinusoid amplitude against its Monte Carlo scatter:
// records of white rate noise plus a sinusoid that dominates the Allan variance near its hump
// (τ ≈ 0.371/f0), one phase per seed, fitted with the frequency known. With R records the
// scatter about the sample mean gives (R − 1) s²/σ² ~ χ²_{R−1} when the stated σ is right.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <boost/math/distributions/chi_squared.hpp>

#include "gyrolab/blocks/noise/rate_noise.h"
#include "gyrolab/reduction/series/noise/noise_fit.h"
#include "gyrolab/reduction/series/noise/noise_model.h"
#include "gyrolab/reduction/series/noise/test/allan_test_helper.h"

namespace gyrolab::reduction::noise {
namespace {

using blocks::SimulateRateNoise;

using testing::OctaveOverlappingAvar;

TEST(NoiseSinusoidUncertainty, StatedAmplitudeSigmaMatchesTheScatterOverSeeds) {
  // 65 536 samples at 10 Hz (1.8 h); N = 1e-4 rad/s·√s, Ω0 = 1e-3 rad/s at f0 = 0.05 Hz: at
  // the hump (τ ≈ 7.4 s) the sinusoid's σ² is ~400 times the white noise's.
  constexpr std::size_t kSamples = 1 << 16;
  constexpr double kDt = 0.1;
  constexpr int kSeeds = 40;
  const double amplitude = 1e-3, f0 = 0.05;
  NoiseFitOptions options;
  options.terms = {NoiseTerm::kAngleRandomWalk, NoiseTerm::kSinusoid};
  options.selection = SelectionRule::kNone;
  options.sinusoid_frequency_hz = f0;
  double sum = 0.0, sum_sq = 0.0, stated_sq = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    NoiseSpec spec;
    spec.angle_random_walk = 1e-4;
    spec.sinusoids = {{amplitude, f0, 2.0 * std::numbers::pi * seed / kSeeds}};
    const NoiseFitResult fit = FitNoiseModel(
        OctaveOverlappingAvar(SimulateRateNoise(spec, kSamples, kDt, 500 + seed), kDt), options);
    const NoiseCoefficient& a = fit.at("sinusoid_amplitude");
    ASSERT_TRUE(std::isfinite(a.uncertainty)) << seed;
    sum += a.value;
    sum_sq += a.value * a.value;
    stated_sq += a.uncertainty * a.uncertainty;
  }
  const double mean = sum / kSeeds;
  const double scatter_sq = (sum_sq - kSeeds * mean * mean) / (kSeeds - 1);
  const double stated_rms = std::sqrt(stated_sq / kSeeds);
  const double ratio = scatter_sq / (stated_sq / kSeeds);
  // Two-sided 99.8 % bounds of χ²_{R−1}/(R − 1): [0.46, 1.85] for R = 40.
  const boost::math::chi_squared_distribution<double> chi2(kSeeds - 1.0);
  const double low = boost::math::quantile(chi2, 0.001) / (kSeeds - 1.0);
  const double high = boost::math::quantile(chi2, 0.999) / (kSeeds - 1.0);
  std::printf(
      "  amplitude: mean %.6g (truth %.6g), scatter %.3g, stated rms σ %.3g, "
      "s²/σ² = %.2f in [%.2f, %.2f]\n",
      mean, amplitude, std::sqrt(scatter_sq), stated_rms, ratio, low, high);
  EXPECT_GT(ratio, low);
  EXPECT_LT(ratio, high);
  // Unbiased within 4 standard errors of the mean of R records.
  EXPECT_NEAR(mean, amplitude, 4.0 * std::sqrt(scatter_sq / kSeeds));
}

}  // namespace
}  // namespace gyrolab::reduction::noise
