#include <variant>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/procedures/catalog/rate_table.h"

namespace gyrolab::procedures {
namespace {

std::vector<std::pair<int, double>> Commands(const Procedure& p) {
  std::vector<std::pair<int, double>> out;
  for (const Step& s : p.steps)
    if (const auto* c = std::get_if<Command>(&s.action)) out.push_back({s.position, c->value[0]});
  return out;
}

TEST(RateTableProcedure, LadderGoesUpAndDownBothWaysThenTheStepSeries) {
  RateTableTestOptions o;
  o.ladder_rates = {1.0, 2.0};
  o.threshold_steps = {0.1};
  o.resolution_baseline = 1.5;
  o.resolution_steps = {0.2};
  o.input_limit_rates = {3.0, 4.0};
  const auto c = Commands(RateTableTest(o));
  const std::vector<std::pair<int, double>> expected = {
      {1001, 0.0},  {1002, 1.0}, {1003, 2.0},  {1004, 1.0}, {1005, 0.0}, {1006, -1.0}, {1007, -2.0},
      {1008, -1.0}, {1009, 0.0}, {2001, 0.0},  {2002, 0.1}, {2003, 0.0}, {2004, -0.1}, {2005, 0.0},
      {3001, 1.5},  {3002, 1.7}, {3003, 1.5},  {3004, 1.3}, {3005, 1.5}, {0, 0.0},     {4001, 3.0},
      {4002, 4.0},  {0, 0.0},    {4003, -3.0}, {4004, -4.0}};
  ASSERT_EQ(c.size(), expected.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    EXPECT_EQ(c[k].first, expected[k].first) << k;
    EXPECT_NEAR(c[k].second, expected[k].second, 1e-15) << k;
  }
  EXPECT_NEAR(o.MaxInRangeRate(), 2.0, 0);
}

TEST(RateTableProcedure, RejectsBadLadders) {
  RateTableTestOptions o;
  EXPECT_THROW(RateTableTest(o), ParameterError);  // empty
  o.ladder_rates = {2.0, 1.0};
  EXPECT_THROW(RateTableTest(o), ParameterError);  // not increasing
  o.ladder_rates = {1.0, -2.0};
  EXPECT_THROW(RateTableTest(o), ParameterError);
}

}  // namespace
}  // namespace gyrolab::procedures
