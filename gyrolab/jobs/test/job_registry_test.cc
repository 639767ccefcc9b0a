#include "gyrolab/jobs/job_registry.h"

#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/jobs/scenario_print.h"
#include "gyrolab/scenario/document.h"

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
  const auto jobs = Jobs();
  ASSERT_FALSE(jobs.empty());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_FALSE(jobs[i].description.empty()) << jobs[i].procedure;
    EXPECT_NE(jobs[i].run, nullptr);
    EXPECT_NE(jobs[i].parse, nullptr);
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(jobs[i].procedure, jobs[j].procedure);
  }
  ASSERT_NE(FindJob(kDefaultJobProcedure), nullptr);
  EXPECT_EQ(FindJob("spin-up"), nullptr);
}

std::vector<std::string> ScenarioFilesOf(const Job& job) {
  std::vector<std::string> files;
  std::istringstream words{std::string(job.scenario_files)};
  for (std::string file; words >> file;) files.push_back(file);
  return files;
}

TEST(ScenarioJobs, EveryJobNamesItsShippedScenarioFilesAndEveryShippedFileHasItsJob) {
  std::set<std::string> listed;
  for (const Job& job : Jobs()) {
    const std::vector<std::string> files = ScenarioFilesOf(job);
    EXPECT_FALSE(files.empty()) << job.procedure;
    for (const std::string& file : files) {
      listed.insert(file);
      const scenario::ScenarioDocument doc =
          scenario::ReadScenarioDocument(std::string(GYROLAB_SOURCE_DIR) + "/" + file);
      EXPECT_EQ(&JobOfDocument(doc), &job) << file;
    }
  }
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(GYROLAB_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".toml") continue;
    const std::string file = "scenarios/" + entry.path().filename().string();
    EXPECT_TRUE(listed.count(file)) << file << " is not listed by any job";
  }
}

// --print-scenario: for every shipped scenario, the printed scenario parses, and printing it
// again gives the same text (every value read back as printed, every default the same).
TEST(PrintScenario, EveryShippedScenarioPrintsToAFixedPoint) {
  for (const Job& job : Jobs()) {
    for (const std::string& file : ScenarioFilesOf(job)) {
      const std::string printed = PrintScenario(std::string(GYROLAB_SOURCE_DIR) + "/" + file, {});
      const std::string again =
          PrintScenarioDocument(scenario::ParseScenarioDocument(printed, "printed.toml"));
      EXPECT_EQ(again.substr(again.find('\n')), printed.substr(printed.find('\n'))) << file;
    }
  }
  const std::string builtin = PrintScenario("", {});
  EXPECT_THAT(builtin, HasSubstr("procedure = 'gyro-acceptance'"));
}

// The printed scenario runs to the same figures, bit for bit, as the file it came from (a
// short six-position run; tools/print_scenario_roundtrip.py checks every shipped scenario).
TEST(PrintScenario, ThePrintedScenarioRunsToTheSameFigures) {
  const std::string text =
      "[scenario]\nname = \"tiny\"\nprocedure = \"six-position-rate\"\nseed = 3\n"
      "[procedure]\nsettle_s = 0.5\nrecord_s = 2.0\nsample_rate_hz = 10.0\n";
  const JobOutput original = RunScenarioText(text, "s.toml", std::nullopt);
  const std::string printed =
      PrintScenarioDocument(scenario::ParseScenarioDocument(text, "s.toml"));
  EXPECT_THAT(printed, HasSubstr("[gyro]"));
  const JobOutput again = RunScenarioText(printed, "printed.toml", std::nullopt);
  ASSERT_EQ(again.figures.size(), original.figures.size());
  for (std::size_t i = 0; i < original.figures.size(); ++i) {
    EXPECT_EQ(again.figures[i].name, original.figures[i].name);
    EXPECT_EQ(again.figures[i].value, original.figures[i].value) << original.figures[i].name;
  }
}

TEST(SetOverride, OverridesAKeyOfTheScenarioAndIsCheckedLikeTheFile) {
  const std::string text =
      "[scenario]\nname = \"tiny\"\nprocedure = \"six-position-rate\"\nseed = 3\n"
      "[procedure]\nsettle_s = 0.5\nrecord_s = 2.0\nsample_rate_hz = 10.0\n";
  EXPECT_EQ(RunScenarioText(text, "s.toml", std::nullopt, {"scenario.seed=11"}).seed, 11u);
  try {
    (void)RunScenarioText(text, "s.toml", std::nullopt, {"gyro.drift=x"});
    FAIL() << "an unknown key was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), StartsWith("--set gyro.drift=x: gyro.drift: unknown key"));
  }
  try {
    (void)RunScenarioText(text, "s.toml", std::nullopt, {"procedure.settle_s=-1"});
    FAIL() << "a negative settle time was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("procedure"));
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
