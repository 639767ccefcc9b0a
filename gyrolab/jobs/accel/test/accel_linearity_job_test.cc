// The accelerometer linearity and centrifuge jobs: the rung-1 accelerometer on the dividing
// head and on the centrifuge arm, simulated and reduced. Noise off, the figures equal the same
// reduction of the static capture (instruments::ForceCoilCurrent at each dial angle or arm
// rate); with white bias noise, within their own uncertainty of the truth over several seeds.
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <Eigen/Core>

#include "gyrolab/core/error.h"
#include "gyrolab/instruments/accel/model_equation_accel.h"
#include "gyrolab/jobs/accel/accel_centrifuge_job.h"
#include "gyrolab/jobs/accel/accel_linearity_job.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/lab/centrifuge.h"
#include "gyrolab/reduction/accel/high_g.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

namespace ra = gyrolab::reduction::accel;

std::string Shipped(const std::string& name) {
  return std::string(GYROLAB_SOURCE_DIR) + "/scenarios/" + name;
}

const Figure& Find(const Figures& figures, const std::string& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no figure " + name);
}

constexpr const char* kNoiseFree = R"(
[scenario]
procedure = "accel-linearity"
[accelerometer]
bias_ug = 40.0
k2_ug_per_g2 = 20.0
k3_ug_per_g3 = 10.0
m1_ug_per_g2 = 15.0
n1_ug_per_g2 = -25.0
axis_error_arcsec = 20.0
velocity_random_walk_ug_per_sqrt_hz = 0.0
markov_sigma_ug = 0.0
[test]
step_deg = 30.0
record_s = 2.0
)";

void ExpectStaticCaptureReduction(const std::string& text, bool about_pa, double absolute = 1e-6) {
  const AccelLinearityScenario s = ParseAccelLinearityScenario(text, "noise-free");
  ASSERT_EQ(s.tilt_about_pa, about_pa);
  const AccelLinearityJobResult r = RunAccelLinearityJob(s);
  const instruments::PendulousAccelParameters& p = s.accelerometer.parameters;
  const double g = s.site.LocalGravity();
  // The static capture (the hinge-torque balance solved directly) at each dial angle:
  // f_c = g (sin α, cos α, 0) about HA, g (sin α, 0, cos α) about PA.
  std::vector<ra::TiltPoint> points;
  for (double a : s.test.Angles()) {
    const Eigen::Vector3d f = about_pa ? g * Eigen::Vector3d(std::sin(a), 0, std::cos(a))
                                       : g * Eigen::Vector3d(std::sin(a), std::cos(a), 0);
    ra::TiltPoint point;
    point.angle_rad = a;
    point.current_A = instruments::ForceCoilCurrent(p, f);
    points.push_back(point);
  }
  const Figures expected = ReduceAccelLinearity(points, g, {.tilt_about_pa = about_pa}).ToFigures();
  ASSERT_EQ(expected.size(), r.figures.size());
  for (const Figure& e : expected) {
    const Figure& f = Find(r.figures, e.name);
    if (!std::isfinite(e.value)) continue;
    // Figures that are zero in closed form (e.g. a cross-coupling the axis does not excite)
    // come out at round-off: compared absolutely against the scale of the bias (µg).
    EXPECT_NEAR(f.value, e.value, 1e-8 * std::fabs(e.value) + absolute) << e.name;
    ASSERT_TRUE(f.truth.has_value()) << e.name;
    EXPECT_NEAR(*f.truth, f.value, 1e-8 * std::fabs(e.value) + 1e-6) << e.name;
  }
}

TEST(AccelLinearityJob, NoiseFreeFiguresAreTheReductionOfTheStaticCaptureAboutHa) {
  ExpectStaticCaptureReduction(kNoiseFree, false);
}

TEST(AccelLinearityJob, NoiseFreeFiguresAreTheReductionOfTheStaticCaptureAboutPa) {
  ExpectStaticCaptureReduction(std::string(kNoiseFree) + "[dividing_head]\ntilt_axis = \"PA\"\n",
                               true);
}

TEST(AccelLinearityJob, NoiseFreeRung3LoopGivesTheStaticCaptureReduction) {
  // The captured pendulous loop (10 µs steps by default at rung 3) settles to the static
  // capture in each position: to 1e-4 µg (1e-10 g) after the 1-s settle and 10-µs RK4 steps.
  std::string text = kNoiseFree;
  text.insert(text.find("bias_ug"), "rung = 3\n");
  ExpectStaticCaptureReduction(text, false, 1e-4);
}

