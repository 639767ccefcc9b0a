// The accelerometer transient-response job end to end (handbook p. 63): a plain tilt step
// through the rung-3 loop equals the inverse Laplace transform of CapturedLoopTransferFunction
// and reduces to its figures; the release off the stops reduces to what a direct computation
// on the noise-free trace gives; the noisy figures lie within their σ of the noise-free ones;
// scenario key errors.
#include "gyrolab/jobs/accel/accel_transient_job.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/instruments/accel/captured_pendulous_accel.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

AccelTransientScenario Shipped() {
  const std::string path =
      std::string(GYROLAB_SOURCE_DIR) + "/scenarios/accel_transient_response.toml";
  return ParseAccelTransientScenario(scenario::ReadScenarioText(path), path);
}

const Figure& Find(const Figures& f, const std::string& name) {
  for (const Figure& x : f) {
    if (x.name == name) return x;
  }
  throw std::runtime_error("no figure " + name);
}

TEST(AccelTransientJob, ShippedScenarioParses) {
  const AccelTransientScenario s = Shipped();
  EXPECT_EQ(s.test.input, procedures::TransientInput::kRelease);
  EXPECT_EQ(s.test.repeats, 5);
  EXPECT_EQ(s.accelerometer.rung, 3);
  EXPECT_DOUBLE_EQ(s.test.hold_torque, HoldTorque(s.accelerometer.parameters, 1.5));
  EXPECT_NEAR(s.test.orientation.ia_n.z(), -1.0, 0.0);
}

TEST(AccelTransientJob, TiltStepIsTheLinearLoopStep) {
  // The loop made linear (errors, dead band and demagnetizing off; the 1 g step is 4 % of the
  // current limit), noise off: the recorded current after the tilt step is ΔI(t) = Δf·g(t),
  // g the step response of CapturedLoopTransferFunction.
  AccelTransientScenario s = Shipped();
  auto& p = s.accelerometer.parameters;
  p.velocity_random_walk = p.markov_sigma = 0.0;
  p.bias = p.k2 = p.k3 = p.axis_error = p.hinge_axis_error = p.demagnetizing = p.threshold = 0.0;
  s.test.input = procedures::TransientInput::kTiltStep;
  s.test.hold_torque = 0.0;
  s.test.repeats = 2;
  s.test.sample_rate_hz = 100000.0;
  const records::TestRecord record = SimulateAccelTransient(s, true);
  const auto& i = record.Readout("torquer_current").values;
  const auto& f = record.Readout("ia_specific_force_mps2").values;
  const records::Segment& before = record.segments[0];
  const records::Segment& after = record.segments[1];
  const double t_step = record.time_s[after.begin];  // the stand moves at this sample instant
  const double df = f[after.end - 1] - f[before.begin];
  const double dt = 1.0 / s.test.sample_rate_hz;
  const TimeResponse g = LinearLoopStep(p, s.test.response_s, dt);
  for (std::size_t k = after.begin; k < after.end; k += 7) {
    const std::size_t n = k - after.begin;
    // RK4 at 10 µs: (ω h)⁴/120 ≈ 1e-7 of the response per unit time constant.
    EXPECT_NEAR(i[k] - i[before.begin], df * g.y[n], 1e-5 * std::fabs(df * p.ScaleFactor()))
        << "t − t_step = " << record.time_s[k] - t_step;
  }
  // Reduced, the figures are AnalyseStep's on g, the time axis moved by −Δt/2: the recorder's
  // sample at the step instant still reads the old input (it is taken before the stand moves),
  // so t₀ is put midway between that sample and the next, Δt/2 after the true step.
  const auto r = reduction::accel::ReduceTransientResponse(record, TransientOptions(s));
  const StepMetrics m =
      AnalyseStep(g, instruments::CapturedLoopTransferFunction(p).DcGain(), s.settling_band);
  EXPECT_NEAR(r.response_time.value, m.response_time_s - 0.5 * dt, 1e-3 * dt);
  EXPECT_NEAR(r.settling_time.value, m.settling_time_s - 0.5 * dt, 1e-2 * dt);
  EXPECT_NEAR(r.overshoot.value, m.overshoot_fraction, 1e-4);
  EXPECT_EQ(r.overshoots, m.overshoots);
}

