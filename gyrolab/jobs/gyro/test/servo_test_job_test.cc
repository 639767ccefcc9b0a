#include "gyrolab/jobs/gyro/servo_test_job.h"

#include <chrono>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "gyrolab/core/units.h"
#include "gyrolab/jobs/gyro/six_position_job.h"
#include "gyrolab/jobs/gyro/torquer_linearity_job.h"
#include "gyrolab/jobs/job_registry.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

ServoTestScenario Short(bool noise, int series) {
  ServoTestScenario s = DefaultServoTestScenario();
  s.procedure.series = series;
  s.procedure.settle_s = 20.0;
  s.procedure.cooling_s = 1.0;
  s.reduction.precise_angle_rad = (0.005 * u::deg).si();
  if (!noise) {
    s.gyro.angle_random_walk = 0;
    s.gyro.markov_sigma = 0;
    s.turn_on_bias_sigma = 0;
    s.simulator.step_ns = 2'000'000;
  }
  return s;
}

const Figure& Find(const Figures& figures, const std::string& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no figure " + name);
}

TEST(ServoTestJob, RecoversMassUnbalanceAndRestraintExactlyWithNoiseOff) {
  const ServoTestJobResult r = RunServoTestJob(Short(false, 1));
  ASSERT_EQ(r.record.segments.size(), 6u);
  int checked = 0;
  for (const Figure& f : r.figures) {
    if (!f.truth) continue;
    // Exact up to the servo transient left after the settle (e^-32) and the second-order
    // harmonic-mean term of the window (≈ 1e-9 relative of ω_e).
    EXPECT_NEAR(f.value, *f.truth, 1e-7) << f.name;
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

TEST(ServoTestJob, WithinThreeSigmaOverSeedsWithNoiseAndColdRestarts) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ServoTestScenario s = Short(true, 5);
    s.reduction.precise_angle_rad = (0.01 * u::deg).si();
    // Speed: the float pole B/J = 400/s is well resolved by RK4 at 2.5 ms (λh = 1); the
    // white rate noise keeps N, its sample period only sets the bandwidth.
    s.gyro.noise_period_s = 0.0025;
    s.simulator.step_ns = 2'500'000;
    s.procedure.settle_s = 10.0;
    s.seed = seed;
    const ServoTestJobResult r = RunServoTestJob(s);
    for (const Figure& f : r.figures) {
      if (!f.truth) continue;
      ASSERT_GT(f.uncertainty, 0) << f.name;
      EXPECT_LT(std::fabs(f.value - *f.truth), 3 * f.uncertainty)
          << f.name << " seed " << seed << " value " << f.value << " truth " << *f.truth;
    }
    // Day-to-day σ of the restraint follows the injected turn-on bias.
    EXPECT_GT(Find(r.figures, "R_IAV_day_to_day").value, 0.0);
    EXPECT_GT(Find(r.figures, "short_term_sigma").value, 0.0);
  }
}

TEST(ServoTestJob, AgreesWithTheSixPositionRateTestOnTheSameGyro) {
  // Handbook p. 15: "identical results whether evaluated by either rate or servo testing".
  ServoTestScenario servo = Short(true, 4);
  servo.turn_on_bias_sigma = 0;
  const ServoTestJobResult s = RunServoTestJob(servo);
  SixPositionScenario rate = DefaultSixPositionScenario();
  rate.gyro = servo.gyro;
  rate.stand.site = servo.site;
  rate.procedure.record_s = 30.0;
  rate.simulator.step_ns = 200'000;
  const SixPositionJobResult r = RunSixPositionJob(rate);
  const std::pair<const char*, const char*> pairs[] = {{"MU_IA", "MU_IA"},
                                                       {"MU_SA", "MU_SA"},
                                                       {"R_IAV", "R_IAV"},
                                                       {"R_SAVN", "R_SAV"},
                                                       {"R_SAVS", "R_SAV"}};
  for (const auto& [servo_name, rate_name] : pairs) {
    const Figure& a = Find(s.figures, servo_name);
    const Figure& b = Find(r.figures, rate_name);
    const double u_ab = std::hypot(a.uncertainty, b.uncertainty);
    EXPECT_LT(std::fabs(a.value - b.value), 3 * u_ab)
        << servo_name << " " << a.value << " vs rate " << b.value << " ± " << u_ab;
  }
}

