// Power-law noise identification (noise_id.h): the Alpha column of Stable32's all-τ runs, and
// round trips on synthetic power-law noise of known α.
#include "gyrolab/reduction/series/allan/noise_id.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/random.h"
#include "gyrolab/reduction/series/allan/statistic.h"

namespace gyrolab::reduction::allan {
namespace {

using Method = NoiseIdentification::Method;

const std::string kDataDir = GYROLAB_SOURCE_DIR "/../shared/data/stable32/";

// (m, Alpha) of the rows of a Stable32 result file (header and commented rows skipped).
std::vector<std::pair<int, int>> ReadAlphaColumn(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::vector<std::pair<int, int>> rows;
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    int m = 0;
    double tau = 0;
    double terms = 0;
    int alpha = 0;
    if (fields >> m >> tau >> terms >> alpha) rows.emplace_back(m, alpha);
  }
  return rows;
}

// First column of a data file ('#' lines skipped).
std::vector<double> ReadColumn(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::vector<double> values;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double v = 0;
    if (fields >> v) values.push_back(v);
  }
  return values;
}

// Phase of frequency data: x[0] = 0, x[k+1] = x[k] + y[k] (τ0 = 1; the scale does not matter).
std::vector<double> PhaseOf(const std::vector<double>& y) {
  std::vector<double> x(y.size() + 1, 0.0);
  for (std::size_t k = 0; k < y.size(); ++k) x[k + 1] = x[k] + y[k];
  return x;
}

std::vector<double> PhaseDat() { return ReadColumn(kDataDir + "phasedat/PHASE.DAT"); }
std::vector<double> PinkPhase() {
  return PhaseOf(ReadColumn(kDataDir + "pink_frequency/pink_frequency.txt"));
}
std::vector<double> OcxoPhase() {
  std::vector<double> f = ReadColumn(kDataDir + "ocxo/ocxo_frequency.txt");
  for (double& v : f) v = (v - 1e7) / 1e7;  // fractional frequency of the 10 MHz OCXO (README)
  return PhaseOf(f);
}
std::vector<double> KeysightPhase() {
  return ReadColumn(kDataDir + "Keysight53230A_ti_noise_floor/tic_phase.txt");
}

struct MatchCount {
  int acf_rows = 0, acf_matches = 0, b1_rows = 0, b1_matches = 0;
};

// Identifies every row of `file` and counts agreements with Stable32's Alpha, per method.
MatchCount CompareWithStable32(const std::vector<double>& phase, const std::string& file,
                               Statistic statistic) {
  MatchCount count;
  std::string mismatches;
  for (const auto& [m, alpha] : ReadAlphaColumn(kDataDir + file)) {
    const NoiseIdentification id = IdentifyNoise(phase, m, statistic);
    const bool acf = id.method == Method::kLag1Acf;
    (acf ? count.acf_rows : count.b1_rows) += 1;
    if (id.alpha == alpha) {
      (acf ? count.acf_matches : count.b1_matches) += 1;
    } else if (acf) {
      mismatches += " m=" + std::to_string(m) + " (Stable32 " + std::to_string(alpha) + ", here " +
                    std::to_string(id.alpha) + ")";
    }
  }
  std::printf("  %-45s lag-1 ACF %3d/%3d  B1 %3d/%3d%s\n", file.c_str(), count.acf_matches,
              count.acf_rows, count.b1_matches, count.b1_rows, mismatches.c_str());
  return count;
}