TEST(AccelTransientJob, ReleaseFromTheStopsReducesToTheDirectComputation) {
  AccelTransientScenario s = Shipped();
  s.test.repeats = 2;
  const records::TestRecord record = SimulateAccelTransient(s, true);
  const auto& i = record.Readout("torquer_current").values;
  const auto& p = s.accelerometer.parameters;
  // The nonlinear start: on the stop the loop is saturated at its limit.
  EXPECT_DOUBLE_EQ(i[record.segments[0].begin], p.CurrentCapacity());
  const auto r = reduction::accel::ReduceTransientResponse(record, TransientOptions(s));
  ASSERT_EQ(r.repeats.size(), 2u);
  // Direct: the 63 % crossing of the second release scanned on the samples.
  const records::Segment& rel = record.segments[3];
  const double i0 = i[record.segments[2].begin];
  double inf = 0;
  const std::size_t nf = (rel.end - rel.begin) / 5;
  for (std::size_t k = rel.end - nf; k < rel.end; ++k) inf += i[k] / static_cast<double>(nf);
  const double level = i0 + (1 - std::exp(-1.0)) * (inf - i0);
  std::size_t k = rel.begin;
  while ((i[k] - level) * (inf - i0) < 0) ++k;
  // t₀: midway between the last sample of the restraint on and the first with it off.
  const auto& restraint = record.Readout("restraint_torque_N_m").values;
  std::size_t k1 = rel.begin;
  while (restraint[k1] != 0.0) ++k1;
  const double t0 = 0.5 * (record.time_s[k1 - 1] + record.time_s[k1]);
  const double t63 = record.time_s[k - 1] + (level - i[k - 1]) / (i[k] - i[k - 1]) *
                                                (record.time_s[k] - record.time_s[k - 1]);
  EXPECT_NEAR(r.repeats[1].response_time.value, t63 - t0, 1e-12);
  EXPECT_NEAR(r.repeats[1].initial_value.value, p.CurrentCapacity(), 1e-12);
  EXPECT_NEAR(r.repeats[1].final_value.value, inf, 1e-12);
  // After capture the loop is linear: the log decrement of its ringing gives the loop's ζ and
  // ω_n although the start (saturated, on the stop) is not second order. Tolerances: ζ from two
  // extrema (4.6 % and 0.2 % of the step) read at 50 µs by parabolas, ~(ω Δt)⁴ ≈ 1e-3 of the
  // smaller; ω_n from their spacing ± √2 Δt/√12 over a 1.4 ms half-period, 1 %.
  EXPECT_NEAR(r.damping_ratio.value, p.LoopDampingRatio(), 1e-3);
  EXPECT_NEAR(r.natural_frequency.value, p.LoopNaturalFrequency(), 0.01 * p.LoopNaturalFrequency());
  EXPECT_EQ(r.damping_method, "log decrement");
  // Identical releases: the same figures.
  EXPECT_NEAR(r.repeats[0].response_time.value, r.repeats[1].response_time.value, 1e-9);
}

TEST(AccelTransientJob, NoisyFiguresAreWithinTheirSigmaOfTheNoiseFree) {
  AccelTransientScenario s = Shipped();
  // Noise raised to 0.3 mg/√Hz (0.1 % of the step per sample) to make the test bite.
  s.accelerometer.parameters.velocity_random_walk = 300e-6 * 9.80665;
  for (std::uint64_t seed : {1u, 2u}) {
    s.seed = seed;
    const AccelTransientJobResult r = RunAccelTransientJob(s);
    for (const Figure& f : r.figures) {
      if (!f.truth || !std::isfinite(f.uncertainty)) continue;
      EXPECT_LT(std::fabs(f.value - *f.truth), 4 * f.uncertainty + 1e-12)
          << f.name << " seed " << seed << ": " << f.value << " vs " << *f.truth << " ± "
          << f.uncertainty;
    }
    EXPECT_GT(Find(r.figures, "transient.t_63").value, 0.0);
  }
}

TEST(AccelTransientJob, ScenarioKeyErrorsNameTheKey) {
  auto fails = [](const std::string& text, const std::string& what) {
    try {
      ParseAccelTransientScenario(text, "t.toml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  fails("[scenario]\nprocedure = \"accel-transient-response\"\n[accelerometer]\nrung = 1\n",
        "t.toml:4");
  fails("[scenario]\nprocedure = \"accel-transient-response\"\n[test]\ninput = \"kick\"\n",
        "input");
  fails("[scenario]\nprocedure = \"accel-transient-response\"\n[test]\nhold_torque_factor = 0.5\n",
        "hold_torque_factor");
  fails(
      "[scenario]\nprocedure = \"accel-transient-response\"\n[test]\ninput = \"tilt-step\"\n"
      "ia = \"horizontal\"\n",
      "ia");
}

}  // namespace
}  // namespace gyrolab::jobs
