// Turn-on (run-to-run) bias of the acceptance job's cold starts: the [accelerometer] keys, and
// the day-to-day stability reduction recovers the injected σ (handbook pp. 57-58).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/jobs/accel/accel_tilt_job.h"
#include "gyrolab/scenario/accel_sections.h"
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

// Quantile of χ²(k) at the standard-normal quantile z (Wilson-Hilferty, to ~1e-3 for k ≥ 10).
double ChiSquareQuantile(double k, double z) {
  const double c = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - c + z * std::sqrt(c), 3);
}

// (n − 1) s²/σ² ~ χ²(n − 1): s/σ within the two-sided ±4σ-equivalent bounds.
void ExpectSigmaWithinChiSquare(double sample, double injected, int n, const std::string& what) {
  const double k = n - 1.0;
  const double ratio2 = k * sample * sample / (injected * injected);
  EXPECT_GT(ratio2, ChiSquareQuantile(k, -4.0)) << what << ": s = " << sample;
  EXPECT_LT(ratio2, ChiSquareQuantile(k, 4.0)) << what << ": s = " << sample;
}

scenario::AccelerometerSection Read(const std::string& text, const std::string& source) {
  const toml::table root = scenario::ParseToml(text, source);
  scenario::AccelerometerSection section;
  scenario::ReadAccelerometer(
      scenario::TomlTableReader(root["accelerometer"].as_table(), "accelerometer", source),
      section);
  return section;
}

TEST(AccelColdStart, TurnOnKeysAreInEngineeringUnits) {
  const scenario::AccelerometerSection s = Read(
      "[accelerometer]\nturn_on_bias_sigma_ug = 30\nturn_on_scale_factor_sigma_ppm = 20\n", "a");
  EXPECT_NEAR(s.parameters.turn_on_bias_sigma, 30e-6 * u::g0.si(), 1e-18);
  EXPECT_NEAR(s.parameters.turn_on_scale_factor_sigma, 20e-6, 1e-18);
  try {
    Read("[accelerometer]\nturn_on_bias_sigma_ug = -1\n", "b.toml");
    FAIL() << "no error for a negative σ";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("b.toml:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("turn_on_bias_sigma_ug"), std::string::npos) << e.what();
  }
}

// Many short cold starts; bias wander off (it would add its own start-to-start scatter).
std::string ManyStarts(int starts, const std::string& noise) {
  return "[scenario]\nprocedure = \"accel-tilt\"\nseed = 5\n[accelerometer]\n"
         "turn_on_bias_sigma_ug = 30.0\nturn_on_scale_factor_sigma_ppm = 40.0\n"
         "markov_sigma_ug = 0.0\n" +
         noise + "[dividing_head]\ndial_error_offset_arcsec = 0.0\n" +
         "[test]\nrecord_s = 2.0\nhinge = false\ncold_starts = " + std::to_string(starts) + "\n";
}

TEST(AccelColdStart, NoiseFreeStabilitiesAreTheScatterOfTheDrawnTurnOnErrors) {
  const AccelTiltJobResult r = RunAccelTiltJob(ParseAccelTiltScenario(
      ManyStarts(6, "velocity_random_walk_ug_per_sqrt_hz = 0.0\n"), "nf", false));
  // Noise and dial errors off: each start's figures are its truth run's (exact), and the
  // first start's B1 is not the preset's K0 (its own turn-on draw).
  for (const char* name :
       {"day_to_day.B1_stability", "day_to_day.S_stability", "day_to_day.start_3.B1_ug"}) {
    const Figure& f = Find(r.figures, name);
    ASSERT_TRUE(f.truth.has_value()) << name;
    EXPECT_NEAR(f.value, *f.truth, 1e-9 * std::fabs(*f.truth)) << name;
  }
  EXPECT_GT(std::fabs(Find(r.figures, "tilt.B1_ug").value - 20.0), 0.01);
  EXPECT_EQ(Find(r.figures, "tilt.B1_ug").value, Find(r.figures, "day_to_day.start_1.B1_ug").value);
}

TEST(AccelColdStart, DayToDayStabilityRecoversTheInjectedTurnOnSigma) {
  constexpr int kStarts = 40;
  const AccelTiltScenario s = ParseAccelTiltScenario(ManyStarts(kStarts, ""), "many", false);
  const AccelTiltJobResult r = RunAccelTiltJob(s);
  const AccelTiltJobResult again = RunAccelTiltJob(s);
  EXPECT_EQ(Find(r.figures, "day_to_day.B1_stability").value,
            Find(again.figures, "day_to_day.B1_stability").value)
      << "same seed, same result";
  // Sample σ of B1 (µg) and S (ppm) over the starts vs the injected 30 µg and 40 ppm. The
  // preset's white noise (2 µg/√Hz over 2-s positions, ≈ 1 µg per B1) adds < 0.1 % in
  // quadrature: inside the bound.
  ExpectSigmaWithinChiSquare(Find(r.figures, "day_to_day.B1_stability").value, 30.0, kStarts,
                             "B1_stability");
  ExpectSigmaWithinChiSquare(Find(r.figures, "day_to_day.S_stability").value, 40.0, kStarts,
                             "S_stability");
  // Each start's B1 is within 4σ of its own truth (the turn-on draw of that start).
  for (int k = 1; k <= kStarts; ++k) {
    const Figure& f = Find(r.figures, "day_to_day.start_" + std::to_string(k) + ".B1_ug");
    ASSERT_TRUE(f.truth.has_value());
    EXPECT_LT(std::fabs(f.value - *f.truth), 4.0 * f.uncertainty) << f.name;
  }
}

}  // namespace
}  // namespace gyrolab::jobs
