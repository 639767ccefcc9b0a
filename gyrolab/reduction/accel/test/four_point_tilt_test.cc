// Four-point tilt reduction against eq 101 written independently (synthetic_tilt_record.h):
// exact with noise off, within 3σ of its own uncertainty with noise, bad records rejected.
#include "gyrolab/reduction/accel/four_point_tilt.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "synthetic_tilt_record.h"

namespace gyrolab::reduction {
namespace {

using testing::Eq101;
using testing::Rotation;
using testing::TiltRecord;
using testing::TiltRecordOptions;

constexpr double kG = 9.80222;

Eq101 Typical() {
  Eq101 m;
  m.K0 = 6e-5;  // 60 µg
  m.dK1 = 2e-4;
  m.M0 = 4e-4;  // axis error 0.4 mrad
  return m;
}

TEST(FourPointTilt, HandbookModelExactWithNoiseOff) {
  const Eq101 m = Typical();
  const auto r = ReduceFourPointTilt(TiltRecord(m, Rotation::kAboutHa, {0, 90, 180, 270}));
  // I = B + S sin(α + γ): S = S0 √((1+ΔK1)² + M0²), γ = atan2(M0, 1+ΔK1), B = S0 K0.
  const double S = m.S0 * std::hypot(1 + m.dK1, m.M0);
  EXPECT_NEAR(r.scale_factor.value, S / kG, 1e-15 * S);
  EXPECT_NEAR(r.axis_error.value, std::atan2(m.M0, 1 + m.dK1), 1e-12);
  EXPECT_NEAR(r.bias_zero_g.value, kG * m.S0 * m.K0 / S, 1e-12);
  EXPECT_NEAR(r.bias_one_g.value, kG * m.S0 * m.K0 / S, 1e-12);
  EXPECT_NEAR(r.bias_discrepancy.value, 0.0, 1e-12);
  EXPECT_NEAR(r.zero_uncertainty.value, std::asin(m.S0 * (m.K0 + m.M0) / S), 1e-12);
  EXPECT_EQ(r.positions.size(), 4u);
  EXPECT_EQ(r.ToFigures().size(), 14u);
}

TEST(FourPointTilt, BiasDiscrepancyEqualsTheDemagnetizingTerm) {
  Eq101 m = Typical();
  m.K2 = -7e-5;  // demagnetizing: force ∝ I(1 − d|I|) reads as an even term at ±1 g
  m.K3 = 3e-5;
  m.M1 = 2e-5;
  const auto r = ReduceFourPointTilt(TiltRecord(m, Rotation::kAboutHa, {90, 0, 270, 180}));
  // I0 + I180 = 2 S0 K0; I90 + I270 = 2 S0 (K0 + K2); I90 − I270 = 2 S0 (1 + ΔK1 + K3).
  const double S = m.S0 * std::hypot(1 + m.dK1 + m.K3, m.M0);
  EXPECT_NEAR(r.scale_factor.value * kG, S, 1e-15);
  EXPECT_NEAR(r.bias_discrepancy.value, -kG * m.S0 * m.K2 / S, 1e-12);
  EXPECT_NEAR(r.bias_one_g.value, kG * m.S0 * (m.K0 + m.K2) / S, 1e-12);
}

TEST(FourPointTilt, WithinThreeSigmaOverSeedsAndHonestUncertainty) {
  const Eq101 m = Typical();
  const auto truth = ReduceFourPointTilt(TiltRecord(m, Rotation::kAboutHa, {0, 90, 180, 270}));
  // 40 batches: the batch-means σ has 39 degrees of freedom (10 would make |z| > 3 a
  // Student-t event of 1.5 % per figure).
  DialRecordOptions options;
  options.batches = 40;
  double z2 = 0;
  int count = 0, beyond3 = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    TiltRecordOptions o;
    o.white_A = 2e-7;  // 0.2 µA per sample
    o.seed = seed;
    o.samples = 200;
    const auto r =
        ReduceFourPointTilt(TiltRecord(m, Rotation::kAboutHa, {0, 90, 180, 270}, o), options);
    const Estimate* est[] = {&r.scale_factor,     &r.bias_zero_g, &r.bias_one_g,
                             &r.bias_discrepancy, &r.axis_error,  &r.zero_uncertainty};
    const Estimate* tru[] = {&truth.scale_factor,     &truth.bias_zero_g, &truth.bias_one_g,
                             &truth.bias_discrepancy, &truth.axis_error,  &truth.zero_uncertainty};
    for (int i = 0; i < 6; ++i) {
      ASSERT_GT(est[i]->uncertainty, 0);
      const double z = (est[i]->value - tru[i]->value) / est[i]->uncertainty;
      EXPECT_LT(std::fabs(z), 4.0) << "seed " << seed << " figure " << i;
      if (std::fabs(z) > 3.0) ++beyond3;
      z2 += z * z;
      ++count;
    }
  }
  EXPECT_LE(beyond3, 1);  // 72 figures (correlated in sixes): 0.2 expected beyond 3σ
  // The stated σ is the scatter: mean z² near 1 (72 draws: 0.5 ... 1.6 is > 3σ wide).
  EXPECT_GT(z2 / count, 0.5);
  EXPECT_LT(z2 / count, 1.6);
}

TEST(FourPointTilt, BadRecordsNameTheProblem) {
  const Eq101 m = Typical();
  auto expect = [](const records::TestRecord& rec, const std::string& text,
                   const DialRecordOptions& o = {}) {
    try {
      ReduceFourPointTilt(rec, o);
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("synthetic.csv"), std::string::npos) << e.what();
    }
  };
  expect(TiltRecord(m, Rotation::kAboutHa, {0, 90, 180}), "no segment at dial angle 270°");
  expect(TiltRecord(m, Rotation::kAboutHa, {0, 90, 180, 90}), "appears twice");
  expect(TiltRecord(m, Rotation::kAboutHa, {0, 90, 180, 45}), "dial angle 45°");
  TiltRecordOptions radians;
  radians.angle_scale = units::kRadiansPerDegree;  // degrees column holding radians
  expect(TiltRecord(m, Rotation::kAboutHa, {0, 90, 180, 270}, radians), "radians");
  DialRecordOptions limit;
  limit.current_limit_A = 1.0e-3;  // below the 1-g current: 90° and 270° saturate
  expect(TiltRecord(m, Rotation::kAboutHa, {0, 90, 180, 270}), "saturation", limit);
  auto varying = TiltRecord(m, Rotation::kAboutHa, {0, 90, 180, 270});
  varying.readouts[1].values[150] += 0.1;  // the dial moved within position 2
  expect(varying, "varies within the segment");
  auto no_angle = TiltRecord(m, Rotation::kAboutHa, {0, 90, 180, 270});
  no_angle.readouts.pop_back();
  expect(no_angle, "head_angle_rad");
}

}  // namespace
}  // namespace gyrolab::reduction
