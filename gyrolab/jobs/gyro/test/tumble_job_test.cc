#include "gyrolab/jobs/gyro/tumble_job.h"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

TumbleScenario Shipped() {
  const std::string path = std::string(GYROLAB_SOURCE_DIR) + "/scenarios/tumble.toml";
  return ParseTumbleScenario(scenario::ReadScenarioText(path), path);
}

const Figure& Find(const Figures& figures, const std::string& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no figure " + name);
}

TumbleScenario Quiet(TumbleScenario s) {
  s.gyro.angle_random_walk = 0.0;
  s.gyro.markov_sigma = 0.0;
  return s;
}

// Noise off, ideal table: the rung-3 loop reproduces the closed forms; CW and CCW cancel the
// loop lag to second order (ω τ)² ~ 1e-7 of the earth rate.
TEST(TumbleJob, RecoversTheCoefficientsThroughTheCaptureLoopWithoutNoise) {
  const auto runs = RunTumbleJob(Quiet(Shipped()));
  ASSERT_EQ(runs.size(), 2u);
  for (const TumbleRun& run : runs) {
    for (const char* name : {"R", "MU_IA", "MU_SA", "S_IS", "S_II_SS"}) {
      const Figure& f = Find(run.figures, name);
      ASSERT_TRUE(f.truth.has_value());
      EXPECT_NEAR(f.value, *f.truth, 2e-5) << name;
    }
    EXPECT_EQ(run.record.procedure, reduction::TumbleProcedureName(run.reduction.configuration));
  }
  const Figure& k = Find(runs[1].figures, "K_check");
  EXPECT_NEAR(k.value / *k.truth, 1.0, 1e-6);
  // The loop lag measured from the CW/CCW phase: a few ms for a 50 Hz loop.
  const Figure& lag = Find(runs[1].figures, "lag_time");
  EXPECT_GT(lag.value, 0.5);
  EXPECT_LT(lag.value, 10.0);
}

// With the navigation-grade random drift: within 3σ of the reduction's own uncertainty over
// several seeds.
TEST(TumbleJob, WithinThreeSigmaOverSeeds) {
  TumbleScenario s = Shipped();
  s.procedure.revolutions = 3;
  s.procedure.table_rate = (12.0 * u::deg_per_s).si();  // 30 s revolutions
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    s.seed = seed;
    for (const TumbleRun& run : RunTumbleJob(s)) {
      for (const Figure& f : run.figures) {
        const std::string& n = f.name;
        if (n != "R" && n != "MU_IA" && n != "MU_SA" && n != "S_IS" && n != "K_check") continue;
        EXPECT_LT(std::fabs(f.value - *f.truth), 3.0 * f.uncertainty) << f.name << " seed " << seed;
      }
    }
  }
}

TEST(TumbleJob, StepsGiveTheSameCoefficients) {
  TumbleScenario s = Quiet(Shipped());
  s.both_axes = false;
  s.table.axis = lab::TumbleAxis::kPolar;
  s.procedure.motion = procedures::TumbleMotion::kSteps;
  s.procedure.revolutions = 1;
  s.procedure.step_record_s = 1.0;
  s.procedure.settle_s = 0.5;
  const auto runs = RunTumbleJob(s);
  for (const char* name : {"R", "MU_IA", "MU_SA", "S_IS"}) {
    const Figure& f = Find(runs[0].figures, name);
    EXPECT_NEAR(f.value, *f.truth, 1e-7) << name;
  }
}

// The simulated record goes through the record CSV and reduces to the same figures.
TEST(TumbleJob, RecordCsvRoundTrip) {
  TumbleScenario s = Shipped();
  s.both_axes = false;
  s.table.axis = lab::TumbleAxis::kEquatorial;
  s.procedure.revolutions = 1;
  const auto runs = RunTumbleJob(s);
  std::stringstream csv;
  records::WriteRecordCsv(runs[0].record, csv);
  const std::string text = csv.str();
  EXPECT_NE(text.find("readout_table_angle_rad"), std::string::npos);
  const records::TestRecord back = records::ParseRecordCsv(text, "tumble.csv");
  reduction::TumbleOptions o;
  o.scale_factor = s.gyro.RateScaleFactor();
  const auto r = reduction::ReduceTumbleTest(back, o);
  EXPECT_DOUBLE_EQ(r.mass_unbalance_ia.value, runs[0].reduction.mass_unbalance_ia.value);
}

TEST(TumbleScenario, BadKeysNameTheirLine) {
  try {
    ParseTumbleScenario("[scenario]\nprocedure = \"tumble\"\n[table]\naxis = \"tilted\"\n",
                        "t.toml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("t.toml:4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseTumbleScenario("[procedure]\nrevolution = 2\n", "t.toml"), ConfigError);
  // 7 °/s at 10 Hz: a revolution is not a whole number of samples.
  EXPECT_THROW(ParseTumbleScenario("[procedure]\ntable_rate_deg_per_s = 7.0\n", "t.toml"),
               ConfigError);
}

}  // namespace
}  // namespace gyrolab::jobs
