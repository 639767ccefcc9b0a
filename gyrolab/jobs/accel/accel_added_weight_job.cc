#include "gyrolab/jobs/accel/accel_added_weight_job.h"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/captured_pendulous_accel.h"
#include "gyrolab/jobs/acceptance/acceptance_limits.h"
#include "gyrolab/jobs/truth.h"
#include "gyrolab/lab/added_weight.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/reduction/accel/added_weight_record.h"

namespace gyrolab::jobs {
namespace {

namespace ra = gyrolab::reduction::accel;
using instruments::PendulousAccelParameters;

// The positions on the accelerometer with its weights; `ideal`: no bias noise, exact weights.
records::TestRecord Simulate(const AccelAddedWeightScenario& s, bool ideal) {
  PendulousAccelParameters instrument = s.accelerometer.parameters;
  lab::AddedWeightParameters rig_parameters;
  rig_parameters.head.site = s.site;
  rig_parameters.head.geometry = lab::HingeAxisTiltGeometry();
  rig_parameters.load_factor_error = s.load_factor_error;
  if (ideal) {
    instrument.velocity_random_walk = instrument.markov_sigma = 0.0;
    rig_parameters.load_factor_error = 0.0;
  }
  const lab::TestRig rig =
      lab::Mount(instruments::BuildPendulousAccel(instrument, s.accelerometer.rung, "accel"),
                 std::make_shared<lab::AddedWeightRig>("head", rig_parameters), s.site,
                 {{"torquer_current", SecondsToNs(1.0 / s.test.sample_rate_hz)}});
  procedures::RunOptions run;
  run.simulator = s.simulator;
  run.seed = s.seed;
  run.readouts = {{"torquer_current", 0, "torquer_current"},
                  {"head_angle", 0, "head_angle_rad"},
                  {"head_load_factor", 0, "load_factor"}};
  run.truth = {{"bias_noise", 0, "true_bias_noise"}};
  records::TestRecord record = procedures::Run(procedures::AccelAddedWeightTest(s.test), rig, run);
  record.source = ideal ? "simulation without noise" : "simulation";
  return record;
}

ra::HighGResult Reduce(const AccelAddedWeightScenario& s, const records::TestRecord& record) {
  ra::AddedWeightRecordOptions o;
  o.batches = s.batches;
  o.load_factor_sigma = s.load_factor_sigma;
  const double capacity = s.accelerometer.parameters.CurrentCapacity();
  o.current_limit_A = std::isfinite(capacity) ? capacity : 0.0;
  return ra::ReduceAddedWeightRecord(record, s.site.LocalGravity(), o);
}

}  // namespace

AccelAddedWeightJobResult RunAccelAddedWeightJob(const AccelAddedWeightScenario& s) {
  AccelAddedWeightJobResult result;
  const PendulousAccelParameters& p = s.accelerometer.parameters;
  const double batch_s = s.test.record_s / s.batches;
  if (p.markov_sigma > 0.0 && p.markov_correlation_time > batch_s) {
    result.notes.push_back(fmt::format(
        "bias wander (Gauss-Markov σ {:.3g} ug, τ {:.3g} s) is slower than a batch ({:.3g} s): "
        "the fit's σ sees it only through its χ²",
        (p.markov_sigma * units::m_per_s2).in(units::ug), p.markov_correlation_time, batch_s));
  }
  result.record = Simulate(s, false);
  const ra::HighGResult measured = Reduce(s, result.record);
  const Figures truths = Reduce(s, Simulate(s, true)).ToFigures();
  Figures figures = measured.ToFigures();
  CopyTruthsByName(figures, truths, {"max_input"});
  AppendPrefixed(result.figures, figures, "added_weight");
  AppendPrefixedNotes(result.notes, measured.fit.quality_flags, "added weight");
  return result;
}

JobOutput RunAccelAddedWeightScenario(const scenario::ScenarioDocument& doc,
                                      std::optional<std::uint64_t> seed) {
  AccelAddedWeightScenario scenario = ParseAccelAddedWeightScenario(doc);
  if (seed) scenario.seed = *seed;
  AccelAddedWeightJobResult result = RunAccelAddedWeightJob(scenario);
  JobOutput out = StartJobOutput(scenario.name, scenario.procedure, scenario.seed);
  out.notes = result.notes;
  out.summary = fmt::format(
      "site latitude {:.4f}°, seed {}, rung {}: added-weight test of a pendulous accelerometer "
      "(S = {:.4f} mA/g), {} load factors at {} dial angles",
      (scenario.site.latitude_rad * units::rad).in(units::deg), scenario.seed,
      scenario.accelerometer.rung, scenario.accelerometer.parameters.ScaleFactorMilliampPerG(),
      scenario.test.load_factors.size(), scenario.test.dial_angles_rad.size());
  out.figures = std::move(result.figures);
  out.record = std::move(result.record);
  return out;
}

}  // namespace gyrolab::jobs