TEST(AccelLinearityJob, ShippedScenarioRunsAndRecoversTheInjectedTerms) {
  const JobOutput out = RunScenarioFile(Shipped("accel_linearity.toml"), std::nullopt);
  EXPECT_EQ(out.procedure, "accel-linearity");
  ASSERT_TRUE(out.record.has_value());
  EXPECT_EQ(out.record->segments.size(), 24u);
  for (const Figure& f : out.figures) {
    if (std::isfinite(f.value)) {
      EXPECT_TRUE(f.truth.has_value()) << f.name;
    }
  }
  // The truth of the eq 101 fit's K2 and M1 is the instrument's effective eq 101 coefficients
  // (the injected 15 and 12 µg/g² plus the preset's demagnetizing and hang-off terms), to the
  // (1 + ΔK1)-type factors of the rung-1 physics. (The preset's slow bias wander is not in the
  // σ, so the measured values are compared with their truth in the seeds test below.)
  const AccelLinearityScenario s = ParseAccelLinearityScenario(
      scenario::ReadScenarioText(Shipped("accel_linearity.toml")), "shipped");
  const instruments::AccelModelCoefficients c =
      instruments::EffectiveCoefficients(s.accelerometer.parameters);
  const double ug_per_g2 = 1e-6 / 9.80665;  // (µg/g²) per 1/(m/s²)
  for (const auto& [name, effective] : std::vector<std::pair<std::string, double>>{
           {"fit.K2", c.k2 / ug_per_g2}, {"fit.M1", c.m1 / ug_per_g2}}) {
    const Figure& f = Find(out.figures, name);
    ASSERT_TRUE(f.truth.has_value()) << name;
    EXPECT_NEAR(*f.truth, effective, 0.01 * std::fabs(effective) + 0.1) << name;
  }
}

TEST(AccelLinearityJob, FiguresAreWithinTheirUncertaintyOfTheTruthOverSeeds) {
  // White bias noise only: batch means then give an honest σ.
  std::string text = scenario::ReadScenarioText(Shipped("accel_linearity.toml"));
  const std::string noise = "velocity_random_walk_ug_per_sqrt_hz = 30.0\nmarkov_sigma_ug = 0.0\n";
  text.insert(text.find("[dividing_head]"), noise);
  int beyond_3_sigma = 0, checked = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const JobOutput out = RunScenarioText(text, "accel_linearity.toml", seed);
    for (const char* name :
         {"linearity.B1", "linearity.B2", "linearity.BD", "linearity.gamma", "linearity.S",
          "linearity.two_cycle_error", "linearity.K2", "linearity.K3", "fit.K0", "fit.K1", "fit.K2",
          "fit.K3", "fit.M0", "fit.M1"}) {
      const Figure& f = Find(out.figures, name);
      ASSERT_TRUE(f.truth.has_value()) << name;
      ASSERT_GT(f.uncertainty, 0.0) << name;
      const double z = (f.value - *f.truth) / f.uncertainty;
      EXPECT_LT(std::fabs(z), 4.5) << name << " seed " << seed;
      beyond_3_sigma += std::fabs(z) > 3.0 ? 1 : 0;
      ++checked;
    }
  }
  EXPECT_LE(beyond_3_sigma, 3) << "of " << checked;
}

TEST(AccelLinearityJob, ShippedNormalisedErrorsHaveUnitScatterOverSeeds) {
  // The shipped noise (white noise and the preset's 300-s bias wander) and dial errors, the
  // dial's offset sign and eccentricity phase varied with the seed (the reduction knows only
  // their magnitudes): over 20 seeds Σ z² of each figure is χ² with 20 degrees of freedom,
  // between 6 and 45 (0.1 % and 99.9 % points) when the σ is honest.
  const std::string shipped = scenario::ReadScenarioText(Shipped("accel_linearity.toml"));
  const std::string offset_key = "dial_error_offset_arcsec = 0.5";
  ASSERT_NE(shipped.find(offset_key), std::string::npos);
  const std::vector<std::string> names{"linearity.B1",
                                       "linearity.B2",
                                       "linearity.BD",
                                       "linearity.S",
                                       "linearity.gamma",
                                       "linearity.linearity_form_a",
                                       "linearity.K2",
                                       "linearity.linearity_form_b",
                                       "linearity.two_cycle_error"};
  std::vector<double> chi2(names.size(), 0.0);
  constexpr int kSeeds = 20;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    std::string text = shipped;
    const double phase_deg = std::fmod(seed * 137.50776, 360.0);  // golden-angle sequence
    text.replace(text.find(offset_key), offset_key.size(),
                 fmt::format("dial_error_offset_arcsec = {}\ndial_eccentricity_phase_deg = {:.6f}",
                             seed % 2 == 0 ? 0.5 : -0.5, phase_deg));
    const JobOutput out =
        RunScenarioText(text, "accel_linearity.toml", static_cast<std::uint64_t>(seed));
    for (std::size_t i = 0; i < names.size(); ++i) {
      const Figure& f = Find(out.figures, names[i]);
      ASSERT_TRUE(f.truth.has_value()) << names[i];
      ASSERT_GT(f.uncertainty, 0.0) << names[i];
      const double z = (f.value - *f.truth) / f.uncertainty;
      chi2[i] += z * z;
    }
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_GT(chi2[i], 5.9) << names[i] << ": σ too wide";
    EXPECT_LT(chi2[i], 45.3) << names[i] << ": σ too narrow";
  }
}

