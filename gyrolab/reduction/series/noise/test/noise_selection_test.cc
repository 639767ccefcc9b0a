// Model selection over seeds: white rate noise N and rate random walk K only, with the N/K
// crossover τ_c = √3 N/K (σ²_N = N²/τ = σ²_K = K²τ/3) at 500 s in a 7.3 h record, 10 Hz:
// K dominates only the last three octaves (τ = 819 … 3277 s), where rate ramp and bias
// instability (not simulated) overlap it. The likelihood-ratio elimination (the default) must
// keep K and not substitute R or B for it.
//
// Expected rates, measured over seeds 1–100 (2^18 samples, the full default term set):
//   K kept 90/100 (seeds 1–40: 37/40), B or R kept instead of K 10/100 (3/40), Q kept 2/40.
// A wrong two-term model (N + B or N + R) has the lower generalized χ² than the true N + K in
// 2/40 records: that share of substitutions is in the data, no rule can avoid it. The old
// lowest-Wald-z elimination (kSignificance) on the same seeds: 90/100 kept, 10/100
// substituted at 500 s; at a 1000 s crossover 46/100 kept and 38/100 substituted against
// 63/100 and 26/100 for the likelihood ratio.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "gyrolab/blocks/noise/rate_noise.h"
#include "gyrolab/reduction/series/noise/noise_fit.h"
#include "gyrolab/reduction/series/noise/test/allan_test_helper.h"

namespace gyrolab::reduction::noise {
namespace {

using blocks::SimulateRateNoise;

using testing::OctaveOverlappingAvar;

TEST(NoiseSelection, LikelihoodRatioKeepsRateRandomWalkAndRarelySubstitutesOverSeeds) {
  constexpr std::size_t kSamples = 1 << 18;
  constexpr double kDt = 0.1;
  constexpr int kSeeds = 40;  // ~0.15 s per record
  NoiseSpec spec;
  spec.angle_random_walk = 1e-4;
  spec.rate_random_walk = std::sqrt(3.0) * 1e-4 / 500.0;
  int n_kept = 0, k_kept = 0, substituted = 0, q_kept = 0, b_kept = 0, r_kept = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const AllanVarianceCurve c =
        OctaveOverlappingAvar(SimulateRateNoise(spec, kSamples, kDt, seed), kDt);
    const NoiseFitResult fit = FitNoiseModel(c);  // default: SelectionRule::kLikelihoodRatio
    const bool k = fit.at("rate_random_walk").significant;
    const bool b = fit.at("bias_instability").significant;
    const bool r = fit.at("rate_ramp").significant;
    n_kept += fit.at("angle_random_walk").significant;
    k_kept += k;
    substituted += !k && (b || r);
    q_kept += fit.at("quantization").significant;
    b_kept += b;
    r_kept += r;
  }
  // K in ≥ 90 % of the records, a substitute for it in ≤ 10 %, and each unsimulated term
  // (Q, B, R) kept in ≤ 10 % (a term at the c = 0 bound passes Δχ² > 4 in 2.3 %, the
  // ½χ²₀ + ½χ²₁ mixture; B more often, as the substitute of K).
  EXPECT_EQ(n_kept, kSeeds);
  EXPECT_GE(k_kept, 36) << "of " << kSeeds;
  EXPECT_LE(substituted, 4) << "of " << kSeeds;
  EXPECT_LE(q_kept, 4) << "of " << kSeeds;
  EXPECT_LE(b_kept, 4) << "of " << kSeeds;
  EXPECT_LE(r_kept, 4) << "of " << kSeeds;
  std::printf("K %d/%d, substituted %d, Q %d, B %d, R %d\n", k_kept, kSeeds, substituted, q_kept,
              b_kept, r_kept);
}

}  // namespace
}  // namespace gyrolab::reduction::noise
