// The vibration job: every simulated drift against its closed-form truth; the shipped
// scenario loads and runs; bad keys name their line.
#include "gyrolab/jobs/gyro/vibration_job.h"

#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

using ::testing::HasSubstr;

TEST(VibrationJob, TheShippedScenarioRunsAndEachDriftMatchesItsClosedForm) {
  const std::string path = std::string(GYROLAB_SOURCE_DIR) + "/scenarios/vibration.toml";
  const JobOutput out = RunScenarioText(scenario::ReadScenarioText(path), path, std::nullopt);
  EXPECT_EQ(out.procedure, "vibration");
  int checked = 0;
  for (const Figure& f : out.figures) {
    if (!f.truth) continue;
    ++checked;
    EXPECT_NEAR(f.value, *f.truth, 3e-3 * std::fabs(*f.truth) + 1e-12) << f.name;
    EXPECT_NE(*f.truth, 0.0) << f.name;
  }
  EXPECT_EQ(checked, 14);  // 5 simulations, 9 of the shaker test (vibration_shaker_run_test.cc)
}

TEST(VibrationJob, IsoelasticBearingsAndZeroAngleGiveNoAnisoelasticDrift) {
  VibrationScenario s = DefaultVibrationScenario();
  s.random.psd.clear();
  s.coning.angular_amplitude.setZero();
  s.bearings.damping_ratio = 0.0;
  s.bearings.radial_stiffness = s.bearings.axial_stiffness;
  for (const Figure& f : RunVibrationJob(s)) {
    if (f.truth) {
      EXPECT_NEAR(f.value, 0.0, 1e-9) << f.name;
    }
  }
}

TEST(VibrationJob, BadKeysNameTheirLine) {
  auto error = [](const std::string& body) {
    try {
      (void)ParseVibrationScenario("[scenario]\nprocedure = \"vibration\"\n[vibration]\n" + body,
                                   "v.toml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error("psd = \"20:0.04\"\n"), HasSubstr("v.toml:4"));
  EXPECT_THAT(error("psd = \"20:0.04, 10:0.04\"\n"), HasSubstr("increase"));
  EXPECT_THAT(error("sine_frequency_hz = -1\n"), HasSubstr("sine_frequency_hz"));
  EXPECT_THAT(error("shake = 1\n"), HasSubstr("shake"));
}

}  // namespace
}  // namespace gyrolab::jobs
