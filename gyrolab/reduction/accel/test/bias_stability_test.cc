// Day-to-day stability, continuous zero stability and temperature coefficients against
// values computed by hand and synthetic eq-101 sessions.
#include "gyrolab/reduction/accel/bias_stability.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/random.h"
#include "synthetic_tilt_record.h"

namespace gyrolab::reduction {
namespace {

using testing::Eq101;
using testing::Rotation;
using testing::TiltRecord;

constexpr double kG = 9.80222;

// A four-point session of the eq-101 model with bias K0 and scale-factor error dK1.
TiltSession Session(double K0, double dK1, double temperature_K) {
  Eq101 m;
  m.K0 = K0;
  m.dK1 = dK1;
  m.M0 = 2e-4;
  TiltSession s;
  s.temperature_K = temperature_K;
  s.label = "T " + std::to_string(temperature_K);
  s.tilt = ReduceFourPointTilt(TiltRecord(m, Rotation::kAboutHa, {0, 90, 180, 270}));
  return s;
}

TEST(BiasStability, SpreadOfKnownValues) {
  const Spread s = SpreadOf({1.0, 2.0, 3.0, 4.0}, "x");
  EXPECT_DOUBLE_EQ(s.mean.value, 2.5);
  EXPECT_DOUBLE_EQ(s.std.value, std::sqrt(5.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.mean.uncertainty, std::sqrt(5.0 / 3.0) / 2.0);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_THROW(SpreadOf({1.0}, "x"), ReductionError);
}

TEST(BiasStability, DayToDayFiguresFromSessions) {
  const double k0[] = {5e-5, 7e-5, 4e-5, 6e-5, 8e-5};
  std::vector<TiltSession> sessions;
  std::vector<double> b;
  for (double k : k0) {
    sessions.push_back(Session(k, 1e-4, 300));
    b.push_back(kG * k / std::hypot(1 + 1e-4, 2e-4));  // B1 = S0 K0 / S, m/s²
  }
  const DayToDayStability r = ReduceDayToDay(sessions);
  const Spread expect = SpreadOf(b, "b");
  EXPECT_NEAR(r.bias.std.value, expect.std.value, 1e-15);
  EXPECT_NEAR(r.bias.max - r.bias.min, kG * 4e-5 / std::hypot(1 + 1e-4, 2e-4), 1e-15);
  EXPECT_NEAR(r.scale_factor.std.value, 0.0, 1e-12);  // same S every day
  // V = asin(I0/S) = asin((K0 + M0)/√((1+ΔK1)² + M0²)); the largest is the zero uncertainty.
  EXPECT_NEAR(r.zero_uncertainty_rad, std::asin((8e-5 + 2e-4) / std::hypot(1 + 1e-4, 2e-4)), 1e-13);
  EXPECT_EQ(r.ToFigures().size(), 10u);
}

TEST(BiasStability, TemperatureCoefficientsExactAndWithinThreeSigma) {
  // B (g) = 5e-5 + 2e-6 (T − 300 K), ΔK1 = 1e-5 (T − 300 K): slopes exact.
  std::vector<TiltSession> sessions;
  for (double t : {290.0, 300.0, 310.0, 320.0}) {
    sessions.push_back(Session(5e-5 + 2e-6 * (t - 300), 1e-5 * (t - 300), t));
  }
  const TemperatureCoefficients r = ReduceTemperatureCoefficients(sessions);
  // B1 = S0 K0 / S with S ∝ √((1+ΔK1)² + M0²): to first order the bias slope is 2e-6 g/K.
  EXPECT_NEAR(r.bias.slope.value / kG, 2e-6, 2e-9);
  EXPECT_NEAR(r.scale_factor.slope.value, 1e-5, 1e-8);
  EXPECT_EQ(r.ToFigures().size(), 4u);
  sessions[0].temperature_K = std::nan("");
  EXPECT_THROW(ReduceTemperatureCoefficients(sessions), ReductionError);
}

TEST(BiasStability, LineFitExactAndHonest) {
  const std::vector<double> x{1, 2, 3, 4, 5}, u{0.1, 0.1, 0.2, 0.1, 0.1};
  std::vector<double> y;
  for (double xi : x) y.push_back(3.0 + 2.0 * xi);
  const LineFit f = FitLine(x, y, u, "line");
  EXPECT_NEAR(f.slope.value, 2.0, 1e-12);
  EXPECT_NEAR(f.intercept.value, 3.0 + 2.0 * f.x0, 1e-12);
  int outside = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    RandomStream rng(seed, "line");
    std::vector<double> yn;
    for (std::size_t k = 0; k < x.size(); ++k) yn.push_back(y[k] + u[k] * rng.Gaussian());
    const LineFit g = FitLine(x, yn, u, "line");
    if (std::fabs(g.slope.value - 2.0) > 3 * g.slope.uncertainty) ++outside;
  }
  EXPECT_LE(outside, 1);
  EXPECT_THROW(FitLine({1, 1}, {2, 3}, {1, 1}, "line"), ReductionError);
}

TEST(BiasStability, ContinuousZeroFromSegmentsBetweenDisturbances) {
  Eq101 m;
  m.K0 = 5e-5;
  auto record = TiltRecord(m, Rotation::kAboutHa, {0, 0, 0, 0});
  const double offsets_g[] = {0.0, 1e-5, -1e-5, 2e-5};  // zero shifts after each step
  std::vector<double> v;
  for (std::size_t s = 0; s < 4; ++s) {
    const auto& seg = record.segments[s];
    for (std::size_t i = seg.begin; i < seg.end; ++i)
      record.readouts[0].values[i] += m.S0 * offsets_g[s];
    v.push_back(std::asin(m.K0 + offsets_g[s]));
  }
  const auto r = ReduceContinuousZero(record, m.S0 / kG, DialRecordOptions{});
  const Spread expect = SpreadOf(v, "v");
  EXPECT_NEAR(r.zero.mean.value, expect.mean.value, 1e-13);
  EXPECT_NEAR(r.zero.std.value, expect.std.value, 1e-13);
  EXPECT_EQ(r.ToFigures().size(), 3u);
  EXPECT_THROW(ReduceContinuousZero(record, 0.0, DialRecordOptions{}), ParameterError);
}

}  // namespace
}  // namespace gyrolab::reduction
