#include "gyrolab/jobs/accel/accel_threshold_job.h"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/captured_pendulous_accel.h"
#include "gyrolab/instruments/accel/model_equation_accel.h"
#include "gyrolab/jobs/acceptance/acceptance_limits.h"
#include "gyrolab/jobs/truth.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/reduction/accel/threshold.h"
#include "gyrolab/scenario/accel_dividing_head.h"

namespace gyrolab::jobs {
namespace {

namespace ra = gyrolab::reduction::accel;
using instruments::PendulousAccelParameters;

// One run of `loads` with the beam root at `base_tilt`; `ideal`: no bias noise, true E·I.
records::TestRecord Simulate(const AccelThresholdScenario& s, double base_tilt,
                             const std::vector<double>& loads, bool ideal) {
  PendulousAccelParameters instrument = s.accelerometer.parameters;
  lab::LoadedBeamParameters beam = s.beam;
  beam.site = s.site;
  // Bending about PA, HA up at zero tilt: inside the dead band only the soft flexure holds the
  // pendulum, and it swings about the vertical HA (about a horizontal HA with PA up it would
  // be an inverted pendulum: m l g > K_h for a 2000:1 loop).
  beam.geometry =
      scenario::AccelDividingHead(s.site, {}, scenario::AccelHeadAxis::kPa, true).geometry;
  beam.base_tilt_rad = base_tilt;
  if (ideal) {
    instrument.velocity_random_walk = instrument.markov_sigma = 0.0;
    beam.rigidity_error = 0.0;
  }
  const lab::TestRig rig =
      lab::Mount(instruments::BuildPendulousAccel(instrument, s.accelerometer.rung, "accel"),
                 std::make_shared<lab::LoadedBeam>("beam", beam), s.site,
                 {{"torquer_current", SecondsToNs(1.0 / s.test.sample_rate_hz)}});
  procedures::RunOptions run;
  run.simulator = s.simulator;
  run.seed = s.seed;
  run.readouts = {{"torquer_current", 0, "torquer_current"}, {"beam_slope", 0, "beam_slope_rad"}};
  run.truth = {{"bias_noise", 0, "true_bias_noise"}};
  procedures::AccelThresholdOptions test = s.test;
  test.loads_kg = loads;
  records::TestRecord record = procedures::Run(procedures::AccelThresholdTest(test), rig, run);
  record.source = ideal ? "simulation without noise" : "simulation";
  return record;
}

double ScaleFactor(const AccelThresholdScenario& s) {
  const PendulousAccelParameters& p = s.accelerometer.parameters;
  return p.ScaleFactor() * (1.0 + instruments::EffectiveCoefficients(p).dk1);
}

ra::ThresholdResult Reduce(const AccelThresholdScenario& s, const records::TestRecord& record,
                           double base_tilt) {
  ra::ThresholdRecordOptions o;
  o.base_tilt_rad = base_tilt;
  o.batches = s.batches;
  const double capacity = s.accelerometer.parameters.CurrentCapacity();
  o.current_limit_A = std::isfinite(capacity) ? capacity : 0.0;
  ra::ThresholdOptions t;
  t.scale_factor = ScaleFactor(s);
  t.fraction = s.fraction;
  return ra::ReduceThreshold(ra::ThresholdPointsFromRecord(record, s.site.LocalGravity(), o), t);
}

Figures RunOne(const AccelThresholdScenario& s, double base_tilt, const std::vector<double>& loads,
               records::TestRecord* record, std::vector<std::string>& notes,
               const std::string& prefix) {
  records::TestRecord measured_record = Simulate(s, base_tilt, loads, false);
  const ra::ThresholdResult measured = Reduce(s, measured_record, base_tilt);
  const Figures truths = Reduce(s, Simulate(s, base_tilt, loads, true), base_tilt).ToFigures();
  Figures figures = measured.ToFigures();
  CopyTruthsByName(figures, truths);
  AppendPrefixedNotes(notes, measured.quality_flags, prefix);
  if (record) *record = std::move(measured_record);
  Figures out;
  AppendPrefixed(out, figures, prefix);
  return out;
}

}  // namespace

double NullBaseTilt(const AccelThresholdScenario& s) {
  // Newton on a(α) = c(g (sin α, 0, cos α)) = 0 (tilt about PA), from the small-angle guess.
  const instruments::AccelModelCoefficients c =
      instruments::EffectiveCoefficients(s.accelerometer.parameters);
  const double g = s.site.LocalGravity();
  double alpha = -(c.k0 + c.n0 * g) / ((1.0 + c.dk1) * g);
  for (int k = 0; k < 8; ++k) {
    const auto a = [&](double x) {
      return c.Evaluate(g * Eigen::Vector3d(std::sin(x), 0.0, std::cos(x)));
    };
    const double h = 1e-7;
    alpha -= a(alpha) / ((a(alpha + h) - a(alpha - h)) / (2.0 * h));
  }
  return alpha;
}

AccelThresholdJobResult RunAccelThresholdJob(const AccelThresholdScenario& s) {
  AccelThresholdJobResult result;
  result.null_base_tilt_rad = NullBaseTilt(s);
  result.figures =
      RunOne(s, result.null_base_tilt_rad, procedures::AlternatingLoads(s.trial_loads_kg),
             &result.record, result.notes, "threshold");
  if (s.sensitivity_base_tilt_rad > 0.0) {
    const Figures sensitivity =
        RunOne(s, s.sensitivity_base_tilt_rad, procedures::AlternatingLoads(s.sensitivity_loads_kg),
               nullptr, result.notes, "sensitivity");
    result.figures.insert(result.figures.end(), sensitivity.begin(), sensitivity.end());
  }
  return result;
}

JobOutput RunAccelThresholdScenario(const scenario::ScenarioDocument& doc,
                                    std::optional<std::uint64_t> seed) {
  AccelThresholdScenario scenario = ParseAccelThresholdScenario(doc);
  if (seed) scenario.seed = *seed;
  AccelThresholdJobResult result = RunAccelThresholdJob(scenario);
  JobOutput out = StartJobOutput(scenario.name, scenario.procedure, scenario.seed);
  out.notes = result.notes;
  out.summary = fmt::format(
      "site latitude {:.4f}°, seed {}, rung {}: loaded-beam threshold of a pendulous "
      "accelerometer (S = {:.4f} mA/g, model threshold {:.4g} ug), beam root nulled at "
      "{:.5g} deg (record.csv: reduce with --base-tilt-deg {:.9g})",
      (scenario.site.latitude_rad * units::rad).in(units::deg), scenario.seed,
      scenario.accelerometer.rung, scenario.accelerometer.parameters.ScaleFactorMilliampPerG(),
      (scenario.accelerometer.parameters.threshold * units::m_per_s2).in(units::ug),
      (result.null_base_tilt_rad * units::rad).in(units::deg),
      (result.null_base_tilt_rad * units::rad).in(units::deg));
  out.details["null_base_tilt_deg"] = (result.null_base_tilt_rad * units::rad).in(units::deg);
  out.figures = std::move(result.figures);
  out.record = std::move(result.record);
  return out;
}

}  // namespace gyrolab::jobs
