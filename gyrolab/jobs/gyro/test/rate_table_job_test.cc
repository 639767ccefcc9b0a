#include "gyrolab/jobs/gyro/rate_table_job.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

using ::testing::HasSubstr;

std::string ShippedText() {
  const char* env = std::getenv("GYROLAB_SOURCE_DIR");
  const std::string dir = env ? env : GYROLAB_SOURCE_DIR;
  return scenario::ReadScenarioText(dir + "/scenarios/rate_table.toml");
}

// The shipped scenario with short steps (the override path: same gyro, table and ladder).
RateTableScenario Short(bool noise) {
  RateTableScenario s = ParseRateTableScenario(ShippedText(), "rate_table.toml");
  s.procedure.settle_s = 0.3;
  s.procedure.record_s = 1.0;
  s.procedure.resolution_steps.clear();
  if (!noise) {
    s.gyro.angle_random_walk = 0.0;
    s.gyro.markov_sigma = 0.0;
  }
  return s;
}

std::map<std::string, Figure> ByName(const Figures& figures) {
  std::map<std::string, Figure> m;
  for (const auto& f : figures) m[f.name] = f;
  return m;
}

TEST(RateTableJob, NoiseOffRecoversEveryFigureExactly) {
  const RateTableJobResult r = RunRateTableJob(Short(false));
  const auto f = ByName(r.figures);
  for (const char* name : {"K", "D", "K_CCW", "K_CW", "asymmetry", "nonlinearity"}) {
    ASSERT_TRUE(f.count(name)) << name;
    ASSERT_TRUE(f.at(name).truth) << name;
  }
  // Scale factor to 0.1 ppm, the others to 1e-4 of their scale (loop settling in 0.3 s).
  EXPECT_NEAR(f.at("K").value / *f.at("K").truth, 1.0, 1e-7);
  EXPECT_NEAR(f.at("D").value, *f.at("D").truth, 1e-4);
  EXPECT_NEAR(f.at("nonlinearity").value, *f.at("nonlinearity").truth, 0.5);  // ppm FS
  EXPECT_NEAR(f.at("asymmetry").value, *f.at("asymmetry").truth, 0.5);        // ppm
  // The cubic torquer is visible: 0.01/A² at ~0.35 A gives hundreds of ppm of full scale.
  EXPECT_GT(f.at("nonlinearity").value, 100.0);
  // The best-line scale factor is the torquer's K (0.6 °/h/mA) raised by the cubic (k3 > 0:
  // less current per unit rate at high rates), by less than k3 i_max².
  EXPECT_GT(*f.at("K").truth, 0.6);
  EXPECT_LT(*f.at("K").truth, 0.6 * (1 + 0.01 * 0.4 * 0.4));
  // Input limits bracket the capture range; threshold: every step passes with noise off.
  ASSERT_TRUE(f.count("input_limit_CCW") && f.count("input_limit_CW"));
  for (const char* name : {"input_limit_CCW", "input_limit_CW"}) {
    EXPECT_LE(f.at(name).value, *f.at(name).truth * 1.02) << name;
    EXPECT_GE(f.at(name).value + 10.0, *f.at(name).truth) << name;  // 10 °/h grid
  }
  // The smallest step, as the table really turned it (100 ppm table scale error).
  EXPECT_NEAR(f.at("threshold").value, 0.005 * (1 + 100e-6), 1e-9);
}

TEST(RateTableJob, NoisyRunsAgreeWithTruthWithin3Sigma) {
  int outside = 0, total = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    RateTableScenario s = Short(true);
    s.seed = seed;
    s.procedure.threshold_steps.clear();
    s.procedure.input_limit_rates.clear();
    const auto f = ByName(RunRateTableJob(s).figures);
    for (const char* name : {"K", "D", "K_CCW", "K_CW", "asymmetry"}) {
      ++total;
      const Figure& x = f.at(name);
      if (std::fabs(x.value - *x.truth) > 3 * x.uncertainty) ++outside;
    }
  }
  EXPECT_LE(outside, 1) << "of " << total;
}

TEST(RateTableJob, RecordCsvRoundTripReducesTheSame) {
  RateTableScenario s = Short(false);
  s.procedure.input_limit_rates.clear();
  const RateTableJobResult r = RunRateTableJob(s);
  std::ostringstream csv;
  records::WriteRecordCsv(r.record, csv);
  EXPECT_THAT(csv.str(), HasSubstr("readout_table_rate_rad_per_s"));
  const records::TestRecord back = records::ParseRecordCsv(csv.str(), "record.csv");
  const auto again = reduction::ReduceRateTableTest(back);
  EXPECT_NEAR(again.K.value / r.reduction.K.value, 1.0, 1e-12);
  EXPECT_NEAR(again.nonlinearity.value, r.reduction.nonlinearity.value, 1e-12);
}

