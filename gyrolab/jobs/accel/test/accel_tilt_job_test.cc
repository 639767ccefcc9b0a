// The accelerometer dividing-head jobs: the rung-1 accelerometer on the head, simulated and
// reduced. Noise off, the figures equal the eq-101 coefficients the instrument's physics
// produces (instruments::EffectiveCoefficients: B1 = k0, BD = −k2 g², γ = m0, β = n0), an
// independent truth; with noise, within their own uncertainty over several seeds.
#include <cmath>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/model_equation_accel.h"
#include "gyrolab/jobs/accel/accel_tilt_job.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/reduction/accel/four_point_tilt.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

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
procedure = "accel-tilt"
[accelerometer]
bias_ug = 40.0
bias_discrepancy_ug = -30.0
axis_error_arcsec = 20.0
hinge_axis_error_mrad = 0.03
velocity_random_walk_ug_per_sqrt_hz = 0.0
markov_sigma_ug = 0.0
turn_on_bias_sigma_ug = 0.0
[test]
record_s = 5.0
)";

TEST(AccelTiltJob, NoiseFreeFiguresAreTheCoefficientsOfTheInstrumentsPhysics) {
  const AccelTiltScenario s = ParseAccelTiltScenario(kNoiseFree, "noise-free", false);
  const AccelTiltJobResult r = RunAccelTiltJob(s);
  const instruments::PendulousAccelParameters& p = s.accelerometer.parameters;
  const instruments::AccelModelCoefficients c = instruments::EffectiveCoefficients(p);
  const double g = s.site.LocalGravity();
  // The four-point formulas on the static capture (instruments::ForceCoilCurrent: the
  // hinge-torque balance solved directly) at the cardinal points, tilt about HA
  // (f = g (sin α, cos α, 0) in case axes IA, PA, HA): the simulation, meter, record and
  // reduction add nothing.
  Eigen::Vector4d currents;
  for (int k = 0; k < 4; ++k) {
    const double a = k * (kPi / 2);
    currents[k] =
        instruments::ForceCoilCurrent(p, g * Eigen::Vector3d(std::sin(a), std::cos(a), 0));
  }
  const Figures expected =
      reduction::FourPointFromCurrents(currents, Eigen::Vector4d::Zero(), g).ToFigures();
  for (const char* name : {"B1_ug", "B2_ug", "BD_ug", "gamma_arcsec", "S"}) {
    const double x = Find(expected, name).value;
    EXPECT_NEAR(Find(r.figures, std::string("tilt.") + name).value, x, 1e-8 * std::fabs(x) + 1e-6)
        << name;
  }
  // First order: B1 = k0, BD = −k2 g² (demagnetizing −30 µg as injected, plus the preset's
  // K2 = 5 µg/g²), γ = m0, β = n0, each to (1 + dk1)-type factors of a few 1e-3.
  EXPECT_NEAR(Find(r.figures, "tilt.B1_ug").value, (c.k0 * u::m_per_s2).in(u::ug), 0.005 * 40.0);
  EXPECT_NEAR(Find(r.figures, "tilt.BD_ug").value, -30.0 - 5.0, 0.005 * 35.0);
  EXPECT_NEAR(Find(r.figures, "tilt.gamma_arcsec").value, (c.m0 * u::rad).in(u::arcsec),
              0.005 * 20.0);
  EXPECT_NEAR(Find(r.figures, "hinge.beta_mrad").value, (c.n0 * u::rad).in(u::mrad), 0.005 * 0.03);
  EXPECT_NEAR(Find(r.figures, "tilt.S").value, s.accelerometer.parameters.ScaleFactorMilliampPerG(),
              1e-4 * s.accelerometer.parameters.ScaleFactorMilliampPerG());
  // Dial errors are the only difference from the truth run.
  for (const Figure& f : r.figures) {
    ASSERT_TRUE(f.truth.has_value()) << f.name;
    EXPECT_NEAR(f.value, *f.truth, 1e-3 * std::max(1.0, std::fabs(*f.truth)) + 0.01) << f.name;
  }
}

