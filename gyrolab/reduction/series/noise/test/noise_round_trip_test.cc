// Round trips (architecture principle 10): simulate a rate record with known noise
// coefficients, compute its overlapping Allan variance on an octave grid, fit, and recover the
// coefficients within the fit's own uncertainty; model selection keeps exactly the simulated
// terms; the classic slope read-off agrees with the fit within its cruder accuracy.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gyrolab/blocks/noise/rate_noise.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/series/noise/noise_fit.h"
#include "gyrolab/reduction/series/noise/noise_model.h"
#include "gyrolab/reduction/series/noise/test/allan_test_helper.h"

namespace gyrolab::reduction::noise {
namespace {

using blocks::SimulateRateNoise;

namespace u = gyrolab::units;
using testing::OctaveOverlappingAvar;

// A recovered coefficient is within this many of its standard uncertainties of the truth: 3σ,
// two-sided 0.27 % per coefficient for a correct uncertainty.
constexpr double kPullLimit = 3.0;

struct Truth {
  std::string name;
  double value;
};

// Checks the pulls (value − truth)/u of `truth` and that exactly those are significant;
// returns the sum of squared pulls.
double CheckRecovered(const NoiseFitResult& fit, const std::vector<Truth>& truth, int seed) {
  double pull2 = 0.0;
  for (const Truth& t : truth) {
    const NoiseCoefficient& c = fit.at(t.name);
    EXPECT_TRUE(c.significant) << t.name << " seed " << seed;
    const double pull = (c.value - t.value) / c.uncertainty;
    EXPECT_LT(std::abs(pull), kPullLimit) << t.name << " seed " << seed << ": " << c.value << " ± "
                                          << c.uncertainty << " vs " << t.value;
    pull2 += pull * pull;
  }
  for (const NoiseCoefficient& c : fit.coefficients) {
    bool simulated = false;
    for (const Truth& t : truth) simulated |= t.name == c.name;
    if (!simulated) {
      EXPECT_FALSE(c.significant) << c.name << " seed " << seed;
    }
  }
  return pull2;
}

TEST(NoiseRoundTrip, AngleRandomWalkBiasInstabilityAndRateRandomWalkAreRecovered) {
  // A tactical gyro at 10 Hz for 29 h: B = 1 °/h, N = 0.061 °/√h (N line meets the floor at
  // 30 s), K = 2.2 °/h/√h (K line meets it at 1000 s); τ = 0.1 … 13 107 s.
  constexpr std::size_t kSamples = 1 << 20;
  constexpr double kDt = 0.1;
  const double B = (1.0 * u::deg_per_h).si();
  const double N = kBiasInstabilityAdevFactor * B * std::sqrt(30.0);
  const double K = kBiasInstabilityAdevFactor * B * std::sqrt(3.0 / 1000.0);
  NoiseSpec spec;
  spec.angle_random_walk = N;
  spec.bias_instability = B;
  spec.rate_random_walk = K;
  const std::vector<Truth> truth = {
      {"angle_random_walk", N}, {"bias_instability", B}, {"rate_random_walk", K}};
  // The slope read-off's own bias, from the noise-free curve of the same model.
  AllanVarianceCurve exact;
  exact.sample_count = kSamples;
  exact.sample_period_s = kDt;
  const std::vector<ModelTerm> model = {{NoiseTerm::kAngleRandomWalk, N * N, 0},
                                        {NoiseTerm::kBiasInstability, B * B, 0},
                                        {NoiseTerm::kRateRandomWalk, K * K, 0}};
  for (std::size_t m = 1; m <= kSamples / 8; m *= 2) {
    exact.tau_s.push_back(static_cast<double>(m) * kDt);
    exact.avar.push_back(ModelAvar(model, exact.tau_s.back()));
  }
  const SlopeReadOff classic_exact = ReadOffSlopes(exact);
  double pull2 = 0.0;
  constexpr int kSeeds = 4;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const AllanVarianceCurve curve =
        OctaveOverlappingAvar(SimulateRateNoise(spec, kSamples, kDt, seed), kDt);
    const NoiseFitResult fit = FitNoiseModel(curve);
    pull2 += CheckRecovered(fit, truth, seed);
    // The read-off agrees with the fit within its bias on the exact curve plus its scatter,
    // taken as 4 times the fit's relative uncertainty (it uses a few points, the fit all).
    const SlopeReadOff classic = ReadOffSlopes(curve);
    for (const Truth& t : truth) {
      const NoiseCoefficient& f = fit.at(t.name);
      const double bias = std::abs(classic_exact.at(t.name).value / t.value - 1);
      EXPECT_NEAR(classic.at(t.name).value / f.value, 1.0, bias + 4 * f.uncertainty / f.value)
          << t.name << " seed " << seed;
    }
  }
  std::printf("rms pull (N, B, K over %d seeds): %.2f\n", kSeeds, std::sqrt(pull2 / (3 * kSeeds)));
}

TEST(NoiseRoundTrip, QuantizationAngleRandomWalkAndRateRampAreRecovered) {
  // A ring-laser gyro at 100 Hz for 2.9 h: quantum q = 1.5″ with dither (Q = q/√12), ARW
  // 0.033 °/√h, warm-up ramp 10 °/h/h. Q dominates below 0.16 s, R above 100 s.
  constexpr std::size_t kSamples = 1 << 20;
  constexpr double kDt = 0.01;
  const double R = (10.0 * u::deg_per_h / u::hour).si();
  const double N = R * std::sqrt(std::pow(100.0, 3) / 2);
  const double Q = N * std::sqrt(0.16 / 3);
  NoiseSpec spec;
  spec.quantization = Q;
  spec.angle_random_walk = N;
  spec.rate_ramp = R;
  const std::vector<Truth> truth = {
      {"quantization", Q}, {"angle_random_walk", N}, {"rate_ramp", R}};
  double pull2 = 0.0;
  constexpr int kSeeds = 4;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const NoiseFitResult fit =
        FitNoiseModel(OctaveOverlappingAvar(SimulateRateNoise(spec, kSamples, kDt, seed), kDt));
    pull2 += CheckRecovered(fit, truth, seed);
  }
  std::printf("rms pull (Q, N, R over %d seeds): %.2f\n", kSeeds, std::sqrt(pull2 / (3 * kSeeds)));
}

