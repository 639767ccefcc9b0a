// High-g (centrifuge, added weight) and loaded-beam threshold reductions on eq 101 data.
#include "gyrolab/reduction/accel/high_g.h"

#include <cmath>
#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/accel/test/synthetic_accel.h"
#include "gyrolab/reduction/accel/threshold.h"

namespace gyrolab::reduction::accel {
namespace {

using testing::Coefficients;
using ::testing::HasSubstr;
using testing::TypicalAccelerometer;

constexpr double kG = 9.80231;

// Centrifuge runs at 1..20 g with IA at the axis and (remounted) away from it; the true input
// departs from the nominal by rel·N(0,1) when rng is given.
std::vector<HighGPoint> CentrifugeRuns(const Coefficients& c, double rel, double noise_A,
                                       std::mt19937_64* rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<HighGPoint> pts;
  const double r = 1.2;
  for (double sign : {1.0, -1.0}) {
    CentrifugeMount m;
    m.toward_axis_c = Eigen::Vector3d(sign, 0, 0);
    for (double n : {1.0, 2.0, 4.0, 7.0, 10.0, 14.0, 20.0}) {
      const double omega = std::sqrt(n * units::g0.si() / r);
      HighGPoint p = CentrifugePoint(omega, r, kG, omega * rel / 2, 0.0, m, 0.0, noise_A);
      Eigen::Vector3d f = p.specific_force_c;
      if (rng) f[0] *= 1 + rel * normal(*rng);
      p.current_A = ModelEquationCurrent(c, f) + (rng ? noise_A * normal(*rng) : 0.0);
      pts.push_back(p);
    }
  }
  return pts;
}

TEST(AccelHighG, CentrifugeRecoversK0ToK3Exactly) {
  Coefficients c = TypicalAccelerometer();
  const HighGResult r = ReduceHighG(CentrifugeRuns(c, 0.0, 0.0, nullptr));
  // With A_j = g in every run M0 g adds to the bias and M1 g to the scale factor:
  // K1' = K1 q, K0' = (K0 + M0 g)/q, K2' = K2/q, K3' = K3/q with q = 1 + M1 g.
  const double q = 1 + c[5] * kG;
  EXPECT_NEAR(r.fit.K0.value, (c[0] + c[4] * kG) / q, 1e-12);
  EXPECT_NEAR(r.fit.K1.value, c[1] * q, 1e-12 * c[1]);
  EXPECT_NEAR(r.fit.K2.value, c[2] / q, 1e-6 * c[2]);
  EXPECT_NEAR(r.fit.K3.value, c[3] / q, 1e-6 * c[3]);
  EXPECT_NEAR(r.max_input_mps2, 20 * units::g0.si(), 1e-9);
}

TEST(AccelHighG, InputUncertaintyOfRateAndRadiusEntersTheCovariance) {
  Coefficients c = TypicalAccelerometer();
  c[4] = c[5] = c[6] = c[7] = 0;
  const double rel = 2e-6;
  for (unsigned seed = 21; seed <= 26; ++seed) {
    std::mt19937_64 rng(seed);
    const HighGResult r = ReduceHighG(CentrifugeRuns(c, rel, 1.2e-9, &rng));
    for (int t = 0; t < 4; ++t) {
      const Estimate& e = r.fit.Coefficient(static_cast<ModelTerm>(t));
      EXPECT_LT(std::fabs(e.value - c[t]), 3 * e.uncertainty) << t << " seed " << seed;
    }
    EXPECT_NEAR(r.fit.chi_square / r.fit.degrees_of_freedom, 1.0, 0.8);
  }
}

TEST(AccelHighG, CrossCouplingIsNotObservableWithPaAlwaysUp) {
  HighGOptions o;
  o.terms = {ModelTerm::kK0, ModelTerm::kK2, ModelTerm::kM0};
  EXPECT_THAT([&] { ReduceHighG(CentrifugeRuns(TypicalAccelerometer(), 0, 0, nullptr), o); },
              ::testing::ThrowsMessage<ReductionError>(HasSubstr("M0 is not observable")));
  EXPECT_THAT([&] { CentrifugePoint(1.0, 0.0, kG, 0, 0, {}, 0, 0); },
              ::testing::ThrowsMessage<ParameterError>(HasSubstr("centrifuge radius_m")));
}

TEST(AccelHighG, AddedWeightTestSeesKTwoAndKThreeAtNTimesG) {
  const Coefficients c = TypicalAccelerometer();
  std::vector<HighGPoint> pts;
  for (double n : {1.0, 2.0, 3.0, 5.0, 8.0}) {
    for (double a : {0.0, 90.0, 180.0, 270.0, 45.0, 135.0, 225.0, 315.0}) {
      HighGPoint p = AddedWeightPoint(n, units::RadiansFromDegrees(a), kG, 0.0, 0.0, 0.0);
      p.current_A = ModelEquationCurrent(c, p.specific_force_c);
      pts.push_back(p);
    }
  }
  HighGOptions o;
  o.terms = {ModelTerm::kK0, ModelTerm::kK2, ModelTerm::kK3, ModelTerm::kM0, ModelTerm::kM1};
  const HighGResult r = ReduceHighG(pts, o);
  for (int t : {0, 1, 2, 3, 4, 5}) {
    EXPECT_NEAR(r.fit.Coefficient(static_cast<ModelTerm>(t)).value, c[t], 1e-7 * std::fabs(c[t]))
        << t;
  }
}

// A sticky accelerometer: the output follows the input only once the input has moved by more
// than `stick` from where the output last moved.
std::vector<ThresholdPoint> BeamSeries(double base, const std::vector<double>& increments,
                                       double k1, double stick) {
  std::vector<ThresholdPoint> pts;
  double a = base, moved_at = base;
  pts.push_back({a, k1 * a, "baseline"});
  for (double d : increments) {
    a += d;
    if (std::fabs(a - moved_at) >= stick) moved_at = a;
    pts.push_back({a, k1 * moved_at, ""});
  }
  return pts;
}

TEST(AccelThreshold, SmallestDetectedIncrementWithTheFiftyPercentRule) {
  const double ug = units::ug.si(), k1 = 1.2e-3 / units::g0.si();
  const std::vector<double> inc{100 * ug, 50 * ug, 20 * ug, 10 * ug, 5 * ug, 2 * ug, 1 * ug};
  ThresholdOptions o;
  o.scale_factor = k1;
  const ThresholdResult r = ReduceThreshold(BeamSeries(0.0, inc, k1, 4 * ug), o);
  ASSERT_TRUE(r.threshold_mps2.has_value());
  EXPECT_NEAR(*r.threshold_mps2, 5 * ug, 1e-15);
  EXPECT_FALSE(r.sensitivity);
  EXPECT_FALSE(r.steps.back().detected);
  // From a 0.5 g preload the same figure is the sensitivity.
  const ThresholdResult s = ReduceThreshold(BeamSeries(0.5 * kG, inc, k1, 8 * ug), o);
  EXPECT_TRUE(s.sensitivity);
  EXPECT_NEAR(*s.threshold_mps2, 10 * ug, 1e-12);
  EXPECT_EQ(s.ToFigures()[0].name, "sensitivity");
  o.scale_factor = 0;
  EXPECT_THROW(ReduceThreshold(BeamSeries(0, inc, k1, 0), o), ParameterError);
}

}  // namespace
}  // namespace gyrolab::reduction::accel
