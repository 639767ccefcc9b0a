// Hinge axis error against eq 101 (rotation about IA, synthetic_tilt_record.h).
#include "gyrolab/reduction/accel/hinge_axis.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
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
  m.K0 = 6e-5;
  m.M0 = 4e-4;
  m.N0 = -3e-5;  // hinge axis error 0.03 mrad
  return m;
}

TEST(HingeAxis, ExactWithNoiseOff) {
  const Eq101 m = Typical();
  HingeAxisOptions o;
  o.scale_factor = {m.S0 / kG, 0.0};
  const auto r = ReduceHingeAxis(TiltRecord(m, Rotation::kAboutIa, {0, 180}), o);
  EXPECT_NEAR(r.hinge_axis_error.value, std::asin(m.N0), 1e-13);
  EXPECT_NEAR(r.bias.value, kG * m.K0, 1e-13);
  EXPECT_FALSE(r.axis_error.has_value());
  const auto r4 = ReduceHingeAxis(TiltRecord(m, Rotation::kAboutIa, {0, 90, 180, 270}), o);
  ASSERT_TRUE(r4.axis_error.has_value());
  EXPECT_NEAR(r4.axis_error->value, std::asin(m.M0), 1e-13);
  EXPECT_NEAR(r4.hinge_axis_error.value, std::asin(m.N0), 1e-13);
  EXPECT_EQ(r4.ToFigures().size(), 6u);
}

TEST(HingeAxis, WithinThreeSigmaOverSeeds) {
  const Eq101 m = Typical();
  HingeAxisOptions o;
  o.scale_factor = {m.S0 / kG, 1e-4 * m.S0 / kG};
  o.record.batches = 40;
  int beyond3 = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    TiltRecordOptions t;
    t.white_A = 2e-7;
    t.seed = seed;
    const auto r = ReduceHingeAxis(TiltRecord(m, Rotation::kAboutIa, {0, 180}, t), o);
    const double z_beta =
        (r.hinge_axis_error.value - std::asin(m.N0)) / r.hinge_axis_error.uncertainty;
    const double z_bias = (r.bias.value - kG * m.K0) / r.bias.uncertainty;
    beyond3 += (std::fabs(z_beta) > 3) + (std::fabs(z_bias) > 3);
    EXPECT_LT(std::fabs(z_beta), 4.0);
    EXPECT_LT(std::fabs(z_bias), 4.0);
  }
  EXPECT_LE(beyond3, 1);
}

TEST(HingeAxis, BadInput) {
  const Eq101 m = Typical();
  HingeAxisOptions o;
  EXPECT_THROW(ReduceHingeAxis(TiltRecord(m, Rotation::kAboutIa, {0, 180}), o), ParameterError);
  o.scale_factor = {m.S0 / kG, 0.0};
  EXPECT_THROW(ReduceHingeAxis(TiltRecord(m, Rotation::kAboutIa, {0, 90}), o), InputError);
  EXPECT_THROW(ReduceHingeAxis(TiltRecord(m, Rotation::kAboutIa, {0}), o), InputError);
}

}  // namespace
}  // namespace gyrolab::reduction
