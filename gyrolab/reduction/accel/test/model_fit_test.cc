// Model-equation (eq 101) least-squares fit: exact recovery without noise, 3σ recovery with
// noise over several seeds, and the unobservable-coefficient errors.
#include "gyrolab/reduction/accel/model_fit.h"

#include <cmath>
#include <random>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/reduction/accel/test/synthetic_accel.h"

namespace gyrolab::reduction::accel {
namespace {

using testing::AnglesEvery;
using testing::Coefficients;
using ::testing::HasSubstr;
using testing::ModelPoints;
using testing::TiltAxis;
using testing::TypicalAccelerometer;

constexpr double kG = 9.80231;

std::vector<ModelFitPoint> BothPlanes(const Coefficients& c, double noise, std::mt19937_64* rng) {
  std::vector<ModelFitPoint> pts =
      ModelPoints(c, AnglesEvery(15), TiltAxis::kHinge, kG, noise, rng);
  const auto pa = ModelPoints(c, AnglesEvery(15), TiltAxis::kPendulous, kG, noise, rng);
  pts.insert(pts.end(), pa.begin(), pa.end());
  return pts;
}

TEST(AccelModelFit, RecoversEveryCoefficientExactlyFromTiltsAboutBothCrossAxes) {
  const Coefficients c = TypicalAccelerometer();
  const ModelFitResult r = FitModelEquation(BothPlanes(c, 0.0, nullptr));
  ASSERT_EQ(r.terms.size(), 8u);
  for (int t = 0; t < kModelTermCount; ++t) {
    const double v = r.Coefficient(static_cast<ModelTerm>(t)).value;
    EXPECT_NEAR(v, c[t], 1e-7 * std::fabs(c[t])) << ModelTermName(static_cast<ModelTerm>(t));
  }
  EXPECT_LT(r.residual_sigma_A, 1e-15);
  EXPECT_EQ(r.degrees_of_freedom, 48 - 8);
}

TEST(AccelModelFit, NoisyCoefficientsAreWithinThreeSigmaOverSeeds) {
  const Coefficients c = TypicalAccelerometer();
  const double noise = 1.2e-9;  // 1 µg of current noise per position mean
  for (unsigned seed = 1; seed <= 6; ++seed) {
    std::mt19937_64 rng(seed);
    const ModelFitResult r = FitModelEquation(BothPlanes(c, noise, &rng));
    for (int t = 0; t < kModelTermCount; ++t) {
      const Estimate& e = r.Coefficient(static_cast<ModelTerm>(t));
      ASSERT_TRUE(std::isfinite(e.uncertainty) && e.uncertainty > 0);
      EXPECT_LT(std::fabs(e.value - c[t]), 3 * e.uncertainty)
          << ModelTermName(static_cast<ModelTerm>(t)) << " seed " << seed;
    }
    // χ² per degree of freedom near 1 (σ known).
    EXPECT_NEAR(r.chi_square / r.degrees_of_freedom, 1.0, 0.6);
    EXPECT_NEAR(r.residual_sigma_A / noise, 1.0, 0.4);
  }
}

TEST(AccelModelFit, TiltAboutTheHingeAxisOnlyCannotSeeTheHingeAxisTerms) {
  const Coefficients c = TypicalAccelerometer();
  const auto pts = ModelPoints(c, AnglesEvery(30), TiltAxis::kHinge, kG, 0.0, nullptr);
  try {
    FitModelEquation(pts);
    FAIL() << "expected ReductionError";
  } catch (const ReductionError& e) {
    EXPECT_THAT(e.what(), HasSubstr("coefficient N0 is not observable"));
    EXPECT_THAT(e.what(), HasSubstr("leave the coefficient out"));
  }
  ModelFitOptions o;
  o.terms = {ModelTerm::kK0, ModelTerm::kK1, ModelTerm::kK2,
             ModelTerm::kK3, ModelTerm::kM0, ModelTerm::kM1};
  const ModelFitResult r = FitModelEquation(pts, o);
  EXPECT_NEAR(r.M1.value, c[5], 1e-7 * c[5]);
  EXPECT_TRUE(std::isnan(r.N0.uncertainty));
}

TEST(AccelModelFit, FourCardinalPointsCannotSeparateK3FromK1) {
  const auto pts =
      ModelPoints(TypicalAccelerometer(), AnglesEvery(90), TiltAxis::kHinge, kG, 0.0, nullptr);
  ModelFitOptions o;
  o.terms = {ModelTerm::kK0, ModelTerm::kK2, ModelTerm::kK3};
  EXPECT_THAT([&] { FitModelEquation(pts, o); },
              ::testing::ThrowsMessage<ReductionError>(HasSubstr("K3 is not observable")));
}

TEST(AccelModelFit, RoundOffUncertaintiesMeanANoiseFreeUnweightedFit) {
  // y = 1 + 2x exactly; σ of 0 at some points and of round-off size (1e-20 of y ~ 1) at
  // others, as batch means of a noise-free record give: an unweighted, exact fit.
  Eigen::MatrixXd X(4, 2);
  X << 1, 0, 1, 1, 1, 2, 1, 3;
  const Eigen::VectorXd y = X * Eigen::Vector2d(1.0, 2.0);
  const Eigen::Vector4d round_off(0.0, 1e-20, 0.0, 3e-19);
  const LinearFit fit = FitLinear(X, y, round_off, {"a", "b"}, "test", "");
  EXPECT_TRUE(fit.unweighted);
  EXPECT_NEAR(fit.parameters[0], 1.0, 1e-12);
  EXPECT_NEAR(fit.parameters[1], 2.0, 1e-12);
  // A real σ at some points and none at others is still refused.
  EXPECT_THROW(FitLinear(X, y, Eigen::Vector4d(0.0, 1e-3, 1e-3, 1e-3), {"a", "b"}, "test", ""),
               ReductionError);
}

TEST(AccelModelFit, ParsesTermNamesAndRejectsUnknownOnes) {
  EXPECT_EQ(ParseModelTerm("M1"), ModelTerm::kM1);
  EXPECT_THROW(ParseModelTerm("K4"), ParameterError);
}

TEST(AccelModelFit, FiguresAreInEngineeringUnits) {
  const ModelFitResult r = FitModelEquation(BothPlanes(TypicalAccelerometer(), 0.0, nullptr));
  const Figures f = r.ToFigures();
  ASSERT_GE(f.size(), 8u);
  EXPECT_EQ(f[0].name, "K0");
  EXPECT_NEAR(f[0].value, 50.0, 1e-4);
  EXPECT_EQ(f[0].unit, "ug");
  EXPECT_NEAR(f[1].value, 1.2, 1e-9);
  EXPECT_NEAR(f[2].value, 20.0, 1e-4);
  EXPECT_NEAR(f[4].value, 30.0, 1e-4);  // M0 in µrad
}

}  // namespace
}  // namespace gyrolab::reduction::accel
