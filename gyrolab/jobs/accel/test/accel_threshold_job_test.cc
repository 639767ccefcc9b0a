// The loaded-beam threshold job: the rung-1 accelerometer on the cantilever, simulated and
// reduced. Noise off, the dead band is the model's threshold and the 50 %-rule threshold the
// smallest trial input at or above a_th/(1 − 0.5) (closed forms); with noise, within 4σ.
#include <cmath>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/model_equation_accel.h"
#include "gyrolab/jobs/accel/accel_threshold_job.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

const Figure& Find(const Figures& figures, const std::string& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no figure " + name);
}

std::string Shipped() {
  return std::string(GYROLAB_SOURCE_DIR) + "/scenarios/accel_threshold.toml";
}

TEST(AccelThresholdJob, NullBaseTiltZeroesTheIndicatedAcceleration) {
  const AccelThresholdScenario s =
      ParseAccelThresholdScenario(scenario::ReadScenarioText(Shipped()), "t");
  const double a = NullBaseTilt(s);
  const double g = s.site.LocalGravity();
  const instruments::AccelModelCoefficients c =
      instruments::EffectiveCoefficients(s.accelerometer.parameters);
  EXPECT_NEAR(c.Evaluate(g * Eigen::Vector3d(std::sin(a), 0, std::cos(a))), 0.0, 1e-12 * g);
  // Inside the dead band at the null: no current.
  EXPECT_EQ(instruments::ForceCoilCurrent(s.accelerometer.parameters,
                                          g * Eigen::Vector3d(std::sin(a), 0, std::cos(a))),
            0.0);
}

TEST(AccelThresholdJob, NoiseFreeDeadBandAndThresholdAreTheModelsClosedForms) {
  std::string text = scenario::ReadScenarioText(Shipped());
  text.replace(text.find("velocity_random_walk_ug_per_sqrt_hz = 1.0"), 41,
               "velocity_random_walk_ug_per_sqrt_hz = 0.0");
  const AccelThresholdScenario s = ParseAccelThresholdScenario(text, "nf");
  const AccelThresholdJobResult r = RunAccelThresholdJob(s);
  const double th = s.accelerometer.parameters.threshold;  // m/s²
  // Dead band: |ΔA| − ΔI/K1 of each detected step; ΔA from the nominal beam (the true E·I is
  // 2000 ppm stiffer: each ΔA is 2000 ppm too large) and K1 the effective S(1 + dk1):
  // a_th + 2e-3 |ΔA| on average over the detected steps (ΔA ≤ 2.45 mg): within 5 µg.
  const Figure& band = Find(r.figures, "threshold.dead_band");
  ASSERT_TRUE(band.truth.has_value());
  EXPECT_NEAR(band.value, th / u::ug.si(), 5.0);
  // The truth run has the true E·I: exactly the dead band (to the eq 101 residue).
  EXPECT_NEAR(*band.truth, th / u::ug.si(), 1e-3 * th / u::ug.si());
  // 50 % rule: detected when 1 − a_th/ΔA ≥ 0.5, ΔA ≥ 2 a_th = 1000 µg: the 100 g trial
  // (1226 µg nominal); 80 g gives 981 µg, not detected.
  const double per_kg = s.beam.Slope(1.0) * s.site.LocalGravity();  // ΔA per kg at the null
  const Figure& threshold = Find(r.figures, "threshold.threshold");
  EXPECT_NEAR(threshold.value, 0.100 * per_kg / u::ug.si(), 0.01 * 0.100 * per_kg / u::ug.si());
  EXPECT_LT(0.080 * per_kg, 2.0 * th);
  EXPECT_GT(0.100 * per_kg, 2.0 * th);
  // Sensitivity from 0.5 g: outside the dead band every step passes (the model has no
  // threshold there): at most the smallest trial, flagged.
  const Figure& sensitivity = Find(r.figures, "sensitivity.sensitivity");
  EXPECT_NEAR(sensitivity.value,
              0.020 * per_kg * std::cos(s.sensitivity_base_tilt_rad) / u::ug.si(),
              0.01 * 0.020 * per_kg / u::ug.si());
  bool flagged = false;
  for (const auto& n : r.notes) flagged |= n.find("every increment detected") != std::string::npos;
  EXPECT_TRUE(flagged);
}

TEST(AccelThresholdJob, ShippedScenarioDeadBandIsWithinItsUncertaintyOverSeeds) {
  const std::string text = scenario::ReadScenarioText(Shipped());
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const JobOutput out = RunScenarioText(text, "accel_threshold.toml", seed);
    EXPECT_EQ(out.procedure, "accel-threshold");
    ASSERT_TRUE(out.record.has_value());
    EXPECT_EQ(out.record->segments.size(), 21u);
    const Figure& f = Find(out.figures, "threshold.dead_band");
    ASSERT_TRUE(f.truth.has_value());
    ASSERT_GT(f.uncertainty, 0.0);
    // The nominal-vs-true E·I bias (≤ 2e-3 · 2.45 mg ≈ 5 µg) is added to 4σ.
    EXPECT_LT(std::fabs(f.value - *f.truth), 4.0 * f.uncertainty + 5.0) << "seed " << seed;
  }
}

TEST(AccelThresholdJob, BadScenariosAreRefusedAtTheirKey) {
  auto error_of = [](const std::string& text) {
    try {
      ParseAccelThresholdScenario(text, "bad.toml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string e = error_of("[beam]\nflexural_rigidity_N_m2 = 0\n");
  EXPECT_NE(e.find("bad.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("flexural_rigidity_N_m2"), std::string::npos) << e;
  e = error_of("[test]\ntrial_loads_g = [10, -5]\n");
  EXPECT_NE(e.find("trial_loads_g"), std::string::npos) << e;
  e = error_of("[test]\nfraction = 1.5\n");
  EXPECT_NE(e.find("fraction"), std::string::npos) << e;
  e = error_of("[beam]\nsensitivity_base_tilt_deg = 90\n");
  EXPECT_NE(e.find("sensitivity_base_tilt_deg"), std::string::npos) << e;
}

}  // namespace
}  // namespace gyrolab::jobs
