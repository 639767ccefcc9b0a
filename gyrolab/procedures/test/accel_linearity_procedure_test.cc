#include "gyrolab/procedures/catalog/accel_centrifuge.h"
#include "gyrolab/procedures/catalog/accel_linearity.h"

#include <cmath>
#include <numbers>
#include <variant>

#include <gtest/gtest.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"

namespace gyrolab::procedures {
namespace {

TEST(AccelLinearityProcedure, OneCommandedAndRecordedSegmentPerDialAngle) {
  const Procedure p = AccelLinearityTest();
  EXPECT_EQ(p.name, "accel-linearity");
  ASSERT_EQ(p.steps.size(), 24u * 3u);
  for (std::size_t k = 0; k < 24; ++k) {
    const auto* c = std::get_if<Command>(&p.steps[3 * k].action);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->input, "dial_angle");
    EXPECT_NEAR(c->value[0], static_cast<double>(k) * kPi / 12, 1e-15);
    EXPECT_EQ(p.steps[3 * k + 2].position, static_cast<int>(k) + 1);
    EXPECT_TRUE(std::holds_alternative<Record>(p.steps[3 * k + 2].action));
  }
  EXPECT_EQ(p.steps[3 * 6].label, "position 7: dial 90 deg");
}

TEST(AccelLinearityProcedure, RejectsDuplicatedAnglesAndBadTiming) {
  AccelLinearityOptions o;
  o.angles_rad = {0.0, kPi / 2, 2 * kPi + kPi / 2};
  EXPECT_THROW(AccelLinearityTest(o), ParameterError);
  o = {};
  o.record_s = 1.05;
  EXPECT_THROW(AccelLinearityTest(o), ParameterError);
}

TEST(AccelCentrifugeProcedure, RateLadderAndItsErrors) {
  AccelCentrifugeOptions o;
  o.rates_rad_per_s = {1.0, 2.0, 4.0};
  const Procedure p = AccelCentrifugeTest(o);
  ASSERT_EQ(p.steps.size(), 9u);
  EXPECT_EQ(std::get<Command>(p.steps[3].action).input, "rate_command");
  EXPECT_DOUBLE_EQ(std::get<Command>(p.steps[6].action).value[0], 4.0);
  o.rates_rad_per_s = {};
  EXPECT_THROW(AccelCentrifugeTest(o), ParameterError);
  o.rates_rad_per_s = {0.0};
  EXPECT_THROW(AccelCentrifugeTest(o), ParameterError);
}

}  // namespace
}  // namespace gyrolab::procedures
