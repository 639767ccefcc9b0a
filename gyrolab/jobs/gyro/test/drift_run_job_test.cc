// Drift runs: simulate → reduce → compare with the injected truth; the shipped scenario loads
// and runs (shortened through the override path); bad keys are errors at their line.
#include "gyrolab/jobs/gyro/drift_run_job.h"

#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

using ::testing::HasSubstr;

const Figure& Find(const Figures& figures, const std::string& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no figure " + name);
}

DriftRunScenario Short(std::uint64_t seed) {
  DriftRunScenario s = DefaultDriftRunScenario();
  s.seed = seed;
  s.runs = 4;
  s.run_s = 2 * 3600.0;
  s.sample_rate_hz = 10.0;
  s.fit_noise = false;
  return s;
}

TEST(DriftRunJob, NoiseOffGivesTheSystematicDriftAndTheTurnOnBiasesExactly) {
  DriftRunScenario s = Short(3);
  s.gyro.angle_random_walk = s.gyro.markov_sigma = 0.0;
  const DriftRunJobResult r = RunDriftRunJob(s);
  ASSERT_EQ(r.reduction.runs.size(), 4u);
  const Figure& mean = Find(r.figures, "drift_mean");
  EXPECT_NEAR(mean.value, *mean.truth, 1e-9);
  const Figure& d2d = Find(r.figures, "day_to_day_sigma");
  EXPECT_NEAR(d2d.value, *d2d.truth, 1e-9);
  EXPECT_GT(d2d.value, 0.0);
  EXPECT_NEAR(Find(r.figures, "drift_sigma").value, 0.0, 1e-9);
}

TEST(DriftRunJob, StatisticsRecoverTheTruthWithinThreeSigmaOverSeeds) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const DriftRunJobResult r = RunDriftRunJob(Short(seed));
    for (const char* name : {"drift_mean", "drift_sigma", "short_term_sigma"}) {
      const Figure& f = Find(r.figures, name);
      ASSERT_TRUE(f.truth.has_value()) << name;
      // Readings of 60 s ≫ T_c = 5 s are nearly independent: u from the reduction itself.
      EXPECT_NEAR(f.value, *f.truth, 3 * f.uncertainty + 1e-12) << name << " seed " << seed;
    }
  }
}

TEST(DriftRunJob, AllanNoiseFitRecoversTheAngleRandomWalk) {
  DriftRunScenario s = Short(5);
  s.runs = 1;
  s.run_s = 3600.0;
  s.sample_rate_hz = 100.0;
  s.fit_noise = true;
  const DriftRunJobResult r = RunDriftRunJob(s);
  const Figure& arw = Find(r.figures, "angle_random_walk");
  ASSERT_TRUE(arw.truth.has_value());
  EXPECT_NEAR(arw.value, *arw.truth, 3 * arw.uncertainty);
}

TEST(DriftRunJob, TheShippedScenarioLoadsAndRuns) {
  const std::string path = std::string(GYROLAB_SOURCE_DIR) + "/scenarios/drift_run.toml";
  std::string text = scenario::ReadScenarioText(path);
  const DriftRunScenario file = ParseDriftRunScenario(text, path);
  EXPECT_EQ(file.runs, 3);
  EXPECT_DOUBLE_EQ(file.run_s, 8 * 3600.0);
  EXPECT_DOUBLE_EQ(file.sample_rate_hz, 100.0);
  // Short settings through the override path: the same file with a shorter run.
  const auto at = text.find("run_h = 8.0");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 11, "run_h = 0.5");
  const JobOutput out = RunScenarioText(text, path, 7);
  EXPECT_EQ(out.procedure, "drift-run");
  EXPECT_EQ(out.seed, 7u);
  for (const Figure& f : out.figures) {
    if (f.name != "drift_spread") {
      EXPECT_TRUE(f.truth.has_value()) << f.name;
    }
  }
  EXPECT_EQ(out.details["runs"].size(), 3u);
}

TEST(DriftRunJob, GyroSectionReadsTurnOnBiasAndErrorMechanisms) {
  const DriftRunScenario s = ParseDriftRunScenario(
      "[scenario]\nprocedure = \"drift-run\"\n[gyro]\nturn_on_bias_sigma_deg_per_h = 0.01\n"
      "taut_wire_bias_dyne_cm = 2.0\nfriction_torque_dyne_cm = 5.0\n"
      "pickoff_reaction_offset_mrad = 1.5\n",
      "g.toml");
  EXPECT_NEAR(s.gyro.turn_on_bias_sigma, 0.01 * units::kRadiansPerDegree / 3600, 1e-18);
  EXPECT_NEAR(s.gyro.mechanisms.taut_wire_bias, 2e-7, 1e-20);
  EXPECT_NEAR(s.gyro.mechanisms.friction_torque, 5e-7, 1e-20);
  EXPECT_NEAR(s.gyro.mechanisms.pickoff_null_offset, 1.5e-3, 1e-18);
}

TEST(DriftRunJob, BadKeysNameTheirLine) {
  auto error = [](const std::string& body) {
    try {
      (void)ParseDriftRunScenario("[scenario]\nprocedure = \"drift-run\"\n[drift_run]\n" + body,
                                  "d.toml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error("ia = \"sideways\"\n"), HasSubstr("d.toml:4"));
  EXPECT_THAT(error("runs = 0\n"), HasSubstr("runs"));
  EXPECT_THAT(error("ia = \"up\"\noa = \"down\"\n"), HasSubstr("perpendicular"));
  EXPECT_THAT(error("averaging_s = 20000\nrun_h = 1\n"), HasSubstr("averaging_s"));
  EXPECT_THAT(error("wobble = 1\n"), HasSubstr("wobble"));
}

}  // namespace
}  // namespace gyrolab::jobs
