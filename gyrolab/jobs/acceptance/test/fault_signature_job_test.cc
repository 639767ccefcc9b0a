#include "gyrolab/jobs/acceptance/fault_signature_job.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"

namespace gyrolab::jobs {
namespace {

TEST(FaultSignatureJob, TheShippedScenarioNamesExactlyTheInjectedFaults) {
  const std::string path = std::string(GYROLAB_SOURCE_DIR) + "/scenarios/fault_signature.toml";
  FaultSignatureScenario s = ParseFaultSignatureScenario(scenario::ReadScenarioText(path), path);
  const FaultSignatureResult r = RunFaultSignature(s);
  int checked = 0;
  for (const Figure& f : r.figures) {
    if (f.name.ends_with("_detected")) {
      ASSERT_TRUE(f.truth.has_value());
      EXPECT_EQ(f.value, *f.truth) << f.name;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 5);
  EXPECT_TRUE(r.diagnosis.Has("mass-shift"));
  EXPECT_EQ(r.diagnosis.findings.size(), 1u);
}

TEST(FaultSignatureJob, AHealthyGyroIsSilentAndWarmFluidIsFound) {
  FaultSignatureScenario s = DefaultFaultSignatureScenario();
  s.faults = {};
  s.cycles = 2;
  s.slew_period_s = 600.0;
  s.diagnosis.anisoelastic_limit = 0.005;
  EXPECT_TRUE(RunFaultSignature(s).diagnosis.findings.empty());
  s.faults.flotation.temperature_offset_K = 2.0;
  s.faults.flotation.drift_per_kelvin = 0.025 * units::kRadiansPerDegree / 3600.0;
  EXPECT_TRUE(RunFaultSignature(s).diagnosis.Has("flotation-temperature"));
}

TEST(FaultSignatureJob, BadKeysAreNamed) {
  auto error = [](const std::string& text) {
    try {
      (void)ParseFaultSignatureScenario(text, "f.toml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error("[procedure]\ncycles = 1\n"), ::testing::StartsWith("f.toml:2:"));
  EXPECT_THAT(error("[faults]\nbubble = 1\n"), ::testing::HasSubstr("unknown key"));
  EXPECT_THAT(error("[faults]\nmass_shift_threshold_g = 2\n"), ::testing::HasSubstr("(0, 1)"));
}

}  // namespace
}  // namespace gyrolab::jobs
