#include "gyrolab/jobs/acceptance/acceptance_job.h"

#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"

namespace gyrolab::jobs {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// The message of a scenario that fails to parse, or (run = true) to run.
std::string ErrorOf(const std::string& text, bool run = false) {
  try {
    const AcceptanceScenario s = ParseAcceptanceScenario(text, "a.toml");
    if (run) (void)RunAcceptance(s);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const std::string kDriftOnly =
    "[scenario]\nprocedure = \"gyro-acceptance\"\n"
    "[tests]\nsix_position = false\ntumble = false\nrate_table = false\nservo = false\n"
    "frequency_response = false\nstep_response = false\n";

TEST(Acceptance, TheShippedScenarioIsTheBuiltInJob) {
  const std::string path = std::string(GYROLAB_SOURCE_DIR) + "/scenarios/acceptance.toml";
  AcceptanceScenario file = ParseAcceptanceScenario(scenario::ReadScenarioText(path), path);
  AcceptanceScenario builtin = DefaultAcceptanceScenario();
  // TOML tables do not keep their key order.
  auto by_name = [](const AcceptanceLimit& a, const AcceptanceLimit& b) {
    return a.figure < b.figure;
  };
  std::sort(file.limits.begin(), file.limits.end(), by_name);
  std::sort(builtin.limits.begin(), builtin.limits.end(), by_name);
  ASSERT_EQ(file.limits.size(), builtin.limits.size());
  for (std::size_t k = 0; k < file.limits.size(); ++k) {
    EXPECT_EQ(file.limits[k].figure, builtin.limits[k].figure);
    EXPECT_EQ(file.limits[k].low, builtin.limits[k].low) << file.limits[k].figure;
    EXPECT_EQ(file.limits[k].high, builtin.limits[k].high) << file.limits[k].figure;
  }
  EXPECT_EQ(file.site.latitude_rad, builtin.site.latitude_rad);
  EXPECT_TRUE(file.six_position && file.tumble && file.rate_table && file.drift_run);
  EXPECT_TRUE(file.servo && file.frequency_response && file.step_response);
  EXPECT_NEAR(file.rate_gyro.NaturalFrequency(), builtin.rate_gyro.NaturalFrequency(), 1e-9);
}

TEST(Acceptance, LimitsJudgeTheFiguresTheTestsProduced) {
  AcceptanceScenario pass = ParseAcceptanceScenario(
      kDriftOnly + "[limits]\n\"drift_run.drift_sigma\" = { max = 1.0 }\n", "a.toml");
  const AcceptanceResult ok = RunAcceptance(pass);
  ASSERT_EQ(ok.verdicts.size(), 1u);
  EXPECT_TRUE(ok.pass());
  for (const Figure& f : ok.figures) EXPECT_THAT(f.name, StartsWith("drift_run."));
  AcceptanceScenario fail = ParseAcceptanceScenario(
      kDriftOnly + "[limits]\n\"drift_run.drift_sigma\" = { max = 1e-9 }\n", "a.toml");
  const AcceptanceResult bad = RunAcceptance(fail);
  EXPECT_FALSE(bad.pass());
  EXPECT_THAT(AcceptanceTable(bad), HasSubstr("FAIL"));
}

TEST(Acceptance, BadLimitsAreNamedWithTheirLine) {
  const std::string unknown =
      ErrorOf(kDriftOnly + "[limits]\n\"six_position.K\" = { max = 1 }\n", /*run=*/true);
  EXPECT_THAT(unknown, StartsWith("a.toml:11:"));
  EXPECT_THAT(unknown, HasSubstr("no test produced figure 'six_position.K'"));
  EXPECT_THAT(ErrorOf(kDriftOnly + "[limits]\n\"drift_run.drift_sigma\" = { min = 2, max = 1 }\n"),
              HasSubstr("must be <= max"));
  EXPECT_THAT(ErrorOf(kDriftOnly + "[limits]\n\"drift_run.drift_sigma\" = { maximum = 1 }\n"),
              HasSubstr("unknown key"));
  EXPECT_THAT(
      ErrorOf(kDriftOnly + "[limits]\n\"drift_run.drift_sigma\" = { max_abs = 1, max = 2 }\n"),
      HasSubstr("not both"));
}

}  // namespace
}  // namespace gyrolab::jobs