void ExpectFailsAt(const std::string& text, const std::string& where, const std::string& key) {
  try {
    ParseAccelLinearityScenario(text, "bad.toml");
    FAIL() << "no error for " << key;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(AccelLinearityJob, BadScenariosAreRefusedAtTheirKey) {
  ExpectFailsAt("[scenario]\nprocedure = \"accel-linearity\"\n[test]\nstep_deg = 7.0\n",
                "bad.toml:4", "step_deg");
  ExpectFailsAt("[test]\n\nbatches = 1\n", "bad.toml:3", "batches");
  ExpectFailsAt("[dividing_head]\ntilt_axis = \"IA\"\n", "bad.toml:2", "tilt_axis");
  ExpectFailsAt("[test]\nstep_deg = 15.0\nrecord_seconds = 3.0\n", "bad.toml:3", "record_seconds");
}

constexpr const char* kCentrifugeNoiseFree = R"(
[scenario]
procedure = "accel-centrifuge"
[accelerometer]
bias_ug = 40.0
k2_ug_per_g2 = 20.0
k3_ug_per_g3 = 10.0
velocity_random_walk_ug_per_sqrt_hz = 0.0
markov_sigma_ug = 0.0
[centrifuge]
radius_m = 1.5
[test]
levels_g = [1.0, 3.0, 5.0, 7.0, 9.0]
record_s = 2.0
)";

TEST(AccelLinearityCentrifugeJob, NoiseFreeFiguresAreTheReductionOfTheStaticCapture) {
  const AccelCentrifugeScenario s = ParseAccelCentrifugeScenario(kCentrifugeNoiseFree, "c");
  const AccelCentrifugeJobResult r = RunAccelCentrifugeJob(s);
  lab::CentrifugeParameters arm = s.centrifuge;
  arm.site = s.site;
  const double g = s.site.LocalGravity();
  std::vector<ra::HighGPoint> points;
  for (double w : s.Rates()) {
    // The static capture at the arm's specific force (centripetal along IA, gravity along PA).
    const double current =
        instruments::ForceCoilCurrent(s.accelerometer.parameters, arm.NominalSpecificForce(w));
    points.push_back(ra::CentrifugePoint(w, arm.radius_m, g, 0.0, 0.0, {}, current, 0.0));
  }
  const Figures expected = ra::ReduceHighG(points).ToFigures();
  for (const Figure& e : expected) {
    if (!std::isfinite(e.value)) continue;
    const Figure& f = Find(r.figures, "centrifuge." + e.name);
    EXPECT_NEAR(f.value, e.value, 1e-8 * std::fabs(e.value) + 1e-6) << e.name;
  }
  // K2, K3 are the instrument's effective eq 101 coefficients (the injected 20 µg/g² and
  // 10 µg/g³ plus the preset's demagnetizing term), to the rung-1 physics' (1 + ΔK1)-type
  // factors.
  const instruments::AccelModelCoefficients c =
      instruments::EffectiveCoefficients(s.accelerometer.parameters);
  const double g0 = 9.80665;
  const double k2 = c.k2 * g0 / 1e-6, k3 = c.k3 * g0 * g0 / 1e-6;  // µg/g², µg/g³
  EXPECT_NEAR(Find(r.figures, "centrifuge.K2").value, k2, 0.01 * std::fabs(k2) + 0.05);
  EXPECT_NEAR(Find(r.figures, "centrifuge.K3").value, k3, 0.01 * std::fabs(k3) + 0.05);
}

TEST(AccelLinearityCentrifugeJob, ShippedScenarioIsWithinItsUncertaintyOfTheTruthOverSeeds) {
  std::string text = scenario::ReadScenarioText(Shipped("accel_centrifuge.toml"));
  const std::string noise = "velocity_random_walk_ug_per_sqrt_hz = 30.0\nmarkov_sigma_ug = 0.0\n";
  text.insert(text.find("[centrifuge]"), noise);
  int beyond_3_sigma = 0, checked = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const JobOutput out = RunScenarioText(text, "accel_centrifuge.toml", seed);
    EXPECT_EQ(out.procedure, "accel-centrifuge");
    ASSERT_TRUE(out.record.has_value());
    EXPECT_EQ(out.record->segments.size(), 6u);
    for (const char* name : {"centrifuge.K0", "centrifuge.K1", "centrifuge.K2", "centrifuge.K3"}) {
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

TEST(AccelLinearityCentrifugeJob, ZeroRadiusIsAConfigErrorNamingTheKey) {
  const std::string text =
      "[scenario]\nprocedure = \"accel-centrifuge\"\n[centrifuge]\nradius_m = 0.0\n";
  try {
    RunScenarioText(text, "z.toml", std::nullopt);
    FAIL() << "no error for radius_m = 0";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("z.toml:4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("radius_m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseAccelCentrifugeScenario("[test]\nlevels_g = [1.0, 2.0]\n", "l.toml"),
               ConfigError);
  EXPECT_THROW(ParseAccelCentrifugeScenario("[centrifuge]\nradius_mm = 1.0\n", "k.toml"),
               ConfigError);
  // Beyond the capture range (the preset's ≈ 27 g) the loop would saturate: refused at the key.
  EXPECT_THROW(ParseAccelCentrifugeScenario("[test]\nlevels_g = [1, 10, 20, 50]\n", "c.toml"),
               ConfigError);
}

}  // namespace
}  // namespace gyrolab::jobs