TEST(AllanNoise, IdentificationReproducesStable32OnEveryLagOneRowAndMostB1Rows) {
  // Rows with at least 30 τ-intervals use the lag-1 ACF method, which must agree on every row
  // of the phase record (phasedat), the flicker-FM frequency record (pink_frequency) and the
  // OCXO, for every statistic Stable32 identified noise for. (The pink totdev_alpha0 and ocxo
  // totdev runs use a fixed α = 0: no identification to compare.)
  // Rows with 3 ≤ K < 30 use Barnes' B1 ratio and R(n). Stable32 computes its B1 ratio in a
  // way its documentation does not pin down (its Alpha at these m changes where the textbook
  // ratio does not), so agreement there is partial: measured 605/760 = 80 % on phasedat,
  // 434/514 = 84 % on pink and 314/612 = 51 % on the OCXO (see the printed counts). The
  // bounds are those fractions less 5 %, to catch a regression without pinning Stable32's
  // undocumented method.
  struct Dataset {
    std::vector<double> phase;
    std::vector<std::pair<std::string, Statistic>> files;
    double min_b1_fraction;
  };
  const std::vector<std::pair<std::string, Statistic>> kinds = {
      {"adev", Statistic::kAdev}, {"oadev", Statistic::kOadev}, {"mdev", Statistic::kMdev},
      {"tdev", Statistic::kTdev}, {"hdev", Statistic::kHdev},   {"ohdev", Statistic::kOhdev}};
  std::vector<Dataset> datasets = {
      {PhaseDat(), {{"phasedat/phase_dat_totdev.txt", Statistic::kTotdev}}, 0.75},
      {PinkPhase(), {}, 0.79},
      {OcxoPhase(), {}, 0.46}};
  for (const auto& [key, statistic] : kinds) {
    datasets[0].files.emplace_back("phasedat/phase_dat_" + key + ".txt", statistic);
    datasets[1].files.emplace_back("pink_frequency/" + key + ".txt", statistic);
    datasets[2].files.emplace_back("ocxo/stable32_" + key + "_alltau.txt", statistic);
  }
  MatchCount total;
  for (const Dataset& dataset : datasets) {
    MatchCount sum;
    for (const auto& [file, statistic] : dataset.files) {
      const MatchCount count = CompareWithStable32(dataset.phase, file, statistic);
      EXPECT_EQ(count.acf_matches, count.acf_rows) << file;
      sum.acf_rows += count.acf_rows;
      sum.acf_matches += count.acf_matches;
      sum.b1_rows += count.b1_rows;
      sum.b1_matches += count.b1_matches;
    }
    ASSERT_GT(sum.b1_rows, 0);
    EXPECT_GE(static_cast<double>(sum.b1_matches) / sum.b1_rows, dataset.min_b1_fraction)
        << dataset.files[0].first;
    total.acf_rows += sum.acf_rows;
    total.acf_matches += sum.acf_matches;
    total.b1_rows += sum.b1_rows;
    total.b1_matches += sum.b1_matches;
  }
  std::printf("  all: lag-1 ACF %d/%d, B1 %d/%d, together %d/%d\n", total.acf_matches,
              total.acf_rows, total.b1_matches, total.b1_rows, total.acf_matches + total.b1_matches,
              total.acf_rows + total.b1_rows);
  EXPECT_GT(total.acf_rows, 1900);
}

TEST(AllanNoise, LagOneIdentificationAgreesWithStable32OnMostOfTheCounterNoiseFloor) {
  // The Keysight 53230A time-interval floor is white PM with quantization; Stable32's ACF
  // identification differs on 9 of its 184 rows with K ≥ 30 (m = 126, 190, 360, 408, 789,
  // 890, 1004, 1370, 1824, where Stable32 reads one step redder), for a reason not found:
  // offset, averaging, detrending and the r1 normalization were tried. Bound: those 9.
  const MatchCount count = CompareWithStable32(
      KeysightPhase(), "Keysight53230A_ti_noise_floor/tic_adev.txt", Statistic::kAdev);
  EXPECT_EQ(count.acf_rows, 184);
  EXPECT_GE(count.acf_matches, 175);
}

// ---- Synthetic power-law noise ------------------------------------------------------------

std::vector<double> WhiteNoise(std::size_t n, RandomStream& rng) {
  std::vector<double> w(n);
  for (double& v : w) v = rng.Gaussian();
  return w;
}

// Flicker (1/f) noise by Kasdin and Walter's fractional-integration filter (N. J. Kasdin,
// "Discrete simulation of colored noise and stochastic processes and 1/f^α power law noise
// generation", Proc. IEEE 83, 1995, eq 116; Kasdin and Walter, Proc. 1992 IEEE FCS): white
// noise convolved with h_0 = 1, h_k = h_{k−1}(k − 1 + a/2)/k for S ∝ 1/f^a, here a = 1, the
// filter as long as the record (direct convolution, O(n²)).
std::vector<double> FlickerNoise(std::size_t n, RandomStream& rng) {
  std::vector<double> h(n);
  h[0] = 1.0;
  for (std::size_t k = 1; k < n; ++k)
    h[k] = h[k - 1] * (static_cast<double>(k) - 1.0 + 0.5) / static_cast<double>(k);
  const std::vector<double> w = WhiteNoise(n, rng);
  std::vector<double> out(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k <= i; ++k) out[i] += h[k] * w[i - k];
  return out;
}

// Cumulative sum starting at 0 (n values → n + 1): frequency → phase, or one more integration.
std::vector<double> Integrate(const std::vector<double>& v) { return PhaseOf(v); }

