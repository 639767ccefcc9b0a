// Round trip of the whole six-position rate test: known coefficients → rung-3 captured gyro on
// a test stand → six-position procedure → record → reduction → recovered coefficients.
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "gyrolab/jobs/gyro/six_position_job.h"
#include "gyrolab/records/csv.h"

namespace gyrolab {
namespace {

jobs::SixPositionScenario Scenario(bool noise, std::uint64_t seed) {
  jobs::SixPositionScenario s = jobs::DefaultSixPositionScenario();
  s.seed = seed;
  if (!noise) {
    s.gyro.angle_random_walk = 0.0;
    s.gyro.markov_sigma = 0.0;
  }
  return s;
}

TEST(SixPositionRoundTrip, RecoversEveryCoefficientToOnePartPerMillionWithNoiseOff) {
  const auto result = jobs::RunSixPositionJob(Scenario(false, 1));
  ASSERT_EQ(result.figures.size(), 6u);
  for (const auto& f : result.figures) {
    ASSERT_TRUE(f.truth.has_value()) << f.name;
    // The loop settles in ≪ 2 s (slowest pole e^{-200 t}); what remains is the RK4 error of
    // a constant-input settled loop (≈ 0) and rounding: 1e-6 relative is the bound.
    EXPECT_NEAR(f.value, *f.truth, 1e-6 * std::fabs(*f.truth)) << f.name;
  }
}

TEST(SixPositionRoundTrip, RecoversCoefficientsWithinThreeSigmaOverSeveralSeeds) {
  double sum_z2 = 0.0;
  int count = 0;
  for (std::uint64_t seed : {11u, 12u, 13u, 14u, 15u}) {
    const auto result = jobs::RunSixPositionJob(Scenario(true, seed));
    for (const auto& f : result.figures) {
      ASSERT_TRUE(f.truth.has_value());
      ASSERT_GT(f.uncertainty, 0.0) << f.name;
      const double z = (f.value - *f.truth) / f.uncertainty;
      EXPECT_LT(std::fabs(z), 3.0) << f.name << " seed " << seed << " value " << f.value
                                   << " truth " << *f.truth << " σ " << f.uncertainty;
      sum_z2 += z * z;
      ++count;
    }
  }
  // If the stated uncertainties are right, Σz²/n ≈ 1. The figures of one run are correlated
  // (the three restraints share K and the position means), so allow the 99.9 % range of a χ²
  // with only 5 independent runs' worth of degrees of freedom: [0.05, 4.1].
  const double mean_z2 = sum_z2 / count;
  EXPECT_GT(mean_z2, 0.05);
  EXPECT_LT(mean_z2, 4.1);
}

TEST(SixPositionRoundTrip, TheWrittenRecordReducesToTheSameFigures) {
  const auto result = jobs::RunSixPositionJob(Scenario(true, 3));
  std::ostringstream csv;
  records::WriteRecordCsv(result.record, csv);
  records::TestRecord loaded = records::ParseRecordCsv(csv.str(), "record.csv");
  loaded.site = result.record.site;
  const auto again = reduction::ReduceSixPositionRateTest(loaded);
  const auto figures = again.ToFigures();
  ASSERT_EQ(figures.size(), result.figures.size());
  for (std::size_t i = 0; i < figures.size(); ++i) {
    // current_mA is written with 17 significant digits: the round trip is exact to rounding.
    EXPECT_NEAR(figures[i].value, result.figures[i].value,
                1e-12 * std::fabs(result.figures[i].value) + 1e-15)
        << figures[i].name;
  }
}

TEST(SixPositionRoundTrip, SameSeedGivesTheSameRecord) {
  const auto a = jobs::RunSixPositionJob(Scenario(true, 7));
  const auto b = jobs::RunSixPositionJob(Scenario(true, 7));
  ASSERT_EQ(a.record.readouts[0].values.size(), b.record.readouts[0].values.size());
  EXPECT_EQ(a.record.readouts[0].values, b.record.readouts[0].values);
  const auto c = jobs::RunSixPositionJob(Scenario(true, 8));
  EXPECT_NE(a.record.readouts[0].values, c.record.readouts[0].values);
}

}  // namespace
}  // namespace gyrolab