TEST(RateTableJob, PolarTableRuns) {
  RateTableScenario s = Short(false);
  s.table.geometry.axis_n = lab::PolarAxisNed(s.table.site.latitude_rad);
  s.procedure.threshold_steps.clear();
  s.procedure.input_limit_rates.clear();
  const auto f = ByName(RunRateTableJob(s).figures);
  EXPECT_NEAR(f.at("K").value / *f.at("K").truth, 1.0, 1e-7);
}

// Pivot stiction of w = M_s/H = 0.012 °/h (0.058 dyne·cm): the float sticks through small
// reversals, so steps about zero rate and about 100 °/h below ~0.05 °/h give less than half
// their expected output. The truth is the same reduction of the quasi-static record (a play
// operator of half-width w from the float's rest point at each series' start); the injected
// band keeps every step ratio well away from 50 % (docs/gyro/rate-table-tests.md), so the
// noise-free simulation must land on the same step.
TEST(RateTableJob, PivotStictionSetsThresholdAndResolutionWithTruth) {
  RateTableScenario s = Short(false);
  s.procedure.resolution_steps = s.procedure.threshold_steps;
  s.procedure.input_limit_rates.clear();
  const double dph = units::kRadiansPerDegree / 3600.0;
  const double w = 0.012 * dph;
  s.gyro.mechanisms.stiction_torque = w * s.gyro.AngularMomentum();
  const RateTableJobResult r = RunRateTableJob(s);
  const auto f = ByName(r.figures);
  for (const char* name : {"threshold", "resolution"}) {
    ASSERT_TRUE(f.count(name)) << name;
    ASSERT_TRUE(f.at(name).truth) << name;
    EXPECT_GT(*f.at(name).truth, 0.01) << name;  // the stiction is visible: not the 0.005 step
    EXPECT_NEAR(f.at(name).value, *f.at(name).truth, 1e-9) << name;
  }
  // The ladder's increasing and decreasing visits differ by at most the band 2w.
  EXPECT_LE(f.at("hysteresis").value, 1e6 * 2 * w / r.reduction.full_scale * 1.05);
  EXPECT_GT(f.at("hysteresis").value, 1.0);  // ppm FS: a stiction-free gyro shows none
}

std::string ErrorOf(const std::string& text) {
  try {
    (void)ParseRateTableScenario(text, "s.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RateTableScenarioFile, BadKeysAndRatesOutsideTheCaptureRangeAreErrors) {
  const std::string head = "[scenario]\nprocedure = \"rate-table\"\n";
  EXPECT_THAT(ErrorOf(head + "[procedure]\nladder_deg_per_h = [50, 300]\n"),
              HasSubstr("s.toml:4:20: procedure.ladder_deg_per_h: rate-table test: table rate "
                        "+300 deg/h is outside the gyro's capture range"));
  EXPECT_THAT(ErrorOf(head + "[procedure]\nladder_deg_per_h = 50\n"),
              HasSubstr("s.toml:4:20: procedure.ladder_deg_per_h: must be an array"));
  EXPECT_THAT(ErrorOf(head + "[procedure]\nladder_deg_per_h = [50, -1]\n"),
              HasSubstr("every element must be a finite number > 0"));
  EXPECT_THAT(ErrorOf(head + "[procedure]\nladder_deg_per_h = [100, 50]\n"),
              HasSubstr("rates must increase"));
  EXPECT_THAT(ErrorOf(head + "[table]\naxis = \"sideways\"\n"), HasSubstr("table.axis"));
  EXPECT_THAT(ErrorOf(head + "[table]\nwobble_deg = 1\n"), HasSubstr("unknown key"));
  EXPECT_THAT(ErrorOf(head + "[table]\nrate_scale_error_ppm = 2e5\n"),
              HasSubstr("rate scale error"));
}

TEST(RateTableScenarioFile, DispatchedByTheJobTable) {
  std::string text = ShippedText();
  for (auto [from, to] : {std::pair{"record_s = 10.0", "record_s = 0.5"},
                          std::pair{"settle_s = 1.0", "settle_s = 0.2"},
                          std::pair{"resolution_steps_deg_per_h = [0.005, 0.01, 0.02, 0.05, 0.1]",
                                    "resolution_steps_deg_per_h = [0.1]"},
                          std::pair{"threshold_steps_deg_per_h = [0.005, 0.01, 0.02, 0.05, 0.1]",
                                    "threshold_steps_deg_per_h = [0.1]"}}) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, std::string(from).size(), to);
  }
  const JobOutput out = RunScenarioText(text, "rate_table.toml", 5);
  EXPECT_EQ(out.procedure, "rate-table");
  EXPECT_EQ(out.seed, 5u);
  EXPECT_TRUE(out.record.has_value());
  EXPECT_TRUE(out.details.contains("ladder"));
  for (const auto& f : out.figures) {
    if (f.name == "threshold" || f.name == "resolution" || f.name == "full_scale") continue;
    EXPECT_TRUE(f.truth.has_value()) << f.name;
  }
}

}  // namespace
}  // namespace gyrolab::jobs