// Phase record of about n points with S_y ∝ f^α: white or flicker noise integrated as often as
// the spectrum needs (S_x = S_y/(2πf)² per integration: α = 2 white PM … α = −4 random run).
std::vector<double> PowerLawPhase(int alpha, std::size_t n, std::uint64_t seed) {
  RandomStream rng(seed, "allan_noise_id_test/" + std::to_string(alpha));
  // Base process: white (even α) or flicker (odd α) phase-like noise with S ∝ f^(α−2 mod 2).
  const bool flicker = (alpha % 2) != 0;
  std::vector<double> x = flicker ? FlickerNoise(n, rng) : WhiteNoise(n, rng);
  // Integrations: white PM 0, white FM 1, RW FM 2, random run 3 (flicker: PM 0, FM 1, FW 2).
  const int integrations = flicker ? (1 - alpha) / 2 : (2 - alpha) / 2;
  for (int i = 0; i < integrations; ++i) x = Integrate(x);
  return x;
}

TEST(AllanNoise, LagOneIdentificationRecoversTheAlphaOfSyntheticPowerLawNoise) {
  // 4096-point records (K ≥ 255 intervals: lag-1 ACF). The standard deviation of 2δ is about
  // 2/√K ≤ 0.13 and the expected 2δ lies 0.5 from the rounding boundaries, so white PM,
  // flicker PM, white FM and RW FM are identified at m = 1, 4 and 16 for any seed.
  // Flicker FM only at m = 1: for m ≫ 1 the m-averaged flicker FM has expected
  // D(2τ)/D(τ) = (9 ln 3 − 8 ln 2)/(4 ln 2), i.e. 2δ = −0.55 at d = 2, only 0.05 from the
  // boundary to −2, so it reads −1 or −2 about equally (as Stable32 does on pink_frequency).
  const std::size_t n = 4096;
  for (int alpha = 2; alpha >= -2; --alpha) {
    const std::vector<double> x = PowerLawPhase(alpha, n, 20240611);
    for (int m : {1, 4, 16}) {
      if (alpha == -1 && m > 1) continue;
      for (Statistic statistic : {Statistic::kOadev, Statistic::kMdev, Statistic::kOhdev}) {
        const NoiseIdentification id = IdentifyNoise(x, m, statistic);
        EXPECT_EQ(id.method, Method::kLag1Acf);
        EXPECT_EQ(id.alpha, alpha) << "m " << m << " estimate " << id.alpha_estimate;
        // Tolerance: 4 standard deviations of α̂ (2·4/√K at K = 255) plus the low-frequency
        // bias of the finite flicker filter (≈ 0.1).
        EXPECT_NEAR(id.alpha_estimate, alpha, 0.6) << "m " << m;
      }
    }
  }
}

TEST(AllanNoise, HadamardIdentificationReachesFlickerWalkAndRandomRunFm) {
  // d_max = 3 for the Hadamard statistics: α = −3 and −4 are identified; the Allan statistics
  // (d_max = 2) report them as −2, the reddest noise their EDF covers. Flicker walk at m = 1
  // only, for the reason given for flicker FM above (here at d = 3).
  const std::size_t n = 4096;
  for (int alpha : {-3, -4}) {
    const std::vector<double> x = PowerLawPhase(alpha, n, 7);
    for (int m : {1, 8}) {
      if (alpha == -3 && m > 1) continue;
      EXPECT_EQ(IdentifyNoise(x, m, Statistic::kHdev).alpha, alpha) << "m " << m;
      EXPECT_EQ(IdentifyNoise(x, m, Statistic::kHtotdev).alpha, alpha) << "m " << m;
      EXPECT_EQ(IdentifyNoise(x, m, Statistic::kOadev).alpha, -2) << "m " << m;
    }
  }
}

TEST(AllanNoise, B1IdentificationSeparatesTheFmNoisesOfShortRecords) {
  // 20 τ-intervals (4096 points, m = 204): B1 method. B1's scatter at K = 20 is large, so over
  // 20 seeds per noise the fraction identified right is counted: measured 18/20 white PM,
  // 19/20 flicker PM (both by R(n) at m = 204), 17/20 white FM, 13/20 flicker FM and 15/20
  // RW FM. Bounds: those counts less 3 (≈ 2 binomial standard deviations at p = 0.75).
  const std::size_t n = 4096;
  const int m = 204;
  struct Case {
    int alpha;
    int min_correct;
  };
  for (const Case& c : {Case{2, 15}, Case{1, 16}, Case{0, 14}, Case{-1, 10}, Case{-2, 12}}) {
    int correct = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const NoiseIdentification id =
          IdentifyNoise(PowerLawPhase(c.alpha, n, seed), m, Statistic::kOadev);
      EXPECT_EQ(id.method, Method::kB1);
      if (id.alpha == c.alpha) ++correct;
    }
    std::printf("  alpha %2d: %d/20 identified by B1 at K = 20\n", c.alpha, correct);
    EXPECT_GE(correct, c.min_correct) << "alpha " << c.alpha;
  }
}

