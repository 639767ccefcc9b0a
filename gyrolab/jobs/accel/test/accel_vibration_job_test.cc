// The accelerometer vibration test end to end: the rung-3 loop on the shaker simulated,
// reduced as a lab record, and compared with the closed form of
// instruments/accel/rectification_closed_form.h (noise off: to the neglected higher orders,
// relative O(H_θ(0) A, ε S A) ≈ 1e-3 at 5 g; noise on: 4σ); the separation of the three causes
// by Θ, frequency, ε = 0 and C1 − C2 = 0; the maximum at the loop resonance and at Θ = 45°;
// cross-axis dwells; bad records and scenario keys.
#include "gyrolab/jobs/accel/accel_vibration_job.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/rectification_closed_form.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;
namespace ra = gyrolab::reduction::accel;
constexpr double kDeg = u::kRadiansPerDegree;

// A clean instrument (no axis errors, threshold, noise) and short dwells: 20 ms records hold
// whole cycles (at least 2) of multiples of 50 Hz from 100 Hz.
AccelVibrationScenario Clean() {
  AccelVibrationScenario s = DefaultAccelVibrationScenario();
  auto& p = s.accelerometer.parameters;
  p.axis_error = p.hinge_axis_error = p.threshold = 0.0;
  p.velocity_random_walk = p.markov_sigma = 0.0;
  p.compliance_anisotropy = 1e-5;  // m/N: c_ae ≈ 10 µg/g²
  s.test.angles_rad = {0.0, 45 * kDeg, -45 * kDeg};
  s.test.frequencies_hz = {100, 200, 400, 500, 600, 800, 1200};
  s.test.amplitudes_mps2 = {(5.0 * u::g0).si()};
  s.test.cross_axis = false;
  s.test.settle_s = 0.01;
  s.test.record_s = 0.02;
  return s;
}

struct Outcome {
  ra::VibrationRectificationResult r;
  instruments::RectificationCoefficients c;
  std::vector<procedures::VibrationLevel> levels;
  double Closed(const AccelVibrationScenario& s, const ra::RectificationSegment& seg) const {
    const auto& prof = levels.at(static_cast<std::size_t>(seg.position - 1)).profile;
    return instruments::InducedError(s.accelerometer.parameters, c, prof.sine_amplitude,
                                     prof.direction, prof.sine_frequency_hz);
  }
};

Outcome RunAndReduce(const AccelVibrationScenario& s) {
  Outcome o;
  o.r = ra::ReduceVibrationRectification(SimulateAccelVibration(s),
                                         AccelVibrationReductionOptions(s));
  o.c = instruments::VibrationRectificationCoefficients(
      s.accelerometer.parameters, Eigen::Vector3d(s.site.LocalGravity(), 0, 0));
  o.levels = procedures::AccelVibrationLevels(s.test);
  return o;
}

TEST(AccelVibration, NoiseFreeDwellsMatchTheClosedFormAndSeparateTheThreeCauses) {
  const AccelVibrationScenario s = Clean();
  const Outcome o = RunAndReduce(s);
  ASSERT_EQ(o.r.segments.size(), 21u);
  for (const auto& seg : o.r.segments) {
    const double e = o.Closed(s, seg);
    EXPECT_NEAR(seg.error.value, e, 2e-3 * std::fabs(e) + 1e-8 * u::g0.si())
        << seg.label << ": " << seg.error.value / u::ug.si() << " vs " << e / u::ug.si() << " µg";
    EXPECT_NEAR(seg.frequency_hz,
                o.levels[static_cast<std::size_t>(seg.position - 1)].profile.sine_frequency_hz,
                1e-9);
  }
  ASSERT_TRUE(o.r.separated);
  const auto near = [](double got, double want, const char* what) {
    EXPECT_NEAR(got, want, 1e-2 * std::fabs(want) + 2e-3 * u::ug_per_g2.si())
        << what << ": " << got / u::ug_per_g2.si() << " vs " << want / u::ug_per_g2.si()
        << " µg/g²";
  };
  near(o.r.nonlinearity.value, o.c.nonlinearity, "c_nl");
  near(o.r.demagnetizing.value, o.c.demagnetizing, "c_dm");
  near(o.r.torque_rectification.value, o.c.torque_rectification, "c_tr");
  near(o.r.anisoelastic.value, o.c.anisoelastic, "c_ae");
  // The torque-rectification coefficient is the hang-off per unit acceleration m l/(K_e + K_h).
  EXPECT_NEAR(o.c.torque_rectification / s.accelerometer.parameters.HangOffPerAcceleration(), 1.0,
              1e-4);
}

