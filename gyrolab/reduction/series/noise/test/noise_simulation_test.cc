// Tests of the noise generators (blocks/noise/rate_noise.h): each term's simulated Allan variance
// is its closed form at every octave, the flicker approximation sits on the bias-instability floor,
// quantization rounds the angle, and records are reproducible.
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gyrolab/blocks/noise/rate_noise.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/random.h"
#include "gyrolab/reduction/series/noise/noise_fit.h"
#include "gyrolab/reduction/series/noise/noise_model.h"
#include "gyrolab/reduction/series/noise/test/allan_test_helper.h"

namespace gyrolab::reduction::noise {
namespace {

using blocks::SimulateRateNoise;

using testing::OctaveOverlappingAvar;

TEST(NoiseSimulation, FlickerApproximationFloorIsTheBiasInstability) {
  const double B = 2.0, t_min = 1.0, t_max = std::pow(4.0, 12);
  const FlickerApproximation flicker = ApproximateFlicker(B, t_min, t_max);
  // Components two octaves apart from T_min to T_max, each σ² = B² ln 4/π.
  ASSERT_EQ(flicker.components.size(), 13u);
  EXPECT_DOUBLE_EQ(flicker.components.back().correlation_time_s, t_max);
  EXPECT_NEAR(flicker.components[3].sigma, B * std::sqrt(std::log(4.0) / std::numbers::pi), 1e-15);
  // The left-out components below T_min as white noise: N_tail² = 2σ² T_min/3.
  EXPECT_NEAR(flicker.tail_angle_random_walk,
              std::sqrt(2 * B * B * std::log(4.0) / std::numbers::pi * t_min / 3), 1e-15);
  const double floor = BiasInstabilityAvar(B);
  // The band of the header: ±0.4 % for 8 T_min ≤ τ ≤ T_max/64, ripple ±0.07 % in its middle
  // (16 T_min … T_max/1024); the values are smooth, so a 1.02 step finds the extremes.
  for (double tau = 8 * t_min; tau <= t_max / 64; tau *= 1.02) {
    EXPECT_NEAR(FlickerApproximationAvar(flicker, tau) / floor, 1.0, 4e-3) << tau;
  }
  for (double tau = 16 * t_min; tau <= t_max / 1024; tau *= 1.02) {
    EXPECT_NEAR(FlickerApproximationAvar(flicker, tau) / floor, 1.0, 7e-4) << tau;
  }
  // The defaults of NoiseSpec (T_min = Δt/16, T_max = 4nΔt): ±0.4 % from Δt to nΔt/16.
  const double dt = 0.1, n = 1 << 20;
  const FlickerApproximation defaults = ApproximateFlicker(B, dt / 16, 4 * n * dt);
  for (double tau = dt; tau <= n * dt / 16; tau *= 1.02) {
    EXPECT_NEAR(FlickerApproximationAvar(defaults, tau) / floor, 1.0, 4e-3) << tau;
  }
  EXPECT_THROW(ApproximateFlicker(B, 2.0, 1.0), ParameterError);
}

struct GeneratorCase {
  std::string name;
  NoiseSpec spec;
  std::vector<ModelTerm> model;                 // for the estimate covariance
  std::function<double(double)> expected_avar;  // the closed form, τ in s
};

TEST(NoiseSimulation, EachGeneratorHasItsClosedFormAllanVarianceAtEveryOctave) {
  constexpr std::size_t kSamples = 1 << 16;
  constexpr double kDt = 0.5;
  constexpr int kSeeds = 6;
  std::vector<GeneratorCase> cases;
  {
    GeneratorCase c{"white rate", {}, {{NoiseTerm::kAngleRandomWalk, 1.0, 0}}, nullptr};
    c.spec.angle_random_walk = 1.0;
    c.expected_avar = [](double tau) { return AngleRandomWalkAvar(1.0, tau); };
    cases.push_back(c);
  }
  {
    GeneratorCase c{"rate random walk", {}, {{NoiseTerm::kRateRandomWalk, 0.01, 0}}, nullptr};
    c.spec.rate_random_walk = 0.1;
    c.expected_avar = [](double tau) { return RateRandomWalkAvar(0.1, tau); };
    cases.push_back(c);
  }
  {
    GeneratorCase c{"Gauss-Markov", {}, {{NoiseTerm::kGaussMarkov, 1.0, 20.0}}, nullptr};
    c.spec.gauss_markov = {{1.0, 20.0}};
    c.expected_avar = [](double tau) { return GaussMarkovAvar(1.0, 20.0, tau); };
    cases.push_back(c);
  }
  {
    GeneratorCase c{"flicker", {}, {{NoiseTerm::kBiasInstability, 1.0, 0}}, nullptr};
    c.spec.bias_instability = 1.0;
    const FlickerApproximation flicker = ApproximateFlicker(1.0, kDt / 16, 4 * kSamples * kDt);
    c.expected_avar = [flicker](double tau) { return FlickerApproximationAvar(flicker, tau); };
    cases.push_back(c);
  }
  {
    // Dithered quantization alone (no other motion of the angle).
    GeneratorCase c{"quantization, dither", {}, {{NoiseTerm::kQuantization, 0.25, 0}}, nullptr};
    c.spec.quantization = 0.5;
    c.expected_avar = [](double tau) { return QuantizationAvar(0.5, tau); };
    cases.push_back(c);
  }
  {
    // Plain rounding, the angle moved by a white rate with N√Δt = 2q per sample: the rounding
    // errors are then uniform and independent to ~2e-9 (the Gaussian's fractional part).
    GeneratorCase c{"quantization, rounding only",
                    {},
                    {{NoiseTerm::kQuantization, 0.01, 0}, {NoiseTerm::kAngleRandomWalk, 0.24, 0}},
                    nullptr};
    c.spec.quantization = 0.1;
    c.spec.quantization_dither = false;
    c.spec.angle_random_walk = 2 * std::sqrt(12.0) * 0.1 / std::sqrt(kDt);
    const double N = c.spec.angle_random_walk;
    c.model[1].c = N * N;
    c.expected_avar = [N](double tau) {
      return QuantizationAvar(0.1, tau) + AngleRandomWalkAvar(N, tau);
    };
    cases.push_back(c);
  }
  for (const GeneratorCase& c : cases) {
    // Mean of the estimates over the seeds at each octave m ≤ n/16.
    std::vector<double> mean;
    std::vector<double> tau;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      const AllanVarianceCurve curve =
          OctaveOverlappingAvar(SimulateRateNoise(c.spec, kSamples, kDt, seed), kDt, 16);
      if (mean.empty()) {
        mean.assign(curve.avar.size(), 0.0);
        tau = curve.tau_s;
      }
      for (std::size_t i = 0; i < mean.size(); ++i) mean[i] += curve.avar[i] / kSeeds;
    }
    // Each point within 4.5 standard errors of the mean (σ from the exact Gaussian covariance
    // of the estimates; 4.5σ keeps the family-wise false-alarm rate over ~70 points below 1e-3).
    const Eigen::MatrixXd cov = AvarEstimateCovariance(c.model, tau, kSamples, kDt);
    for (std::size_t i = 0; i < mean.size(); ++i) {
      const double expected = c.expected_avar(tau[i]);
      const double se =
          std::sqrt(cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) / kSeeds);
      EXPECT_NEAR(mean[i], expected, 4.5 * se) << c.name << " at τ = " << tau[i] << " s";
    }
  }
}

