// The shipped dynamic-test scenarios run end to end (simulate → reduce) and recover their
// truth; bad keys and out-of-range inputs are ConfigErrors at their line.
#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/jobs/gyro/dynamic_test_job.h"
#include "gyrolab/jobs/job_registry.h"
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

void ExpectWithin(const Figures& figures, const std::string& name, double sigmas) {
  const Figure& f = Find(figures, name);
  ASSERT_TRUE(f.truth.has_value()) << name;
  EXPECT_NEAR(f.value, *f.truth, sigmas * f.uncertainty) << name;
}

// The shipped file as it is: its Coulomb friction (0.01 °/s) adds the describing-function
// damping B_eq = 4 M_f / (π θ̇_amplitude), a few thousandths of ζ here, so the check is 3σ
// plus 1 % of ζ; the table's amplitude error and wobble do not bias the reduction (the
// encoder measures the true motion; 20″ of wobble lowers the IA rate by cos δ ≈ 1 − 5e-9).
TEST(DynamicTestScenarios, ShippedFrequencyResponseRuns) {
  const JobOutput out = RunScenarioFile(Shipped("frequency_response.toml"), std::nullopt);
  EXPECT_EQ(out.procedure, "frequency-response");
  ASSERT_TRUE(out.record.has_value());
  EXPECT_EQ(out.record->segments.size(), 12u);
  for (const char* name : {"S", "f_n", "zeta", "J_over_B"}) {
    const Figure& f = Find(out.figures, name);
    ASSERT_TRUE(f.truth.has_value()) << name;
    EXPECT_NEAR(f.value, *f.truth, 3 * f.uncertainty + 0.01 * *f.truth) << name;
  }
}

// The shipped gyro made linear (no friction, no pickoff non-linearity, which raises the
// first-harmonic gain by ¾ε(θ_a/θ_ε)² = 2e-4 at 1°): within 3σ over several seeds.
TEST(DynamicTestScenarios, FrequencyResponseWithinThreeSigmaOverSeeds) {
  const std::string path = Shipped("frequency_response.toml");
  DynamicTestScenario s =
      ParseDynamicTestScenario(scenario::ReadScenarioText(path), path, "frequency-response");
  s.gyro.friction_torque = 0;
  s.gyro.pickoff_nonlinearity = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    s.seed = seed;
    FrequencyResponseJobResult r = RunFrequencyResponseJob(s);
    ExpectWithin(r.figures, "f_n", 3.0);
    ExpectWithin(r.figures, "zeta", 3.0);
    ExpectWithin(r.figures, "S", 3.0);
    EXPECT_LT(Find(r.figures, "zeta").uncertainty, 0.01);
  }
}

TEST(DynamicTestScenarios, ShippedStepResponseMatchesEq32) {
  const JobOutput out = RunScenarioFile(Shipped("step_response.toml"), std::nullopt);
  EXPECT_EQ(out.procedure, "step-response");
  for (const char* name : {"M_p", "zeta", "f_n", "t_peak", "t_90", "S_step"}) {
    const Figure& f = Find(out.figures, name);
    ASSERT_TRUE(f.truth.has_value()) << name;
    // Friction (0.01 °/s against a 30 °/s step) and noise leave the closed form within 3σ
    // plus 0.5 % of the value (the Coulomb torque bends the trajectory slightly).
    EXPECT_NEAR(f.value, *f.truth, 3 * f.uncertainty + 5e-3 * std::fabs(*f.truth)) << name;
  }
}

TEST(DynamicTestScenarios, NoiseOffFrictionOffIsExact) {
  DynamicTestScenario s = DefaultDynamicTestScenario("frequency-response");
  s.gyro.pickoff_noise_density = 0;
  s.gyro.friction_torque = 0;
  s.gyro.pickoff_nonlinearity = 0;
  s.frequency.frequencies_hz = {5, 15, 25, 30, 35, 50, 80};
  const auto r = RunFrequencyResponseJob(s);
  EXPECT_NEAR(r.reduction.natural_frequency.value, s.gyro.NaturalFrequency(),
              1e-4 * s.gyro.NaturalFrequency());
  EXPECT_NEAR(r.reduction.damping_ratio.value, s.gyro.DampingRatio(), 1e-4);
  EXPECT_NEAR(r.reduction.sensitivity.value, s.gyro.VoltageSensitivity(),
              1e-4 * s.gyro.VoltageSensitivity());
}

std::string ErrorOf(const std::string& text) {
  try {
    (void)RunScenarioText(text, "d.toml", std::nullopt);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(DynamicTestScenarios, BadKeysAndInputsBeyondTheStops) {
  const std::string head = "[scenario]\nprocedure = \"frequency-response\"\n";
  EXPECT_THAT(ErrorOf(head + "[rate_gyro]\ndamping_ratoi = 0.5\n"),
              HasSubstr("d.toml:4:17: rate_gyro.damping_ratoi: unknown key"));
  EXPECT_THAT(ErrorOf(head + "[rate_gyro]\ndamping_ratio = -1\n"), HasSubstr("damping_ratio"));
  EXPECT_THAT(ErrorOf(head + "[procedure]\nrate_amplitude_deg_per_s = 80\n"),
              HasSubstr("d.toml:4:28: procedure.rate_amplitude_deg_per_s: 80 deg/s reaches"));
  EXPECT_THAT(ErrorOf("[scenario]\nprocedure = \"step-response\"\n[procedure]\n"
                      "rate_step_deg_per_s = -70\n"),
              HasSubstr("reaches the gyro's stops"));
  EXPECT_THAT(ErrorOf(head + "[procedure]\nfrequency_min_hz = 2\n"), HasSubstr("together"));
}

}  // namespace
}  // namespace gyrolab::jobs
