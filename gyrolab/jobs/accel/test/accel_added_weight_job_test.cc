// The added-weight job: the rung-1 accelerometer with weights on the dividing head, simulated
// and reduced. Noise and weight errors off, K2 and K3 are the instrument's eq 101 coefficients
// (instruments::EffectiveCoefficients, an independent truth); with noise, within their σ.
#include <cmath>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/model_equation_accel.h"
#include "gyrolab/jobs/accel/accel_added_weight_job.h"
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
  return std::string(GYROLAB_SOURCE_DIR) + "/scenarios/accel_added_weight.toml";
}

TEST(AccelAddedWeightJob, NoiseFreeK2AndK3AreTheInstrumentsEffectiveCoefficients) {
  std::string text = scenario::ReadScenarioText(Shipped());
  // The dead band (threshold, a − th·sign a) is outside eq 101: off for the exact comparison.
  text.insert(
      text.find("[added_weight]"),
      "velocity_random_walk_ug_per_sqrt_hz = 0.0\nmarkov_sigma_ug = 0.0\nthreshold_ug = 0.0\n");
  text.replace(text.find("load_factor_error_ppm = 10.0"), 28, "load_factor_error_ppm = 0.0");
  const AccelAddedWeightScenario s = ParseAccelAddedWeightScenario(text, "nf");
  const AccelAddedWeightJobResult r = RunAccelAddedWeightJob(s);
  const instruments::AccelModelCoefficients c =
      instruments::EffectiveCoefficients(s.accelerometer.parameters);
  const double g0 = u::g0.si();
  // The effective coefficients are stated within ±1 g (model_equation_accel.h); to 8 g their
  // residue against the exact static capture is ≤ 3e-4 of K2, K3 and 0.01 µg in K0 (measured
  // here): bounded by 1e-3 relative and 0.02 µg. The truth run below is the exact comparison.
  EXPECT_NEAR(Find(r.figures, "added_weight.K2").value, c.k2 * g0 * g0 / u::ug.si(),
              1e-3 * std::fabs(c.k2 * g0 * g0 / u::ug.si()));
  EXPECT_NEAR(Find(r.figures, "added_weight.K3").value, c.k3 * g0 * g0 * g0 / u::ug.si(),
              1e-3 * std::fabs(c.k3 * g0 * g0 * g0 / u::ug.si()));
  EXPECT_NEAR(Find(r.figures, "added_weight.K0").value, c.k0 / u::ug.si(), 0.02);
  EXPECT_NEAR(Find(r.figures, "added_weight.max_input").value, 8.0 * s.site.LocalGravity() / g0,
              1e-9);
  for (const char* name :
       {"added_weight.K0", "added_weight.K1", "added_weight.K2", "added_weight.K3"}) {
    const Figure& f = Find(r.figures, name);
    ASSERT_TRUE(f.truth.has_value()) << name;
    EXPECT_NEAR(f.value, *f.truth, 1e-9 * std::fabs(*f.truth) + 1e-9) << name;
  }
}

TEST(AccelAddedWeightJob, ShippedScenarioIsWithinItsUncertaintyOfTheTruthOverSeeds) {
  std::string text = scenario::ReadScenarioText(Shipped());
  // White noise only (batch means then give an honest σ) but loud enough to matter.
  text.insert(text.find("[added_weight]"),
              "velocity_random_walk_ug_per_sqrt_hz = 30.0\nmarkov_sigma_ug = 0.0\n");
  int beyond_3_sigma = 0, checked = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const JobOutput out = RunScenarioText(text, "accel_added_weight.toml", seed);
    EXPECT_EQ(out.procedure, "accel-added-weight");
    ASSERT_TRUE(out.record.has_value());
    EXPECT_EQ(out.record->segments.size(), 12u);
    for (const char* name :
         {"added_weight.K0", "added_weight.K1", "added_weight.K2", "added_weight.K3"}) {
      const Figure& f = Find(out.figures, name);
      ASSERT_TRUE(f.truth.has_value()) << name;
      ASSERT_GT(f.uncertainty, 0.0) << name;
      const double z = (f.value - *f.truth) / f.uncertainty;
      EXPECT_LT(std::fabs(z), 4.5) << name << " seed " << seed;
      beyond_3_sigma += std::fabs(z) > 3.0 ? 1 : 0;
      ++checked;
    }
  }
  EXPECT_LE(beyond_3_sigma, 2) << "of " << checked;
}

TEST(AccelAddedWeightJob, BadScenariosAreRefusedAtTheirKey) {
  auto error_of = [](const std::string& text) {
    try {
      ParseAccelAddedWeightScenario(text, "bad.toml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string e = error_of("[test]\nload_factors = [0.5, 2]\n");
  EXPECT_NE(e.find("bad.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("load_factors"), std::string::npos) << e;
  e = error_of("[test]\nload_factors = [1, 40]\n");
  EXPECT_NE(e.find("capture range"), std::string::npos) << e;
  e = error_of("[test]\nload_factors = [1]\ndial_angles_deg = [90, 270]\n");
  EXPECT_NE(e.find("fewer than 4 distinct inputs"), std::string::npos) << e;
  e = error_of("[added_weight]\nload_factor_sigma_ppm = -1\n");
  EXPECT_NE(e.find("load_factor_sigma_ppm"), std::string::npos) << e;
}

}  // namespace
}  // namespace gyrolab::jobs
