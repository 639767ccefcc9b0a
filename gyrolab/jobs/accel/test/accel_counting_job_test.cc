// The counting-accelerometer job (accel-counting): the VSA, the PIGA and the pulse-rebalanced
// accelerometer on the dividing head, simulated, counted and reduced, against the closed forms
// of their parameters (counting_accel.h: eq 94, eq 99-100, the pulse weight with eq 101).
// Noise off: every dwell's count within the quantisation bound of the closed form and every
// coefficient within 4σ of its quantisation σ; with noise, within 4σ.
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/jobs/accel/accel_counting_job.h"
#include "gyrolab/jobs/accel/accel_linearity_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

namespace ra = gyrolab::reduction::accel;

const Figure& Find(const Figures& figures, const std::string& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no figure " + name);
}

std::string Scenario(const std::string& accelerometer, double noise_ug, double record_s = 10.0) {
  return "[scenario]\nprocedure = \"accel-counting\"\nseed = 3\n[accelerometer]\n" + accelerometer +
         "\nvelocity_random_walk_ug_per_sqrt_hz = " + std::to_string(noise_ug) +
         "\n[test]\nstep_deg = 30.0\nsettle_s = 2.0\nrecord_s = " + std::to_string(record_s) + "\n";
}

const char* kVsa = "type = \"vibrating_string\"\nproof_mass_g = 2.0";
const char* kVsaNoServo =
    "type = \"vibrating_string\"\nproof_mass_g = 2.0\nsum_servo_bandwidth_hz = 0";
const char* kPiga = "type = \"piga\"";
const char* kPulse =
    "type = \"pulse_rebalanced\"\nbias_ug = 50\nscale_factor_error_ppm = 100\nk2_ug_per_g2 = "
    "20\nk3_ug_per_g3 = 5";

// Noise off: each dwell's count equals the closed-form ∫Ṅ dt within `bound` counts (one count
// per counter of reading quantisation: two for the VSA's two string counters; the pulse loop's
// stored velocity adds up to one more pulse), and
// each coefficient is within 4σ of the closed form, σ from the quantisation alone.
void ExpectClosedForm(const std::string& accelerometer, double bound) {
  const AccelCountingScenario s = ParseAccelCountingScenario(Scenario(accelerometer, 0.0), "t");
  const AccelCountingJobResult r = RunAccelCountingJob(s);
  const instruments::CountingClosedForm c = instruments::CountingAccelClosedForm(s.accelerometer);
  const double g = s.site.LocalGravity();
  const std::vector<double> angles = s.test.Angles();
  ASSERT_EQ(r.reduction.rates.size(), angles.size());
  // The dwell's duration: the first to the last sample of a 10 s record at 10 Hz.
  const double duration = s.test.record_s - 1.0 / s.test.sample_rate_hz;
  for (std::size_t k = 0; k < angles.size(); ++k) {
    const double a = g * std::sin(angles[k]);
    const double expected = c.k1 * (c.k0 + a + c.k2 * a * a + c.k3 * a * a * a);
    EXPECT_LT(std::fabs(r.reduction.rates[k] - expected) * duration, bound)
        << "dwell " << k << " at " << angles[k] << " rad";
  }
  for (const Figure& f : r.figures) {
    if (!f.truth || !std::isfinite(f.uncertainty)) continue;
    // 4σ of the quantisation σ (plus 1e-9 relative for exact zeros).
    EXPECT_NEAR(f.value, *f.truth, 4.0 * f.uncertainty + 1e-9 * std::fabs(*f.truth)) << f.name;
  }
}

TEST(AccelCountingJob, VibratingStringCountsAreEq94WithinTwoCycles) { ExpectClosedForm(kVsa, 2.0); }
TEST(AccelCountingJob, UnservoedStringsCountTheSquareRootLawWithItsCubicTerm) {
  ExpectClosedForm(kVsaNoServo, 2.0);
}
TEST(AccelCountingJob, PigaEncoderCountsAreEq99WithinOneCount) { ExpectClosedForm(kPiga, 1.0); }
TEST(AccelCountingJob, PulseCountIsIntegratedSpecificForceWithinTwoPulses) {
  ExpectClosedForm(kPulse, 2.0);
}

