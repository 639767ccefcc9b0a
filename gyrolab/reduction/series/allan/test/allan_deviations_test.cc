// The Allan family (deviations.h) and its τ grids (tau_grid.h) against the Stable32 tables in
// ../shared/data/stable32 (Stable32 1.53/1.60 runs published with allantools, see that folder's
// README.md), plus closed forms, invariances and the error paths.
#include "gyrolab/reduction/series/allan/deviations.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/random.h"
#include "gyrolab/reduction/series/allan/kernels.h"
#include "gyrolab/reduction/series/allan/tau_grid.h"
#include "gyrolab/reduction/series/allan/test/stable32_reference.h"

namespace gyrolab::reduction::allan {
namespace {

using ::testing::ElementsAreArray;
using ::testing::HasSubstr;
using testing::ReadReferenceTable;
using testing::ReadSeries;
using testing::ReferenceRow;
using testing::ReferenceTable;
using testing::Stable32Path;

// Stable32 prints σ with five significant digits: rounding alone is ≤ 5e-5 relative, and the
// README's expected agreement of a correct implementation is 1e-4.
constexpr double kSigmaTolerance = 1e-4;
// τ is printed with five significant digits too (e.g. 2426·42 s = 1.0189e+05): half a unit.
constexpr double kTauTolerance = 0.5e-4;

// A phase record and its sampling interval.
struct DataSet {
  std::vector<double> x;
  double tau0_s = 1;
};

const DataSet& PhaseDat() {
  static const DataSet data{ReadSeries(Stable32Path("phasedat/PHASE.DAT")), 1.0};
  return data;
}

// Fractional frequency, τ0 = 42 s: converted to phase.
const DataSet& PinkFrequency() {
  static const DataSet data{
      PhaseFromFrequency(ReadSeries(Stable32Path("pink_frequency/pink_frequency.txt")), 42.0),
      42.0};
  return data;
}

// The same frequencies with τ0 = 1 s.
const DataSet& PinkFrequencyAtTau0OfOneSecond() {
  static const DataSet data{
      PhaseFromFrequency(ReadSeries(Stable32Path("pink_frequency/pink_frequency.txt")), 1.0), 1.0};
  return data;
}

// Frequency in Hz of a 10 MHz OCXO: y = (f − 1e7)/1e7 (the subtraction is exact), then phase.
const DataSet& Ocxo() {
  static const DataSet data = [] {
    std::vector<double> y = ReadSeries(Stable32Path("ocxo/ocxo_frequency.txt"));
    for (double& v : y) v = (v - 1e7) / 1e7;
    return DataSet{PhaseFromFrequency(y, 1.0), 1.0};
  }();
  return data;
}

const DataSet& Keysight() {
  static const DataSet data{ReadSeries(Stable32Path("Keysight53230A_ti_noise_floor/tic_phase.txt")),
                            1.0};
  return data;
}

const DataSet& Gps() {
  static const DataSet data{ReadSeries(Stable32Path("gps/gps_1pps_phase_data.txt.gz")), 1.0};
  return data;
}

const DataSet& Cs5071A() {
  static const DataSet data{ReadSeries(Stable32Path("Cs5071A/5071A_phase.txt.gz")), 1.0};
  return data;
}

// Which rows of a table to compare.
enum class Rows { kUncommented, kAll };

// Stable32's bias B of a row: the variance it prints is the raw one divided by B (1: none).
using BiasOfRow = std::function<double(const ReferenceRow&)>;

// Compares `statistic` on `data` with every selected row of the table at `relative`: m, τ,
// "#" exactly (to the print), σ/√B to `tolerance` relative. Returns the largest |Δσ|/σ.
double ExpectReproducesTable(const std::string& relative, Statistic statistic, const DataSet& data,
                             Rows rows = Rows::kUncommented, double tolerance = kSigmaTolerance,
                             const BiasOfRow& bias = nullptr) {
  SCOPED_TRACE(relative);
  const ReferenceTable table = ReadReferenceTable(Stable32Path(relative));
  // The header's point count is of the input record: phase, or frequency (one fewer).
  EXPECT_TRUE(table.data_points == data.x.size() || table.data_points + 1 == data.x.size())
      << table.data_points << " points in the header, " << data.x.size() << " phase points";
  std::vector<const ReferenceRow*> selected;
  std::vector<int> m;
  for (const ReferenceRow& row : table.rows) {
    if (row.commented && rows == Rows::kUncommented) continue;
    selected.push_back(&row);
    m.push_back(row.m);
  }
  const std::vector<AllanPoint> points = PhaseSeries(data.x, data.tau0_s).Compute(statistic, m);
  double worst = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const ReferenceRow& row = *selected[k];
    SCOPED_TRACE(fmt::format("AF = {}", row.m));
    EXPECT_EQ(points[k].m, row.m);
    EXPECT_NEAR(points[k].tau_s, row.tau, kTauTolerance * row.tau);
    if (statistic == Statistic::kTheo1) {
      // Stable32 prints Thêo1's "#" = (N − m)·m/2 as a float with five digits (1.0050e+05 for
      // 100497): equal to the print.
      EXPECT_NEAR(static_cast<double>(points[k].terms), row.terms, kTauTolerance * row.terms);
    } else {
      EXPECT_EQ(static_cast<double>(points[k].terms), row.terms);
    }
    const double sigma = points[k].deviation / std::sqrt(bias ? bias(row) : 1.0);
    EXPECT_NEAR(sigma, row.sigma, tolerance * row.sigma);
    worst = std::max(worst, std::abs(sigma / row.sigma - 1));
  }
  std::cout << fmt::format("[ Stable32 ] {:<56} {:>4} rows  max |dsigma|/sigma = {:.2e}\n",
                           relative, points.size(), worst);
  return worst;
}

// The m column of a table, commented rows included (Stable32 computed them all).
std::vector<int> AveragingFactorsOf(const std::string& relative) {
  std::vector<int> m;
  for (const ReferenceRow& row : ReadReferenceTable(Stable32Path(relative)).rows)
    m.push_back(row.m);
  return m;
}

// ---------------------------------------------------------------------------------------------
// Stable32 reference tables

TEST(AllanPhaseDat, EveryO1StatisticReproducesStable32AtAllItsTaus) {
  const DataSet& d = PhaseDat();
  ExpectReproducesTable("phasedat/phase_dat_adev.txt", Statistic::kAdev, d);
  ExpectReproducesTable("phasedat/phase_dat_oadev.txt", Statistic::kOadev, d);
  ExpectReproducesTable("phasedat/phase_dat_mdev.txt", Statistic::kMdev, d);
  ExpectReproducesTable("phasedat/phase_dat_tdev.txt", Statistic::kTdev, d);
  ExpectReproducesTable("phasedat/phase_dat_hdev.txt", Statistic::kHdev, d);
  ExpectReproducesTable("phasedat/phase_dat_ohdev.txt", Statistic::kOhdev, d);
  ExpectReproducesTable("phasedat/phase_dat_totdev.txt", Statistic::kTotdev, d);
}

TEST(AllanPhaseDat, OctaveTablesAreReproducedOnTheOctaveGridOfEachStatistic) {
  const DataSet& d = PhaseDat();
  const std::map<std::string, Statistic> files = {
      {"adev", Statistic::kAdev},      {"oadev", Statistic::kOadev},
      {"mdev", Statistic::kMdev},      {"tdev", Statistic::kTdev},
      {"hdev", Statistic::kHdev},      {"ohdev", Statistic::kOhdev},
      {"totdev", Statistic::kTotdev},  {"mtotdev", Statistic::kMtotdev},
      {"ttotdev", Statistic::kTtotdev}};
  for (const auto& [key, statistic] : files) {
    const std::string file = "phasedat/phase_dat_" + key + "_octave.txt";
    SCOPED_TRACE(file);
    EXPECT_THAT(AveragingFactors(TauGrid::kOctave, statistic, d.x.size()),
                ElementsAreArray(AveragingFactorsOf(file)));
    ExpectReproducesTable(file, statistic, d, Rows::kAll);
  }
}

TEST(AllanPhaseDat, TotalDeviationsWithoutBiasCorrectionReproduceStable32) {
  const DataSet& d = PhaseDat();
  // MTOTDEV and TTOTDEV in octave and decade mode: Stable32 applies no bias correction there.
  ExpectReproducesTable("phasedat/phase_dat_mtotdev_octave_alpha0.txt", Statistic::kMtotdev, d,
                        Rows::kAll);
  ExpectReproducesTable("phasedat/phase_dat_mtotdev_decade.txt", Statistic::kMtotdev, d);
  ExpectReproducesTable("phasedat/phase_dat_ttotdev_decade.txt", Statistic::kTtotdev, d);
  EXPECT_THAT(AveragingFactors(TauGrid::kDecade, Statistic::kMtotdev, d.x.size()),
              ElementsAreArray(AveragingFactorsOf("phasedat/phase_dat_mtotdev_decade.txt")));
  // HTOTDEV run without bias correction: OHDEV at m = 1, raw HTOTVAR above.
  const std::string htot = "phasedat/phase_dat_htotdev_octave_nobias.txt";
  ExpectReproducesTable(htot, Statistic::kHtotdev, d, Rows::kAll);
  EXPECT_THAT(AveragingFactors(TauGrid::kOctave, Statistic::kHtotdev, d.x.size()),
              ElementsAreArray(AveragingFactorsOf(htot)));
}

TEST(AllanPhaseDat, Theo1WithWhiteFmBiasOneReproducesStable32) {
  const DataSet& d = PhaseDat();
  ExpectReproducesTable("phasedat/phase_dat_theo1_alpha0.txt", Statistic::kTheo1, d);
  ExpectReproducesTable("phasedat/phase_dat_theo1_alpha0_decade.txt", Statistic::kTheo1, d);
}

TEST(AllanPinkFrequency, FrequencyInputAtTau0Of42SecondsReproducesStable32) {
  const DataSet& d = PinkFrequency();
  // Stable32 computed the two commented rows (AF 2426, 2484) too; they match as well.
  ExpectReproducesTable("pink_frequency/adev.txt", Statistic::kAdev, d, Rows::kAll);
  ExpectReproducesTable("pink_frequency/oadev.txt", Statistic::kOadev, d, Rows::kAll);
  ExpectReproducesTable("pink_frequency/mdev.txt", Statistic::kMdev, d, Rows::kAll);
  ExpectReproducesTable("pink_frequency/tdev.txt", Statistic::kTdev, d, Rows::kAll);
  ExpectReproducesTable("pink_frequency/hdev.txt", Statistic::kHdev, d, Rows::kAll);
  ExpectReproducesTable("pink_frequency/ohdev.txt", Statistic::kOhdev, d, Rows::kAll);
  ExpectReproducesTable("pink_frequency/totdev_alpha0.txt", Statistic::kTotdev, d, Rows::kAll);
  // This run of Stable32 was given τ0 = 1 s (its Tau column is AF); the deviation of
  // frequency data does not depend on τ0, so the same frequencies at τ0 = 1 s match it.
  const std::string octave = "pink_frequency/s32_oadev_octave.txt";
  ExpectReproducesTable(octave, Statistic::kOadev, PinkFrequencyAtTau0OfOneSecond());
  EXPECT_THAT(AveragingFactors(TauGrid::kOctave, Statistic::kOadev, d.x.size()),
              ElementsAreArray(AveragingFactorsOf(octave)));
}

TEST(AllanOcxo, FrequencyInHertzOfA10MHzOscillatorReproducesStable32AllTauTables) {
  const DataSet& d = Ocxo();
  const std::map<std::string, Statistic> files = {
      {"adev", Statistic::kAdev},    {"oadev", Statistic::kOadev}, {"mdev", Statistic::kMdev},
      {"tdev", Statistic::kTdev},    {"hdev", Statistic::kHdev},   {"ohdev", Statistic::kOhdev},
      {"totdev", Statistic::kTotdev}};
  // In its octave runs Stable32 divides TOTVAR by its flicker and random-walk FM bias
  // B = 1 − a·τ/T, a = 1/(3 ln 2) (α = −1) or 3/4 (α = −2), T = (N − 1)·τ0 (the TOTVAR bias
  // SP 1065 gives with eq 25): 2.5 % at AF 1024 here. The all-τ run had α = 0 throughout, so no
  // bias there.
  const auto n_frequency = static_cast<double>(d.x.size() - 1);
  const BiasOfRow totvar_bias = [&](const ReferenceRow& row) {
    const double a = row.alpha == -1 ? 1.0 / (3.0 * std::log(2.0)) : row.alpha == -2 ? 0.75 : 0.0;
    return 1.0 - a * row.m / n_frequency;
  };
  for (const auto& [key, statistic] : files) {
    ExpectReproducesTable("ocxo/stable32_" + key + "_alltau.txt", statistic, d);
    // The octave files lost precision inside Stable32 (README: 1e-3 … 1e-2; measured up to
    // 1.8e-3 on σ, OADEV at AF 1 already 5e-4), so only their τ list and term counts are
    // exact; σ to 2e-3.
    const std::string octave = "ocxo/" + key + "_octave.txt";
    SCOPED_TRACE(octave);
    EXPECT_THAT(AveragingFactors(TauGrid::kOctave, statistic, d.x.size()),
                ElementsAreArray(AveragingFactorsOf(octave)));
    ExpectReproducesTable(octave, statistic, d, Rows::kAll, 2e-3,
                          statistic == Statistic::kTotdev ? totvar_bias : nullptr);
  }
}

TEST(AllanKeysight53230A, TimeIntervalCounterNoiseFloorReproducesStable32) {
  const DataSet& d = Keysight();
  ExpectReproducesTable("Keysight53230A_ti_noise_floor/tic_adev.txt", Statistic::kAdev, d);
  const std::map<std::string, Statistic> octave = {
      {"oadev", Statistic::kOadev}, {"mdev", Statistic::kMdev},   {"tdev", Statistic::kTdev},
      {"hdev", Statistic::kHdev},   {"ohdev", Statistic::kOhdev}, {"totdev", Statistic::kTotdev}};
  for (const auto& [key, statistic] : octave) {
    const std::string file = "Keysight53230A_ti_noise_floor/tic_" + key + ".txt";
    SCOPED_TRACE(file);
    EXPECT_THAT(AveragingFactors(TauGrid::kOctave, statistic, d.x.size()),
                ElementsAreArray(AveragingFactorsOf(file)));
    ExpectReproducesTable(file, statistic, d, Rows::kAll);
  }
}

TEST(AllanGps, OnePpsPhaseReproducesStable32OnItsDecadeAndOctaveGrids) {
  const DataSet& d = Gps();
  const std::string decade = "gps/stable32_ADEV_decade.txt";
  EXPECT_THAT(AveragingFactors(TauGrid::kDecade, Statistic::kAdev, d.x.size()),
              ElementsAreArray(AveragingFactorsOf(decade)));
  ExpectReproducesTable(decade, Statistic::kAdev, d);
  const std::map<std::string, Statistic> octave = {
      {"OADEV", Statistic::kOadev}, {"MDEV", Statistic::kMdev},   {"TDEV", Statistic::kTdev},
      {"HDEV", Statistic::kHdev},   {"OHDEV", Statistic::kOhdev}, {"TOTDEV", Statistic::kTotdev}};
  for (const auto& [key, statistic] : octave) {
    const std::string file = "gps/stable32_" + key + "_octave.txt";
    SCOPED_TRACE(file);
    EXPECT_THAT(AveragingFactors(TauGrid::kOctave, statistic, d.x.size()),
                ElementsAreArray(AveragingFactorsOf(file)));
    ExpectReproducesTable(file, statistic, d, Rows::kAll);
  }
}

TEST(AllanCs5071A, CaesiumClockPhaseReproducesStable32OnTheDecadeGrid) {
  const DataSet& d = Cs5071A();
  const std::map<std::string, Statistic> decade = {
      {"adev", Statistic::kAdev},    {"oadev", Statistic::kOadev}, {"mdev", Statistic::kMdev},
      {"tdev", Statistic::kTdev},    {"hdev", Statistic::kHdev},   {"ohdev", Statistic::kOhdev},
      {"totdev", Statistic::kTotdev}};
  for (const auto& [key, statistic] : decade) {
    const std::string file = "Cs5071A/" + key + "_decade.txt";
    SCOPED_TRACE(file);
    EXPECT_THAT(AveragingFactors(TauGrid::kDecade, statistic, d.x.size()),
                ElementsAreArray(AveragingFactorsOf(file)));
    ExpectReproducesTable(file, statistic, d, Rows::kAll);
  }
}

// The total deviations Stable32 prints with a bias correction divide the raw variance by a
// noise-dependent factor B(α) (W. J. Riley, "Confidence intervals and bias corrections for
// the Stable32 variance functions", as quoted by allantools' mtotdev/htotdev documentation):
// MTOT/TTOT B = 0.94, 0.83, 0.73, 0.70, 0.69 for α = 2, 1, 0, −1, −2; HTOT B = 0.995, 0.851,
// 0.771, 0.717, 0.679 for α = 0 … −4 (none at m = 1, where HTOTDEV is OHDEV, nor for α > 0).
// With the α of each row, the raw estimators reproduce those tables too.
TEST(AllanPhaseDat, BiasCorrectedStable32TotalDeviationsAreTheRawOnesOverTheNoiseBias) {
  const DataSet& d = PhaseDat();
  // The factors have two or three digits; with them the tables match to their print (1e-4):
  // 0.73 fits all 133 white-FM rows of the MTOTDEV table within ±0.00006.
  const BiasOfRow mtot_bias = [](const ReferenceRow& row) {
    const std::map<int, double> b = {{2, 0.94}, {1, 0.83}, {0, 0.73}, {-1, 0.70}, {-2, 0.69}};
    return b.at(row.alpha);
  };
  const BiasOfRow htot_bias = [](const ReferenceRow& row) {
    const std::map<int, double> b = {
        {0, 0.995}, {-1, 0.851}, {-2, 0.771}, {-3, 0.717}, {-4, 0.679}};
    return row.m == 1 || row.alpha > 0 ? 1.0 : b.at(row.alpha);
  };
  ExpectReproducesTable("phasedat/phase_dat_mtotdev.txt", Statistic::kMtotdev, d,
                        Rows::kUncommented, kSigmaTolerance, mtot_bias);
  ExpectReproducesTable("phasedat/phase_dat_ttotdev_all.txt", Statistic::kTtotdev, d,
                        Rows::kUncommented, kSigmaTolerance, mtot_bias);
  ExpectReproducesTable("phasedat/phase_dat_htotdev_octave.txt", Statistic::kHtotdev, d, Rows::kAll,
                        kSigmaTolerance, htot_bias);
}

// ---------------------------------------------------------------------------------------------
// Literal formulas of SP 1065 (1-based, O(N·m) or worse, with explicit extended sequences) as
// a second implementation for the fused, chained and mirrored kernels.

// x_k for k = 1..N.
double X(const std::vector<double>& x, std::int64_t k) {
  return x[static_cast<std::size_t>(k - 1)];
}

double LiteralVariance(Statistic s, const std::vector<double>& x, double tau0, int mi) {
  const auto n = static_cast<std::int64_t>(x.size());
  const std::int64_t m = mi;
  const double tau = static_cast<double>(m) * tau0;
  double sum = 0;
  std::int64_t terms = 0;
  switch (s) {
    case Statistic::kAdev:
    case Statistic::kOadev: {
      const std::int64_t stride = s == Statistic::kAdev ? m : 1;
      for (std::int64_t i = 1; i + 2 * m <= n; i += stride, ++terms) {
        const double d = X(x, i + 2 * m) - 2 * X(x, i + m) + X(x, i);
        sum += d * d;
      }
      return sum / (2.0 * static_cast<double>(terms) * tau * tau);
    }
    case Statistic::kHdev:
    case Statistic::kOhdev: {
      const std::int64_t stride = s == Statistic::kHdev ? m : 1;
      for (std::int64_t i = 1; i + 3 * m <= n; i += stride, ++terms) {
        const double d = X(x, i + 3 * m) - 3 * X(x, i + 2 * m) + 3 * X(x, i + m) - X(x, i);
        sum += d * d;
      }
      return sum / (6.0 * static_cast<double>(terms) * tau * tau);
    }
    case Statistic::kMdev:
    case Statistic::kTdev: {
      for (std::int64_t j = 1; j <= n - 3 * m + 1; ++j, ++terms) {
        double inner = 0;
        for (std::int64_t i = j; i <= j + m - 1; ++i)
          inner += X(x, i + 2 * m) - 2 * X(x, i + m) + X(x, i);
        sum += inner * inner;
      }
      const double mvar =
          sum / (2.0 * static_cast<double>(m * m) * tau * tau * static_cast<double>(terms));
      return s == Statistic::kTdev ? mvar * tau * tau / 3.0 : mvar;
    }
    case Statistic::kTotdev: {
      // x* of length 3N − 4 with x*_k stored at index k + N − 2.
      std::vector<double> star(static_cast<std::size_t>(3 * n - 4));
      auto at = [&](std::int64_t k) -> double& {
        return star[static_cast<std::size_t>(k + n - 3)];
      };
      for (std::int64_t k = 1; k <= n; ++k) at(k) = X(x, k);
      for (std::int64_t j = 1; j <= n - 2; ++j) {
        at(1 - j) = 2 * X(x, 1) - X(x, 1 + j);
        at(n + j) = 2 * X(x, n) - X(x, n - j);
      }
      for (std::int64_t i = 2; i <= n - 1; ++i) {
        const double d = at(i - m) - 2 * at(i) + at(i + m);
        sum += d * d;
      }
      return sum / (2.0 * tau * tau * static_cast<double>(n - 2));
    }
    case Statistic::kMtotdev:
    case Statistic::kTtotdev:
    case Statistic::kHtotdev: {
      const bool hadamard = s == Statistic::kHtotdev;
      std::vector<double> v;  // phase, or frequency (N − 1 points)
      if (hadamard) {
        for (std::int64_t k = 1; k < n; ++k) v.push_back((X(x, k + 1) - X(x, k)) / tau0);
      } else {
        v = x;
      }
      const auto nv = static_cast<std::int64_t>(v.size());
      const std::int64_t length = 3 * m;
      for (std::int64_t start = 0; start + length <= nv; ++start, ++terms) {
        // Half-average trend, then [reversed, forward, reversed].
        const std::int64_t half = length / 2;
        double first = 0, last = 0;
        for (std::int64_t k = 0; k < half; ++k) {
          first += v[static_cast<std::size_t>(start + k)];
          last += v[static_cast<std::size_t>(start + length - half + k)];
        }
        const double slope =
            (last - first) / static_cast<double>(half) / static_cast<double>(length - half);
        std::vector<double> sub;
        for (std::int64_t k = 0; k < length; ++k)
          sub.push_back(v[static_cast<std::size_t>(start + k)] - slope * static_cast<double>(k));
        std::vector<double> ext(sub.rbegin(), sub.rend());
        ext.insert(ext.end(), sub.begin(), sub.end());
        ext.insert(ext.end(), sub.rbegin(), sub.rend());
        double inner = 0;
        for (std::int64_t j = 0; j < 6 * m; ++j) {
          double a[3] = {0, 0, 0};
          for (int part = 0; part < 3; ++part)
            for (std::int64_t k = 0; k < m; ++k)
              a[part] += ext[static_cast<std::size_t>(j + part * m + k)] / static_cast<double>(m);
          const double z = a[0] - 2 * a[1] + a[2];
          inner += z * z;
        }
        sum += inner / (6.0 * static_cast<double>(m));
      }
      if (hadamard) return sum / (6.0 * static_cast<double>(terms));
      const double mtot = sum / (2.0 * tau * tau * static_cast<double>(terms));
      return s == Statistic::kTtotdev ? mtot * tau * tau / 3.0 : mtot;
    }
    case Statistic::kTheo1: {
      const std::int64_t h = m / 2;
      for (std::int64_t i = 1; i <= n - m; ++i)
        for (std::int64_t delta = 0; delta < h; ++delta) {
          const double d = (X(x, i) - X(x, i - delta + h)) + (X(x, i + m) - X(x, i + delta + h));
          sum += d * d / static_cast<double>(h - delta);
        }
      return sum / (0.75 * static_cast<double>(n - m) * tau * tau);
    }
  }
  return 0;
}

// A random-walk phase with white phase noise, drift and offset (all noise types the kernels
// treat differently), N points.
std::vector<double> TestPhase(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(n);
  double walk = 0;
  for (std::size_t i = 0; i < n; ++i) {
    walk += g(rng);
    const double t = static_cast<double>(i);
    x[i] = 3.0 + 0.2 * t + 1e-4 * t * t + walk + 0.5 * g(rng);
  }
  return x;
}

TEST(AllanDeviations, EveryStatisticEqualsItsLiteralSp1065FormulaAtChainedAndIrregularTaus) {
  const std::vector<double> x = TestPhase(301, 7);
  const double tau0 = 0.25;
  // Doubling runs (chains), breaks, duplicates and m near each statistic's limit.
  const std::vector<int> m_o1 = {1, 2, 4, 8, 16, 32, 64, 3, 6, 12, 24, 5, 7, 7, 49, 99};
  const std::map<Statistic, std::vector<int>> cases = {
      {Statistic::kAdev, {1, 2, 3, 4, 8, 16, 50, 100, 149}},
      {Statistic::kOadev, {1, 2, 4, 8, 16, 32, 64, 3, 6, 12, 24, 5, 7, 7, 100, 150}},
      {Statistic::kMdev, m_o1},
      {Statistic::kTdev, m_o1},
      {Statistic::kHdev, {1, 2, 3, 4, 8, 16, 33, 99}},
      {Statistic::kOhdev, m_o1},
      {Statistic::kTotdev, {1, 2, 4, 8, 16, 32, 64, 128, 3, 150, 151, 200, 299, 300}},
      {Statistic::kMtotdev, {1, 2, 3, 4, 5, 8, 16, 33, 100}},
      {Statistic::kTtotdev, {1, 2, 7, 16}},
      {Statistic::kHtotdev, {1, 2, 3, 4, 5, 8, 16, 33, 99}},
      {Statistic::kTheo1, {2, 4, 10, 12, 16, 32, 64, 100, 298, 300}}};
  for (const auto& [statistic, m] : cases) {
    SCOPED_TRACE(std::string(StatisticKey(statistic)));
    const std::vector<AllanPoint> points = Compute(statistic, x, tau0, m);
    ASSERT_EQ(points.size(), m.size());
    for (std::size_t k = 0; k < m.size(); ++k) {
      // HTOTDEV at m = 1 is OHDEV by Stable32's convention, not the literal HTOTVAR.
      const Statistic literal =
          statistic == Statistic::kHtotdev && m[k] == 1 ? Statistic::kOhdev : statistic;
      const double expected = std::sqrt(LiteralVariance(literal, x, tau0, m[k]));
      // Two double-precision evaluations of one sum of up to ~1e5 squares in different
      // orders (and the literal one of raw x, without differences): 1e-9 relative.
      EXPECT_NEAR(points[k].deviation, expected, 1e-9 * expected) << "m = " << m[k];
      EXPECT_EQ(points[k].m, m[k]);
      EXPECT_EQ(points[k].terms, TermCount(statistic, x.size(), m[k]));
    }
  }
}

TEST(AllanDeviations, FusedChainsOverManyTilesEqualTheLiteralSp1065Formula) {
  // 20000 points: several 4096-term tiles, so the octave τ run as register-sharing chains
  // (and MDEV both with and without the low parts of its prefix sums), then as single τ near
  // the end of the data.
  const std::vector<double> x = TestPhase(20000, 13);
  const std::vector<int> octave = {1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024};
  for (Statistic s : {Statistic::kOadev, Statistic::kOhdev, Statistic::kMdev, Statistic::kTotdev,
                      Statistic::kAdev, Statistic::kHdev}) {
    SCOPED_TRACE(std::string(StatisticKey(s)));
    const std::vector<AllanPoint> points = Compute(s, x, 1.0, octave);
    for (std::size_t k = 0; k < octave.size(); ++k) {
      const double expected = std::sqrt(LiteralVariance(s, x, 1.0, octave[k]));
      // As in the test above: 1e-9.
      EXPECT_NEAR(points[k].deviation, expected, 1e-9 * expected) << "m = " << octave[k];
    }
  }
}

// MVAR at m by a sliding window in long double: D_{j+1} = D_j + s_{j+m} − s_j with
// s_i = x_{i+2m} − 2x_{i+m} + x_i, O(N) per m (the literal double sum is O(N·m)), and
// independent of the prefix sums the kernels use.
double SlidingWindowMvar(const std::vector<double>& x, double tau0, std::size_t m) {
  const std::size_t n = x.size();
  auto s = [&](std::size_t i) {
    return static_cast<long double>(x[i + 2 * m]) - 2.0L * static_cast<long double>(x[i + m]) +
           static_cast<long double>(x[i]);
  };
  long double d = 0;
  for (std::size_t i = 0; i < m; ++i) d += s(i);
  long double sum = 0;
  const std::size_t terms = n - 3 * m + 1;
  for (std::size_t j = 0; j < terms; ++j) {
    sum += d * d;
    if (j + 1 < terms) d += s(j + m) - s(j);
  }
  const double tau = static_cast<double>(m) * tau0;
  return static_cast<double>(sum) /
         (2.0 * static_cast<double>(m * m) * tau * tau * static_cast<double>(terms));
}

TEST(AllanDeviations, FarTausTraversedByColumnsEqualTheLiteralSp1065Formula) {
  // m ≥ 2^14 (multiples of 256) run as a column traversal: octave chains, a lone τ that is not
  // a power of two (3·2^14), partial strips and columns at the end of the data.
  const std::vector<double> x = TestPhase(200'001, 17);
  const double tau0 = 0.5;
  const std::map<Statistic, std::vector<int>> cases = {
      {Statistic::kOadev, {16384, 32768, 65536, 49152, 99840}},
      {Statistic::kTotdev, {16384, 32768, 65536, 49152}},
      {Statistic::kOhdev, {16384, 32768, 49152, 66560}},
      {Statistic::kMdev, {16384, 32768, 49152, 66560}}};
  for (const auto& [statistic, m] : cases) {
    SCOPED_TRACE(std::string(StatisticKey(statistic)));
    const std::vector<AllanPoint> points = Compute(statistic, x, tau0, m);
    for (std::size_t k = 0; k < m.size(); ++k) {
      const double expected = std::sqrt(
          statistic == Statistic::kMdev ? SlidingWindowMvar(x, tau0, static_cast<std::size_t>(m[k]))
                                        : LiteralVariance(statistic, x, tau0, m[k]));
      // As above: 1e-9.
      EXPECT_NEAR(points[k].deviation, expected, 1e-9 * expected) << "m = " << m[k];
    }
  }
}

TEST(AllanDeviations, OneCallForSeveralStatisticsEqualsOneCallEach) {
  // 5000 points: every τ tiled; 300001: the τ from m = 2^14 on traversed by columns, in chains
  // that differ between the calls (TOTDEV adds m = 2^17 to OADEV's second differences).
  for (const std::size_t n : {std::size_t{5000}, std::size_t{300'001}}) {
    SCOPED_TRACE(n);
    const std::vector<double> x = TestPhase(n, 11);
    const PhaseSeries series(x, 1.0);
    std::vector<AllanRequest> requests;
    for (Statistic s :
         {Statistic::kAdev, Statistic::kOadev, Statistic::kMdev, Statistic::kTdev, Statistic::kHdev,
          Statistic::kOhdev, Statistic::kTotdev, Statistic::kMtotdev, Statistic::kTtotdev,
          Statistic::kHtotdev, Statistic::kTheo1}) {
      std::vector<int> m = AveragingFactors(TauGrid::kOctave, s, x.size());
      // The O(N·m) statistics up to m = 64 only on the long record.
      if (n > 5000 && (s == Statistic::kMtotdev || s == Statistic::kTtotdev ||
                       s == Statistic::kHtotdev || s == Statistic::kTheo1))
        std::erase_if(m, [](int v) { return v > 64; });
      requests.push_back({s, m});
    }
    const auto together = series.Compute(requests);
    ASSERT_EQ(together.size(), requests.size());
    for (std::size_t r = 0; r < requests.size(); ++r) {
      const auto alone = Compute(requests[r].statistic, x, 1.0, requests[r].m);
      ASSERT_EQ(alone.size(), together[r].size());
      for (std::size_t k = 0; k < alone.size(); ++k)
        // Same kernels over the same cells, summed exactly: identical.
        EXPECT_EQ(alone[k].deviation, together[r][k].deviation);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Closed forms and invariances

TEST(AllanDeviations, LinearPhaseGivesZeroForEveryStatistic) {
  // x = a + b·i: a frequency offset, which every statistic of the family ignores.
  std::vector<double> x(2000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 5.0 + 0.125 * static_cast<double>(i);
  for (Statistic s : {Statistic::kAdev, Statistic::kOadev, Statistic::kMdev, Statistic::kTdev,
                      Statistic::kHdev, Statistic::kOhdev, Statistic::kTotdev, Statistic::kMtotdev,
                      Statistic::kTtotdev, Statistic::kHtotdev, Statistic::kTheo1}) {
    for (const AllanPoint& p : Compute(s, x, 1.0, AveragingFactors(TauGrid::kOctave, s, 2000)))
      // Rounding of the ramp (≤ 250·ε per point) against y = 0.125: 1e-12.
      EXPECT_LT(p.deviation, 1e-12) << StatisticKey(s) << " m = " << p.m;
  }
}

TEST(AllanDeviations, LinearFrequencyDriftGivesDriftTimesTauOverRootTwoAndNoHadamard) {
  // x(t) = D t²/2 (D in 1/s): second differences D τ², so σ_ADEV = σ_MDEV = D τ/√2 (the
  // drift response of SP 1065 eq 7 and 14), while the third differences of the Hadamard
  // family vanish.
  const double tau0 = 0.5;
  const double drift = 2e-3;
  std::vector<double> x(3001);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i) * tau0;
    x[i] = 0.5 * drift * t * t;
  }
  const std::vector<int> m = {1, 2, 4, 8, 16, 64, 256, 512};
  for (Statistic s : {Statistic::kAdev, Statistic::kOadev, Statistic::kMdev}) {
    for (const AllanPoint& p : Compute(s, x, tau0, m))
      // Exact in exact arithmetic; x up to 2e3 against second differences of 2.5e-4 τ²: 1e-9.
      EXPECT_NEAR(p.deviation, drift * p.tau_s / std::sqrt(2.0), 1e-9 * drift * p.tau_s)
          << StatisticKey(s) << " m = " << p.m;
  }
  for (Statistic s : {Statistic::kHdev, Statistic::kOhdev})
    for (const AllanPoint& p : Compute(s, x, tau0, m))
      // Zero up to the rounding of x (|x| ≤ 2.3e3, ε|x| ~ 5e-13) over τ: 1e-11.
      EXPECT_LT(p.deviation, 1e-11) << StatisticKey(s) << " m = " << p.m;
}

TEST(AllanDeviations, TimeDeviationsAreTauOverRootThreeTimesTheModifiedOnes) {
  const std::vector<double> x = TestPhase(1000, 3);
  const std::vector<int> m = {1, 2, 4, 8, 16, 32, 64};
  const auto mdev = Mdev(x, 2.0, m);
  const auto tdev = Tdev(x, 2.0, m);
  const auto mtot = Mtotdev(x, 2.0, m);
  const auto ttot = Ttotdev(x, 2.0, m);
  for (std::size_t k = 0; k < m.size(); ++k) {
    // SP 1065 eq 15 and 28: one multiplication apart, 1e-15.
    EXPECT_NEAR(tdev[k].deviation, mdev[k].tau_s / std::sqrt(3.0) * mdev[k].deviation,
                1e-15 * tdev[k].deviation);
    EXPECT_NEAR(ttot[k].deviation, mtot[k].tau_s / std::sqrt(3.0) * mtot[k].deviation,
                1e-15 * ttot[k].deviation);
  }
}

TEST(AllanDeviations, AtTheSamplingIntervalTheAllanAndTheHadamardFamiliesEachAgree) {
  // m = 1: ADEV = OADEV = MDEV = TOTDEV (one second difference per term; TOTDEV's reflected
  // terms start at m = 2) and HDEV = OHDEV = HTOTDEV (Stable32's convention).
  const std::vector<double> x = TestPhase(777, 5);
  const std::vector<int> one = {1};
  const double adev = Adev(x, 1.0, one)[0].deviation;
  // Same sum in different orders: 1e-13.
  EXPECT_NEAR(Oadev(x, 1.0, one)[0].deviation, adev, 1e-13 * adev);
  EXPECT_NEAR(Mdev(x, 1.0, one)[0].deviation, adev, 1e-13 * adev);
  EXPECT_NEAR(Totdev(x, 1.0, one)[0].deviation, adev, 1e-13 * adev);
  const double hdev = Hdev(x, 1.0, one)[0].deviation;
  EXPECT_NEAR(Ohdev(x, 1.0, one)[0].deviation, hdev, 1e-13 * hdev);
  EXPECT_NEAR(Htotdev(x, 1.0, one)[0].deviation, hdev, 1e-13 * hdev);
}

TEST(AllanPrecision, ModifiedDeviationsKeepTheirDigitsUnderAHugeLinearPhaseRamp) {
  // 2e6 points of a random walk (σ = 1e-9 per step) on top of a ramp of 1e3 + 1e-2·i: the
  // prefix sums reach ~2e10 while the m = 1 terms are ~1e-9, 19 decades apart. MDEV, TDEV and
  // MTOTDEV ignore the ramp (a linear phase), so they must equal the ramp-free values.
  const std::size_t n = 2'000'000;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0.0, 1e-9);
  std::vector<double> noise(n);
  std::vector<double> ramped(n);
  double walk = 0;
  for (std::size_t i = 0; i < n; ++i) {
    walk += g(rng);
    noise[i] = walk;
    ramped[i] = 1e3 + 1e-2 * static_cast<double>(i) + walk;
  }
  // 16384 and 65536: traversed by columns.
  const std::vector<int> m = {1, 2, 16, 1024, 16384, 65536};
  const auto plain = Mdev(noise, 1.0, m);
  const auto with_ramp = Mdev(ramped, 1.0, m);
  const auto oadev_plain = Oadev(noise, 1.0, m);
  const auto oadev_ramp = Oadev(ramped, 1.0, m);
  for (std::size_t k = 0; k < m.size(); ++k) {
    // Rounding ramped[i] itself (ε·2e4 ≈ 4e-12 against steps of 1e-9) already moves OADEV,
    // which needs no prefix sums, by up to 4e-6 at m = 1 (measured 3.8e-6); MDEV moves as
    // much and no more (3.9e-6), so the prefix sums add nothing: 1e-5. Plain double prefix
    // sums of this record give 2.0e-6 instead of 1.0e-9 at m = 1.
    EXPECT_NEAR(with_ramp[k].deviation, plain[k].deviation, 1e-5 * plain[k].deviation)
        << "m = " << m[k];
    EXPECT_NEAR(oadev_ramp[k].deviation, oadev_plain[k].deviation, 1e-5 * oadev_plain[k].deviation)
        << "m = " << m[k];
  }
  const std::vector<int> small = {1, 4};
  const std::vector<double> head_noise(noise.begin(), noise.begin() + 20000);
  const std::vector<double> head_ramped(ramped.begin(), ramped.begin() + 20000);
  const auto mtot_plain = Mtotdev(head_noise, 1.0, small);
  const auto mtot_ramp = Mtotdev(head_ramped, 1.0, small);
  for (std::size_t k = 0; k < small.size(); ++k)
    // As above, on the first 2e4 points.
    EXPECT_NEAR(mtot_ramp[k].deviation, mtot_plain[k].deviation, 1e-5 * mtot_plain[k].deviation);
}

TEST(AllanPhaseFromFrequency, IntegratesWithCompensatedSummationFromZero) {
  // 1e7 frequencies of 0.1 at τ0 = 1 s: the exact phase at the end is 1e6 s (0.1 is not a
  // binary fraction, so a naive running sum drifts by ~1e-4 s).
  const std::vector<double> y(10'000'000, 0.1);
  const std::vector<double> x = PhaseFromFrequency(y, 1.0);
  ASSERT_EQ(x.size(), y.size() + 1);
  EXPECT_EQ(x[0], 0.0);
  // Compensated: the correctly rounded value of 1e7 × fl(0.1) = 1e6 + 5.6e-11.
  EXPECT_NEAR(x.back(), 1e6, 1e-9);
  EXPECT_NEAR(x[3], 0.3, 1e-16);
  // Rate to angle: 2 rad/s for 0.5 s at τ0 = 0.25 s is 1 rad.
  const std::vector<double> rate = {2.0, 2.0};
  EXPECT_THAT(PhaseFromFrequency(rate, 0.25), ElementsAreArray({0.0, 0.5, 1.0}));
}

// ---------------------------------------------------------------------------------------------
// Errors

// Message of the ParameterError `f` throws ("" when none).
template <typename F>
std::string ParameterErrorOf(F f) {
  try {
    f();
  } catch (const ParameterError& error) {
    return error.what();
  }
  return "";
}

TEST(AllanErrors, BadInputsAndUndefinedAveragingFactorsThrowParameterErrorsNamingTheRule) {
  const std::vector<double> x = TestPhase(100, 2);
  const std::vector<int> one = {1};
  EXPECT_THAT(ParameterErrorOf([&] { Oadev(x, 0.0, one); }), HasSubstr("tau0 = 0 s"));
  EXPECT_THAT(ParameterErrorOf([&] { Oadev(x, std::nan(""), one); }), HasSubstr("tau0"));
  std::vector<double> bad = x;
  bad[42] = std::nan("");
  EXPECT_THAT(ParameterErrorOf([&] { Mdev(bad, 1.0, one); }), HasSubstr("x[42] = nan"));
  EXPECT_THAT(ParameterErrorOf([&] { Adev(std::vector<double>{1.0}, 1.0, one); }),
              HasSubstr("N = 1"));
  EXPECT_THAT(ParameterErrorOf([&] { Oadev(x, 1.0, std::vector<int>{50}); }),
              HasSubstr("oadev: m = 50 is not defined for N = 100 phase points (rule: N - 2m"));
  EXPECT_THAT(ParameterErrorOf([&] { Theo1(x, 1.0, std::vector<int>{11}); }), HasSubstr("m even"));
  EXPECT_THAT(ParameterErrorOf([&] { Mdev(x, 1.0, std::vector<int>{0}); }), HasSubstr("m = 0"));
  // A request list is checked before anything is computed.
  const PhaseSeries series(x, 1.0);
  const std::vector<AllanRequest> requests = {{Statistic::kOadev, {1, 2}},
                                              {Statistic::kHdev, {1, 40}}};
  EXPECT_THAT(ParameterErrorOf([&] { series.Compute(requests); }), HasSubstr("hdev: m = 40"));
  EXPECT_THAT(ParameterErrorOf([&] {
                PhaseFromFrequency(std::vector<double>{1.0, INFINITY}, 1.0);
              }),
              HasSubstr("y[1] = inf"));
  EXPECT_TRUE(Oadev(x, 1.0, std::vector<int>{}).empty());
}

// ---------------------------------------------------------------------------------------------
// τ grids

TEST(AllanTauGrid, DecadeGridIsOneTwoFourPerDecadeUpToEachStatisticsLimit) {
  EXPECT_THAT(AveragingFactors(TauGrid::kDecade, Statistic::kOadev, 556990),
              ElementsAreArray({1, 2, 4, 10, 20, 40, 100, 200, 400, 1000, 2000, 4000, 10000, 20000,
                                40000, 100000}));
  // Thêo1: even m from 10 (SP 1065 eq 30), up to N − 1.
  EXPECT_THAT(AveragingFactors(TauGrid::kDecade, Statistic::kTheo1, 1001),
              ElementsAreArray({10, 20, 40, 100, 200, 400, 1000}));
  EXPECT_THAT(AveragingFactors(TauGrid::kOctave, Statistic::kTheo1, 1001),
              ElementsAreArray({16, 32, 64, 128, 256, 512}));
  EXPECT_TRUE(AveragingFactors(TauGrid::kOctave, Statistic::kTheo1, 10).empty());
  EXPECT_TRUE(AveragingFactors(TauGrid::kOctave, Statistic::kAdev, 2).empty());
}

TEST(AllanTauGrid, LimitsAreStable32sForEachStatistic) {
  // N = 1001 (PHASE.DAT): the last m of the reference files and the first one left out.
  EXPECT_EQ(MaxAveragingFactor(Statistic::kAdev, 1001), 199);
  EXPECT_EQ(MaxAveragingFactor(Statistic::kHdev, 1001), 199);
  EXPECT_EQ(MaxAveragingFactor(Statistic::kOadev, 1001), 250);
  EXPECT_EQ(MaxAveragingFactor(Statistic::kMdev, 1001), 250);
  EXPECT_EQ(MaxAveragingFactor(Statistic::kOhdev, 1001), 250);
  EXPECT_EQ(MaxAveragingFactor(Statistic::kTotdev, 1001), 500);
  EXPECT_EQ(MaxAveragingFactor(Statistic::kMtotdev, 1001), 333);
  EXPECT_EQ(MaxAveragingFactor(Statistic::kTheo1, 1001), 1000);
  EXPECT_EQ(MaxAveragingFactor(Statistic::kTheo1, 1000), 998);
  EXPECT_FALSE(IsAllowedAveragingFactor(Statistic::kTheo1, 1001, 8));
  EXPECT_FALSE(IsAllowedAveragingFactor(Statistic::kTheo1, 1001, 13));
  EXPECT_TRUE(IsAllowedAveragingFactor(Statistic::kTheo1, 1001, 998));
  // Within the limits every statistic is defined.
  for (Statistic s : {Statistic::kAdev, Statistic::kOadev, Statistic::kMdev, Statistic::kTdev,
                      Statistic::kHdev, Statistic::kOhdev, Statistic::kTotdev, Statistic::kMtotdev,
                      Statistic::kTtotdev, Statistic::kHtotdev, Statistic::kTheo1})
    for (std::size_t n : {12u, 13u, 1001u, 55688u})
      EXPECT_GE(TermCount(s, n, MaxAveragingFactor(s, n)), 1) << StatisticKey(s) << " N " << n;
}

TEST(AllanTauGrid, AllPerDecadeAndExplicitListsKeepTheAllowedAndReportTheRest) {
  EXPECT_THAT(AveragingFactors(TauGrid::kAll, Statistic::kHdev, 23),
              ElementsAreArray({1, 2, 3, 4}));
  EXPECT_THAT(AveragingFactors(TauGrid::kAll, Statistic::kTheo1, 17),
              ElementsAreArray({10, 12, 14, 16}));
  EXPECT_THAT(
      ParameterErrorOf([] { AveragingFactors(TauGrid::kAll, Statistic::kOadev, 2'000'000); }),
      HasSubstr("O(N^2)"));
  EXPECT_THAT(
      ParameterErrorOf([] { AveragingFactors(TauGrid::kExplicit, Statistic::kOadev, 100); }),
      HasSubstr("SelectAveragingFactors"));
  EXPECT_THAT(
      ParameterErrorOf([] { AveragingFactors(TauGrid::kPerDecade, Statistic::kOadev, 100); }),
      HasSubstr("per_decade = 0"));
  // Five per decade: 10^(k/5) rounded, duplicates removed.
  EXPECT_THAT(AveragingFactors(TauGrid::kPerDecade, Statistic::kOadev, 1001, 5),
              ElementsAreArray({1, 2, 3, 4, 6, 10, 16, 25, 40, 63, 100, 158}));

  const TauSelection chosen =
      SelectAveragingFactors(Statistic::kOadev, 1001, std::vector<int>{300, 4, 0, 1, 4, 251, 250});
  EXPECT_THAT(chosen.m, ElementsAreArray({1, 4, 250}));
  EXPECT_THAT(chosen.dropped, ElementsAreArray({300, 0, 251}));
  // τ in seconds: 30 s at τ0 = 10 s is m = 3; Thêo1's τ is 0.75·m·τ0.
  const TauSelection taus =
      SelectTaus(Statistic::kOadev, 1001, 10.0, std::vector<double>{30.0, 31.0, 1e6});
  EXPECT_THAT(taus.m, ElementsAreArray({3}));
  EXPECT_THAT(taus.dropped, ElementsAreArray({100000}));
  EXPECT_THAT(SelectTaus(Statistic::kTheo1, 1001, 1.0, std::vector<double>{7.5, 150.0}).m,
              ElementsAreArray({10, 200}));
  EXPECT_THAT(
      ParameterErrorOf([] { SelectTaus(Statistic::kOadev, 10, 1.0, std::vector<double>{-1}); }),
      HasSubstr("tau = -1 s"));
}

TEST(AllanStatistic, KeysRoundTripAndUnknownKeysAreRejected) {
  for (Statistic s : {Statistic::kAdev, Statistic::kOadev, Statistic::kMdev, Statistic::kTdev,
                      Statistic::kHdev, Statistic::kOhdev, Statistic::kTotdev, Statistic::kMtotdev,
                      Statistic::kTtotdev, Statistic::kHtotdev, Statistic::kTheo1})
    EXPECT_EQ(ParseStatistic(StatisticKey(s)), s);
  EXPECT_EQ(StatisticKey(Statistic::kTheo1), "theo1");
  EXPECT_FALSE(ParseStatistic("ADEV").has_value());
  EXPECT_FALSE(ParseStatistic("mtie").has_value());
}

}  // namespace
}  // namespace gyrolab::reduction::allan

namespace gyrolab::reduction::allan {
namespace {

TEST(AllanThreads, ResultsAreIdenticalOnOneAndSeveralThreads) {
  // The fused pass adds its partial sums exactly (detail::ExactSum), so whichever thread sums
  // which tiles and columns, the sums, and every deviation, must agree bit for bit. m = 65536
  // is traversed by columns.
  RandomStream random(9, "threads");
  std::vector<double> x(1'000'001);
  double phase = 0;
  for (auto& v : x) v = phase += random.Gaussian();
  const std::vector<int> m = {1, 2, 4, 8, 16, 32, 64, 128, 1024, 65536};
  std::vector<AllanRequest> requests;
  for (Statistic s : {Statistic::kOadev, Statistic::kMdev, Statistic::kOhdev, Statistic::kTotdev}) {
    requests.push_back({s, m});
  }
  detail::SetFusedPassThreads(1);
  const auto one = PhaseSeries(x, 1.0).Compute(requests);
  detail::SetFusedPassThreads(3);
  const auto three = PhaseSeries(x, 1.0).Compute(requests);
  detail::SetFusedPassThreads(0);
  ASSERT_EQ(one.size(), three.size());
  for (std::size_t r = 0; r < one.size(); ++r) {
    for (std::size_t k = 0; k < one[r].size(); ++k) {
      EXPECT_EQ(one[r][k].deviation, three[r][k].deviation) << r << " " << k;
    }
  }
}

}  // namespace
}  // namespace gyrolab::reduction::allan