TEST(AccelTiltJob, FiguresAreWithinTheirUncertaintyOfTheTruthOverSeeds) {
  // White bias noise (velocity random walk) only: batch means then give an honest σ. A
  // Gauss-Markov wander slower than a batch is not in the σ (the job says so in a note).
  std::string text = scenario::ReadScenarioText(Shipped("accel_tilt.toml"));
  const std::string noise = "velocity_random_walk_ug_per_sqrt_hz = 30.0\nmarkov_sigma_ug = 0.0\n";
  text.insert(text.find("[dividing_head]"), noise);
  int beyond_3_sigma = 0, checked = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const JobOutput out = RunScenarioText(text, "accel_tilt.toml", seed);
    EXPECT_EQ(out.procedure, "accel-tilt");
    ASSERT_TRUE(out.record.has_value());
    EXPECT_EQ(out.record->segments.size(), 4u);
    for (const char* name : {"tilt.B1_ug", "tilt.B2_ug", "tilt.BD_ug", "tilt.gamma_arcsec",
                             "tilt.S", "hinge.beta_mrad"}) {
      const Figure& f = Find(out.figures, name);
      ASSERT_TRUE(f.truth.has_value()) << name;
      ASSERT_GT(f.uncertainty, 0.0) << name;
      const double z = (f.value - *f.truth) / f.uncertainty;
      EXPECT_LT(std::fabs(z), 4.5) << name << " seed " << seed;
      beyond_3_sigma += std::fabs(z) > 3.0 ? 1 : 0;
      ++checked;
    }
  }
  // Batch-means σ from 10 batches is itself uncertain (t with 9 dof): |z| > 3 in ~1.5 %.
  EXPECT_LE(beyond_3_sigma, 2) << "of " << checked;
}

TEST(AccelTiltJob, ShippedAcceptanceScenarioJudgesEveryLimit) {
  const JobOutput out = RunScenarioFile(Shipped("accel_acceptance.toml"), std::nullopt);
  EXPECT_EQ(out.procedure, "accel-acceptance");
  ASSERT_TRUE(out.details.contains("acceptance"));
  EXPECT_EQ(out.details["acceptance"]["limits"].size(), 6u);
  EXPECT_TRUE(out.details["acceptance"]["pass"].get<bool>()) << out.summary;
  // The temperature coefficients are the injected ones (preset: 5 µg/K, 5 ppm/K).
  const Figure& b_tc = Find(out.figures, "temperature.B1_tc");
  ASSERT_TRUE(b_tc.truth.has_value());
  EXPECT_NEAR(*b_tc.truth, 5.0, 0.05);
  EXPECT_LT(std::fabs(b_tc.value - *b_tc.truth), 4.0 * b_tc.uncertainty);
  EXPECT_NO_THROW(Find(out.figures, "day_to_day.B1_stability"));
  bool wander_noted = false;
  for (const auto& note : out.notes) wander_noted |= note.find("bias wander") != std::string::npos;
  EXPECT_TRUE(wander_noted) << "the preset's 300-s bias wander is not in the batch-means σ";
  EXPECT_NO_THROW(Find(out.figures, "continuous.V_cont_stability"));
}

TEST(AccelTiltJob, TheRung3LoopGivesTheFiguresOfRung1) {
  // The captured loop settles to the static capture (instruments test: to 1e-12): the same
  // noise-free tilt figures through the rung-3 loop at its 10 µs default step.
  std::string rung3 = std::string(kNoiseFree);
  rung3.insert(rung3.find("bias_ug"), "rung = 3\n");
  rung3.replace(rung3.find("record_s = 5.0"), 14, "record_s = 1.0");
  std::string rung1 = std::string(kNoiseFree);
  rung1.replace(rung1.find("record_s = 5.0"), 14, "record_s = 1.0");
  const AccelTiltJobResult r3 = RunAccelTiltJob(ParseAccelTiltScenario(rung3, "r3", false));
  const AccelTiltJobResult r1 = RunAccelTiltJob(ParseAccelTiltScenario(rung1, "r1", false));
  for (const char* name : {"tilt.B1_ug", "tilt.BD_ug", "tilt.gamma_arcsec", "hinge.beta_mrad"}) {
    EXPECT_NEAR(Find(r3.figures, name).value, Find(r1.figures, name).value, 1e-3) << name;
  }
}

TEST(AccelTiltJob, BadScenariosAreRefusedAtTheirKey) {
  const std::string limits_in_tilt =
      std::string(kNoiseFree) + "[limits]\n\"tilt.B1\" = { max_abs = 1 }\n";
  EXPECT_THROW(ParseAccelTiltScenario(limits_in_tilt, "t.toml", false), ConfigError);
  const std::string unknown_figure =
      "[scenario]\nprocedure = \"accel-acceptance\"\n[test]\nrecord_s = 2.0\ncold_starts = 1\n"
      "[limits]\n\"tilt.B9\" = { max_abs = 1 }\n";
  try {
    RunScenarioText(unknown_figure, "a.toml", std::nullopt);
    FAIL() << "no error for a limit on an unknown figure";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("a.toml:7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tilt.B9"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseAccelTiltScenario("[test]\nbatches = 1\n", "b.toml", false), ConfigError);
  EXPECT_THROW(ParseAccelTiltScenario("[dividing_head]\ntilt_axis = \"IA\"\n", "c.toml", false),
               ConfigError);
}

}  // namespace
}  // namespace gyrolab::jobs
