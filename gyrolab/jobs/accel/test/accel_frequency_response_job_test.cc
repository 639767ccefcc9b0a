// The accelerometer shaker jobs end to end through the rung-3 loop: simulated frequency
// response against the closed form of eq 89 (captured_loop_response.h), capture limits
// against i_max/|I/a(jω)| and θ_stop/|Θ/a(jω)|, and the scenario's key errors.
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/captured_loop_response.h"
#include "gyrolab/jobs/accel/accel_frequency_response_job.h"
#include "gyrolab/reduction/accel/capture_limits.h"
#include "gyrolab/reduction/accel/frequency_response.h"
#include "gyrolab/scenario/document.h"

namespace gyrolab::jobs {
namespace {

namespace ra = gyrolab::reduction::accel;
using ::testing::AllOf;
using ::testing::HasSubstr;
const double kG = units::g0.si();

// The inertial preset without noise and without the non-linear terms the closed form leaves
// out (dead band, demagnetizing, K2, K3, axis errors, bias).
const char* kQuiet = R"(
[accelerometer]
preset = "inertial"
rung = 3
velocity_random_walk_ug_per_sqrt_hz = 0.0
markov_sigma_ug = 0.0
threshold_ug = 0.0
demagnetizing_ppm_per_mA = 0.0
k2_ug_per_g2 = 0.0
k3_ug_per_g3 = 0.0
bias_ug = 0.0
axis_error_arcsec = 0.0
hinge_axis_error_mrad = 0.0
)";

AccelShakerScenario Scenario(std::string_view procedure, const std::string& extra_accel,
                             const std::string& test) {
  const std::string text = "[scenario]\nprocedure = \"" + std::string(procedure) + "\"\n" + kQuiet +
                           extra_accel + "\n[test]\n" + test;
  return ParseAccelShakerScenario(text, "test.toml", procedure);
}

const Figure& Named(const Figures& figures, const std::string& name) {
  for (const Figure& f : figures) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no figure " + name);
}

TEST(AccelFrequencyResponseJob, Rung3DbAndPhaseMatchTheClosedLoopWithNoiseOff) {
  const AccelShakerScenario s =
      Scenario(kAccelFrequencyResponseProcedure, "damping_dyne_cm_s = 14984.0\n",
               "frequencies_hz = [20, 100, 200, 300, 400, 450, 500, 600, 700, 800, 1000]\n");
  const records::TestRecord record = SimulateAccelShakerTest(s);
  ra::AccelFrequencyResponseOptions o;
  o.scale_factor = s.accelerometer.parameters.ScaleFactor();
  const auto r = ra::ReduceAccelFrequencyResponse(record, o);
  const instruments::CapturedLoopResponse loop(s.accelerometer.parameters);
  ASSERT_EQ(r.points.size(), s.frequencies_hz.size());
  for (const auto& p : r.points) {
    // RK4 at 10 µs: (hω)⁴ ≤ 2e-7 at 1 kHz, far below the 1e-4 dB (1.2e-5) asked.
    EXPECT_NEAR(p.gain_db, loop.GainDb(p.frequency_hz), 1e-4) << p.label;
    EXPECT_NEAR(p.phase_rad, loop.PhaseRad(p.frequency_hz), 1.2e-5) << p.label;
  }
  // ζ = 0.3: the largest gain at 450 Hz (ω_n √(1 − 2ζ²) = 453 Hz), the closed form's value.
  EXPECT_NEAR(r.resonant_frequency_hz, 450.0, 1e-6);
  EXPECT_NEAR(r.resonant_rise_db.value, loop.GainDb(450.0), 1e-4);
  // Bandwidth: the (log f, dB) interpolation between 700 and 800 Hz of the closed form.
  ASSERT_TRUE(r.has_bandwidth);
  const double d0 = loop.GainDb(700), d1 = loop.GainDb(800);
  EXPECT_NEAR(r.bandwidth_hz.value, 700 * std::pow(800.0 / 700.0, (-3 - d0) / (d1 - d0)), 1e-3);
  EXPECT_NEAR(r.bandwidth_hz.value, loop.BandwidthHz(), 0.005 * loop.BandwidthHz());
  // G = 1: the loop is second order, the fit recovers f_n and ζ.
  const auto& p = s.accelerometer.parameters;
  EXPECT_NEAR(r.natural_frequency.value / p.LoopNaturalFrequency(), 1.0, 1e-5);
  EXPECT_NEAR(r.damping_ratio.value / p.LoopDampingRatio(), 1.0, 1e-5);
}

TEST(AccelFrequencyResponseJob, JobFiguresCarryTheClosedFormTruthWithinFourSigma) {
  // The shipped scenario's noise (the preset's 2 µg/√Hz), no dead band.
  const std::string text = R"([scenario]
procedure = "accel-frequency-response"
[accelerometer]
rung = 3
damping_dyne_cm_s = 14984.0
threshold_ug = 0.0
[test]
frequencies_hz = [20, 200, 450, 700, 800, 1000]
)";
  const JobOutput out = RunAccelFrequencyResponseScenario(
      scenario::ParseScenarioDocument(text, "noisy.toml"), std::nullopt);
  for (const char* name :
       {"frequency_response.resonant_rise", "frequency_response.flat_band_gain"}) {
    const Figure& f = Named(out.figures, name);
    ASSERT_TRUE(f.truth.has_value()) << name;
    // 4σ of the noise plus 1e-3 dB for the K2, K3, demagnetizing terms the closed form drops.
    EXPECT_NEAR(f.value, *f.truth, 4 * f.uncertainty + 1e-3) << name;
  }
  EXPECT_TRUE(out.record.has_value());
}