TEST(AccelVibration, DemagnetizingAndAnisoelasticPartsVanishWithTheirCoefficients) {
  AccelVibrationScenario s = Clean();
  s.accelerometer.parameters.demagnetizing = 0.0;
  s.accelerometer.parameters.compliance_anisotropy = 0.0;
  const Outcome o = RunAndReduce(s);
  const double tr = o.c.torque_rectification, nl = o.c.nonlinearity;
  EXPECT_EQ(o.c.anisoelastic, 0.0);
  // c_dm holds only the geometric cos θ term, ~1e-4 of the preset's demagnetizing part.
  EXPECT_LT(std::fabs(o.r.demagnetizing.value), 1e-2 * nl);
  EXPECT_LT(std::fabs(o.r.anisoelastic.value), 1e-2 * tr);
  EXPECT_NEAR(o.r.torque_rectification.value, tr, 1e-2 * tr);
  EXPECT_NEAR(o.r.nonlinearity.value, nl, 1e-2 * nl);
}

TEST(AccelVibration, InducedErrorPeaksAtTheLoopResonanceOfAnUnderdampedLoop) {
  AccelVibrationScenario s = Clean();
  auto& p = s.accelerometer.parameters;
  p.damping *= 0.2 / p.LoopDampingRatio();  // ζ = 0.2: |h|² peaks at f_n √(1 − 2ζ²) = 480 Hz
  p.compliance_anisotropy = 0.0;
  s.test.angles_rad = {0.0};
  s.test.frequencies_hz = {100, 300, 400, 450, 500, 550, 600, 800};
  s.test.amplitudes_mps2 = {(2.0 * u::g0).si()};
  s.test.settle_s = 0.06;  // the ζ = 0.2 start transient decays as exp(−ζ ω_n t)
  const Outcome o = RunAndReduce(s);
  ASSERT_GE(o.r.max_segment, 0);
  EXPECT_NEAR(o.r.segments[static_cast<std::size_t>(o.r.max_segment)].frequency_hz, 500.0, 1e-6);
  double best = 0, best_hz = 0;
  for (const auto& seg : o.r.segments) {
    if (std::fabs(o.Closed(s, seg)) > best) {
      best = std::fabs(o.Closed(s, seg));
      best_hz = seg.frequency_hz;
    }
  }
  EXPECT_NEAR(best_hz, 500.0, 1e-6);
  // |h|² peaks at ~1/(4ζ²) = 6.25 at 500 Hz against 1.08 at 100 Hz (the flat c_nl dilutes it).
  EXPECT_GT(std::fabs(o.r.segments[static_cast<std::size_t>(o.r.max_segment)].error.value),
            3.0 * std::fabs(o.r.segments.front().error.value));
}

TEST(AccelVibration, TorqueRectificationIsLargestAtFortyFiveDegrees) {
  AccelVibrationScenario s = Clean();
  auto& p = s.accelerometer.parameters;
  p.demagnetizing = p.k2 = p.k3 = p.compliance_anisotropy = 0.0;
  s.test.angles_rad = {15 * kDeg, 30 * kDeg, 45 * kDeg, 60 * kDeg, 75 * kDeg};
  s.test.frequencies_hz = {100};
  const Outcome o = RunAndReduce(s);
  ASSERT_EQ(o.r.segments.size(), 5u);
  EXPECT_NEAR(o.r.segments[static_cast<std::size_t>(o.r.max_segment)].angle_rad, 45 * kDeg, 1e-9);
  // ∝ sin Θ cos Θ: 15° and 75° give half the 45° error.
  const double peak = o.r.segments[2].error.value;
  EXPECT_NEAR(o.r.segments[0].error.value / peak, 0.5, 2e-3);
  EXPECT_NEAR(o.r.segments[4].error.value / peak, 0.5, 2e-3);
}

TEST(AccelVibration, WithBiasNoiseEveryDwellIsWithinFourSigmaOfTheClosedForm) {
  AccelVibrationScenario s = Clean();
  s.accelerometer.parameters.velocity_random_walk = (2.0 * u::ug_per_sqrt_hz).si();
  s.test.record_s = 0.1;
  s.test.frequencies_hz = {50, 300, 500, 800};
  s.seed = 7;
  const Outcome o = RunAndReduce(s);
  for (const auto& seg : o.r.segments) {
    ASSERT_TRUE(std::isfinite(seg.error.uncertainty)) << seg.label;
    EXPECT_GT(seg.error.uncertainty, 0.5 * u::ug.si());
    EXPECT_NEAR(seg.error.value, o.Closed(s, seg), 4 * seg.error.uncertainty) << seg.label;
  }
  EXPECT_NEAR(o.r.torque_rectification.value, o.c.torque_rectification,
              4 * o.r.torque_rectification.uncertainty);
}

