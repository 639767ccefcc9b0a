#include "gyrolab/jobs/accel/accel_transient_job.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "gyrolab/core/linear_systems.h"
#include "gyrolab/instruments/accel/captured_pendulous_accel.h"
#include "gyrolab/jobs/acceptance/acceptance_limits.h"
#include "gyrolab/jobs/truth.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"

namespace gyrolab::jobs {
namespace {

namespace ra = gyrolab::reduction::accel;
using instruments::PendulousAccelParameters;

// The step figures of the linearised loop I(s)/a(s), normalised to its DC gain.
nlohmann::json LinearLoop(const PendulousAccelParameters& p, double band) {
  const double wn = p.LoopNaturalFrequency();
  // Forty natural periods at 200 samples a period: the loop has settled.
  const double t_end = 40.0 * 2.0 * std::numbers::pi / wn;
  const TimeResponse step = LinearLoopStep(p, t_end, t_end / 8000.0);
  const StepMetrics m =
      AnalyseStep(step, instruments::CapturedLoopTransferFunction(p).DcGain(), band);
  nlohmann::json j;
  j["t_63_ms"] = m.response_time_s * 1e3;
  j["t_settle_ms"] = m.settling_time_s * 1e3;
  j["M_p_percent"] = m.overshoot_fraction * 100.0;
  j["overshoots"] = m.overshoots;
  j["f_n_Hz"] = wn / (2.0 * std::numbers::pi);
  j["zeta_without_lag_lead"] = p.LoopDampingRatio();
  return j;
}

}  // namespace

TimeResponse LinearLoopStep(const PendulousAccelParameters& p, double t_end_s, double dt_s) {
  const TransferFunction g = instruments::CapturedLoopTransferFunction(p);
  const double w0 = p.LoopNaturalFrequency();
  // G'(σ) = G(ω0 σ) in t' = ω0 t: the s^k coefficient of a degree-n polynomial times ω0^(n−k).
  auto scale = [w0](const Polynomial& poly) {
    std::vector<double> c = poly.coefficients();
    const int n = poly.degree();
    for (int k = 0; k <= n; ++k) c[static_cast<std::size_t>(k)] *= std::pow(w0, n - k);
    return Polynomial(c);
  };
  TimeResponse step = StepResponse(TransferFunction{.num = scale(g.num), .den = scale(g.den)},
                                   t_end_s * w0, dt_s * w0);
  for (double& t : step.t_s) t /= w0;
  return step;
}

ra::TransientResponseOptions TransientOptions(const AccelTransientScenario& s) {
  ra::TransientResponseOptions o;
  o.settling_band = s.settling_band;
  o.input_channel = s.test.input == procedures::TransientInput::kRelease ? "restraint_torque_N_m"
                                                                         : "ia_specific_force_mps2";
  return o;
}

records::TestRecord SimulateAccelTransient(const AccelTransientScenario& s, bool ideal) {
  PendulousAccelParameters instrument = s.accelerometer.parameters;
  if (ideal) instrument.velocity_random_walk = instrument.markov_sigma = 0.0;
  lab::TestStandParameters stand;
  stand.site = s.site;
  const lab::TestRig rig = lab::MountOnTestStand(
      instruments::BuildCapturedPendulousAccel(instrument, "accel", {.test_torque_input = true}),
      stand);
  procedures::RunOptions run;
  run.simulator = s.simulator;
  run.seed = s.seed;
  run.readouts = {{"torquer_current", 0, "torquer_current"},
                  {"restraint_torque", 0, "restraint_torque_N_m"},
                  {"case_specific_force", 0, "ia_specific_force_mps2"}};
  run.truth = {{"bias_noise", 0, "true_bias_noise"},
               {"pendulum_angle", 0, "true_pendulum_angle_rad"}};
  records::TestRecord record =
      procedures::Run(procedures::AccelTransientResponseTest(s.test), rig, run);
  record.source = ideal ? "simulation without noise" : "simulation";
  return record;
}

AccelTransientJobResult RunAccelTransientJob(const AccelTransientScenario& s) {
  AccelTransientJobResult result;
  const ra::TransientResponseOptions options = TransientOptions(s);
  result.record = SimulateAccelTransient(s, false);
  const ra::TransientResponseResult measured = ra::ReduceTransientResponse(result.record, options);
  const ra::TransientResponseResult truth =
      ra::ReduceTransientResponse(SimulateAccelTransient(s, true), options);
  Figures figures = measured.ToFigures();
  const Figures truths = truth.ToFigures();
  CopyTruthsByName(figures, truths);
  AppendPrefixed(result.figures, figures, "transient");
  AppendPrefixedNotes(result.notes, measured.quality_flags, "transient");
  result.linear_loop = LinearLoop(s.accelerometer.parameters, s.settling_band);
  return result;
}

JobOutput RunAccelTransientScenario(const scenario::ScenarioDocument& doc,
                                    std::optional<std::uint64_t> seed) {
  AccelTransientScenario scenario = ParseAccelTransientScenario(doc);
  if (seed) scenario.seed = *seed;
  AccelTransientJobResult result = RunAccelTransientJob(scenario);
  const bool release = scenario.test.input == procedures::TransientInput::kRelease;
  JobOutput out = StartJobOutput(scenario.name, scenario.procedure, scenario.seed);
  out.notes = result.notes;
  out.summary = fmt::format(
      "seed {}, rung 3: transient response of a pendulous accelerometer (loop {:.4g} Hz), {} × "
      "{}, recorded at {:g} kHz",
      scenario.seed,
      scenario.accelerometer.parameters.LoopNaturalFrequency() / (2.0 * std::numbers::pi),
      scenario.test.repeats,
      release
          ? fmt::format("release from the stop (test torque {:.4g} N·m)", scenario.test.hold_torque)
          : std::string("tilt step from IA horizontal"),
      scenario.test.sample_rate_hz / 1e3);
  out.details["input"] = release ? "release" : "tilt-step";
  out.details["hold_torque_N_m"] = scenario.test.hold_torque;
  out.details["linear_loop"] = result.linear_loop;
  out.figures = std::move(result.figures);
  out.record = std::move(result.record);
  return out;
}

}  // namespace gyrolab::jobs
