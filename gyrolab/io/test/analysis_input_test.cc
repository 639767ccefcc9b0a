#include "gyrolab/io/analysis_input.h"

#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/series/allan/deviations.h"

namespace gyrolab::io {
namespace {

Series Of(std::vector<double> v) {
  Series s;
  s.values = std::move(v);
  s.source = "x";
  return s;
}

constexpr double kDegPerH = units::deg_per_h.si();  // (π/180)/3600: 1 °/h in rad/s

TEST(AnalysisInput, RateIntegratesToPhaseWithOneMoreSample) {
  const auto in = PrepareAnalysisInput(Of({1.0, 2.0, 3.0}), DataKind::kRate, "deg/h", 10.0);
  ASSERT_EQ(in.phase.size(), 4u);
  EXPECT_DOUBLE_EQ(in.tau0_s, 0.1);
  EXPECT_NEAR(in.rate[1], 2.0 * kDegPerH, 1e-20);
  EXPECT_NEAR(in.phase[3], 0.6 * kDegPerH, 1e-20);  // (1+2+3)·0.1 s
  EXPECT_EQ(in.output_unit.name, "deg/h");
  EXPECT_EQ(in.integrated_unit.name, "deg");
}

TEST(AnalysisInput, AnglesDifferentiateAndIncrementsAccumulate) {
  const auto angle = PrepareAnalysisInput(Of({0.0, 1.0, 3.0}), DataKind::kAngle, "arcsec", 1.0);
  ASSERT_EQ(angle.rate.size(), 2u);
  EXPECT_NEAR(angle.rate[1], (2.0 * units::arcsec / units::s).si(), 1e-20);  // 2″/s
  EXPECT_EQ(angle.output_unit.name, "deg/h");
  const auto inc = PrepareAnalysisInput(Of({1.0, 1.0}), DataKind::kIncrement, "rad", 100.0);
  EXPECT_DOUBLE_EQ(inc.rate[0], 100.0);  // 1 rad per 10 ms
  EXPECT_DOUBLE_EQ(inc.phase[2], 2.0);
  const auto clock = PrepareAnalysisInput(Of({0.0, 1e-9}), DataKind::kPhase, "s", 1.0);
  EXPECT_DOUBLE_EQ(clock.rate[0], 1e-9);  // fractional frequency
  EXPECT_EQ(clock.output_unit.name, "1");
}

TEST(AnalysisInput, RejectsUnitsOfTheWrongQuantityAndBadRates) {
  EXPECT_THROW(PrepareAnalysisInput(Of({1, 2}), DataKind::kRate, "m/s2", 1.0), InputError);
  EXPECT_THROW(PrepareAnalysisInput(Of({1, 2}), DataKind::kRate, "furlong/fortnight", 1.0),
               InputError);
  EXPECT_THROW(PrepareAnalysisInput(Of({1, 2}), DataKind::kRate, "deg/h", 0.0), InputError);
  EXPECT_THROW(PrepareAnalysisInput(Of({1}), DataKind::kRate, "deg/h", 1.0), InputError);
  EXPECT_THROW(PrepareAnalysisInput(Of({1, 2}), DataKind::kRate, "", 1.0), InputError);
  EXPECT_THROW(ParseDataKind("rates"), InputError);
}

TEST(AnalysisInput, CompensatedPrefixSumKeepsDigitsOverManySamples) {
  // 1e7 samples of 0.1 + tiny: a naive running sum drifts by ~1e-9 relative; the compensated
  // one matches n·v to a few ulp.
  std::vector<double> v(10'000'000, 0.1);
  const auto in = PrepareAnalysisInput(Of(v), DataKind::kFrequency, "1", 1.0);
  EXPECT_NEAR(in.phase.back(), 1e6, 1e-8);
}

TEST(AnalysisInput, IntegratesBitForBitAsPhaseFromFrequency) {
  // The drift commands' integration (PhaseIntegrator, Neumaier) and the Allan library's
  // (PhaseFromFrequency, TwoSum) carry the exact rounding error of every add: the same x.
  std::vector<double> y(100'000);
  std::uint64_t state = 12345;
  for (double& v : y) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    v = 1e-3 + static_cast<double>(state >> 11) * 0x1.0p-53 * std::pow(10.0, (state >> 60) % 8);
  }
  const auto in = PrepareAnalysisInput(Of(y), DataKind::kFrequency, "1", 400.0);
  const std::vector<double> x = reduction::allan::PhaseFromFrequency(y, in.tau0_s);
  ASSERT_EQ(in.phase.size(), x.size());
  for (std::size_t k = 0; k < x.size(); ++k) ASSERT_EQ(in.phase[k], x[k]) << k;
}

}  // namespace
}  // namespace gyrolab::io
