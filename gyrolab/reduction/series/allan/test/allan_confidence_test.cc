// Equivalent degrees of freedom and χ² confidence intervals (confidence.h): closed forms of
// Greenhall's sums, exact χ² quantiles, and Stable32's MinSigma/MaxSigma columns recomputed from
// each row's σ, α, m and record length (reference files in shared/data/stable32, see its
// README: bounds at confidence 0.683 with the row's α).
#include "gyrolab/reduction/series/allan/confidence.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/reduction/series/allan/statistic.h"

namespace gyrolab::reduction::allan {
namespace {

const std::string kDataDir = GYROLAB_SOURCE_DIR "/../shared/data/stable32/";

// One row of a Stable32 result file: AF Tau #terms Alpha MinSigma Sigma MaxSigma.
struct Stable32Row {
  int m = 0;
  double tau = 0;
  double terms = 0;
  int alpha = 0;
  double min_sigma = 0;
  double sigma = 0;
  double max_sigma = 0;
  bool commented = false;  // the row is commented out with '#' in the file
};

// Rows of a Stable32 result file, commented-out rows included (flagged); header lines skipped.
std::vector<Stable32Row> ReadStable32(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::vector<Stable32Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    Stable32Row row;
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    if (line[first] == '#') {
      row.commented = true;
      line = line.substr(first + 1);
    }
    std::istringstream fields(line);
    if (fields >> row.m >> row.tau >> row.terms >> row.alpha >> row.min_sigma >> row.sigma >>
        row.max_sigma)
      rows.push_back(row);
  }
  return rows;
}

// A result file whose bounds are recomputed: statistic, N phase points, the tolerance on
// |bound/Stable32 − 1| and per-m exceptions (each with its reason in the table below).
struct BoundsCase {
  std::string file;
  Statistic statistic;
  std::size_t n_phase;
  double tolerance;
  std::map<int, double> tolerance_at_m = {};
  MtotEdf mtot = MtotEdf::kSp1065;  // convention for MTOTDEV/TTOTDEV
};

// Checks every row with non-zero bounds; returns the number of rows checked.
int CheckBounds(const BoundsCase& c) {
  int rows = 0;
  double worst = 0.0;
  for (const Stable32Row& row : ReadStable32(kDataDir + c.file)) {
    if (row.min_sigma == 0.0) continue;  // all-τ runs print no bounds
    ++rows;
    const double edf = EquivalentDegreesOfFreedom(c.statistic, row.alpha, row.m, c.n_phase, c.mtot);
    const Interval interval = ChiSquareInterval(row.sigma, edf, 0.683);
    const double lower_error = interval.lower / row.min_sigma - 1.0;
    const double upper_error = interval.upper / row.max_sigma - 1.0;
    worst = std::max({worst, std::abs(lower_error), std::abs(upper_error)});
    const auto exception = c.tolerance_at_m.find(row.m);
    const double tolerance = exception == c.tolerance_at_m.end() ? c.tolerance : exception->second;
    EXPECT_LE(std::abs(lower_error), tolerance)
        << c.file << " m = " << row.m << " alpha = " << row.alpha << " edf = " << edf;
    EXPECT_LE(std::abs(upper_error), tolerance)
        << c.file << " m = " << row.m << " alpha = " << row.alpha << " edf = " << edf;
  }
  std::printf("  %-52s %3d rows, max |bound/Stable32 - 1| = %.1e\n", c.file.c_str(), rows, worst);
  return rows;
}

// Stable32 prints five significant digits and approximates the χ² quantiles (Abramowitz and
// Stegun 26.4.17 above 100 degrees of freedom, an iteration to 1e-4 below): its bounds carry
// up to ~4e-4 relative error, so 1e-3 is the agreement of a correct EDF (README).
constexpr double kBoundsTolerance = 1e-3;

// 1/ν = (1/M)[1 + 2 Σ_j (1 − j·s/M) ρ_j²] for M Gaussian terms z_k whose correlation at lag j
// (in units of the stride s) is ρ_j: the exact EDF of a mean of squares (ν = 2E²/Var, SP 1065).
double EdfOfCorrelatedSquares(double M, double s, const std::vector<double>& rho) {
  double sum = 1.0;
  for (std::size_t j = 1; j <= rho.size(); ++j)
    sum += 2.0 * (1.0 - static_cast<double>(j) * s / M) * rho[j - 1] * rho[j - 1];
  return M / sum;
}

TEST(AllanConfidence, GreenhallEdfOfWhitePmAllanVarianceIsThatOfIndependentPhaseSamples) {
  // White PM: independent phase samples, so the second differences z_k = x_{k+2m} − 2x_{k+m} +
  // x_k correlate only at lags m and 2m, with ρ = −4/6 and 1/6. Non-overlapped: stride m,
  // M = ⌊(N − 1)/m⌋ − 1 terms; overlapped: stride 1, M = N − 2m terms, the lags are j·m.
  for (std::size_t n : {101u, 1001u}) {
    for (int m : {1, 3, 10}) {
      const auto md = static_cast<double>(m);
      const double M_non = std::floor((static_cast<double>(n) - 1.0) / md) - 1.0;
      const double M_over = static_cast<double>(n) - 2.0 * md;
      const double non = EdfOfCorrelatedSquares(M_non, 1.0, {-4.0 / 6.0, 1.0 / 6.0});
      const double over = EdfOfCorrelatedSquares(M_over, md, {-4.0 / 6.0, 1.0 / 6.0});
      // Tolerance: rounding of a short sum.
      EXPECT_NEAR(GreenhallEdf(2, 2, m, false, false, n), non, 1e-9 * non) << n << " " << m;
      EXPECT_NEAR(GreenhallEdf(2, 2, m, false, true, n), over, 1e-9 * over) << n << " " << m;
    }
  }
}

TEST(AllanConfidence, GreenhallEdfOfWhiteFmAtTauZeroIsThatOfAveragedBrownianPhase) {
  // [GR] model the phase as the τ0-average of a continuous process: for white FM (m = 1,
  // F = 1) x_k is the mean of a Brownian motion over [k − 1, k], so y_k = x_{k+1} − x_k has a
  // triangular kernel: Var y = 2/3, Cov(y_k, y_{k+1}) = 1/6. Then z_k = y_{k+1} − y_k has
  // Var 1 and ρ1 = −1/3, ρ2 = −1/6 (zero beyond), and ADEV at m = 1 has M = N − 2 terms.
  // (Stable32's bounds, checked below, follow this model: 782.0 at N = 1001, where independent
  // frequency samples would give 666.2.)
  for (std::size_t n : {12u, 101u, 1001u}) {
    const double M = static_cast<double>(n) - 2.0;
    const double expected = EdfOfCorrelatedSquares(M, 1.0, {-1.0 / 3.0, -1.0 / 6.0});
    // Tolerance: rounding of a short sum.
    EXPECT_NEAR(GreenhallEdf(0, 2, 1, false, false, n), expected, 1e-9 * expected) << n;
    EXPECT_NEAR(GreenhallEdf(0, 2, 1, false, true, n), expected, 1e-9 * expected) << n;
  }
}

TEST(AllanConfidence, GreenhallFullAndSimpleVersionsAgreeWhereTheFullOneSumsExactly) {
  // Case 4 (white PM, closed form) and the other exact branches equal the truncated sum of
  // §3.5 whenever J ≤ J_max: same expectation, different code paths.
  struct Setup {
    int alpha, d, m;
    bool modified, overlapping;
  };
  for (const Setup& s :
       {Setup{2, 2, 4, false, false}, Setup{2, 3, 8, false, false}, Setup{2, 2, 3, false, true},
        Setup{1, 2, 5, false, true}, Setup{0, 2, 7, true, true}, Setup{-1, 3, 4, false, true},
        Setup{-4, 3, 2, false, false}}) {
    const double full = GreenhallEdf(s.alpha, s.d, s.m, s.modified, s.overlapping, 500);
    const double simple =
        GreenhallEdf(s.alpha, s.d, s.m, s.modified, s.overlapping, 500, GreenhallVersion::kSimple);
    // Tolerance: rounding of sums of ~100 terms.
    EXPECT_NEAR(full, simple, 1e-9 * full) << s.alpha << " " << s.d << " " << s.m;
  }
}

TEST(AllanConfidence, GreenhallLargeNTablesContinueTheExactSums) {
  // Beyond J_max the full version switches to (a0 − a1/r)/r; at the switch the simple
  // version's exact sum and the table form agree to the tables' three printed digits.
  for (int alpha : {1, 0, -1, -2}) {
    const std::size_t n = 10000;
    const int m = 100;  // J = 3m = 300 > J_max for the overlapped and modified estimators
    for (bool modified : {false, true}) {
      const double full = GreenhallEdf(alpha, 2, m, modified, true, n);
      const double simple = GreenhallEdf(alpha, 2, m, modified, true, n, GreenhallVersion::kSimple);
      // Tolerance: Tables 1–3 carry three significant digits and the large-N form drops
      // O(1/r²) terms: 1 % ([GR] §3.6 states the tables' accuracy as about this).
      EXPECT_NEAR(full / simple, 1.0, 1e-2) << "alpha " << alpha << " modified " << modified;
    }
  }
}

TEST(AllanConfidence, ChiSquareIntervalWithTwoDegreesOfFreedomIsTheExponentialQuantile) {
  // χ²₂ is exponential with mean 2: χ²(P, 2) = −2 ln(1 − P), exactly.
  const double p = 0.683;
  const double sigma = 3.0;
  const Interval interval = ChiSquareInterval(sigma, 2.0, p);
  const double chi2_high = -2.0 * std::log(1.0 - 0.5 * (1.0 + p));
  const double chi2_low = -2.0 * std::log(1.0 - 0.5 * (1.0 - p));
  // Tolerance: Boost's quantile is accurate to a few ulp.
  EXPECT_NEAR(interval.lower, sigma * std::sqrt(2.0 / chi2_high), 1e-12);
  EXPECT_NEAR(interval.upper, sigma * std::sqrt(2.0 / chi2_low), 1e-12);
}

TEST(AllanConfidence, ChiSquareIntervalApproachesTheNormalOneForManyDegreesOfFreedom) {
  // For large ν, σ̂²/σ² ~ N(1, 2/ν), so the bounds are σ̂(1 ∓ z/√(2ν)) + O(1/ν) with z the
  // normal quantile at (1 + p)/2 (= 1.0 for p = erf(1/√2)).
  const double p = std::erf(1.0 / std::numbers::sqrt2);
  const double nu = 1e6;
  const Interval interval = ChiSquareInterval(1.0, nu, p);
  const double half_width = 1.0 / std::sqrt(2.0 * nu);
  // Tolerance: the O(1/ν) remainder, a few times 1e-6.
  EXPECT_NEAR(interval.lower, 1.0 - half_width, 5e-6);
  EXPECT_NEAR(interval.upper, 1.0 + half_width, 5e-6);
  EXPECT_LT(interval.lower, 1.0);
  EXPECT_GT(interval.upper, 1.0);
}

TEST(AllanConfidence, BoundsOfTheGreenhallStatisticsReproduceStable32) {
  // ADEV, OADEV, MDEV, TDEV, HDEV, OHDEV and TOTDEV on every file that prints bounds.
  // The ocxo octave runs lost precision in σ inside Stable32 (README), but the bounds are
  // consistent with the printed σ, so they are checked too. The all-τ runs of phasedat,
  // pink_frequency and ocxo (stable32_*_alltau.txt) print no bounds (zeros): nothing to check.
  const std::vector<BoundsCase> cases = {
      {"phasedat/phase_dat_adev_octave.txt", Statistic::kAdev, 1001, kBoundsTolerance},
      {"phasedat/phase_dat_oadev_octave.txt", Statistic::kOadev, 1001, kBoundsTolerance},
      {"phasedat/phase_dat_mdev_octave.txt", Statistic::kMdev, 1001, kBoundsTolerance},
      {"phasedat/phase_dat_tdev_octave.txt", Statistic::kTdev, 1001, kBoundsTolerance},
      {"phasedat/phase_dat_hdev_octave.txt", Statistic::kHdev, 1001, kBoundsTolerance},
      {"phasedat/phase_dat_ohdev_octave.txt", Statistic::kOhdev, 1001, kBoundsTolerance},
      {"phasedat/phase_dat_totdev_octave.txt", Statistic::kTotdev, 1001, kBoundsTolerance},
      // 10 000 frequency points → 10 001 phase points.
      {"pink_frequency/s32_oadev_octave.txt", Statistic::kOadev, 10001, kBoundsTolerance},
      // 19 982 frequency points → 19 983 phase points.
      {"ocxo/adev_octave.txt", Statistic::kAdev, 19983, kBoundsTolerance},
      {"ocxo/oadev_octave.txt", Statistic::kOadev, 19983, kBoundsTolerance},
      {"ocxo/mdev_octave.txt", Statistic::kMdev, 19983, kBoundsTolerance},
      {"ocxo/tdev_octave.txt", Statistic::kTdev, 19983, kBoundsTolerance},
      {"ocxo/hdev_octave.txt", Statistic::kHdev, 19983, kBoundsTolerance},
      {"ocxo/ohdev_octave.txt", Statistic::kOhdev, 19983, kBoundsTolerance},
      {"ocxo/totdev_octave.txt", Statistic::kTotdev, 19983, kBoundsTolerance},
      {"Keysight53230A_ti_noise_floor/tic_oadev.txt", Statistic::kOadev, 55688, kBoundsTolerance},
      {"Keysight53230A_ti_noise_floor/tic_mdev.txt", Statistic::kMdev, 55688, kBoundsTolerance},
      {"Keysight53230A_ti_noise_floor/tic_tdev.txt", Statistic::kTdev, 55688, kBoundsTolerance},
      {"Keysight53230A_ti_noise_floor/tic_hdev.txt", Statistic::kHdev, 55688, kBoundsTolerance},
      {"Keysight53230A_ti_noise_floor/tic_ohdev.txt", Statistic::kOhdev, 55688, kBoundsTolerance},
      {"Keysight53230A_ti_noise_floor/tic_totdev.txt", Statistic::kTotdev, 55688, kBoundsTolerance},
      {"gps/stable32_ADEV_decade.txt", Statistic::kAdev, 241218, kBoundsTolerance},
      {"gps/stable32_OADEV_octave.txt", Statistic::kOadev, 241218, kBoundsTolerance},
      {"gps/stable32_MDEV_octave.txt", Statistic::kMdev, 241218, kBoundsTolerance},
      {"gps/stable32_TDEV_octave.txt", Statistic::kTdev, 241218, kBoundsTolerance},
      {"gps/stable32_HDEV_octave.txt", Statistic::kHdev, 241218, kBoundsTolerance},
      {"gps/stable32_OHDEV_octave.txt", Statistic::kOhdev, 241218, kBoundsTolerance},
      // m = 65536, α = 1 (N/m = 3.7): Stable32's flicker-PM EDF is 43.7, SP 1065 Table 5 gives
      // 41.6; its bounds are 2.1e-3 and 3.3e-3 away. Stable32 runs 1.5–5 % above Table 5 for
      // flicker PM, more as N/m falls (an undocumented variant); 4e-3 covers this row.
      {"gps/stable32_TOTDEV_octave.txt",
       Statistic::kTotdev,
       241218,
       kBoundsTolerance,
       {{65536, 4e-3}}},
      {"Cs5071A/adev_decade.txt", Statistic::kAdev, 556990, kBoundsTolerance},
      {"Cs5071A/oadev_decade.txt", Statistic::kOadev, 556990, kBoundsTolerance},
      {"Cs5071A/mdev_decade.txt", Statistic::kMdev, 556990, kBoundsTolerance},
      {"Cs5071A/tdev_decade.txt", Statistic::kTdev, 556990, kBoundsTolerance},
      {"Cs5071A/hdev_decade.txt", Statistic::kHdev, 556990, kBoundsTolerance},
      {"Cs5071A/ohdev_decade.txt", Statistic::kOhdev, 556990, kBoundsTolerance},
      {"Cs5071A/totdev_decade.txt", Statistic::kTotdev, 556990, kBoundsTolerance},
  };
  int rows = 0;
  for (const BoundsCase& c : cases) rows += CheckBounds(c);
  std::printf("  %d rows checked\n", rows);
  EXPECT_GT(rows, 350);  // every listed file has bounds
}

TEST(AllanConfidence, HadamardTotalBoundsReproduceStable32WhereTheSp1065TableApplies) {
  // HTOTDEV on phasedat (1001 phase points): Howe's (N/m)/(b0 + b1 m/N) for m ≥ 16 and α ≤ 0;
  // below m = 16 and for PM noise Stable32's choice, the simple Allan formulas (their EDF is
  // 1.5–2.5 % below Stable32's here, a bound error ≤ 6.5e-4). The nobias file is for another
  // record of the same length (nbs14, 1000 frequency points).
  // Exceptions, rows commented out in the file: m = 128 and 256 with α = 1 (flicker PM,
  // N/m = 7.8 and 3.9), where Stable32's EDF (50.7, 18.6) is 4 % and 11 % above Table 5's; the
  // bounds are 2.6e-3 and 1.4e-2 away.
  int rows = CheckBounds({"phasedat/phase_dat_htotdev_octave.txt",
                          Statistic::kHtotdev,
                          1001,
                          kBoundsTolerance,
                          {{128, 3e-3}, {256, 1.5e-2}}});
  rows += CheckBounds({"phasedat/phase_dat_htotdev_octave_nobias.txt", Statistic::kHtotdev, 1001,
                       kBoundsTolerance});
  EXPECT_EQ(rows, 18);
}

TEST(AllanConfidence, ModifiedTotalBoundsReproduceStable32WithItsConvention) {
  // MTOTDEV and TTOTDEV on phasedat (1001 phase points), MtotEdf::kStable32: the MDEV EDF for
  // m < 10, Stable32's line for m ≥ 10 (confidence.h). Every row with bounds, commented-out
  // rows included, α = 0 and 1, at the tolerance of every other statistic. The m ≥ 10
  // coefficients were inferred from these rows (2 per α from 8 and 4 rows), so this pins
  // the convention and the straight-line form; it cannot test other records or α.
  int rows = 0;
  for (const char* file :
       {"phasedat/phase_dat_mtotdev_octave.txt", "phasedat/phase_dat_mtotdev_octave_alpha0.txt",
        "phasedat/phase_dat_mtotdev_decade.txt"})
    rows +=
        CheckBounds({file, Statistic::kMtotdev, 1001, kBoundsTolerance, {}, MtotEdf::kStable32});
  for (const char* file :
       {"phasedat/phase_dat_ttotdev_octave.txt", "phasedat/phase_dat_ttotdev_decade.txt"})
    rows +=
        CheckBounds({file, Statistic::kTtotdev, 1001, kBoundsTolerance, {}, MtotEdf::kStable32});
  EXPECT_EQ(rows, 43);
}

TEST(AllanConfidence, ModifiedTotalBoundsOfSp1065DifferFromStable32AsDocumented) {
  // The default MtotEdf::kSp1065 (ν = b·N/m − c of SP 1065) on the same rows: Stable32's EDF
  // is the MDEV EDF at m ≤ 8 (13 % below SP 1065's there) and 1.332·N/m − 1.89 (α = 0),
  // 1.733·N/m − 2.99 (α = 1) for m ≥ 10, against SP 1065's 1.10·N/m − 1.2 and 1.20·N/m − 1.40.
  // The bounds therefore differ by 1.8e-3 … 4.5e-3 at m ≤ 8, 6e-3 … 1.5e-2 for α = 0 at
  // m ≥ 10 and 1.7e-2 … 6.4e-2 for α = 1. The tolerances are those measured differences
  // rounded up: they pin the documented difference (the Monte Carlo in
  // allan_total_edf_test.cc says which EDF describes the estimator).
  const std::map<int, double> measured = {{1, 5e-3},     {2, 5e-3},    {4, 5e-3},    {8, 5e-3},
                                          {10, 1e-2},    {16, 1e-2},   {20, 1.2e-2}, {32, 1.4e-2},
                                          {40, 1.6e-2},  {64, 2.1e-2}, {100, 5e-2},  {128, 5.5e-2},
                                          {200, 6.5e-2}, {256, 6.5e-2}};
  int rows = 0;
  for (const char* file :
       {"phasedat/phase_dat_mtotdev_octave.txt", "phasedat/phase_dat_mtotdev_octave_alpha0.txt",
        "phasedat/phase_dat_mtotdev_decade.txt"})
    rows += CheckBounds({file, Statistic::kMtotdev, 1001, kBoundsTolerance, measured});
  for (const char* file :
       {"phasedat/phase_dat_ttotdev_octave.txt", "phasedat/phase_dat_ttotdev_decade.txt"})
    rows += CheckBounds({file, Statistic::kTtotdev, 1001, kBoundsTolerance, measured});
  EXPECT_EQ(rows, 43);
}

TEST(AllanConfidence, Stable32ModifiedTotalConventionIsMdevBelowTenAndALineAbove) {
  // The branches of MtotEdf::kStable32, exactly (tolerance: exact arithmetic).
  const std::size_t n = 1001;
  for (int alpha = -2; alpha <= 2; ++alpha) {
    for (int m : {1, 5, 9}) {
      EXPECT_EQ(EquivalentDegreesOfFreedom(Statistic::kMtotdev, alpha, m, n, MtotEdf::kStable32),
                GreenhallEdf(alpha, 2, m, true, true, n))
          << alpha << " " << m;
      EXPECT_EQ(EquivalentDegreesOfFreedom(Statistic::kTtotdev, alpha, m, n, MtotEdf::kStable32),
                GreenhallEdf(alpha, 2, m, true, true, n))
          << alpha << " " << m;
    }
  }
  EXPECT_NEAR(EquivalentDegreesOfFreedom(Statistic::kMtotdev, 0, 10, n, MtotEdf::kStable32),
              1.332 * 1001.0 / 10.0 - 1.89, 1e-12);
  EXPECT_NEAR(EquivalentDegreesOfFreedom(Statistic::kTtotdev, 1, 100, n, MtotEdf::kStable32),
              1.733 * 1001.0 / 100.0 - 2.99, 1e-12);
  // No Stable32 observation for α ∉ {0, 1}: SP 1065's line, as the default convention.
  for (int alpha : {2, -1, -2})
    EXPECT_EQ(EquivalentDegreesOfFreedom(Statistic::kMtotdev, alpha, 16, n, MtotEdf::kStable32),
              EquivalentDegreesOfFreedom(Statistic::kMtotdev, alpha, 16, n))
        << alpha;
  EXPECT_NEAR(EquivalentDegreesOfFreedom(Statistic::kMtotdev, 0, 16, n), 1.10 * 1001 / 16.0 - 1.2,
              1e-12);
}

TEST(AllanConfidence, TotalDeviationEdfIsTheSp1065LineForFmNoise) {
  // ν = b·N/m − c with (b, c) = (1.50, 0), (1.17, 0.22), (0.93, 0.36) for α = 0, −1, −2.
  // Tolerance: exact arithmetic.
  EXPECT_NEAR(EquivalentDegreesOfFreedom(Statistic::kTotdev, 0, 4, 1001), 1.5 * 1001 / 4.0, 1e-12);
  EXPECT_NEAR(EquivalentDegreesOfFreedom(Statistic::kTotdev, -1, 8, 1001), 1.17 * 1001 / 8.0 - 0.22,
              1e-12);
  EXPECT_NEAR(EquivalentDegreesOfFreedom(Statistic::kTotdev, -2, 16, 1001),
              0.93 * 1001 / 16.0 - 0.36, 1e-12);
}

TEST(AllanConfidence, Theo1EdfIsPositiveAndFallsWithTheAveragingFactorForFmAndFlickerPm) {
  // No Stable32 file prints Thêo1 bounds (all are zeros), so only the shape of the SP 1065
  // formulas is checked: ν > 0 for every α up to 0.75·m = 0.6·N (beyond ≈ 0.63·N the RW FM form
  // turns negative and EquivalentDegreesOfFreedom throws), and ν decreasing in m for
  // α ≤ 1 once the factors τ^k/(τ^k + c) have saturated (m ≥ 10); for white PM ν stays near
  // 0.86·N (the formula's leading term) instead.
  const std::size_t n = 1001;
  for (int alpha = -2; alpha <= 2; ++alpha) {
    double previous = EquivalentDegreesOfFreedom(Statistic::kTheo1, alpha, 10, n);
    for (int m = 2; m <= 800; m += 2) {
      const double edf = EquivalentDegreesOfFreedom(Statistic::kTheo1, alpha, m, n);
      EXPECT_GT(edf, 0.0) << "alpha " << alpha << " m " << m;
      if (alpha <= 1 && m > 10) {
        EXPECT_LT(edf, previous) << "alpha " << alpha << " m " << m;
        previous = edf;
      }
      // Tolerance: τ/(τ + 1.14) ≥ 0.57 and (N − 4τ/3)/(N − τ) ≥ 0 … 1 bound the white-PM form.
      if (alpha == 2) {
        EXPECT_LE(edf, 0.86 * (n + 1.0)) << m;
      }
    }
  }
}

TEST(AllanConfidence, SimpleAllanFormulasAreCloseToGreenhallForOverlappedAllanVariance) {
  // SP 1065 Table 5 approximates the OADEV EDF; at N = 1001 the two agree to 16 % for the FM
  // noises and m ≤ 32 (largest for flicker FM at m = 2): the simple formulas are empirical fits
  // of that accuracy, hence 20 %.
  for (int alpha : {0, -1, -2}) {
    for (int m : {2, 8, 32}) {
      const double simple = SimpleAllanEdf(alpha, m, 1001);
      const double greenhall = GreenhallEdf(alpha, 2, m, false, true, 1001);
      EXPECT_NEAR(simple / greenhall, 1.0, 0.20) << "alpha " << alpha << " m " << m;
    }
  }
}

TEST(AllanConfidence, InvalidArgumentsThrowParameterError) {
  EXPECT_THROW(ChiSquareInterval(1.0, 0.0), ParameterError);
  EXPECT_THROW(ChiSquareInterval(1.0, 10.0, 1.0), ParameterError);
  EXPECT_THROW(ChiSquareInterval(-1.0, 10.0), ParameterError);
  EXPECT_THROW(EquivalentDegreesOfFreedom(Statistic::kAdev, 3, 1, 100), ParameterError);
  EXPECT_THROW(EquivalentDegreesOfFreedom(Statistic::kAdev, -3, 1, 100), ParameterError);
  EXPECT_THROW(EquivalentDegreesOfFreedom(Statistic::kOadev, 0, 50, 100), ParameterError);
  EXPECT_THROW(EquivalentDegreesOfFreedom(Statistic::kTheo1, 0, 3, 100), ParameterError);
  EXPECT_THROW(EquivalentDegreesOfFreedom(Statistic::kMtotdev, 0, 0, 100), ParameterError);
  EXPECT_THROW(GreenhallEdf(-2, 1, 1, false, false, 100), ParameterError);  // α + 2d ≤ 1
  EXPECT_NO_THROW(EquivalentDegreesOfFreedom(Statistic::kHdev, -4, 4, 100));
}

}  // namespace
}  // namespace gyrolab::reduction::allan
