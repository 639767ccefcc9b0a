// `--set KEY=VALUE` overrides (scenario/overrides.h) and the complete scenario with its
// defaults (scenario/document.h): values from the command line are checked like the file's
// and located at "--set KEY=VALUE"; the printed scenario reads back to the same values.
#include "gyrolab/scenario/overrides.h"

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::scenario {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const char* kFile = "[scenario]\nname = \"x\"\nseed = 3\n[gyro]\nfixed_drift_deg_per_h = 0.5\n";

std::string SetError(const std::string& text, const std::string& assignment) {
  try {
    (void)ParseScenarioDocument(text, "s.toml", {assignment});
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SetOverride, ReplacesAValueOfTheFileAndAddsNewKeysAndTables) {
  const ScenarioDocument doc = ParseScenarioDocument(
      kFile, "s.toml",
      {"gyro.fixed_drift_deg_per_h=0.25", "scenario.seed=7", "site.latitude_deg=10",
       "test.rates_deg_per_s=[1, 2]", "scenario.name=\"y z\""});
  EXPECT_EQ(doc.root["gyro"]["fixed_drift_deg_per_h"].value<double>(), 0.25);
  EXPECT_EQ(doc.root["scenario"]["seed"].value<std::int64_t>(), 7);
  EXPECT_EQ(doc.root["site"]["latitude_deg"].value<std::int64_t>(), 10);
  EXPECT_EQ(doc.root["test"]["rates_deg_per_s"].as_array()->size(), 2u);
  EXPECT_EQ(doc.root["scenario"]["name"].value<std::string>(), "y z");
}

TEST(SetOverride, TakesABareWordThatIsNotTomlAsAString) {
  const ScenarioDocument doc =
      ParseScenarioDocument("", "s.toml", {"gyro.preset=navigation-grade-floated"});
  EXPECT_EQ(doc.root["gyro"]["preset"].value<std::string>(), "navigation-grade-floated");
}

TEST(SetOverride, ValuesAreLocatedAtTheSetOptionInTheReadersMessages) {
  const ScenarioDocument doc = ParseScenarioDocument(kFile, "s.toml", {"gyro.drift=x"});
  TomlTableReader top = doc.Reader();
  TomlTableReader gyro = top.Table("gyro");
  (void)gyro.Number("fixed_drift_deg_per_h");
  try {
    gyro.Finish();
    FAIL() << "the unknown key was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), StartsWith("--set gyro.drift=x: gyro.drift: unknown key"));
  }
  // A key of the file keeps its line.
  EXPECT_THAT(gyro.Where("fixed_drift_deg_per_h"), StartsWith("s.toml:5:"));
  const ScenarioDocument typed = ParseScenarioDocument(kFile, "s.toml", {"scenario.seed=abc"});
  TomlTableReader header = typed.Reader().Table("scenario");
  try {
    (void)header.Integer("seed");
    FAIL() << "a string seed was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), StartsWith("--set scenario.seed=abc: scenario.seed: must be an integer"));
  }
}

TEST(SetOverride, BadAssignmentsAreOneClearMessage) {
  EXPECT_THAT(SetError(kFile, "gyro.fixed_drift_deg_per_h"),
              StartsWith("--set gyro.fixed_drift_deg_per_h: expected KEY=VALUE"));
  EXPECT_THAT(SetError(kFile, "=1"), HasSubstr("no key before '='"));
  EXPECT_THAT(SetError(kFile, "gyro.x="), HasSubstr("no value after '='"));
  EXPECT_THAT(SetError(kFile, "gyro..x=1"), HasSubstr("is not a scenario key"));
  EXPECT_THAT(SetError(kFile, "test.rates=[1, 2"), HasSubstr("the value is not valid TOML"));
  EXPECT_THAT(SetError(kFile, "scenario.seed.x=1"),
              HasSubstr("scenario.seed is a number in the scenario, not a table"));
  EXPECT_THAT(SetError(kFile, "gyro=1"),
              HasSubstr("gyro is a table ([gyro]); set one of its keys"));
}

TEST(ScenarioWithDefaults, FillsInTheDefaultsTheReadersAskedForAndReadsBackBitForBit) {
  const ScenarioDocument doc = ParseScenarioDocument(kFile, "s.toml", {"site.height_m=12.5"});
  earth::Site site = earth::Site::AtDegrees(40.88, -74.26, 100.0);
  TomlTableReader top = doc.Reader();
  ReadSite(top.Table("site"), site);
  const std::string printed = ScenarioWithDefaults(doc);
  EXPECT_THAT(printed, HasSubstr("height_m = 12.5\n"));
  EXPECT_THAT(printed, HasSubstr("fixed_drift_deg_per_h = 0.5\n"));
  EXPECT_THAT(printed, HasSubstr("[site]\n"));

  const ScenarioDocument back = ParseScenarioDocument(printed, "printed.toml");
  earth::Site again = earth::Site::AtDegrees(0.0);
  TomlTableReader back_top = back.Reader();
  ReadSite(back_top.Table("site"), again);
  EXPECT_EQ(std::memcmp(&again.latitude_rad, &site.latitude_rad, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&again.longitude_rad, &site.longitude_rad, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&again.gravity_mps2, &site.gravity_mps2, sizeof(double)), 0);
  EXPECT_EQ(again.height_m, 12.5);
  // Printing the printed scenario changes nothing but the first comment line.
  const std::string reprinted = ScenarioWithDefaults(back);
  EXPECT_EQ(reprinted.substr(reprinted.find('\n')), printed.substr(printed.find('\n')));
}

TEST(ExactValueInUnit, GivesADoubleThatMultipliesBackExactly) {
  const double deg = units::deg.si();
  for (double degrees : {40.88, -74.26, 0.1, 89.999, 1e-7}) {
    const double si = degrees * deg;
    const auto v = ExactValueInUnit(si, deg);
    ASSERT_TRUE(v.has_value()) << degrees;
    EXPECT_EQ(*v * deg, si) << degrees;
  }
  EXPECT_FALSE(ExactValueInUnit(std::numeric_limits<double>::infinity(), deg).has_value());
}

}  // namespace
}  // namespace gyrolab::scenario