TEST(NoiseRoundTrip, PullsOfAngleAndRateRandomWalkHaveUnitSpread) {
  // 40 records of 65 536 samples with N and K (crossover √3 N/K = 300 s): the rms of the 80
  // pulls is 1 within its sampling spread (±0.08 for 80 independent pulls; N and K pulls of a
  // record are correlated, so ±0.3 is about 3σ).
  constexpr std::size_t kSamples = 1 << 16;
  constexpr double kDt = 1.0;
  constexpr int kSeeds = 40;
  NoiseSpec spec;
  spec.angle_random_walk = 1e-4;
  spec.rate_random_walk = std::sqrt(3.0) * 1e-4 / 300;
  NoiseFitOptions options;
  options.terms = {NoiseTerm::kAngleRandomWalk, NoiseTerm::kRateRandomWalk};
  options.selection = SelectionRule::kNone;
  double pull2_n = 0.0, pull2_k = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const NoiseFitResult fit = FitNoiseModel(
        OctaveOverlappingAvar(SimulateRateNoise(spec, kSamples, kDt, 1000 + seed), kDt), options);
    const NoiseCoefficient& n = fit.at("angle_random_walk");
    const NoiseCoefficient& k = fit.at("rate_random_walk");
    pull2_n += std::pow((n.value - spec.angle_random_walk) / n.uncertainty, 2);
    pull2_k += std::pow((k.value - spec.rate_random_walk) / k.uncertainty, 2);
  }
  const double rms = std::sqrt((pull2_n + pull2_k) / (2 * kSeeds));
  std::printf("rms pull N %.2f, K %.2f, both %.2f\n", std::sqrt(pull2_n / kSeeds),
              std::sqrt(pull2_k / kSeeds), rms);
  EXPECT_NEAR(rms, 1.0, 0.3);
}

TEST(NoiseRoundTrip, GaussMarkovSigmaAndCorrelationTimeAreRecovered) {
  // White rate plus an exponentially correlated rate (σ_m = 5e-5 rad/s, T_c = 30 s) whose hump
  // at 1.89 T_c stands above the white line.
  constexpr std::size_t kSamples = 1 << 18;
  constexpr double kDt = 0.1;
  NoiseSpec spec;
  spec.angle_random_walk = 1e-4;
  spec.gauss_markov = {{5e-5, 30.0}};
  NoiseFitOptions options;
  options.terms = {NoiseTerm::kAngleRandomWalk, NoiseTerm::kGaussMarkov};
  const std::vector<Truth> truth = {
      {"angle_random_walk", 1e-4}, {"markov_sigma", 5e-5}, {"markov_correlation_time", 30.0}};
  for (int seed = 1; seed <= 3; ++seed) {
    const NoiseFitResult fit = FitNoiseModel(
        OctaveOverlappingAvar(SimulateRateNoise(spec, kSamples, kDt, seed), kDt), options);
    CheckRecovered(fit, truth, seed);
  }
}

}  // namespace
}  // namespace gyrolab::reduction::noise
