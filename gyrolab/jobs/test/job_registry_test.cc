#include "gyrolab/jobs/job_registry.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"

namespace gyrolab::jobs {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string ErrorOf(const std::string& text) {
  try {
    (void)RunScenarioText(text, "s.toml", std::nullopt);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioJobs, EveryJobHasAUniqueProcedureNameAndADescription) {
  const auto jobs = ScenarioJobs();
  ASSERT_FALSE(jobs.empty());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_FALSE(jobs[i].description.empty()) << jobs[i].procedure;
    EXPECT_NE(jobs[i].run, nullptr);
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(jobs[i].procedure, jobs[j].procedure);
  }
}

TEST(ScenarioJobs, DispatchesOnTheProcedureAndAppliesTheSeedOverride) {
  const std::string text =
      "[scenario]\nname = \"tiny\"\nprocedure = \"six-position-rate\"\nseed = 3\n"
      "[procedure]\nsettle_s = 0.5\nrecord_s = 2.0\nsample_rate_hz = 10.0\n";
  const JobOutput run = RunScenarioText(text, "s.toml", std::nullopt);
  EXPECT_EQ(run.name, "tiny");
  EXPECT_EQ(run.procedure, "six-position-rate");
  EXPECT_EQ(run.seed, 3u);
  ASSERT_TRUE(run.record.has_value());
  EXPECT_EQ(run.record->segments.size(), 6u);
  EXPECT_FALSE(run.figures.empty());
  EXPECT_EQ(RunScenarioText(text, "s.toml", 9).seed, 9u);
}

TEST(ScenarioJobs, AnUnknownProcedureNamesTheLineAndTheKnownOnes) {
  const std::string unknown = ErrorOf("[scenario]\nprocedure = \"spin-up\"\n");
  EXPECT_THAT(unknown, StartsWith("s.toml:2:"));
  EXPECT_THAT(unknown, HasSubstr("unknown 'spin-up' (known: six-position-rate"));
  EXPECT_THAT(ErrorOf("[scenario\n"), HasSubstr("TOML syntax"));
}

}  // namespace
}  // namespace gyrolab::jobs
