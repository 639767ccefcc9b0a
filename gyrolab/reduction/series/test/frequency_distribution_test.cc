#include "gyrolab/reduction/series/frequency_distribution.h"

#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"

namespace gyrolab::reduction {
namespace {

TEST(FrequencyDistribution, ClassesAsTheHandbooksTableWithValuesRoundedToItsResolution) {
  // Fig 17's short-term classes: 0.000-0.001, 0.002-0.003, 0.004-0.005, 0.006 and up (°/h).
  const std::vector<double> edges = {0.001, 0.003, 0.005};
  const std::vector<double> sigma = {0.0004, 0.0014, 0.0016, 0.0031, 0.0049,
                                     0.0051, 0.0054, 0.0056, 0.02};
  const FrequencyDistribution d = Distribute(sigma, edges, 0.001, "short-term σ", "deg/h");
  ASSERT_EQ(d.classes.size(), 4u);
  EXPECT_EQ(d.classes[0].label, "0.000 to 0.001");
  EXPECT_EQ(d.classes[1].label, "0.002 to 0.003");
  EXPECT_EQ(d.classes[3].label, "0.006 and up");
  // 0.0004→0.000, 0.0014→0.001 | 0.0016→0.002, 0.0031→0.003 | 0.0049→0.005, 0.0051→0.005,
  // 0.0054→0.005 | 0.0056→0.006, 0.02.
  EXPECT_EQ(d.classes[0].count, 2u);
  EXPECT_EQ(d.classes[1].count, 2u);
  EXPECT_EQ(d.classes[2].count, 3u);
  EXPECT_EQ(d.classes[3].count, 2u);
  EXPECT_EQ(d.total, sigma.size());
  const std::string table = FrequencyTable(std::vector<FrequencyDistribution>{d});
  EXPECT_THAT(table, ::testing::HasSubstr("0.004 to 0.005      3  ###"));
}

TEST(FrequencyDistribution, RejectsBadEdgesAndValues) {
  const std::vector<double> ok = {0.01};
  const std::vector<double> edges_down = {0.01, 0.005};
  const std::vector<double> off_grid = {0.0105};
  const std::vector<double> negative = {-0.001};
  EXPECT_THROW(Distribute(ok, edges_down, 0.001, "q", "deg/h"), ParameterError);
  EXPECT_THROW(Distribute(ok, off_grid, 0.001, "q", "deg/h"), ParameterError);
  EXPECT_THROW(Distribute(negative, ok, 0.001, "q", "deg/h"), ParameterError);
  EXPECT_THROW(Distribute(ok, ok, 0.0, "q", "deg/h"), ParameterError);
}

}  // namespace
}  // namespace gyrolab::reduction
