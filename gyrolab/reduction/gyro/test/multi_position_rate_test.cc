// Multi-position rate test (weighted least squares of the eq 46 model): agreement with the
// closed form, 8- and 12-position sets with S, uncertainty checks, dropped terms and errors.
#include "gyrolab/reduction/gyro/multi_position_rate.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/gyro/six_position_rate.h"
#include "gyrolab/reduction/gyro/test/synthetic_rate_record.h"

namespace gyrolab::reduction {
namespace {

using testing::GyroCoefficients;
using ::testing::HasSubstr;
using testing::MakeRateTestRecord;
using testing::SixPositionSegments;
using testing::SyntheticOptions;
using testing::SyntheticSegment;
using testing::Tilted;
using testing::TypicalGyro;

const double kDegPerH = units::deg_per_h.si();  // 1 °/h in rad/s
const Eigen::Vector3d kN(1, 0, 0), kE(0, 1, 0), kS(-1, 0, 0), kW(0, -1, 0), kUp(0, 0, -1),
    kDown(0, 0, 1);

// A gyro with an anisoelastic term: S = 0.05 °/h/g² (standard g).
GyroCoefficients GyroWithS() {
  GyroCoefficients c = TypicalGyro();
  c.S = (0.05 * units::deg_per_h_per_g2).si();
  return c;
}

SyntheticSegment Segment(int position, const records::GyroOrientation& o) {
  SyntheticSegment s;
  s.position = position;
  s.orientation = o;
  return s;
}

// The six handbook positions plus two with OA east and IA 45° from vertical (IA up-north and
// up-south), where a_i·a_s = ∓g²/2 determines S.
std::vector<SyntheticSegment> EightPositions() {
  std::vector<SyntheticSegment> segments = SixPositionSegments();
  const double q = std::numbers::pi / 4;
  segments.push_back(Segment(7, Tilted(kE, kN, kUp, q)));
  segments.push_back(Segment(8, Tilted(kE, kS, kUp, q)));
  return segments;
}

// Twelve: the eight, OA east with IA north and IA up, and two 45° tilts with OA north.
std::vector<SyntheticSegment> TwelvePositions() {
  std::vector<SyntheticSegment> segments = EightPositions();
  segments.push_back(Segment(9, Tilted(kE, kN, kUp, 0.0)));
  segments.push_back(Segment(10, Tilted(kE, kN, kUp, std::numbers::pi / 2)));
  segments.push_back(Segment(11, Tilted(kN, kE, kUp, std::numbers::pi / 4)));
  segments.push_back(Segment(12, Tilted(kN, kW, kDown, std::numbers::pi / 4)));
  return segments;
}

std::string ReductionErrorOf(const records::TestRecord& record,
                             const MultiPositionRateOptions& options = {}) {
  try {
    ReduceMultiPositionRateTest(record, options);
  } catch (const ReductionError& error) {
    return error.what();
  }
  return "";
}

TEST(ReduceMultiPositionRateTest, GivesTheClosedFormsKAndMassUnbalancesForTheSixPositions) {
  // With equal restraints and no noise both recover the truth; with noise and even unequal
  // restraints K, MU_IA and MU_SA are the same linear combinations of J (the three sums only
  // inform R), so they agree to round-off, uncertainties included.
  const GyroCoefficients c = TypicalGyro();
  SyntheticOptions options;
  const records::TestRecord exact = MakeRateTestRecord(SixPositionSegments(), c, options);
  const SixPositionRateResult closed = ReduceSixPositionRateTest(exact);
  const MultiPositionRateResult fitted = ReduceMultiPositionRateTest(exact);
  // Round-off of QR on six rows and of the means, 1e-12 relative.
  EXPECT_NEAR(fitted.K.value, closed.K.value, 1e-12 * c.K);
  EXPECT_NEAR(fitted.K.value, c.K, 1e-12 * c.K);
  EXPECT_NEAR(fitted.MU_IA.value, c.MU_IA, 1e-12 * std::fabs(c.MU_IA));
  EXPECT_NEAR(fitted.MU_SA.value, c.MU_SA, 1e-12 * std::fabs(c.MU_SA));
  EXPECT_NEAR(fitted.R.value, c.R, 1e-12 * c.R);
  EXPECT_NEAR(fitted.R.value, closed.R_OAV.value, 1e-12 * c.R);

  // The same noise sequence in every position gives six equal uncertainties σ_k. With equal
  // weights the sums J1+J2, J3+J4, J5+J6 (which inform only R) are uncorrelated with the
  // differences (which give s, sU_i, sU_s), so least squares reduces to eq 53-54 exactly, even
  // with unequal restraints: K, MU and their uncertainties agree to round-off.
  options.white_A = 0.02 * kDegPerH / c.K;
  options.samples = 400;
  options.same_noise_in_every_segment = true;
  const records::TestRecord equal_sigma = MakeRateTestRecord(
      SixPositionSegments(0.12 * kDegPerH, 0.10 * kDegPerH, 0.08 * kDegPerH), c, options);
  const SixPositionRateResult a = ReduceSixPositionRateTest(equal_sigma);
  const MultiPositionRateResult b = ReduceMultiPositionRateTest(equal_sigma);
  // Round-off of QR vs the closed form, and of the σ_k (equal to ~1e-13), well below 1e-9.
  EXPECT_NEAR(b.K.value, a.K.value, 1e-9 * a.K.value);
  EXPECT_NEAR(b.MU_IA.value, a.MU_IA.value, 1e-9 * std::fabs(a.MU_IA.value));
  EXPECT_NEAR(b.MU_SA.value, a.MU_SA.value, 1e-9 * std::fabs(a.MU_SA.value));
  EXPECT_NEAR(b.K.uncertainty, a.K.uncertainty, 1e-9 * a.K.uncertainty);
  EXPECT_NEAR(b.MU_IA.uncertainty, a.MU_IA.uncertainty, 1e-9 * a.MU_IA.uncertainty);
  EXPECT_NEAR(b.MU_SA.uncertainty, a.MU_SA.uncertainty, 1e-9 * a.MU_SA.uncertainty);
  // R = K·ΣJ/6: the mean of the closed form's three restraints.
  const double mean_restraint = (a.R_SAV.value + a.R_IAV.value + a.R_OAV.value) / 3.0;
  EXPECT_NEAR(b.R.value, mean_restraint, 1e-9 * std::fabs(mean_restraint));
}

TEST(ReduceMultiPositionRateTest, AgreesWithTheClosedFormWithinTheirDifferenceUncertainty) {
  // Independent noise, equal restraints: least squares also uses R from positions 1-4 to
  // calibrate K, so it differs from the closed form; as the efficient estimator its difference
  // from the closed form has variance u_CF² − u_LS² (Hausman). 20 seeds × 3 coefficients within
  // 4 such σ (P(any of 60 beyond) ≈ 0.4 % for normal differences, a few % for the t-like ones
  // of estimated σ's; 10 other sets of 20 seeds gave at most 3.4).
  const GyroCoefficients c = TypicalGyro();
  SyntheticOptions options;
  options.white_A = 0.02 * kDegPerH / c.K;
  options.samples = 400;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    options.seed = seed;
    const records::TestRecord record = MakeRateTestRecord(SixPositionSegments(), c, options);
    const SixPositionRateResult a = ReduceSixPositionRateTest(record);
    const MultiPositionRateResult b = ReduceMultiPositionRateTest(record);
    const Estimate* cf[3] = {&a.K, &a.MU_IA, &a.MU_SA};
    const Estimate* ls[3] = {&b.K, &b.MU_IA, &b.MU_SA};
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(ls[i]->uncertainty, cf[i]->uncertainty * (1.0 + 1e-12)) << seed;
      const double u_difference = std::sqrt(cf[i]->uncertainty * cf[i]->uncertainty -
                                            ls[i]->uncertainty * ls[i]->uncertainty);
      EXPECT_LT(std::fabs(ls[i]->value - cf[i]->value), 4.0 * u_difference) << seed << " " << i;
    }
  }
}

