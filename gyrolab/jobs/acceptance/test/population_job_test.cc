// The population study: simulate a lot → reduce each gyro → compare the lot's figures with the
// injected truth.
#include "gyrolab/jobs/acceptance/population_job.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

const Figure& Named(const Figures& figures, const std::string& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no figure " + name);
}

PopulationScenario Small(int gyros) {
  PopulationScenario s = DefaultPopulationScenario();
  s.gyros = gyros;
  s.days = 3;
  s.six_position.record_s = 20.0;
  s.short_term_run_s = 1200.0;
  return s;
}

TEST(Population, WithoutNoiseTheDayToDayFiguresAreTheInjectedOnes) {
  PopulationScenario s = Small(6);
  s.nominal.angle_random_walk = 0.0;
  const PopulationResult r = RunPopulation(s);
  ASSERT_EQ(r.gyros.size(), 6u);
  for (const char* name :
       {"lot_day_to_day_spread_MU_IA", "lot_day_to_day_spread_MU_SA", "lot_day_to_day_spread_R",
        "lot_day_to_day_sigma_MU_IA", "lot_sigma_MU_SA", "lot_sigma_R"}) {
    const Figure& f = Named(r.figures, name);
    ASSERT_TRUE(f.truth.has_value()) << name;
    EXPECT_NEAR(f.value, *f.truth, 1e-9 * std::fabs(*f.truth) + 1e-12) << name;
  }
  // Only the meter's rounding remains in the one-hour σ (deg/h).
  for (const auto& gyro : r.gyros) EXPECT_LT(gyro.short_term_iav, 1e-9);
}

TEST(Population, ShortTermSigmaIsNOverRootTauWithinTheLotsOwnUncertainty) {
  // One N for all gyros: the figure's standard error is then the measurement scatter alone.
  PopulationScenario s = Small(12);
  s.tolerances.angle_random_walk_log_sigma = 0.0;
  s.nominal.angle_random_walk = (0.001 * u::deg_per_sqrt_h).si();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    s.header.seed = seed;
    const PopulationResult r = RunPopulation(s);
    const double truth =
        (s.nominal.angle_random_walk / std::sqrt(s.short_term_sample_s) * u::rad_per_s)
            .in(u::deg_per_h);
    for (const char* name : {"lot_short_term_sigma_IAV", "lot_short_term_sigma_OAV"}) {
      const Figure& f = Named(r.figures, name);
      EXPECT_NEAR(*f.truth, truth, 1e-12 * truth);
      EXPECT_LT(std::fabs(f.value - truth), 3.0 * f.uncertainty) << name << " seed " << seed;
    }
  }
}

TEST(Population, FrequencyTablesCountEveryGyroAndTheRunIsReproducible) {
  const PopulationScenario s = Small(8);
  const PopulationResult a = RunPopulation(s);
  const PopulationResult b = RunPopulation(s);
  ASSERT_EQ(a.distributions.size(), 8u);
  for (const auto& d : a.distributions) {
    std::size_t total = 0;
    for (const auto& c : d.classes) total += c.count;
    EXPECT_EQ(total, 8u) << d.quantity;
  }
  for (std::size_t k = 0; k < a.figures.size(); ++k) {
    EXPECT_EQ(a.figures[k].value, b.figures[k].value) << a.figures[k].name;
  }
}

TEST(Population, TheShippedScenarioParsesAndBadKeysAreNamed) {
  const std::string path = std::string(GYROLAB_SOURCE_DIR) + "/scenarios/gyro_population.toml";
  const PopulationScenario s = ParsePopulationScenario(scenario::ReadScenarioText(path), path);
  EXPECT_EQ(s.gyros, 130);
  EXPECT_EQ(s.days, 5);
  EXPECT_NEAR((s.tolerances.mass_unbalance_ia * u::rad_per_s / u::m_per_s2).in(u::deg_per_h_per_g),
              0.5, 1e-12);
  auto error = [](const std::string& text) {
    try {
      (void)ParsePopulationScenario(text, "p.toml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error("[population]\ngyros = 1\n"), ::testing::StartsWith("p.toml:2:"));
  EXPECT_THAT(error("[population]\ngyros = 1\n"), ::testing::HasSubstr("between 2 and 100000"));
  EXPECT_THAT(error("[tolerances]\nfixed_drift_deg_per_hr = 1\n"),
              ::testing::HasSubstr("unknown key"));
  EXPECT_THAT(error("[population]\nshort_term_edges_deg_per_h = [0.01, 0.005]\n"),
              ::testing::HasSubstr("edges must increase"));
}

}  // namespace
}  // namespace gyrolab::jobs