// The lag-1 method as first written: a stored copy of the decimated phase, differenced in place
// (Riley and Greenhall 2004, steps a-d of noise_id.h), for the test below.
NoiseIdentification Lag1WithStoredCopy(const std::vector<double>& phase, std::size_t m, int d_max,
                                       int alpha_min) {
  std::vector<double> z;
  for (std::size_t k = 0; k < phase.size(); k += m) z.push_back(phase[k]);
  for (int d = 0;; ++d) {
    const auto n = static_cast<double>(z.size());
    double mean = 0.0;
    for (double v : z) mean += v;
    mean /= n;
    double covariance = 0.0;
    for (std::size_t k = 0; k + 1 < z.size(); ++k) covariance += (z[k] - mean) * (z[k + 1] - mean);
    double variance = 0.0;
    for (double v : z) variance += (v - mean) * (v - mean);
    const double r1 = (covariance / n) / (variance / (n - 1.0));
    const double delta = r1 / (1.0 + r1);
    if (delta < 0.25 || d >= d_max) {
      const int alpha = 2 - static_cast<int>(std::lround(2.0 * delta)) - 2 * d;
      return NoiseIdentification{std::clamp(alpha, alpha_min, 2), -2.0 * (delta + d) + 2.0,
                                 Method::kLag1Acf, d};
    }
    for (std::size_t k = 0; k + 1 < z.size(); ++k) z[k] = z[k + 1] - z[k];
    z.pop_back();
  }
}

TEST(AllanNoise, LagOneIdentificationWithoutACopyIsBitForBitTheStoredCopyOne) {
  // IdentifyNoise generates the decimated, differenced phase block by block (no O(N/m) copy,
  // for records larger than memory); every α̂ must equal the stored-copy computation exactly,
  // over several 4096-value blocks and every difference order d = 0..3.
  const std::size_t n = 20'011;
  for (int alpha = 2; alpha >= -4; --alpha) {
    const std::vector<double> x = PowerLawPhase(alpha, n, 99);
    for (std::size_t m : {1u, 3u, 7u, 64u}) {
      for (Statistic statistic : {Statistic::kOadev, Statistic::kHdev}) {
        const bool hadamard = statistic == Statistic::kHdev;
        const NoiseIdentification id = IdentifyNoise(x, static_cast<int>(m), statistic);
        const NoiseIdentification ref =
            Lag1WithStoredCopy(x, m, hadamard ? 3 : 2, hadamard ? -4 : -2);
        EXPECT_EQ(id.alpha, ref.alpha) << "alpha " << alpha << " m " << m;
        EXPECT_EQ(id.differences, ref.differences) << "alpha " << alpha << " m " << m;
        EXPECT_EQ(id.alpha_estimate, ref.alpha_estimate) << "alpha " << alpha << " m " << m;
      }
    }
  }
}

TEST(AllanNoise, TooShortRecordsAreNotIdentified) {
  const std::vector<double> x = PowerLawPhase(0, 10, 3);
  const NoiseIdentification id = IdentifyNoise(x, 5, Statistic::kOadev);  // K = 1 interval
  EXPECT_EQ(id.method, Method::kNone);
  EXPECT_EQ(id.alpha, 0);
  EXPECT_TRUE(std::isnan(id.alpha_estimate));
  const std::vector<double> constant(100, 1.0);
  EXPECT_EQ(IdentifyNoise(constant, 1, Statistic::kAdev).method, Method::kNone);
}

TEST(AllanNoise, InvalidArgumentsThrowParameterError) {
  const std::vector<double> x = PowerLawPhase(0, 100, 3);
  EXPECT_THROW(IdentifyNoise(x, 0, Statistic::kAdev), ParameterError);
  std::vector<double> bad = x;
  bad[50] = std::nan("");
  EXPECT_THROW(IdentifyNoise(bad, 1, Statistic::kAdev), ParameterError);
}

}  // namespace
}  // namespace gyrolab::reduction::allan