TEST(NoiseSimulation, RampAndSinusoidAreDeterministicClosedForms) {
  constexpr std::size_t kSamples = 1 << 16;
  constexpr double kDt = 0.5;
  NoiseSpec ramp;
  ramp.rate_ramp = 1e-3;
  const AllanVarianceCurve r =
      OctaveOverlappingAvar(SimulateRateNoise(ramp, kSamples, kDt, 1), kDt);
  // Every second difference of θ = R t²/2 is R τ²: exact up to the long-double sum (~1e-12).
  for (std::size_t i = 0; i < r.tau_s.size(); ++i) {
    EXPECT_NEAR(r.avar[i] / RateRampAvar(1e-3, r.tau_s[i]), 1.0, 1e-9) << r.tau_s[i];
  }
  // A sinusoid's time average over the record replaces the phase average: the estimate is
  // Ω0² (sin²x/x)² (1 + ⟨cos(4π f0 t + 2φ)⟩) over the L = T − 2τ ≥ 3T/4 of cluster positions,
  // and |⟨cos⟩| ≤ 2/(4π f0 L) = 6.5e-4 here (T = 32768 s, f0 = 0.01 Hz): relative to the model,
  // also at its zeros.
  NoiseSpec sine;
  sine.sinusoids = {{2.0, 0.01, 0.3}};
  const AllanVarianceCurve s =
      OctaveOverlappingAvar(SimulateRateNoise(sine, kSamples, kDt, 1), kDt);
  for (std::size_t i = 0; i < s.tau_s.size(); ++i) {
    const double model = SinusoidAvar(2.0, 0.01, s.tau_s[i]);
    EXPECT_NEAR(s.avar[i], model, 6.5e-4 * model + 1e-15) << s.tau_s[i];
  }
}