TEST(ReduceMultiPositionRateTest, DropsSForTheSixPositionsWithAQualityNote) {
  const MultiPositionRateResult r =
      ReduceMultiPositionRateTest(MakeRateTestRecord(SixPositionSegments(), TypicalGyro(), {}));
  ASSERT_EQ(r.dropped_terms, std::vector<std::string>{"S"});
  EXPECT_TRUE(std::isnan(r.S.value));
  EXPECT_TRUE(std::isnan(r.covariance(4, 4)));
  bool noted = false;
  for (const std::string& flag : r.quality_flags)
    noted = noted || flag.find("S (anisoelastic") == 0;
  EXPECT_TRUE(noted) << r.Report();
  EXPECT_EQ(r.degrees_of_freedom, 2);  // 6 positions, 4 terms
  for (const Figure& f : r.ToFigures()) EXPECT_NE(f.name, "S");
}

TEST(ReduceMultiPositionRateTest, RecoversAllFiveCoefficientsExactlyFromEightPositions) {
  const GyroCoefficients c = GyroWithS();
  const MultiPositionRateResult r =
      ReduceMultiPositionRateTest(MakeRateTestRecord(EightPositions(), c, SyntheticOptions{}));
  EXPECT_TRUE(r.dropped_terms.empty());
  // Noise-free: QR round-off on 8 well-conditioned rows, 1e-12 relative.
  EXPECT_NEAR(r.K.value, c.K, 1e-12 * c.K);
  EXPECT_NEAR(r.R.value, c.R, 1e-12 * c.R);
  EXPECT_NEAR(r.MU_IA.value, c.MU_IA, 1e-12 * std::fabs(c.MU_IA));
  EXPECT_NEAR(r.MU_SA.value, c.MU_SA, 1e-12 * std::fabs(c.MU_SA));
  EXPECT_NEAR(r.S.value, c.S, 1e-12 * c.S);
  for (const SegmentResidual& residual : r.residuals) {
    EXPECT_NEAR(residual.residual_A, 0.0, 1e-15);  // QR round-off, 1e-13 of the ~19 mA currents
  }
}