TEST(AccelVibration, CrossAxisDwellsAlongPaAndHaAreFarBelowTheHandbookLimit) {
  AccelVibrationScenario s = DefaultAccelVibrationScenario();
  s.accelerometer.parameters.velocity_random_walk = 0.0;
  s.test.angles_rad = {};
  s.test.frequencies_hz = {100, 500};
  s.test.cross_axis = true;
  s.test.settle_s = 0.01;
  s.test.record_s = 0.02;
  const Outcome o = RunAndReduce(s);
  ASSERT_EQ(o.r.segments.size(), 4u);
  for (const auto& seg : o.r.segments) {
    EXPECT_NE(seg.axis, ra::VibrationAxis::kInPlane);
    EXPECT_LT(std::fabs(seg.cross_axis), 0.005) << seg.label;  // %/g, handbook p. 63
    EXPECT_NEAR(seg.error.value, o.Closed(s, seg), 1e-3 * u::ug.si()) << seg.label;
  }
  EXPECT_GE(o.r.max_cross_pa, 0);
  EXPECT_GE(o.r.max_cross_ha, 0);
}

TEST(AccelVibration, OneMountingAngleGivesPerDwellErrorsButNoSeparation) {
  AccelVibrationScenario s = Clean();
  s.test.angles_rad = {45 * kDeg};
  s.test.frequencies_hz = {100, 500};
  const Outcome o = RunAndReduce(s);
  ASSERT_EQ(o.r.segments.size(), 2u);
  EXPECT_FALSE(o.r.separated);
  EXPECT_TRUE(std::isnan(o.r.nonlinearity.value));
  EXPECT_TRUE(std::isnan(o.r.torque_rectification.value));
  for (const auto& seg : o.r.segments) {
    EXPECT_NEAR(seg.error.value, o.Closed(s, seg), 2e-3 * std::fabs(o.Closed(s, seg)));
  }
}

// A short noise-free record for the bad-input cases.
records::TestRecord Small() {
  AccelVibrationScenario s = Clean();
  s.test.angles_rad = {0.0};
  s.test.frequencies_hz = {200};
  return SimulateAccelVibration(s);
}

TEST(AccelVibration, ARecordWithoutAReferenceOrWithPartialCyclesIsRejected) {
  const ra::VibrationRectificationOptions options;
  records::TestRecord r = Small();
  ASSERT_EQ(r.segments.size(), 2u);
  records::TestRecord no_ref = r;
  no_ref.segments.erase(no_ref.segments.begin());
  EXPECT_THROW(ra::ReduceVibrationRectification(no_ref, options), ReductionError);
  records::TestRecord partial = r;
  partial.segments[1].end -= 12;  // 200 Hz at 10 kHz: 50 samples per cycle
  try {
    ra::ReduceVibrationRectification(partial, options);
    ADD_FAILURE() << "no error";
  } catch (const ReductionError& e) {
    EXPECT_NE(std::string(e.what()).find("whole number"), std::string::npos) << e.what();
  }
  records::TestRecord missing = r;
  missing.readouts.pop_back();  // a control-accelerometer channel
  EXPECT_THROW(ra::ReduceVibrationRectification(missing, options), InputError);
  records::TestRecord clipped = r;
  auto& current = clipped.readouts.front().values;
  double top = 0;
  for (std::size_t i = clipped.segments[1].begin; i < clipped.segments[1].end; ++i)
    top = std::max(top, current[i]);
  for (std::size_t i = clipped.segments[1].begin; i < clipped.segments[1].end; ++i)
    current[i] = std::min(current[i], 0.9 * top);
  EXPECT_THROW(ra::ReduceVibrationRectification(clipped, options), ReductionError);
}

TEST(AccelVibration, ShippedScenarioParsesAndBadKeysNameTheirLine) {
  const std::string path = std::string(GYROLAB_SOURCE_DIR) + "/scenarios/accel_vibration.toml";
  const AccelVibrationScenario s =
      ParseAccelVibrationScenario(scenario::ReadScenarioText(path), path);
  EXPECT_EQ(s.accelerometer.rung, 3);
  EXPECT_FALSE(s.test.frequencies_hz.empty());
  const auto fails = [](const std::string& text, const std::string& key) {
    try {
      ParseAccelVibrationScenario(text, "x.toml");
      ADD_FAILURE() << "no error for " << key;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  fails("[scenario]\nprocedure = \"accel-vibration\"\n[accelerometer]\nrung = 1\n", "rung");
  fails(
      "[scenario]\nprocedure = \"accel-vibration\"\n[test]\nfrequencies_hz = [55]\n"
      "record_s = 0.1\n",
      "record_s");
  fails("[scenario]\nprocedure = \"accel-vibration\"\n[test]\namplitudes_g = [30]\n",
        "amplitudes_g");
}

}  // namespace
}  // namespace gyrolab::jobs