TEST(NoiseSimulation, QuantizedAngleIsAWholeNumberOfQuantaAndItsErrorIsUniform) {
  constexpr std::size_t kSamples = 1 << 16;
  constexpr double kDt = 0.01;
  const double Q = 1e-6, q = std::sqrt(12.0) * Q;
  NoiseSpec spec;
  spec.angle_random_walk = 3e-5;
  spec.quantization = Q;
  spec.quantization_dither = false;
  const std::vector<double> rate = SimulateRateNoise(spec, kSamples, kDt, 3);
  // Without dither the output angle moves by whole quanta: Σ ω̂ Δt / q is an integer (to the
  // rounding of 6e4 sums of ~1e-7 rad, ≪ 1e-6 of a quantum).
  long double angle = 0.0L;
  for (double w : rate) {
    angle += static_cast<long double>(w) * kDt;
    const double quanta = static_cast<double>(angle / q);
    ASSERT_NEAR(quanta, std::round(quanta), 1e-6);
  }
  // With dither the angle error θ̂ − θ is uniform on [−q/2, q/2): mean 0 and variance q²/12,
  // within 4 standard errors (var of a uniform's sample variance: (9/5 − 1) σ⁴/n).
  spec.quantization_dither = true;
  NoiseSpec truth = spec;
  truth.quantization = 0;
  const std::vector<double> quantized = SimulateRateNoise(spec, kSamples, kDt, 3);
  const std::vector<double> exact = SimulateRateNoise(truth, kSamples, kDt, 3);
  long double error = 0.0L;
  double sum = 0.0, sum2 = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < kSamples; ++k) {
    error += static_cast<long double>(quantized[k] - exact[k]) * kDt;
    const double e = static_cast<double>(error);
    sum += e;
    sum2 += e * e;
    largest = std::max(largest, std::abs(e));
  }
  const double n = static_cast<double>(kSamples);
  // The accumulated difference is e_k − e_0 (θ̂_0 = e_0): |·| ≤ q, and its spread over k is
  // that of e_k, q²/12 (the constant e_0 does not change a sample variance).
  EXPECT_LE(largest, q * (1 + 1e-9));
  const double variance = sum2 / n - (sum / n) * (sum / n);
  EXPECT_NEAR(variance / (q * q / 12), 1.0, 4 * std::sqrt(0.8 / n));
}

TEST(NoiseSimulation, SamplesAreNOverRootDtAndReproducibleTermByTerm) {
  constexpr std::size_t kSamples = 1 << 18;
  constexpr double kDt = 0.01;
  NoiseSpec white;
  white.angle_random_walk = 2e-4;
  const std::vector<double> a = SimulateRateNoise(white, kSamples, kDt, 7);
  // σ per sample = N/√Δt, i.e. the two-sided PSD N² integrated over ±f_s/2 (4 standard errors
  // of a sample variance, √(2/n)).
  double sum2 = 0.0;
  for (double w : a) sum2 += w * w;
  EXPECT_NEAR(sum2 / kSamples / (2e-4 * 2e-4 / kDt), 1.0, 4 * std::sqrt(2.0 / kSamples));
  // The same seed gives the same record.
  EXPECT_EQ(a, SimulateRateNoise(white, kSamples, kDt, 7));
  EXPECT_NE(a, SimulateRateNoise(white, kSamples, kDt, 8));
  // Each term has its own stream: adding a rate random walk leaves the white samples alone.
  NoiseSpec walk;
  walk.rate_random_walk = 1e-6;
  NoiseSpec both = white;
  both.rate_random_walk = walk.rate_random_walk;
  const std::vector<double> b = SimulateRateNoise(walk, kSamples, kDt, 7);
  const std::vector<double> ab = SimulateRateNoise(both, kSamples, kDt, 7);
  for (std::size_t k = 0; k < kSamples; k += 997) {
    EXPECT_NEAR(ab[k], a[k] + b[k], 1e-15 * (std::abs(a[k]) + std::abs(b[k]))) << k;
  }
}

TEST(NoiseSimulation, InvalidSpecsAreRejectedNamingTheField) {
  NoiseSpec spec;
  spec.angle_random_walk = -1;
  EXPECT_THROW(spec.Validate(), ParameterError);
  spec = {};
  spec.gauss_markov = {{1.0, 0.0}};
  EXPECT_THROW(SimulateRateNoise(spec, 10, 1.0, 1), ParameterError);
  spec = {};
  spec.flicker_min_correlation_time_s = 10;
  spec.flicker_max_correlation_time_s = 1;
  try {
    spec.Validate();
    FAIL() << "no throw";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("flicker_max_correlation_time_s"), std::string::npos);
  }
  EXPECT_THROW(SimulateRateNoise(NoiseSpec{}, 0, 1.0, 1), ParameterError);
  EXPECT_THROW(SimulateRateNoise(NoiseSpec{}, 10, 0.0, 1), ParameterError);
}

}  // namespace
}  // namespace gyrolab::reduction::noise