TEST(ServoTestJob, RejectsASeriesWithAMissingPosition) {
  ServoTestJobResult r = RunServoTestJob(Short(false, 1));
  r.record.segments.erase(r.record.segments.begin() + 2);
  reduction::ServoReductionOptions o;
  o.precise_angle_rad = (0.005 * u::deg).si();
  try {
    reduction::ReduceServoTest(r.record, o);
    FAIL() << "no error";
  } catch (const ReductionError& e) {
    EXPECT_NE(std::string(e.what()).find("series 1 has no position 3"), std::string::npos)
        << e.what();
  }
  // A precise angle larger than the table turned.
  o.precise_angle_rad = (1.0 * u::deg).si();
  const ServoTestJobResult full = RunServoTestJob(Short(false, 1));
  EXPECT_THROW(reduction::ReduceServoTest(full.record, o), ReductionError);
}

TEST(TorquerLinearityJob, RecoversScaleFactorAndCubicExactlyWithNoiseOff) {
  TorquerLinearityScenario s = DefaultTorquerLinearityScenario();
  s.gyro.angle_random_walk = 0;
  s.gyro.markov_sigma = 0;
  s.simulator.step_ns = 2'000'000;
  const TorquerLinearityJobResult r = RunTorquerLinearityJob(s);
  EXPECT_EQ(r.reduction.levels.size(), 11u);
  EXPECT_NEAR(Find(r.figures, "K").value, *Find(r.figures, "K").truth, 1e-9);
  EXPECT_NEAR(Find(r.figures, "k3").value, 0.02, 1e-5);
  EXPECT_NEAR(Find(r.figures, "null_rate").value, *Find(r.figures, "null_rate").truth, 1e-8);
  EXPECT_NEAR(Find(r.figures, "asymmetry").value, *Find(r.figures, "asymmetry").truth, 0.05);
  EXPECT_GT(Find(r.figures, "nonlinearity").value, 10.0);  // ppm: the cubic is visible
}

TEST(TorquerLinearityJob, WithinThreeSigmaOverSeeds) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    TorquerLinearityScenario s = DefaultTorquerLinearityScenario();
    s.seed = seed;
    const TorquerLinearityJobResult r = RunTorquerLinearityJob(s);
    for (const char* name : {"K", "k3", "null_rate"}) {
      const Figure& f = Find(r.figures, name);
      EXPECT_LT(std::fabs(f.value - *f.truth), 3 * f.uncertainty)
          << name << " seed " << seed << " " << f.value << " vs " << *f.truth;
    }
  }
}

TEST(ServoScenarios, ShippedFilesRunThroughTheJobTable) {
  const std::string root = GYROLAB_SOURCE_DIR;
  const auto t0 = std::chrono::steady_clock::now();
  const JobOutput servo = RunScenarioFile(root + "/scenarios/servo_test.toml", 7);
  EXPECT_EQ(servo.procedure, "six-position-servo");
  EXPECT_EQ(servo.seed, 7u);
  const JobOutput torquer = RunScenarioFile(root + "/scenarios/torquer_linearity.toml", 7);
  EXPECT_EQ(torquer.procedure, "torquer-linearity");
  std::printf("shipped servo + torquer scenarios: %.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  for (const JobOutput* out : {&servo, &torquer}) {
    ASSERT_TRUE(out->record.has_value());
    int with_truth = 0;
    for (const Figure& f : out->figures) with_truth += f.truth ? 1 : 0;
    EXPECT_GE(with_truth, 3) << out->procedure;
  }
}

TEST(ServoScenarios, UnknownKeyIsAnErrorNamingIt) {
  const std::string text =
      "[scenario]\nprocedure = \"six-position-servo\"\n[procedure]\nprecise_angel_deg = 1\n";
  try {
    ParseServoTestScenario(text, "bad.toml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("precise_angel_deg"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gyrolab::jobs