TEST(AccelCaptureLimitsJob, AmplifierLimitIsTheCurrentCapacityOverTheLoopGain) {
  const AccelShakerScenario s =
      Scenario(kAccelCaptureLimitsProcedure, "",
               "frequencies_hz = [20, 500]\namplitudes_g = [20, 24, 26, 27, 28, 32, 36, 38, 40]\n");
  const JobOutput out = RunAccelShakerJob(s);
  const instruments::CapturedLoopResponse loop(s.accelerometer.parameters);
  for (double f : {20.0, 500.0}) {
    const std::string tag = "capture." + ra::FrequencyTag(f);
    const double truth = loop.AmplifierLimit(f) / kG;
    const Figure& limit = Named(out.figures, tag + ".amplifier_limit");
    ASSERT_TRUE(limit.truth.has_value());
    EXPECT_NEAR(*limit.truth, truth, 1e-9);
    // Extrapolated from the last linear step of the rung-3 loop: linear to ~1e-5.
    EXPECT_NEAR(limit.value / truth, 1.0, 1e-4) << tag;
    // The first clipped step is the first step at or above the closed form.
    const double step = Named(out.figures, tag + ".amplifier_step").value;
    EXPECT_GE(step, truth) << tag;
    EXPECT_LT(step - truth, 4.0) << tag;  // the largest step of the staircase near 27-37 g
  }
}

TEST(AccelCaptureLimitsJob, SmallStopsAreReachedBeforeTheAmplifierLimitAtTheLinearAmplitude) {
  // θ_stop 0.05°: θ_stop/|Θ/a| ≈ 17.5 g at 20 Hz, below the 26.7 g amplifier limit.
  const AccelShakerScenario s =
      Scenario(kAccelCaptureLimitsProcedure, "stop_angle_deg = 0.05\n",
               "frequencies_hz = [20, 500]\namplitudes_g = [10, 14, 16, 17, 18, 20, 22, 24, 26, "
               "28]\n");
  const JobOutput out = RunAccelShakerJob(s);
  const instruments::CapturedLoopResponse loop(s.accelerometer.parameters);
  for (double f : {20.0, 500.0}) {
    const std::string tag = "capture." + ra::FrequencyTag(f);
    const double truth = loop.StopLimit(f) / kG;
    ASSERT_LT(truth, loop.AmplifierLimit(f) / kG);
    const Figure& limit = Named(out.figures, tag + ".stop_limit");
    ASSERT_TRUE(limit.truth.has_value());
    EXPECT_NEAR(limit.value / truth, 1.0, 1e-4) << tag;
    const double step = Named(out.figures, tag + ".stop_step").value;
    EXPECT_GE(step, truth) << tag;
    EXPECT_LT(step - truth, 4.0) << tag;
  }
}

TEST(AccelShakerScenario, BadKeysAreConfigErrorsNamingTheKey) {
  auto message = [](std::string_view procedure, const std::string& text) {
    try {
      ParseAccelShakerScenario(text, "bad.toml", procedure);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string fr = "[scenario]\nprocedure = \"accel-frequency-response\"\n";
  const auto fr_procedure = kAccelFrequencyResponseProcedure;
  EXPECT_THAT(message(fr_procedure, fr + "[accelerometer]\nrung = 1\n"),
              AllOf(HasSubstr("bad.toml:4:"), HasSubstr("accelerometer.rung: must be 3")));
  EXPECT_THAT(message(fr_procedure, fr + "[test]\nfrequencies_hz = [20, 100, 100]\n"),
              HasSubstr("test.frequencies_hz: must increase strictly"));
  EXPECT_THAT(message(fr_procedure, fr + "[test]\nrecord_s = 0.0123\n"),
              HasSubstr("test.record_s"));
  EXPECT_THAT(message(fr_procedure, fr + "[test]\namplitude_g = 30.0\n"),
              HasSubstr("test.amplitude_g"));
  EXPECT_THAT(message(fr_procedure, fr + "[test]\namplitude = 1.0\n"), HasSubstr("amplitude"));
}

}  // namespace
}  // namespace gyrolab::jobs