TEST(ReduceMultiPositionRateTest, RecoversAllFiveCoefficientsExactlyFromTwelvePositions) {
  const GyroCoefficients c = GyroWithS();
  const MultiPositionRateResult r =
      ReduceMultiPositionRateTest(MakeRateTestRecord(TwelvePositions(), c, SyntheticOptions{}));
  EXPECT_EQ(r.degrees_of_freedom, 7);
  // 1e-12 relative, as for eight positions.
  EXPECT_NEAR(r.K.value, c.K, 1e-12 * c.K);
  EXPECT_NEAR(r.R.value, c.R, 1e-12 * c.R);
  EXPECT_NEAR(r.MU_IA.value, c.MU_IA, 1e-12 * std::fabs(c.MU_IA));
  EXPECT_NEAR(r.MU_SA.value, c.MU_SA, 1e-12 * std::fabs(c.MU_SA));
  EXPECT_NEAR(r.S.value, c.S, 1e-12 * c.S);
  const Figures f = r.ToFigures();
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[4].name, "S");
  EXPECT_EQ(f[4].unit, "deg/h/g^2");
  EXPECT_NEAR(f[4].value, 0.05, 1e-12);  // S = 0.05 °/h/g², back through units.h
  EXPECT_NEAR(f[0].value, 0.6, 1e-12);   // K = 0.6 °/h/mA
}

TEST(ReduceMultiPositionRateTest, EstimatesLieWithinTheirUncertaintyAndChiSquareFollowsItsDof) {
  // Twelve positions, 400 white-noise samples each, 20 seeds: 100 pulls of five coefficients.
  const GyroCoefficients c = GyroWithS();
  SyntheticOptions options;
  options.samples = 400;
  options.white_A = 0.02 * kDegPerH / c.K;
  MultiPositionRateOptions reduce;
  reduce.batches = 20;
  double sum_squares = 0.0, chi_square = 0.0;
  int count = 0, dof = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    options.seed = seed;
    const MultiPositionRateResult r =
        ReduceMultiPositionRateTest(MakeRateTestRecord(TwelvePositions(), c, options), reduce);
    const Estimate* e[5] = {&r.K, &r.R, &r.MU_IA, &r.MU_SA, &r.S};
    const double truth[5] = {c.K, c.R, c.MU_IA, c.MU_SA, c.S};
    for (int i = 0; i < 5; ++i) {
      const double pull = (e[i]->value - truth[i]) / e[i]->uncertainty;
      // t₁₉-distributed pulls (20-batch uncertainties): P(any of 100 beyond 5) ≈ 1 %.
      EXPECT_LT(std::fabs(pull), 5.0) << "seed " << seed << " term " << i;
      sum_squares += pull * pull;
      ++count;
    }
    chi_square += r.chi_square;
    dof += r.degrees_of_freedom;
  }
  // rms pull within the 99.7 % range of √(χ²₁₀₀/100), [0.78, 1.21], shifted up for the
  // estimated (20-batch, t₁₉: ×1.06) weights and uncertainties and widened for the correlated
  // pulls of one fit: [0.75, 1.35]. 10 other sets of 20 seeds gave 0.94-1.20.
  const double rms = std::sqrt(sum_squares / count);
  EXPECT_GT(rms, 0.75);
  EXPECT_LT(rms, 1.35);
  // Σχ² over 20 fits ~ χ² with 140 dof (99.7 % range [~97, ~190]), ~7 % larger on average for
  // the estimated σ's: bounds [95, 210]. 10 other sets gave 122-180.
  EXPECT_EQ(dof, 140);
  EXPECT_GT(chi_square, 95.0);
  EXPECT_LT(chi_square, 210.0);
}

