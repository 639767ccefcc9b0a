#include <cmath>
#include <numbers>
#include <numeric>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/random.h"
#include "gyrolab/reduction/series/drift/autocorrelation.h"
#include "gyrolab/reduction/series/drift/drift_statistics.h"
#include "gyrolab/reduction/series/drift/psd.h"

namespace gyrolab::reduction::drift {
namespace {

std::vector<double> Gaussian(std::size_t n, double sigma, std::uint64_t seed) {
  RandomStream r(seed, "test");
  std::vector<double> x(n);
  for (auto& v : x) v = sigma * r.Gaussian();
  return x;
}

std::vector<double> GaussMarkov(std::size_t n, double sigma, double phi, std::uint64_t seed) {
  RandomStream r(seed, "gm");
  std::vector<double> x(n);
  x[0] = sigma * r.Gaussian();
  for (std::size_t i = 1; i < n; ++i) {
    x[i] = phi * x[i - 1] + sigma * std::sqrt(1 - phi * phi) * r.Gaussian();
  }
  return x;
}

TEST(DriftStatistics, SmallRecordMatchesEquation63ByHand) {
  const std::vector<double> x = {0.010, 0.012, 0.008, 0.011, 0.009};  // °/h, Δt = 60 s
  const DriftStatistics s = DescribeDrift(x, 60.0);
  EXPECT_NEAR(s.mean, 0.010, 1e-15);
  // Σ(x − μ)² = 4+4+1+1 (×1e-6) = 1e-5; σ = sqrt(1e-5/4).
  EXPECT_NEAR(s.sigma, std::sqrt(1e-5 / 4.0), 1e-15);
  EXPECT_NEAR(s.spread, 0.004, 1e-15);
  EXPECT_NEAR(s.integrated_drift, 0.050 * 60.0, 1e-12);  // Σ x Δt
  EXPECT_NEAR(s.integrated_drift_rate, 0.010, 1e-15);
  EXPECT_EQ(s.samples, 5u);
  EXPECT_DOUBLE_EQ(s.duration_s, 300.0);
}

TEST(DriftStatistics, GaussianDriftFillsTheHandbooksSigmaBands) {
  const auto x = Gaussian(200'000, 0.003, 1);
  const DriftStatistics s = DescribeDrift(x, 1.0);
  for (std::size_t k = 0; k < 4; ++k) {
    const double p = kGaussianFractions[k];
    // Binomial σ of a fraction over 2e5 samples, 4σ allowance.
    EXPECT_NEAR(s.fraction_within[k], p, 4 * std::sqrt(p * (1 - p) / 2e5)) << k;
  }
  EXPECT_NEAR(s.sigma / 0.003, 1.0, 4 / std::sqrt(2 * 2e5));
}

TEST(DriftStatistics, WindowsDayToDayAndRss) {
  std::vector<double> x(3 * 3600 + 100, 1.0);
  EXPECT_EQ(DescribeWindows(x, 1.0, 3600.0).size(), 3u);  // short-term: three whole hours
  const std::vector<double> means = {0.010, 0.013, 0.009};
  const DayToDay d = DescribeDayToDay(means);
  EXPECT_NEAR(d.max_successive_change, 0.004, 1e-15);
  EXPECT_NEAR(d.total_spread, 0.004, 1e-15);
  const std::vector<double> sources = {3.0, 4.0};
  EXPECT_DOUBLE_EQ(RootSumSquare(sources), 5.0);  // eq 64
  EXPECT_THROW(DescribeDrift(std::vector<double>{}, 1.0), InputError);
  EXPECT_THROW(DescribeDrift(std::vector<double>{1.0, std::nan("")}, 1.0), InputError);
  EXPECT_THROW(DescribeDayToDay(std::vector<double>{1.0}), InputError);
}

TEST(Autocorrelation, FftEqualsTheDirectSumOfEquation65) {
  const auto x = Gaussian(500, 1.0, 2);
  const auto psi = Autocorrelation(x, 50);
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / 500.0;
  for (std::size_t k = 0; k <= 50; ++k) {
    double sum = 0;
    for (std::size_t i = 0; i + k < x.size(); ++i) sum += (x[i] - mean) * (x[i + k] - mean);
    EXPECT_NEAR(psi[k], sum / static_cast<double>(500 - k), 1e-12) << k;
  }
}

TEST(Autocorrelation, RecoversTheCorrelationTimeOfAGaussMarkovDrift) {
  const double dt = 1.0, tc = 20.0;
  const auto x = GaussMarkov(1'000'000, 0.005, std::exp(-dt / tc), 3);
  const auto psi = Autocorrelation(x, 200);
  const AutocorrelationTime fit = FitAutocorrelationTime(psi, dt, x.size());
  // The ACF estimate at lag τ has relative σ ≈ sqrt(2T_c/T) ≈ 0.6 % here; the fitted T_c
  // inherits a few times that: allow 5 %.
  EXPECT_NEAR(fit.time_s / tc, 1.0, 0.05);
  EXPECT_LT(std::fabs(fit.time_s - tc), 3 * fit.uncertainty_s);
  EXPECT_NEAR(psi[0] / (0.005 * 0.005), 1.0, 0.03);
  const auto white = Gaussian(10'000, 1.0, 4);
  EXPECT_THROW(FitAutocorrelationTime(Autocorrelation(white, 20), 1.0, white.size()),
               ReductionError);
}

TEST(DriftStatistics, IntervalIntegratesAConstantPlusRampToItsClosedForm) {
  // x_i = a + b·i·Δt: over samples [i0, i1) Σ x Δt = Δt(a·m + b·Δt·(i0 + i1 − 1)·m/2), m = i1 − i0.
  const double dt = 0.5, a = 2e-6, b = 3e-9;
  std::vector<double> x(1000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = a + b * static_cast<double>(i) * dt;
  const SampleRange r = IntervalSamples(100.0, 300.0, dt, x.size());
  EXPECT_EQ(r.first, 200u);
  EXPECT_EQ(r.count, 400u);
  const DriftStatistics s = DescribeDrift(std::span<const double>(x).subspan(r.first, r.count), dt);
  const double m = 400, expected = dt * (a * m + b * dt * (200 + 600 - 1) * m / 2);
  EXPECT_NEAR(s.integrated_drift / expected, 1.0, 1e-12);
  EXPECT_NEAR(s.integrated_drift_rate / (expected / 200.0), 1.0, 1e-12);
  // The whole record is an interval; END ≤ START, outside the record or empty are refused.
  EXPECT_EQ(IntervalSamples(0.0, 500.0, dt, x.size()).count, x.size());
  EXPECT_THROW(IntervalSamples(300.0, 100.0, dt, x.size()), InputError);
  EXPECT_THROW(IntervalSamples(100.0, 100.0, dt, x.size()), InputError);
  EXPECT_THROW(IntervalSamples(-1.0, 100.0, dt, x.size()), InputError);
  EXPECT_THROW(IntervalSamples(0.0, 501.0, dt, x.size()), InputError);
  EXPECT_THROW(IntervalSamples(10.0, 10.1, dt, x.size()), InputError);
}

TEST(Autocorrelation, MaxLagDefaultsToAQuarterAndIsCappedAtHalfTheRecord) {
  EXPECT_EQ(ChooseMaxLag(1000, 1.0, std::nan("")).lags, 250u);
  EXPECT_EQ(ChooseMaxLag(10'000'000, 1.0, std::nan("")).lags, 100'000u);
  const LagChoice asked = ChooseMaxLag(1000, 0.1, 30.0);
  EXPECT_EQ(asked.lags, 300u);
  EXPECT_FALSE(asked.capped);
  const LagChoice capped = ChooseMaxLag(1000, 0.1, 80.0);
  EXPECT_EQ(capped.lags, 500u);
  EXPECT_TRUE(capped.capped);
  EXPECT_THROW(ChooseMaxLag(1000, 0.1, 0.0), InputError);
}

TEST(Autocorrelation, ALongerMaxLagResolvesACorrelationTimeOf2e5Samples) {
  // T_c = 2e5 τ0 over 4e6 samples (20 T_c): the default lags (1e5 = T_c/2) cannot reach the
  // fit's 2 T_c; --max-lag 5e5 τ0 can. Bartlett σ ≈ T_c·sqrt(2·T_c/T) = 0.32 T_c.
  const double dt = 1.0, tc = 2e5;
  const auto x = GaussMarkov(4'000'000, 1.0, std::exp(-dt / tc), 11);
  const LagChoice lag = ChooseMaxLag(x.size(), dt, 5e5);
  ASSERT_EQ(lag.lags, 500'000u);
  const AutocorrelationTime fit =
      FitAutocorrelationTime(Autocorrelation(x, lag.lags), dt, x.size());
  // Tolerance: 4σ of the fit's own uncertainty.
  EXPECT_LT(std::fabs(fit.time_s - tc), 4.0 * fit.uncertainty_s)
      << fit.time_s << " ± " << fit.uncertainty_s;
  EXPECT_LT(fit.uncertainty_s, 0.5 * tc);
  // With the default lags the fit cannot see Ψ fall to Ψ(1)/e²: T_c comes out far short
  // (or not at all).
  const std::size_t default_lags = ChooseMaxLag(x.size(), dt, std::nan("")).lags;
  try {
    const AutocorrelationTime short_fit =
        FitAutocorrelationTime(Autocorrelation(x, default_lags), dt, x.size());
    EXPECT_GT(std::fabs(short_fit.time_s - tc), std::fabs(fit.time_s - tc));
  } catch (const ReductionError&) {
  }
}

TEST(Autocorrelation, HandbookBiasingRuleAndTheExactGaussMarkovMean) {
  // p. 31: 68.3 % at one correlation time, 95.4 % at two.
  EXPECT_NEAR(HandbookBiasingTime(10.0, 0.6827), 10.0, 0.001);
  EXPECT_NEAR(HandbookBiasingTime(10.0, 0.9545), 20.0, 0.001);
  // Exact variance of a T-mean: σ for T ≪ T_c, σ·sqrt(2T_c/T) for T ≫ T_c.
  EXPECT_NEAR(GaussMarkovMeanSigma(1.0, 10.0, 1e-4), 1.0, 1e-5);
  EXPECT_NEAR(GaussMarkovMeanSigma(1.0, 10.0, 1e6), std::sqrt(20.0 / 1e6), 1e-7);
}

TEST(WelchPsd, WhiteNoiseIsFlatAtTwoSigmaSquaredOverFs) {
  const double fs = 100.0, sigma = 0.5;
  const auto x = Gaussian(1 << 18, sigma, 5);
  const Spectrum s = WelchPsd(x, fs, {.segment_length = 1024});
  double mean = 0;
  for (std::size_t k = 1; k + 1 < s.density.size(); ++k) mean += s.density[k];
  mean /= static_cast<double>(s.density.size() - 2);
  // One-sided: S = 2σ²/f_s. ~500 segments × 511 bins: the bin average is good to ≪ 1 %.
  EXPECT_NEAR(mean / (2 * sigma * sigma / fs), 1.0, 0.01);
  // Parseval: ∫ S df ≈ variance.
  double power = 0;
  for (double d : s.density) power += d * s.resolution_hz;
  EXPECT_NEAR(power / (sigma * sigma), 1.0, 0.01);
  EXPECT_NE(s.convention.find("one-sided"), std::string::npos);
}

TEST(WelchPsd, ASineCarriesHalfItsSquaredAmplitude) {
  const double fs = 64.0, f0 = 8.0, a = 3.0;
  std::vector<double> x(1 << 14);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = a * std::sin(2 * std::numbers::pi * f0 * static_cast<double>(i) / fs);
  }
  const Spectrum s = WelchPsd(x, fs, {.segment_length = 256});
  double power = 0;
  for (double d : s.density) power += d * s.resolution_hz;
  EXPECT_NEAR(power, a * a / 2, 1e-6 * a * a);  // Hann on whole cycles: leakage-free sum
}

}  // namespace
}  // namespace gyrolab::reduction::drift
