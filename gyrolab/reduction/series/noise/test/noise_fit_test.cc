// Tests of the noise-model fit (noise_fit.h): exact curves, the edf and estimate covariance of
// the overlapping Allan variance against Monte Carlo, the IRLS bias removal, model selection,
// the slope read-off and the engineering-unit figures.
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gyrolab/blocks/noise/rate_noise.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/series/noise/noise_fit.h"
#include "gyrolab/reduction/series/noise/noise_model.h"
#include "gyrolab/reduction/series/noise/test/allan_test_helper.h"

namespace gyrolab::reduction::noise {
namespace {

using blocks::SimulateRateNoise;

namespace u = gyrolab::units;
using testing::OctaveOverlappingAvar;

// An exact model curve on the octave grid of n samples at dt (m = 1 … n/8).
AllanVarianceCurve ExactCurve(const std::vector<ModelTerm>& model, std::size_t n, double dt) {
  AllanVarianceCurve curve;
  curve.sample_count = n;
  curve.sample_period_s = dt;
  for (std::size_t m = 1; m <= n / 8; m *= 2) {
    const double tau = static_cast<double>(m) * dt;
    curve.tau_s.push_back(tau);
    curve.avar.push_back(ModelAvar(model, tau));
  }
  return curve;
}

// Noise-free data give the model back: the only errors are the linear algebra (~1e-12 of the
// scaled problem) and, for the shapes, the golden-section bracket (1e-10 in ln s).
constexpr double kExactRel = 1e-6;

TEST(NoiseFit, ExactPowerLawCurveRecoversEveryCoefficient) {
  // Each term dominates a region of τ = 0.01 … 1310 s: Q below 0.05 s, N to 1 s, B to 100 s,
  // K to 1000 s, R beyond (crossovers 3Q²/N², N²/(0.441B²), 3·0.441B²/K², 2K²/(3R²)).
  const double B = 1e-5;
  const double N = B * std::sqrt(kBiasInstabilityAvarFactor * 1.0);
  const double Q = N * std::sqrt(0.05 / 3);
  const double K = B * std::sqrt(3 * kBiasInstabilityAvarFactor / 100);
  const double R = K * std::sqrt(2.0 / (3 * 1000));
  const std::vector<ModelTerm> truth = {{NoiseTerm::kQuantization, Q * Q, 0},
                                        {NoiseTerm::kAngleRandomWalk, N * N, 0},
                                        {NoiseTerm::kBiasInstability, B * B, 0},
                                        {NoiseTerm::kRateRandomWalk, K * K, 0},
                                        {NoiseTerm::kRateRamp, R * R, 0}};
  NoiseFitOptions options;
  options.selection = SelectionRule::kNone;
  const NoiseFitResult fit = FitNoiseModel(ExactCurve(truth, 1 << 20, 0.01), options);
  EXPECT_NEAR(fit.at("quantization").value / Q, 1, kExactRel);
  EXPECT_NEAR(fit.at("angle_random_walk").value / N, 1, kExactRel);
  EXPECT_NEAR(fit.at("bias_instability").value / B, 1, kExactRel);
  EXPECT_NEAR(fit.at("rate_random_walk").value / K, 1, kExactRel);
  EXPECT_NEAR(fit.at("rate_ramp").value / R, 1, kExactRel);
  EXPECT_NEAR(fit.chi2, 0, 1e-12);
  EXPECT_TRUE(fit.correlated_uncertainty);
  // The model-based uncertainties of this record (n = 2^20): Q, N, B to ≲ 1 %, K to 13 %;
  // R dominates only the last octave (u(R)/R ≈ 0.5), so z = c/u(c) ≈ 1 and it is not
  // significant: the exact curve does not make a short record long.
  for (const std::string name : {"quantization", "angle_random_walk", "bias_instability"}) {
    EXPECT_LT(fit.at(name).uncertainty / fit.at(name).value, 0.02) << name;
    EXPECT_TRUE(fit.at(name).significant) << name;
  }
  EXPECT_LT(fit.at("rate_random_walk").uncertainty / K, 0.15);
  EXPECT_TRUE(fit.at("rate_random_walk").significant);
  EXPECT_GT(fit.at("rate_ramp").uncertainty / R, 0.3);
  EXPECT_FALSE(fit.at("rate_ramp").significant);
}

TEST(NoiseFit, ExactCurveWithMarkovAndSinusoidRecoversTheirShapes) {
  // White rate plus a Gauss-Markov hump at 1.89 T_c ≈ 9.5 s and a sinusoid hump at
  // 0.371/f0 ≈ 1.9 s, both found by the shape search.
  const double N = 1e-4, sigma = 2e-4, T = 5.0, amplitude = 1e-3, f0 = 0.2;
  const std::vector<ModelTerm> truth = {{NoiseTerm::kAngleRandomWalk, N * N, 0},
                                        {NoiseTerm::kGaussMarkov, sigma * sigma, T},
                                        {NoiseTerm::kSinusoid, amplitude * amplitude, f0}};
  NoiseFitOptions options;
  options.terms = {NoiseTerm::kAngleRandomWalk, NoiseTerm::kGaussMarkov, NoiseTerm::kSinusoid};
  options.selection = SelectionRule::kNone;
  const NoiseFitResult fit = FitNoiseModel(ExactCurve(truth, 1 << 20, 0.01), options);
  EXPECT_NEAR(fit.at("angle_random_walk").value / N, 1, kExactRel);
  EXPECT_NEAR(fit.at("markov_sigma").value / sigma, 1, kExactRel);
  EXPECT_NEAR(fit.at("markov_correlation_time").value / T, 1, kExactRel);
  EXPECT_NEAR(fit.at("sinusoid_amplitude").value / amplitude, 1, kExactRel);
  EXPECT_NEAR(fit.at("sinusoid_frequency").value / f0, 1, kExactRel);
  EXPECT_TRUE(std::isfinite(fit.at("markov_correlation_time").uncertainty));
  ASSERT_EQ(fit.parameter_names.size(), 5u);
  EXPECT_EQ(fit.parameter_names[3], "markov_correlation_time");
}

TEST(NoiseFit, DefaultEdfFormulasAgreeWithTheExactGaussianEdf) {
  // SP 1065 Table 5 against ν = 2σ⁴/var from the exact estimate covariance: white FM agrees to
  // 2e-5 at m = 1 (exact: M²/(1.5M − 0.5), M = N − 2, from the MA(1) second differences) and
  // within 2 % up to m = n/8; the flicker and random-walk FM approximations are within 13 %
  // (they are fits to simulations, Howe, Allan & Barnes 1981).
  const std::size_t n = 1 << 15;
  const double dt = 1.0;
  struct Case {
    PowerLawNoise noise;
    NoiseTerm term;
    double tolerance;
  };
  for (const Case& c : {Case{PowerLawNoise::kWhiteFm, NoiseTerm::kAngleRandomWalk, 0.02},
                        Case{PowerLawNoise::kFlickerFm, NoiseTerm::kBiasInstability, 0.13},
                        Case{PowerLawNoise::kRandomWalkFm, NoiseTerm::kRateRandomWalk, 0.13}}) {
    const std::vector<ModelTerm> model = {{c.term, 1.0, 0}};
    std::vector<double> tau;
    for (double m = 1; m <= n / 8; m *= 2) tau.push_back(m * dt);
    const Eigen::MatrixXd cov = AvarEstimateCovariance(model, tau, n, dt);
    for (std::size_t i = 0; i < tau.size(); ++i) {
      const double mu = ModelAvar(model, tau[i]);
      const double exact =
          2 * mu * mu / cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
      EXPECT_NEAR(OverlappingAvarEdf(c.noise, n, tau[i] / dt) / exact, 1.0, c.tolerance)
          << NoiseTermKey(c.term) << " m = " << tau[i];
      // A one-term model's default edf is its type's formula.
      EXPECT_NEAR(DefaultEdf(model, n, dt, tau[i]), OverlappingAvarEdf(c.noise, n, tau[i] / dt),
                  1e-9 * exact);
    }
  }
  EXPECT_NEAR(
      OverlappingAvarEdf(PowerLawNoise::kWhiteFm, n, 1),
      2 * 1.0 /
          AvarEstimateCovariance(std::vector<ModelTerm>{{NoiseTerm::kAngleRandomWalk, 1.0, 0}},
                                 std::vector<double>{1.0}, n, 1.0)(0, 0),
      2e-5 * n);
  EXPECT_THROW(OverlappingAvarEdf(PowerLawNoise::kWhiteFm, 10, 6), ParameterError);
}

TEST(NoiseFit, EstimateCovarianceMatchesMonteCarlo) {
  // A mixture with every compact term (white angle with uniform errors, white rate, rate random
  // walk, ramp): the variance of each octave estimate and the covariance of neighbours over
  // 300 records of 4096 samples.
  constexpr std::size_t kSamples = 4096;
  constexpr int kRecords = 300;
  constexpr double kDt = 1.0;
  NoiseSpec spec;
  spec.quantization = 0.3;
  spec.angle_random_walk = 1.0;
  spec.rate_random_walk = 0.02;
  spec.rate_ramp = 2e-4;
  const std::vector<ModelTerm> model = {{NoiseTerm::kQuantization, 0.09, 0},
                                        {NoiseTerm::kAngleRandomWalk, 1.0, 0},
                                        {NoiseTerm::kRateRandomWalk, 4e-4, 0},
                                        {NoiseTerm::kRateRamp, 4e-8, 0}};
  std::vector<std::vector<double>> estimates;
  std::vector<double> tau;
  for (int k = 0; k < kRecords; ++k) {
    const AllanVarianceCurve c =
        OctaveOverlappingAvar(SimulateRateNoise(spec, kSamples, kDt, 100 + k), kDt);
    estimates.push_back(c.avar);
    tau = c.tau_s;
  }
  const std::size_t points = tau.size();
  std::vector<double> mean(points, 0.0);
  for (const auto& e : estimates) {
    for (std::size_t i = 0; i < points; ++i) mean[i] += e[i] / kRecords;
  }
  auto sample_cov = [&](std::size_t i, std::size_t j) {
    double s = 0.0;
    for (const auto& e : estimates) s += (e[i] - mean[i]) * (e[j] - mean[j]);
    return s / (kRecords - 1);
  };
  const Eigen::MatrixXd cov = AvarEstimateCovariance(model, tau, kSamples, kDt);
  for (std::size_t i = 0; i < points; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    const double model_var = cov(ii, ii);
    const double mu = ModelAvar(model, tau[i]);
    const double edf = 2 * mu * mu / model_var;
    // Sample variance of a scaled χ²_ν: relative standard error √((2 + 12/ν)/records); 4σ.
    EXPECT_NEAR(sample_cov(i, i) / model_var, 1.0, 4 * std::sqrt((2 + 12 / edf) / kRecords))
        << "τ = " << tau[i];
    if (i + 1 < points) {
      const auto jj = static_cast<Eigen::Index>(i + 1);
      const double model_rho = cov(ii, jj) / std::sqrt(cov(ii, ii) * cov(jj, jj));
      const double rho =
          sample_cov(i, i + 1) / std::sqrt(sample_cov(i, i) * sample_cov(i + 1, i + 1));
      // Standard error of a correlation ≈ (1 − ρ²)/√records, inflated ×1.5 for the skew of
      // low-ν estimates; 4σ.
      EXPECT_NEAR(rho, model_rho, 6 * (1 - model_rho * model_rho) / std::sqrt(kRecords))
          << "τ = " << tau[i];
    }
  }
}

TEST(NoiseFit, ModelWeightsRemoveTheDownwardBiasOfDataWeights) {
  // Short records (n = 1024, ν from ~680 down to ~10 per octave): weighting each point by its
  // own noisy estimate (one pass) biases N² low by ≈ 4·points/Σν ≈ 2 %; the IRLS model weights
  // do not. 400 records: standard error of the mean ratio ≈ 0.25 %.
  constexpr std::size_t kSamples = 1024;
  constexpr int kRecords = 400;
  NoiseSpec spec;
  spec.angle_random_walk = 1.0;
  NoiseFitOptions irls;
  irls.terms = {NoiseTerm::kAngleRandomWalk};
  irls.selection = SelectionRule::kNone;
  NoiseFitOptions one_pass = irls;
  one_pass.max_irls_iterations = 1;
  double sum_irls = 0.0, sum_one = 0.0, sum2_irls = 0.0;
  for (int k = 0; k < kRecords; ++k) {
    const AllanVarianceCurve c =
        OctaveOverlappingAvar(SimulateRateNoise(spec, kSamples, 1.0, 500 + k), 1.0);
    const double a = std::pow(FitNoiseModel(c, irls).at("angle_random_walk").value, 2);
    sum_irls += a;
    sum2_irls += a * a;
    sum_one += std::pow(FitNoiseModel(c, one_pass).at("angle_random_walk").value, 2);
  }
  const double mean_irls = sum_irls / kRecords, mean_one = sum_one / kRecords;
  const double se = std::sqrt((sum2_irls / kRecords - mean_irls * mean_irls) / kRecords);
  EXPECT_NEAR(mean_irls, 1.0, 4 * se);
  EXPECT_LT(mean_one, 1.0 - 4 * se);
}

TEST(NoiseFit, SelectionKeepsTheSimulatedTermsAndDropsTheOthers) {
  // White rate and rate random walk only (crossover √3 N/K = 100 s in a 7.3 h record).
  constexpr std::size_t kSamples = 1 << 18;
  constexpr double kDt = 0.1;
  NoiseSpec spec;
  spec.angle_random_walk = 1e-4;
  spec.rate_random_walk = std::sqrt(3.0) * 1e-4 / 100;
  for (int seed = 1; seed <= 3; ++seed) {
    const AllanVarianceCurve c =
        OctaveOverlappingAvar(SimulateRateNoise(spec, kSamples, kDt, seed), kDt);
    for (SelectionRule rule :
         {SelectionRule::kLikelihoodRatio, SelectionRule::kSignificance, SelectionRule::kBic}) {
      NoiseFitOptions options;
      options.selection = rule;
      const NoiseFitResult fit = FitNoiseModel(c, options);
      EXPECT_TRUE(fit.at("angle_random_walk").significant) << seed;
      EXPECT_TRUE(fit.at("rate_random_walk").significant) << seed;
      EXPECT_FALSE(fit.at("bias_instability").significant)
          << seed << " rule " << static_cast<int>(rule);
      EXPECT_FALSE(fit.at("quantization").significant) << seed;
      EXPECT_FALSE(fit.at("rate_ramp").significant) << seed;
      EXPECT_EQ(fit.dropped.size(), 3u) << seed;
      EXPECT_EQ(fit.model.size(), 2u) << seed;
      // The dropped bias instability gets a 2σ upper limit instead of a value figure.
      bool has_limit = false;
      for (const Figure& f : fit.ToFigures(true))
        has_limit |= f.name == "bias_instability_upper_limit";
      EXPECT_TRUE(has_limit);
    }
  }
}

TEST(NoiseFit, SlopeReadOffIsExactOnSingleTermCurvesAndBiasedUpForBiasInstability) {
  const std::size_t n = 1 << 16;
  const double dt = 0.05;
  struct Case {
    NoiseTerm term;
    double coefficient;
  };
  for (const Case& c :
       {Case{NoiseTerm::kQuantization, 3e-6}, Case{NoiseTerm::kAngleRandomWalk, 2e-5},
        Case{NoiseTerm::kRateRandomWalk, 4e-7}, Case{NoiseTerm::kRateRamp, 1e-8}}) {
    const SlopeReadOff r =
        ReadOffSlopes(ExactCurve({{c.term, c.coefficient * c.coefficient, 0}}, n, dt));
    // The straight line through exact points is the term itself.
    EXPECT_NEAR(r.at(std::string(NoiseTermKey(c.term))).value / c.coefficient, 1, 1e-12)
        << NoiseTermKey(c.term);
  }
  // N + B + K: the minimum of σ lies above the 0.664 B floor by the N and K shares there.
  // Crossovers with the 0.664 B floor at 56 s (N) and 130 s (K): an interior minimum.
  const double N = 1e-5, B = 2e-6, K = 2e-7;
  const std::vector<ModelTerm> model = {{NoiseTerm::kAngleRandomWalk, N * N, 0},
                                        {NoiseTerm::kBiasInstability, B * B, 0},
                                        {NoiseTerm::kRateRandomWalk, K * K, 0}};
  const AllanVarianceCurve curve = ExactCurve(model, n, dt);
  const SlopeReadOff r = ReadOffSlopes(curve);
  double min_avar = curve.avar.front();
  for (double a : curve.avar) min_avar = std::min(min_avar, a);
  EXPECT_NEAR(r.at("bias_instability").value, std::sqrt(min_avar) / kBiasInstabilityAdevFactor,
              1e-12 * B);
  EXPECT_GT(r.at("bias_instability").value, B);
  EXPECT_FALSE(r.at("rate_ramp").significant);
  EXPECT_TRUE(std::isnan(r.at("quantization").value));
}

TEST(NoiseFit, FiguresAreInEngineeringUnitsWithUnconfusableNames) {
  NoiseFitResult result;
  result.sample_period_s = 0.01;
  auto coefficient = [](std::string name, double value) {
    NoiseCoefficient c;
    c.name = std::move(name);
    c.value = value;
    c.uncertainty = 0.1 * value;
    c.significant = true;
    return c;
  };
  result.coefficients = {coefficient("quantization", (2.0 * u::arcsec).si()),
                         coefficient("angle_random_walk", (0.1 * u::deg_per_sqrt_h).si()),
                         coefficient("bias_instability", (0.5 * u::deg_per_h).si()),
                         coefficient("rate_random_walk", (0.3 * u::deg_per_h_per_sqrt_h).si()),
                         coefficient("rate_ramp", (4.0 * u::deg_per_h / u::hour).si())};
  const Figures gyro = result.ToFigures(true);
  auto find = [](const Figures& figures, const std::string& name) {
    for (const Figure& f : figures) {
      if (f.name == name) return f;
    }
    ADD_FAILURE() << "no figure " << name;
    return Figure{};
  };
  // Round trips through units.h are exact to a few ulp.
  EXPECT_NEAR(find(gyro, "quantization").value, 2.0, 1e-12);
  EXPECT_EQ(find(gyro, "quantization").unit, "arcsec");
  EXPECT_NEAR(find(gyro, "angle_random_walk").value, 0.1, 1e-12);
  EXPECT_EQ(find(gyro, "angle_random_walk").unit, "deg/sqrt(h)");
  EXPECT_NEAR(find(gyro, "angle_random_walk").uncertainty, 0.01, 1e-12);
  EXPECT_NEAR(find(gyro, "bias_instability").value, 0.5, 1e-12);
  EXPECT_NEAR(find(gyro, "rate_random_walk").value, 0.3, 1e-12);
  EXPECT_NEAR(find(gyro, "rate_ramp").value, 4.0, 1e-12);
  // 0.1 °/√h = 0.1·(π/180)/60 rad/s/√Hz; σ per 10 ms sample = N/√Δt.
  const double n_si = units::RadiansFromDegrees(0.1) / units::sqrt_h.si();
  EXPECT_NEAR(find(gyro, "angle_random_walk_density").value, n_si, 1e-18);
  EXPECT_NEAR(find(gyro, "angle_random_walk_discrete_sigma").value, n_si / 0.1, 1e-17);
  EXPECT_NEAR(find(gyro, "rate_random_walk_discrete_sigma").value,
              (0.3 * u::deg_per_h_per_sqrt_h).si() * 0.1, 1e-20);
  std::set<std::string> names;
  for (const Figure& f : gyro) EXPECT_TRUE(names.insert(f.name).second) << f.name;
  // The accelerometer reading of the same SI numbers.
  result.coefficients = {coefficient("angle_random_walk", (0.02 * u::m_per_s_per_sqrt_h).si()),
                         coefficient("bias_instability", (25.0 * u::ug).si())};
  const Figures accel = result.ToFigures(false);
  EXPECT_NEAR(find(accel, "velocity_random_walk").value, 0.02, 1e-12);
  EXPECT_EQ(find(accel, "velocity_random_walk").unit, "m/s/sqrt(h)");
  EXPECT_NEAR(find(accel, "bias_instability").value, 25.0, 1e-9);
  EXPECT_EQ(find(accel, "bias_instability").unit, "ug");
  EXPECT_NEAR(find(accel, "velocity_random_walk_density").value, 0.02 / 60, 1e-15);
  EXPECT_NE(result.Report(false).find("velocity_random_walk"), std::string::npos);
}

TEST(NoiseFit, MalformedCurvesAndOptionsAreRejected) {
  AllanVarianceCurve c;
  c.tau_s = {1, 2, 4, 8, 16, 32, 64};
  c.avar = {1, 0.5, 0.25, 0.125, 0.0625, 0.03, 0.016};
  c.sample_count = 1000;
  c.sample_period_s = 1.0;
  EXPECT_NO_THROW(FitNoiseModel(c));
  // With the caller's edf and no record geometry the fit runs with independent points, says so.
  AllanVarianceCurve no_geometry = c;
  no_geometry.sample_count = 0;
  no_geometry.edf.assign(c.tau_s.size(), 50.0);
  const NoiseFitResult independent = FitNoiseModel(no_geometry);
  EXPECT_FALSE(independent.correlated_uncertainty);
  EXPECT_TRUE(std::isnan(independent.generalized_chi2));
  bool flagged = false;
  for (const std::string& f : independent.quality_flags) {
    flagged |= f.find("independent") != std::string::npos;
  }
  EXPECT_TRUE(flagged);
  AllanVarianceCurve bad = c;
  bad.avar[2] = -1;
  EXPECT_THROW(FitNoiseModel(bad), InputError);
  bad = c;
  bad.tau_s[3] = 3;  // not increasing
  EXPECT_THROW(FitNoiseModel(bad), InputError);
  bad = c;
  bad.sample_period_s = 0;  // no edf and no τ0
  EXPECT_THROW(FitNoiseModel(bad), InputError);
  bad = c;
  bad.tau_s.resize(5);
  bad.avar.resize(5);  // 5 points for 5 parameters
  EXPECT_THROW(FitNoiseModel(bad), InputError);
  NoiseFitOptions options;
  options.terms = {NoiseTerm::kAngleRandomWalk, NoiseTerm::kAngleRandomWalk};
  EXPECT_THROW(FitNoiseModel(c, options), ParameterError);
  options = {};
  options.significance = 0;
  EXPECT_THROW(FitNoiseModel(c, options), ParameterError);
  EXPECT_THROW(FitNoiseModel(c).at("no_such_coefficient"), ParameterError);
}

}  // namespace
}  // namespace gyrolab::reduction::noise