TEST(ReduceMultiPositionRateTest, FlagsAChiSquareThatTheModelCannotExplain) {
  // Restraints differing by 0.05 °/h between position pairs, noise 1000 times smaller: the
  // single-R model does not fit.
  const GyroCoefficients c = TypicalGyro();
  SyntheticOptions options;
  options.white_A = 1e-5 * kDegPerH / c.K;
  const MultiPositionRateResult r = ReduceMultiPositionRateTest(MakeRateTestRecord(
      SixPositionSegments(0.15 * kDegPerH, 0.10 * kDegPerH, 0.05 * kDegPerH), c, options));
  bool flagged = false;
  for (const std::string& flag : r.quality_flags) flagged = flagged || flag.find("χ² =") == 0;
  EXPECT_TRUE(flagged) << r.Report();
}

TEST(ReduceMultiPositionRateTest, OmitsSWhenAnisoelasticFitIsOff) {
  MultiPositionRateOptions options;
  options.fit_anisoelastic = false;
  const MultiPositionRateResult r =
      ReduceMultiPositionRateTest(MakeRateTestRecord(EightPositions(), TypicalGyro(), {}), options);
  EXPECT_EQ(r.dropped_terms, std::vector<std::string>{"S"});
  EXPECT_TRUE(std::isnan(r.S.value));
  EXPECT_THAT(r.Report(), HasSubstr("S not fitted (fit_anisoelastic = false)"));
}

TEST(ReduceMultiPositionRateTest, RejectsFewerThanFourSegments) {
  std::vector<SyntheticSegment> segments = SixPositionSegments();
  segments.resize(3);
  const std::string message = ReductionErrorOf(MakeRateTestRecord(segments, TypicalGyro(), {}));
  EXPECT_THAT(message, HasSubstr("has 3 segment(s)"));
  EXPECT_THAT(message, HasSubstr("needs at least 4 positions"));
}

TEST(ReduceMultiPositionRateTest, RejectsOrientationsThatDoNotSeparateKFromR) {
  // IA up in four segments (OA north, east, south, west): ω_ie·ia = ω_e sin λ is constant.
  std::vector<SyntheticSegment> segments{Segment(1, Tilted(kN, kE, kUp, std::numbers::pi / 2)),
                                         Segment(2, Tilted(kE, kS, kUp, std::numbers::pi / 2)),
                                         Segment(3, Tilted(kS, kW, kUp, std::numbers::pi / 2)),
                                         Segment(4, Tilted(kW, kN, kUp, std::numbers::pi / 2))};
  const std::string message = ReductionErrorOf(MakeRateTestRecord(segments, TypicalGyro(), {}));
  EXPECT_THAT(message, HasSubstr("K and R cannot be separated"));
  EXPECT_THAT(message, HasSubstr("include positions with IA north and IA south"));
}

TEST(ReduceMultiPositionRateTest, RejectsASegmentWithoutSamples) {
  records::TestRecord record = MakeRateTestRecord(EightPositions(), TypicalGyro(), {});
  record.segments[7].end = record.segments[7].begin;
  EXPECT_THAT(ReductionErrorOf(record), HasSubstr("has no samples"));
}

TEST(ReduceMultiPositionRateTest, RejectsBadOptions) {
  const records::TestRecord record = MakeRateTestRecord(EightPositions(), TypicalGyro(), {});
  MultiPositionRateOptions options;
  options.batches = 0;
  EXPECT_THROW(ReduceMultiPositionRateTest(record, options), ParameterError);
}

TEST(MultiPositionRateResult, ReportListsFiguresResidualsAndChiSquare) {
  SyntheticOptions options;
  options.white_A = 1e-5;
  const std::string report =
      ReduceMultiPositionRateTest(MakeRateTestRecord(TwelvePositions(), GyroWithS(), options))
          .Report();
  EXPECT_THAT(report, HasSubstr("deg/h/mA"));
  EXPECT_THAT(report, HasSubstr("deg/h/g^2"));
  EXPECT_THAT(report, HasSubstr("for 7 degrees of freedom"));
  EXPECT_THAT(report, HasSubstr("resid [deg/h]"));
  EXPECT_THAT(report, HasSubstr("segment 12"));
}

}  // namespace
}  // namespace gyrolab::reduction
