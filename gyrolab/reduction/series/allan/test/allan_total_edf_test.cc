// The EDF of the modified total variance measured on the estimator itself: a seeded Monte
// Carlo of MTOTVAR on white-FM records, against the two conventions of confidence.h (MtotEdf).
// ν = 2 E[σ̂²]² / Var[σ̂²] (SP 1065's definition of the EDF) is estimated from R records
// with a jackknife standard error over K blocks. The harness is first checked on MVAR, whose
// EDF has an exact theory (Greenhall & Riley 2003).
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "gyrolab/core/random.h"
#include "gyrolab/reduction/series/allan/confidence.h"
#include "gyrolab/reduction/series/allan/deviations.h"
#include "gyrolab/reduction/series/allan/statistic.h"

namespace gyrolab::reduction::allan {
namespace {

constexpr std::size_t kPhasePoints = 1001;  // the length of PHASE.DAT, Stable32's record
constexpr int kRecords = 4000;              // R
constexpr std::size_t kBlocks = 20;         // K, jackknife blocks of R/K records
const std::vector<int> kFactors = {4, 10, 32};

// Sample EDF with its jackknife standard error.
struct EdfEstimate {
  double edf = 0;
  double sigma = 0;
};

// ν̂ = 2 μ̂²/v̂ from the sums of σ̂² and σ̂⁴ over `count` records.
double SampleEdf(double sum, double sum_sq, double count) {
  const double mean = sum / count;
  return 2.0 * mean * mean / (sum_sq / count - mean * mean);
}

// Per-statistic, per-m block sums of σ̂² and σ̂⁴ over kRecords white-FM records
// (x_{k+1} = x_k + w_k, w_k ~ N(0, 1): random-walk phase, α = 0), then the jackknife.
std::vector<std::vector<EdfEstimate>> MonteCarloEdf(const std::vector<Statistic>& statistics) {
  const std::size_t ns = statistics.size();
  const std::size_t nm = kFactors.size();
  std::vector<double> sum(ns * nm * kBlocks, 0.0), sum_sq(ns * nm * kBlocks, 0.0);
  RandomStream random(2026, "allan/total-edf-monte-carlo");
  std::vector<double> x(kPhasePoints);
  for (int r = 0; r < kRecords; ++r) {
    double phase = 0.0;
    for (double& v : x) {
      v = phase;
      phase += random.Gaussian();
    }
    const auto block = static_cast<std::size_t>(r) % kBlocks;
    for (std::size_t s = 0; s < ns; ++s) {
      const auto points =
          statistics[s] == Statistic::kMdev ? Mdev(x, 1.0, kFactors) : Mtotdev(x, 1.0, kFactors);
      for (std::size_t k = 0; k < nm; ++k) {
        const double variance = points[k].deviation * points[k].deviation;
        const std::size_t i = (s * nm + k) * kBlocks + block;
        sum[i] += variance;
        sum_sq[i] += variance * variance;
      }
    }
  }
  std::vector<std::vector<EdfEstimate>> out(ns, std::vector<EdfEstimate>(nm));
  const auto blocks = static_cast<double>(kBlocks);
  const double per_block = static_cast<double>(kRecords) / blocks;
  for (std::size_t s = 0; s < ns; ++s) {
    for (std::size_t k = 0; k < nm; ++k) {
      const double* b1 = &sum[(s * nm + k) * kBlocks];
      const double* b2 = &sum_sq[(s * nm + k) * kBlocks];
      double t1 = 0.0, t2 = 0.0;
      for (std::size_t b = 0; b < kBlocks; ++b) {
        t1 += b1[b];
        t2 += b2[b];
      }
      const double full = SampleEdf(t1, t2, kRecords);
      // Jackknife: σ² = (K − 1)/K Σ_b (ν̂_(−b) − mean)².
      std::vector<double> loo(kBlocks);
      double loo_mean = 0.0;
      for (std::size_t b = 0; b < kBlocks; ++b) {
        loo[b] = SampleEdf(t1 - b1[b], t2 - b2[b], kRecords - per_block);
        loo_mean += loo[b] / blocks;
      }
      double ss = 0.0;
      for (double v : loo) ss += (v - loo_mean) * (v - loo_mean);
      out[s][k] = {full, std::sqrt((blocks - 1.0) / blocks * ss)};
    }
  }
  return out;
}

TEST(AllanTotalEdf, MonteCarloOfTheEstimatorFavoursSp1065OverStable32ForModifiedTotal) {
  const auto mc = MonteCarloEdf({Statistic::kMdev, Statistic::kMtotdev});
  for (std::size_t k = 0; k < kFactors.size(); ++k) {
    const int m = kFactors[k];
    const double greenhall = EquivalentDegreesOfFreedom(Statistic::kMdev, 0, m, kPhasePoints);
    const double sp1065 = EquivalentDegreesOfFreedom(Statistic::kMtotdev, 0, m, kPhasePoints);
    const double stable32 =
        EquivalentDegreesOfFreedom(Statistic::kMtotdev, 0, m, kPhasePoints, MtotEdf::kStable32);
    const EdfEstimate& mdev = mc[0][k];
    const EdfEstimate& mtot = mc[1][k];
    std::printf(
        "  m = %2d  MVAR: MC %6.1f ± %4.1f, Greenhall %6.1f   MTOTVAR: MC %6.1f ± %4.1f, "
        "SP 1065 %6.1f, Stable32 %6.1f\n",
        m, mdev.edf, mdev.sigma, greenhall, mtot.edf, mtot.sigma, sp1065, stable32);
    // Harness check: Greenhall's exact MVAR EDF within 4 jackknife σ (his model averages a
    // Brownian phase over τ0, ours sums independent steps: a difference of ≤ 3 % at m ≥ 4,
    // inside the 4σ ≈ 9 %).
    EXPECT_NEAR(mdev.edf, greenhall, 4.0 * mdev.sigma) << "m = " << m;
    // SP 1065's line describes the estimator: within 4σ.
    EXPECT_NEAR(mtot.edf, sp1065, 4.0 * mtot.sigma) << "m = " << m;
    // Stable32's convention does not (15 % low at m = 4, 23–26 % high at m = 10 and 32):
    // more than 4σ away. This documents why it is not the default.
    EXPECT_GT(std::abs(stable32 - mtot.edf), 4.0 * mtot.sigma) << "m = " << m;
  }
}

}  // namespace
}  // namespace gyrolab::reduction::allan
