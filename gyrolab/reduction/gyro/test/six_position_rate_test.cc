// Six-position rate test reduction (eq 53-55): exact inversion of eq 47-52, recovery of known
// coefficients within the reduction's own uncertainty, batch means under correlated drift,
// errors, figures and report.
#include "gyrolab/reduction/gyro/six_position_rate.h"

#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/records/six_position.h"
#include "gyrolab/reduction/gyro/test/synthetic_rate_record.h"

namespace gyrolab::reduction {
namespace {

using testing::GyroCoefficients;
using ::testing::HasSubstr;
using testing::MakeRateTestRecord;
using testing::SixPositionSegments;
using testing::SyntheticOptions;
using testing::TypicalGyro;

const double kDegPerH = units::deg_per_h.si();  // 1 °/h in rad/s

// Message of the ReductionError `f` throws ("" when none).
template <typename F>
std::string ReductionErrorOf(F f) {
  try {
    f();
  } catch (const ReductionError& error) {
    return error.what();
  }
  return "";
}

// A record with one segment of `n` equal samples per position, currents J[0..5] in A.
records::TestRecord RecordFromCurrents(const std::vector<double>& J, double latitude_rad,
                                       std::size_t n = 3) {
  records::TestRecord record;
  record.site.latitude_rad = latitude_rad;
  records::Channel current{"torquer_current", {}};
  for (int p = 1; p <= 6; ++p) {
    records::Segment segment;
    segment.position = p;
    segment.label = records::SixPositionLabel(p);
    segment.orientation = records::SixPositionOrientation(p);
    segment.begin = current.values.size();
    for (std::size_t i = 0; i < n; ++i)
      current.values.push_back(J[static_cast<std::size_t>(p - 1)]);
    segment.end = current.values.size();
    record.segments.push_back(segment);
  }
  record.readouts = {current};
  return record;
}

TEST(ReduceSixPositionRateTest, InvertsHandbookEquations47To52ForHandComputedCurrents) {
  // Currents written directly from eq 47-52 with ω_e cos λ, ω_e sin λ computed here (not by
  // the earth module), so the signs of the reduction are checked against the handbook's.
  const double lat = (40.88 * units::deg).si();
  const double wh = earth::kEarthRate * std::cos(lat), wv = earth::kEarthRate * std::sin(lat);
  const double K = 0.6 * kDegPerH / units::mA.si();
  const double MU_IA = 0.35 * kDegPerH, MU_SA = -0.22 * kDegPerH;
  const double R_SAV = 0.12 * kDegPerH, R_IAV = 0.10 * kDegPerH, R_OAV = 0.08 * kDegPerH;
  const std::vector<double> J{(-MU_IA + R_SAV) / K,      (MU_IA + R_SAV) / K,
                              (-MU_SA + R_IAV + wv) / K, (MU_SA + R_IAV - wv) / K,
                              (R_OAV + wh) / K,          (R_OAV - wh) / K};
  const SixPositionRateResult r = ReduceSixPositionRateTest(RecordFromCurrents(J, lat));
  // Round-off only: a few ulps of the currents relative to their differences, < 1e-12.
  EXPECT_NEAR(r.K.value, K, 1e-12 * K);
  EXPECT_NEAR(r.MU_IA.value, MU_IA, 1e-12 * std::fabs(MU_IA));
  EXPECT_NEAR(r.MU_SA.value, MU_SA, 1e-12 * std::fabs(MU_SA));
  EXPECT_NEAR(r.R_SAV.value, R_SAV, 1e-12 * R_SAV);
  EXPECT_NEAR(r.R_IAV.value, R_IAV, 1e-12 * R_IAV);
  EXPECT_NEAR(r.R_OAV.value, R_OAV, 1e-12 * R_OAV);
  // Equal samples: every position mean is exact and has zero uncertainty.
  EXPECT_EQ(r.K.uncertainty, 0.0);
}

TEST(ReduceSixPositionRateTest, RecoversKnownCoefficientsExactlyFromNoiseFreeSyntheticCurrents) {
  const GyroCoefficients c = TypicalGyro();
  const double R_SAV = 0.12 * kDegPerH, R_IAV = -0.05 * kDegPerH, R_OAV = 0.08 * kDegPerH;
  SyntheticOptions options;
  const SixPositionRateResult r = ReduceSixPositionRateTest(
      MakeRateTestRecord(SixPositionSegments(R_SAV, R_IAV, R_OAV), c, options));
  // Relative 1e-12: round-off of the model currents and of 200-sample means (~1e-14).
  EXPECT_NEAR(r.K.value, c.K, 1e-12 * c.K);
  EXPECT_NEAR(r.MU_IA.value, c.MU_IA, 1e-12 * std::fabs(c.MU_IA));
  EXPECT_NEAR(r.MU_SA.value, c.MU_SA, 1e-12 * std::fabs(c.MU_SA));
  EXPECT_NEAR(r.R_SAV.value, R_SAV, 1e-12 * std::fabs(R_SAV));
  EXPECT_NEAR(r.R_IAV.value, R_IAV, 1e-12 * std::fabs(R_IAV));
  EXPECT_NEAR(r.R_OAV.value, R_OAV, 1e-12 * std::fabs(R_OAV));
  EXPECT_TRUE(r.quality_flags.empty()) << r.Report();
}

// Pulls (estimate − truth)/uncertainty of the six coefficients for one noisy record.
std::vector<double> Pulls(const GyroCoefficients& c, const SyntheticOptions& options,
                          const SixPositionRateOptions& reduce = {}) {
  const double R_SAV = 0.12 * kDegPerH, R_IAV = -0.05 * kDegPerH, R_OAV = 0.08 * kDegPerH;
  const SixPositionRateResult r = ReduceSixPositionRateTest(
      MakeRateTestRecord(SixPositionSegments(R_SAV, R_IAV, R_OAV), c, options), reduce);
  const Estimate* e[6] = {&r.K, &r.R_OAV, &r.MU_IA, &r.MU_SA, &r.R_SAV, &r.R_IAV};
  const double truth[6] = {c.K, R_OAV, c.MU_IA, c.MU_SA, R_SAV, R_IAV};
  std::vector<double> pulls;
  for (int i = 0; i < 6; ++i) pulls.push_back((e[i]->value - truth[i]) / e[i]->uncertainty);
  return pulls;
}

double Mean(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double Rms(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return std::sqrt(s / static_cast<double>(x.size()));
}

TEST(ReduceSixPositionRateTest, RecoveredCoefficientsLieWithinTheirOwnUncertaintyOverTwentySeeds) {
  const GyroCoefficients c = TypicalGyro();
  SyntheticOptions options;
  options.samples = 400;
  options.white_A = 0.02 * kDegPerH / c.K;  // 0.02 °/h per 1 s sample, 0.033 mA
  SixPositionRateOptions reduce;
  reduce.batches = 20;
  std::vector<double> all;
  int beyond_3 = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    options.seed = seed;
    for (double pull : Pulls(c, options, reduce)) {
      all.push_back(pull);
      // The uncertainty is estimated from 20 batch means, so a pull is t-distributed with ~19
      // degrees of freedom: P(|t₁₉| > 5) = 8e-5, so P(any of 120 beyond 5) ≈ 1 %.
      EXPECT_LT(std::fabs(pull), 5.0) << "seed " << seed;
      if (std::fabs(pull) > 3.0) ++beyond_3;
    }
  }
  // "Within 3σ": P(|t₁₉| > 3) = 0.0074, 0.9 of 120 expected; P(more than 3) ≈ 1.3 %.
  EXPECT_LE(beyond_3, 3);
  // Pull distribution: mean 0 ± 3/√120 and standard deviation 1 within the 99.7 % range of
  // √(χ²₁₂₀/120), [0.80, 1.19], widened to [0.75, 1.25] because the 20-batch uncertainty is
  // itself estimated (t₁₉ pulls have standard deviation √(19/17) = 1.06) and the six pulls of
  // a seed share the K term (fewer independent pulls). 10 other sets of 20 seeds gave
  // 0.94-1.15.
  EXPECT_NEAR(Mean(all), 0.0, 3.0 / std::sqrt(120.0));
  EXPECT_GT(Rms(all), 0.75);
  EXPECT_LT(Rms(all), 1.25);
}

TEST(ReduceSixPositionRateTest,
     BatchMeansUncertaintyHoldsUnderGaussMarkovDriftWhereSigmaOverRootNFails) {
  // Correlated (Gauss-Markov, τ = 5 s) current noise sampled at 1 s: the variance of a mean is
  // (1 + φ)/(1 − φ) = 10 times σ²/n (φ = e^(−1/5)), so σ/√n is √10 too small. Batches of
  // 100 samples (20 τ) make the batch means nearly independent.
  const GyroCoefficients c = TypicalGyro();
  SyntheticOptions options;
  options.samples = 1000;
  options.markov_A = 0.05 * kDegPerH / c.K;
  options.markov_tau_s = 5.0;
  std::vector<double> all;
  double ratio_sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    options.seed = seed;
    const auto pulls = Pulls(c, options);
    all.insert(all.end(), pulls.begin(), pulls.end());
    const SixPositionRateResult r =
        ReduceSixPositionRateTest(MakeRateTestRecord(SixPositionSegments(), c, options));
    for (const PositionMean& p : r.positions) {
      ratio_sum += p.uncertainty_A / (p.std_current_A / std::sqrt(static_cast<double>(p.samples)));
    }
  }
  // Batch means see the √10 = 3.2 inflation (the batch-means estimate is biased low by ~2τ/m
  // ≈ 10 %, and scatters ±25 % per position; mean of 120 within [2.6, 3.6]; 10 other sets of
  // 20 seeds gave 2.88-3.13).
  EXPECT_GT(ratio_sum / 120.0, 2.6);
  EXPECT_LT(ratio_sum / 120.0, 3.6);
  // Pulls with the batch-means uncertainty: rms 1 within [0.8, 1.45]: the χ²₁₂₀ range
  // [0.80, 1.19] shifted by the 10-batch t₉ pulls (standard deviation √(9/7) = 1.13) and the
  // ~10 % batch-means bias. 10 other sets of 20 seeds gave 0.95-1.23.
  EXPECT_GT(Rms(all), 0.8);
  EXPECT_LT(Rms(all), 1.45);
}

TEST(ReduceSixPositionRateTest, FlagsPositionsWithFewerThanTwoSamplesPerBatch) {
  SyntheticOptions options;
  options.samples = 15;
  options.white_A = 1e-6;
  const SixPositionRateResult r =
      ReduceSixPositionRateTest(MakeRateTestRecord(SixPositionSegments(), TypicalGyro(), options));
  ASSERT_EQ(r.quality_flags.size(), 6u);
  EXPECT_THAT(r.quality_flags[0], HasSubstr("fewer than 2·batches = 20"));
  // The fallback σ/√n.
  EXPECT_DOUBLE_EQ(r.positions[0].uncertainty_A, r.positions[0].std_current_A / std::sqrt(15.0));
}

TEST(ReduceSixPositionRateTest, FlagsStronglyCorrelatedBatchMeans) {
  // A current ramp (thermal drift) makes successive batch means correlated (lag-1 ≈ 0.85 for
  // 20 batches of a trend, above the 0.51 limit).
  const GyroCoefficients c = TypicalGyro();
  SyntheticOptions options;
  options.samples = 400;
  options.white_A = 1e-7;
  options.ramp_A_per_s = 1e-8;
  SixPositionRateOptions reduce;
  reduce.batches = 20;
  const SixPositionRateResult r =
      ReduceSixPositionRateTest(MakeRateTestRecord(SixPositionSegments(), c, options), reduce);
  ASSERT_FALSE(r.quality_flags.empty());
  EXPECT_THAT(r.quality_flags[0], HasSubstr("lag-1 autocorrelation"));
}

TEST(ReduceSixPositionRateTest, NamesAMissingPosition) {
  records::TestRecord record = MakeRateTestRecord(SixPositionSegments(), TypicalGyro(), {});
  record.segments.erase(record.segments.begin() + 3);
  const std::string message = ReductionErrorOf([&] { ReduceSixPositionRateTest(record); });
  EXPECT_THAT(message, HasSubstr("lacks position(s) (4) OA N, IA Down, SA E"));
  EXPECT_THAT(message, HasSubstr("record the capture current in all six positions"));
}

TEST(ReduceSixPositionRateTest, RejectsEqualCurrentsInPositionsFiveAndSix) {
  const double lat = 0.7;
  std::vector<double> J{1e-3, 2e-3, 3e-3, 4e-3, 5e-3, 5e-3};
  std::string message =
      ReductionErrorOf([&] { ReduceSixPositionRateTest(RecordFromCurrents(J, lat)); });
  EXPECT_THAT(message, HasSubstr("positions 5 and 6 have equal currents"));
  EXPECT_THAT(message, HasSubstr("check that the current channel"));
  // A difference of 1e-13 relative is rounding, not earth rate.
  J[5] = 5e-3 * (1.0 + 1e-13);
  message = ReductionErrorOf([&] { ReduceSixPositionRateTest(RecordFromCurrents(J, lat)); });
  EXPECT_THAT(message, HasSubstr("K = 2 ω_e cos λ / (J5 − J6) is undetermined"));
  // 1e-11 relative is determined (if weakly).
  J[5] = 5e-3 * (1.0 + 1e-11);
  EXPECT_NO_THROW(ReduceSixPositionRateTest(RecordFromCurrents(J, lat)));
}

TEST(ReduceSixPositionRateTest, RejectsALatitudeAtAPole) {
  const std::vector<double> J{1e-3, 2e-3, 3e-3, 4e-3, 5e-3, 6e-3};
  const std::string message = ReductionErrorOf(
      [&] { ReduceSixPositionRateTest(RecordFromCurrents(J, (90.0 * units::deg).si())); });
  EXPECT_THAT(message, HasSubstr("at a pole"));
  EXPECT_THAT(message, HasSubstr("test away from the poles"));
}

TEST(ReduceSixPositionRateTest, RejectsASegmentWithoutSamples) {
  records::TestRecord record = MakeRateTestRecord(SixPositionSegments(), TypicalGyro(), {});
  // Position 6 ends where it begins (its samples are left outside every segment).
  record.segments[5].end = record.segments[5].begin;
  const std::string message = ReductionErrorOf([&] { ReduceSixPositionRateTest(record); });
  EXPECT_THAT(message, HasSubstr("has no samples"));
  EXPECT_THAT(message, HasSubstr("record the capture current in that position"));
}

TEST(ReduceSixPositionRateTest, RejectsAPositionTwiceAndAWrongOrientation) {
  records::TestRecord record = MakeRateTestRecord(SixPositionSegments(), TypicalGyro(), {});
  record.segments[1].position = 1;
  EXPECT_THAT(ReductionErrorOf([&] { ReduceSixPositionRateTest(record); }),
              HasSubstr("position 1 appears in two segments"));
  record = MakeRateTestRecord(SixPositionSegments(), TypicalGyro(), {});
  record.segments[4].orientation = records::SixPositionOrientation(6);
  EXPECT_THAT(ReductionErrorOf([&] { ReduceSixPositionRateTest(record); }),
              HasSubstr("is position 5 but its orientation is OA Up, IA S, SA W"));
}

TEST(ReduceSixPositionRateTest, RejectsBadOptionsAndAMissingChannel) {
  const records::TestRecord record = MakeRateTestRecord(SixPositionSegments(), TypicalGyro(), {});
  SixPositionRateOptions options;
  options.batches = 1;
  EXPECT_THROW(ReduceSixPositionRateTest(record, options), ParameterError);
  options = {};
  options.current_channel = "";
  EXPECT_THROW(ReduceSixPositionRateTest(record, options), ParameterError);
  options.current_channel = "pickoff_voltage";
  EXPECT_THROW(ReduceSixPositionRateTest(record, options), InputError);
}

TEST(SixPositionRateResult, FiguresAreInDegreesPerHourAndPerMilliampere) {
  const GyroCoefficients c = TypicalGyro();
  const SixPositionRateResult r =
      ReduceSixPositionRateTest(MakeRateTestRecord(SixPositionSegments(), c, {}));
  const Figures figures = r.ToFigures();
  ASSERT_EQ(figures.size(), 6u);
  const char* names[6] = {"K", "R_OAV", "MU_IA", "MU_SA", "R_SAV", "R_IAV"};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(figures[static_cast<std::size_t>(i)].name, names[i]);
  EXPECT_EQ(figures[0].unit, "deg/h/mA");
  EXPECT_EQ(figures[2].unit, "deg/h");
  // TypicalGyro: K = 0.6 °/h/mA, MU_IA = 0.35 °/h, MU_SA = −0.22 °/h, R = 0.10 °/h; the
  // conversion back to engineering units is a couple of roundings (1e-12 relative).
  EXPECT_NEAR(figures[0].value, 0.6, 1e-12);
  EXPECT_NEAR(figures[2].value, 0.35, 1e-12);
  EXPECT_NEAR(figures[3].value, -0.22, 1e-12);
  EXPECT_NEAR(figures[4].value, 0.10, 1e-12);
}

TEST(SixPositionRateResult, ReportShowsFiguresUnitsPositionsAndFlags) {
  SyntheticOptions options;
  options.white_A = 1e-5;
  const std::string report =
      ReduceSixPositionRateTest(MakeRateTestRecord(SixPositionSegments(), TypicalGyro(), options))
          .Report();
  EXPECT_THAT(report, HasSubstr("eq 53-55"));
  EXPECT_THAT(report, HasSubstr("deg/h/mA"));
  EXPECT_THAT(report, HasSubstr("R_IAV"));
  EXPECT_THAT(report, HasSubstr("(6) OA Up, IA S, SA W"));
  EXPECT_THAT(report, HasSubstr("quality flags"));
}

TEST(ReduceSixPositionRateTest, ReducesTheExampleLabFileToItsGeneratingCoefficients) {
  // examples/data/six_position_currents.csv states in its comments the coefficients it was
  // generated with: K = 0.6 °/h/mA, R_SAV = 0.12, R_IAV = 0.10, R_OAV = 0.08, MU_IA = 0.35,
  // MU_SA = −0.22 °/h, white noise 0.02 °/h per sample.
  const records::TestRecord record = records::LoadRecordCsv(
      std::string(GYROLAB_SOURCE_DIR) + "/examples/data/six_position_currents.csv");
  const SixPositionRateResult r = ReduceSixPositionRateTest(record);
  const Figures f = r.ToFigures();
  const double truth[6] = {0.6, 0.08, 0.35, -0.22, 0.12, 0.10};
  for (std::size_t i = 0; i < 6; ++i) {
    // Within 4σ of the reduction's own uncertainty (2-sample batches: t-like with 9 dof).
    EXPECT_NEAR(f[i].value, truth[i], 4.0 * f[i].uncertainty) << f[i].name;
  }
}

}  // namespace
}  // namespace gyrolab::reduction
