// The shipped rate-switch and rate-gyro mass-unbalance scenarios load and run through
// `gyrolab run`'s job table, their figures agree with the closed-form / injected truth, a
// written record reduces back to the same figures, and bad keys fail at their line.
#include <cmath>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/jobs/gyro/rate_gyro_mass_unbalance_job.h"
#include "gyrolab/jobs/gyro/rate_switch_job.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

using ::testing::HasSubstr;

std::string Shipped(const std::string& name) {
  return std::string(GYROLAB_SOURCE_DIR) + "/scenarios/" + name;
}

const Figure& Find(const Figures& figures, const std::string& name) {
  for (const Figure& f : figures)
    if (f.name == name) return f;
  throw std::runtime_error("no figure " + name);
}

// Contact sampled every 0.1 ms, record every 1 ms: 3σ of the reduction's ±√2·Δt/√12 plus the
// contact sampling period.
TEST(RateSwitchScenario, ShippedFileRunsAndMatchesTheClosedForms) {
  const JobOutput out = RunScenarioFile(Shipped("rate_switch.toml"), std::nullopt);
  EXPECT_EQ(out.procedure, "rate-switch");
  ASSERT_TRUE(out.record.has_value());
  EXPECT_EQ(out.record->segments.size(), 4u);
  for (const char* name : {"t_close", "t_open"}) {
    const Figure& f = Find(out.figures, name);
    ASSERT_TRUE(f.truth.has_value()) << name;
    EXPECT_NEAR(f.value, *f.truth, 3 * f.uncertainty + 0.1) << name;  // ms
  }
  const Figure& rate = Find(out.figures, "rate_to_close");
  ASSERT_TRUE(rate.truth.has_value());
  EXPECT_NEAR(rate.value, *rate.truth, 3 * rate.uncertainty + 6.0 * 1e-4);  // ramp · 0.1 ms
  const Figure& closures = Find(out.figures, "oscillation_closures");
  ASSERT_TRUE(closures.truth.has_value());
  EXPECT_EQ(closures.value, 0.0);
  EXPECT_TRUE(out.notes.empty());
}

TEST(RateSwitchScenario, WrittenRecordReducesToTheSameFigures) {
  const std::string path = Shipped("rate_switch.toml");
  RateSwitchScenario s = ParseRateSwitchScenario(scenario::ReadScenarioText(path), path);
  s.procedure.oscillation_s = 2.0;  // short settings
  s.procedure.hold_s = 1.0;
  const RateSwitchJobResult r = RunRateSwitchJob(s);
  std::stringstream csv;
  records::WriteRecordCsv(r.record, csv);
  const records::TestRecord back = records::ReadRecordCsv(csv, "memory.csv");
  const Figures again = reduction::ReduceRateSwitchTest(back).ToFigures();
  ASSERT_EQ(again.size(), r.figures.size());
  for (std::size_t k = 0; k < again.size(); ++k) {
    EXPECT_NEAR(again[k].value, r.figures[k].value, 1e-9 * (1 + std::fabs(again[k].value)))
        << again[k].name;
  }
}

TEST(RateSwitchScenario, BadKeysFailAtTheirLine) {
  auto fail = [](const std::string& text) {
    try {
      ParseRateSwitchScenario(text, "t.toml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(fail("[scenario]\nprocedure = \"rate-switch\"\n[procedure]\n"
                   "prescribed_rate_deg_per_min = 6\n"),
              HasSubstr("t.toml:4:"));
  EXPECT_THAT(fail("[procedure]\nramp_s = 0.5\n"), HasSubstr("t.toml:2:"));
  EXPECT_THAT(fail("[rate_switch]\nopen_rate_deg_per_min = 20\n"),
              HasSubstr("open_rate_deg_per_min: must be below"));
  EXPECT_THAT(fail("[rate_switch]\nclose_rate_deg_per_minute = 20\n"), HasSubstr("t.toml:2:"));
}

// The friction band ±M_f/H (0.001 °/s in the shipped file) is a systematic error on top of
// the noise: 3σ plus that band.
TEST(RateGyroMassUnbalanceScenario, ShippedFileRunsAndRecoversTheUnbalances) {
  const std::string path = Shipped("rate_gyro_mass_unbalance.toml");
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const JobOutput out = RunScenarioFile(path, seed);
    EXPECT_EQ(out.procedure, "rate-gyro-mass-unbalance");
    ASSERT_TRUE(out.record.has_value());
    for (const char* name : {"MU_IA", "MU_SA"}) {
      const Figure& f = Find(out.figures, name);
      ASSERT_TRUE(f.truth.has_value()) << name;
      EXPECT_NEAR(f.value, *f.truth, 3 * f.uncertainty + 0.001) << name << " seed " << seed;
      EXPECT_GT(f.uncertainty, 0.0);
    }
  }
}

TEST(RateGyroMassUnbalanceScenario, WrittenRecordReducesToTheSameFigures) {
  const std::string path = Shipped("rate_gyro_mass_unbalance.toml");
  const RateGyroMassUnbalanceScenario s =
      ParseRateGyroMassUnbalanceScenario(scenario::ReadScenarioText(path), path);
  const RateGyroMassUnbalanceJobResult r = RunRateGyroMassUnbalanceJob(s);
  std::stringstream csv;
  records::WriteRecordCsv(r.record, csv);
  const records::TestRecord back = records::ReadRecordCsv(csv, "memory.csv");
  reduction::RateGyroMassUnbalanceOptions o;
  o.sensitivity = s.Sensitivity();
  const Figures again = reduction::ReduceRateGyroMassUnbalance(back, o).ToFigures();
  ASSERT_EQ(again.size(), r.figures.size());
  for (std::size_t k = 0; k < again.size(); ++k) {
    EXPECT_NEAR(again[k].value, r.figures[k].value, 1e-6 * (1 + std::fabs(again[k].value)))
        << again[k].name;
  }
}

TEST(RateGyroMassUnbalanceScenario, EightPositionsRunWithoutARecordFile) {
  const std::string text =
      "[scenario]\nprocedure = \"rate-gyro-mass-unbalance\"\n[procedure]\npositions = 8\n"
      "record_s = 0.5\n";
  const JobOutput out = RunScenarioText(text, "eight.toml", std::nullopt);
  EXPECT_FALSE(out.record.has_value());
  ASSERT_FALSE(out.notes.empty());
  EXPECT_THAT(out.notes.back(), HasSubstr("positions = 4"));
  try {
    RunScenarioText(
        "[scenario]\nprocedure = \"rate-gyro-mass-unbalance\"\n[procedure]\n"
        "positions = 2\n",
        "two.toml", std::nullopt);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("two.toml:4:"));
  }
}

}  // namespace
}  // namespace gyrolab::jobs