TEST(AccelCountingJob, UnservoedStringsTruthHasTheirK3AndServoedStringsNone) {
  const AccelCountingJobResult servo =
      RunAccelCountingJob(ParseAccelCountingScenario(Scenario(kVsa, 0.0), "t"));
  const AccelCountingJobResult bare =
      RunAccelCountingJob(ParseAccelCountingScenario(Scenario(kVsaNoServo, 0.0), "t"));
  EXPECT_EQ(*Find(servo.figures, "counting.k3").truth, 0.0);
  // By hand: T0 = 4 δ L² f0² = 0.155 N, b = m/(2 T0) = 6.4516e-3 s²/m, K3 = b²/8 = 5.2029e-6
  // (m/s²)^-2, times g0³/ug = 500.37 ug/g^3.
  EXPECT_NEAR(*Find(bare.figures, "counting.k3").truth, 500.37, 0.05);
}

TEST(AccelCountingJob, WithNoiseEveryFigureIsWithinFourSigmaOfItsClosedForm) {
  for (const char* accelerometer : {kVsa, kPiga, kPulse}) {
    const AccelCountingJobResult r =
        RunAccelCountingJob(ParseAccelCountingScenario(Scenario(accelerometer, 200.0), "t"));
    for (const Figure& f : r.figures) {
      if (!f.truth || !std::isfinite(f.uncertainty)) continue;
      // 4σ of the figure's own σ (quantisation and batch-scatter noise).
      EXPECT_NEAR(f.value, *f.truth, 4.0 * f.uncertainty) << accelerometer << ": " << f.name;
    }
  }
}

TEST(AccelCountingJob, SameSeedSameFigures) {
  const std::string text = Scenario(kPulse, 200.0);
  const JobOutput a = RunScenarioText(text, "t", std::nullopt);
  const JobOutput b = RunScenarioText(text, "t", std::nullopt);
  ASSERT_EQ(a.figures.size(), b.figures.size());
  for (std::size_t i = 0; i < a.figures.size(); ++i) {
    EXPECT_EQ(a.figures[i].value, b.figures[i].value);
  }
}

void ExpectConfigError(const std::string& text, const std::string& fragment) {
  try {
    ParseAccelCountingScenario(text, "bad.toml");
    FAIL() << "no error for " << text;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(AccelCountingScenario, RejectsAMissingUnknownOrPendulousType) {
  ExpectConfigError("[scenario]\nprocedure = \"accel-counting\"\n[accelerometer]\nbias_ug = 1\n",
                    "accelerometer.type");
  ExpectConfigError(
      "[scenario]\nprocedure = \"accel-counting\"\n[accelerometer]\ntype = \"spring\"\n",
      "unknown type 'spring'");
  ExpectConfigError(
      "[scenario]\nprocedure = \"accel-counting\"\n[accelerometer]\ntype = \"pendulous\"\n",
      "accel-linearity");
}

TEST(AccelCountingScenario, RejectsAKeyOfAnotherTypeNamingWhoseItIs) {
  ExpectConfigError(
      "[scenario]\nprocedure = \"accel-counting\"\n[accelerometer]\ntype = \"piga\"\nclock_hz = "
      "1000\n",
      "bad.toml:5:12: accelerometer.clock_hz: is a pulse_rebalanced key; this [accelerometer] has "
      "type = \"piga\"");
  ExpectConfigError(
      "[scenario]\nprocedure = \"accel-counting\"\n[accelerometer]\ntype = "
      "\"pulse_rebalanced\"\nproof_mass_g = 1\n",
      "is a vibrating_string key");
}

TEST(AccelCountingScenario, PendulousJobsRejectACountingTypeAndAcceptPendulous) {
  try {
    ParseAccelLinearityScenario(
        "[scenario]\nprocedure = \"accel-linearity\"\n[accelerometer]\ntype = \"piga\"\n", "l");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("accelerometer.type"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("accel-counting"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(ParseAccelLinearityScenario(
      "[scenario]\nprocedure = \"accel-linearity\"\n[accelerometer]\ntype = \"pendulous\"\n", "l"));
}

TEST(AccelCountingScenario, ShippedScenariosParse) {
  for (const char* name :
       {"accel_vibrating_string.toml", "accel_piga.toml", "accel_pulse_rebalanced.toml"}) {
    const std::string path = std::string(GYROLAB_SOURCE_DIR) + "/scenarios/" + name;
    EXPECT_NO_THROW(ParseAccelCountingScenario(scenario::ReadScenarioText(path), path)) << name;
  }
}

}  // namespace
}  // namespace gyrolab::jobs
