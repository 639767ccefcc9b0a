// Linearity (forms A and B, two-cycle error) against the closed forms of eq 101 in a tilt
// test about HA, 3σ recovery with noise over seeds, and bad input.
#include "gyrolab/reduction/accel/linearity.h"

#include <cmath>
#include <random>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/accel/test/synthetic_accel.h"
#include "gyrolab/reduction/accel/tilt_model_fit.h"

namespace gyrolab::reduction::accel {
namespace {

using testing::AnglesEvery;
using testing::Coefficients;
using ::testing::HasSubstr;
using testing::TiltPoints;
using testing::TypicalAccelerometer;

constexpr double kG = 9.80231;

TEST(AccelLinearity, CardinalFiguresAndFormsMatchTheClosedForms) {
  const Coefficients c = TypicalAccelerometer();
  const double K0 = c[0], K1 = c[1], K2 = c[2], K3 = c[3], M0 = c[4], M1 = c[5];
  const double g = kG, q = 1 + K3 * g * g;  // S = K1 g (1 + K3 g²)
  const LinearityResult r = ReduceLinearity(TiltPoints(c, AnglesEvery(30), g, 0, nullptr), g);
  EXPECT_NEAR(r.S.value, K1 * q, 1e-12 * K1);
  EXPECT_NEAR(r.B1.value, K0 / q, 1e-12);
  EXPECT_NEAR(r.B2.value, (K0 + K2 * g * g) / q, 1e-12);
  EXPECT_NEAR(r.bias_discrepancy.value, -K2 * g * g / q, 1e-12);
  EXPECT_NEAR(r.axis_error.value, M0 / q, 1e-12);
  ASSERT_EQ(r.points.size(), 12u);
  for (const LinearityPoint& p : r.points) {
    const double s = std::sin(p.angle_rad), co = std::cos(p.angle_rad);
    const double form_a =
        (K2 * g * g * s * s + K3 * g * g * g * (s * s * s - s) + M1 * g * g * s * co) / q;
    EXPECT_NEAR(p.form_a.value, form_a, 1e-12) << p.angle_rad;
    // Form B: the line through the cardinal points sits (B2 − B1)/2 above B1, and keeps the
    // axis error: δ_B = δ_A + γ g cos α − (B2 − B1)/2.
    const double form_b = form_a + M0 / q * g * co - K2 * g * g / q / 2;
    EXPECT_NEAR(p.form_b.value, form_b, 1e-12) << p.angle_rad;
  }
  // Form A is largest at 90°/270° for a pure K2 (demagnetizing) error: = −BD.
  Coefficients k2only = Coefficients::Zero();
  k2only[1] = K1;
  k2only[2] = K2;
  const LinearityResult r2 = ReduceLinearity(TiltPoints(k2only, AnglesEvery(30), g, 0, nullptr), g);
  EXPECT_NEAR(std::fabs(r2.max_form_a.value), K2 * g * g, 1e-12);
  EXPECT_NEAR(std::fabs(std::sin(r2.max_form_a_angle)), 1.0, 1e-12);
  EXPECT_NEAR(r2.max_form_a.value, -r2.bias_discrepancy.value, 1e-12);
}

TEST(AccelLinearity, TwoCycleErrorIsTheHangOffAndEqualsM1GOverTwo) {
  const Coefficients c = TypicalAccelerometer();
  const double K2 = c[2], K3 = c[3], M1 = c[5], g = kG, q3 = 1 + 0.75 * K3 * g * g;
  const LinearityResult r = ReduceLinearity(TiltPoints(c, AnglesEvery(30), g, 0, nullptr), g);
  ASSERT_TRUE(r.two_cycle && r.hang_off_at_1g && r.K2 && r.K3);
  EXPECT_NEAR(r.two_cycle->value, M1 * g * g / 2 / q3, 1e-12);
  EXPECT_NEAR(r.hang_off_at_1g->value, M1 * g / q3, 1e-12);
  EXPECT_NEAR(r.K2->value, K2 / q3, 1e-9 * K2);
  EXPECT_NEAR(r.K3->value, K3 / q3, 1e-9 * K3);
}

TEST(AccelLinearity, NoisyFiguresAreWithinThreeSigmaOverSeeds) {
  const Coefficients c = TypicalAccelerometer();
  const double K0 = c[0], K2 = c[2], M1 = c[5], g = kG;
  const double noise = 2.4e-9;  // 2 µg
  for (unsigned seed = 11; seed <= 16; ++seed) {
    std::mt19937_64 rng(seed);
    const LinearityResult r = ReduceLinearity(TiltPoints(c, AnglesEvery(15), g, noise, &rng), g);
    EXPECT_LT(std::fabs(r.B1.value - K0), 3 * r.B1.uncertainty) << seed;
    EXPECT_LT(std::fabs(r.bias_discrepancy.value + K2 * g * g), 3 * r.bias_discrepancy.uncertainty)
        << seed;
    ASSERT_TRUE(r.two_cycle && r.K2);
    EXPECT_LT(std::fabs(r.two_cycle->value - M1 * g * g / 2), 3 * r.two_cycle->uncertainty) << seed;
    EXPECT_LT(std::fabs(r.K2->value - K2), 3 * r.K2->uncertainty) << seed;
    for (const LinearityPoint& p : r.points) {
      const double s = std::sin(p.angle_rad), co = std::cos(p.angle_rad);
      const double truth = K2 * g * g * s * s + M1 * g * g * s * co;  // K3 part < 0.05 µg
      if (p.form_a.uncertainty > 0) {
        EXPECT_LT(std::fabs(p.form_a.value - truth), 3 * p.form_a.uncertainty + 0.1e-6 * g)
            << p.angle_rad;
      }
    }
  }
}

TEST(AccelLinearity, CurrentModesWidenTheFiguresByTheirExactShift) {
  // A common current shift d (a bias offset common to all positions) moves B1 and B2 by
  // d g/S and nothing else of the linear forms: their σ² grows by exactly that shift².
  const Coefficients c = TypicalAccelerometer();
  const std::vector<TiltPoint> points = TiltPoints(c, AnglesEvery(30), kG, 0, nullptr);
  const LinearityResult plain = ReduceLinearity(points, kG);
  const double d = 1e-7;  // A
  const LinearityResult r = ReduceLinearity(points, kG, {std::vector<double>(points.size(), d)});
  const double shift = d / (plain.S.value * kG) * kG;
  EXPECT_NEAR(r.B1.uncertainty, std::hypot(plain.B1.uncertainty, shift), 1e-9 * shift);
  EXPECT_NEAR(r.B2.uncertainty, std::hypot(plain.B2.uncertainty, shift), 1e-9 * shift);
  EXPECT_NEAR(r.bias_discrepancy.uncertainty, plain.bias_discrepancy.uncertainty, 1e-9 * shift);
  EXPECT_NEAR(r.max_form_a.uncertainty, plain.max_form_a.uncertainty, 1e-9 * shift);
  EXPECT_EQ(r.B1.value, plain.B1.value);
  EXPECT_THROW(ReduceLinearity(points, kG, {std::vector<double>(3, d)}), ParameterError);
}

TEST(AccelLinearity, MarkovCurrentModesReproduceTheGaussMarkovCovariance) {
  const std::vector<double> t{5.5, 16.5, 27.5, 38.5, 200.0};
  const double sigma = 3e-8, tau = 300.0;
  const std::vector<std::vector<double>> modes = MarkovCurrentModes(t, sigma, tau);
  for (std::size_t j = 0; j < t.size(); ++j) {
    for (std::size_t k = 0; k < t.size(); ++k) {
      double sum = 0.0;
      for (const std::vector<double>& m : modes) sum += m[j] * m[k];
      EXPECT_NEAR(sum, sigma * sigma * std::exp(-std::fabs(t[j] - t[k]) / tau),
                  1e-12 * sigma * sigma);
    }
  }
  EXPECT_TRUE(MarkovCurrentModes(t, 0.0, tau).empty());
  EXPECT_THROW(MarkovCurrentModes(t, sigma, 0.0), ParameterError);
}

TEST(AccelLinearity, MissingCardinalAngleAndDuplicatedAngleAreInputErrors) {
  const Coefficients c = TypicalAccelerometer();
  std::vector<double> angles = AnglesEvery(30);
  angles.erase(angles.begin() + 3);  // 90°
  EXPECT_THAT(
      [&] { ReduceLinearity(TiltPoints(c, angles, kG, 0, nullptr), kG); },
      ::testing::ThrowsMessage<InputError>(HasSubstr("cardinal dial angle(s) 90 deg are missing")));
  angles = AnglesEvery(30);
  angles.push_back(2 * kPi + angles[2]);  // 60° again, as 420°
  EXPECT_THAT([&] { ReduceLinearity(TiltPoints(c, angles, kG, 0, nullptr), kG); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("both at dial angle 60 deg")));
}

TEST(AccelLinearity, FlagsUncoveredQuadrantsAndSkipsTheHarmonicsWithFewPoints) {
  const LinearityResult r =
      ReduceLinearity(TiltPoints(TypicalAccelerometer(), AnglesEvery(90), kG, 0, nullptr), kG);
  EXPECT_FALSE(r.two_cycle.has_value());
  EXPECT_EQ(r.quality_flags.size(), 5u);
}

TEST(AccelLinearity, RecordAdapterRejectsRadiansInADegreeColumnAndChangingAngles) {
  records::TestRecord rec;
  rec.source = "lab.csv";
  rec.site = earth::Site::AtDegrees(40.0);
  records::Channel cur{"torquer_current", {}}, ang{"head_angle_rad", {}};
  for (int k = 0; k < 12; ++k) {
    records::Segment s;
    s.position = k + 1;
    s.label = fmt::format("position {}", k + 1);
    s.begin = cur.values.size();
    for (int i = 0; i < 4; ++i) {
      cur.values.push_back(1e-3 * std::sin(k * kPi / 6));
      // Radians written into the degree column: loaded as k·π/6 "degrees".
      ang.values.push_back(units::RadiansFromDegrees(k * kPi / 6));
    }
    s.end = cur.values.size();
    rec.segments.push_back(s);
  }
  rec.readouts = {cur, ang};
  EXPECT_THAT(
      [&] { TiltPointsFromRecord(rec); },
      ::testing::ThrowsMessage<InputError>(HasSubstr("lab.csv: the dial angles span only")));
  for (std::size_t k = 0; k < rec.readouts[1].values.size(); ++k)
    rec.readouts[1].values[k] = static_cast<double>(k / 4) * kPi / 6;
  const std::vector<TiltPoint> pts = TiltPointsFromRecord(rec);
  ASSERT_EQ(pts.size(), 12u);
  EXPECT_NEAR(pts[3].angle_rad, kPi / 2, 1e-15);
  rec.readouts[1].values[5] += 0.01;
  EXPECT_THAT([&] { TiltPointsFromRecord(rec); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("changes within the segment")));
  rec.readouts.pop_back();
  EXPECT_THAT([&] { TiltPointsFromRecord(rec); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("readout_head_angle_deg")));
}

}  // namespace
}  // namespace gyrolab::reduction::accel
