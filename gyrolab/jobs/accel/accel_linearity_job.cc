#include "gyrolab/jobs/accel/accel_linearity_job.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/captured_pendulous_accel.h"
#include "gyrolab/jobs/acceptance/acceptance_limits.h"
#include "gyrolab/jobs/truth.h"
#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/scenario/accel_dividing_head.h"

namespace gyrolab::jobs {
namespace {

namespace ra = gyrolab::reduction::accel;
using instruments::PendulousAccelParameters;

// The multi-point tilt on the accelerometer mounted on the head; `ideal`: no bias noise, no
// dial errors (the truth run).
records::TestRecord Simulate(const AccelLinearityScenario& s, std::uint64_t seed, bool ideal) {
  PendulousAccelParameters instrument = s.accelerometer.parameters;
  if (ideal) instrument.velocity_random_walk = instrument.markov_sigma = 0.0;
  const double meter_period_s = 1.0 / s.test.sample_rate_hz;
  const lab::TestRig rig = lab::Mount(
      instruments::BuildPendulousAccel(instrument, s.accelerometer.rung, "accel"),
      std::make_shared<lab::DividingHead>(
          "head", scenario::AccelDividingHead(
                      s.site, s.head,
                      s.tilt_about_pa ? scenario::AccelHeadAxis::kPa : scenario::AccelHeadAxis::kHa,
                      ideal)),
      s.site, {{"torquer_current", SecondsToNs(meter_period_s)}});
  procedures::RunOptions run;
  run.simulator = s.simulator;
  run.seed = seed;
  run.readouts = {{"torquer_current", 0, "torquer_current"}, {"head_angle", 0, "head_angle_rad"}};
  run.truth = {{"bias_noise", 0, "true_bias_noise"}};
  records::TestRecord record = procedures::Run(procedures::AccelLinearityTest(s.test), rig, run);
  record.source = ideal ? "simulation without noise" : "simulation";
  return record;
}

AccelLinearityReduction Reduce(const AccelLinearityScenario& s, const records::TestRecord& record) {
  ra::TiltRecordOptions options;
  options.batches = s.batches;
  // Samples at the loop's largest current are saturated (capture lost): refused.
  const double capacity = s.accelerometer.parameters.CurrentCapacity();
  options.current_limit_A = std::isfinite(capacity) ? capacity : 0.0;
  // The head's stated accuracy: its offset and eccentricity, each to its magnitude.
  ra::TiltFitOptions fit;
  fit.tilt_about_pa = s.tilt_about_pa;
  fit.dial_offset_sigma_rad = std::fabs(s.head.dial_error_offset);
  fit.dial_eccentricity_sigma_rad = std::fabs(s.head.dial_eccentricity);
  const std::vector<ra::TiltPoint> points = ra::TiltPointsFromRecord(record, options);
  // The preset's stated bias wander at each position's (segment's) mid-time.
  TiltBiasWander wander;
  wander.sigma_mps2 = s.accelerometer.parameters.markov_sigma;
  wander.tau_s = s.accelerometer.parameters.markov_correlation_time;
  for (const records::Segment& seg : record.segments) {
    wander.mid_times_s.push_back(0.5 * (record.time_s[seg.begin] + record.time_s[seg.end - 1]));
  }
  return ReduceAccelLinearity(points, s.site.LocalGravity(), fit, wander);
}

}  // namespace

Figures AccelLinearityReduction::ToFigures() const {
  Figures figures;
  AppendPrefixed(figures, linearity.ToFigures(), "linearity");
  AppendPrefixed(figures, fit.ToFigures(), "fit");
  return figures;
}

AccelLinearityReduction ReduceAccelLinearity(const std::vector<ra::TiltPoint>& points, double g,
                                             const ra::TiltFitOptions& fit,
                                             const TiltBiasWander& wander) {
  AccelLinearityReduction r;
  ra::ReduceLinearity(points, g);  // the tilt test's own input checks first
  // The eq 101 fit over the same positions (as `gyrolab reduce accel-linearity`): the terms a
  // tilt about HA (PA) determines, with the dial and Birge-ratio covariance.
  r.fit = ra::FitTiltModelEquation(points, g, fit);
  // Forms A/B and the harmonics with the same dial modes and the fit's position scatter.
  std::vector<std::vector<double>> modes = ra::DialCurrentModes(points, g, fit, r.fit);
  if (wander.sigma_mps2 > 0.0) {
    for (std::vector<double>& m : ra::MarkovCurrentModes(
             wander.mid_times_s, wander.sigma_mps2 * std::fabs(r.fit.K1.value), wander.tau_s)) {
      modes.push_back(std::move(m));
    }
  }
  r.linearity = ra::ReduceLinearity(ra::WithFitScatter(points, r.fit), g, modes);
  return r;
}

AccelLinearityJobResult RunAccelLinearityJob(const AccelLinearityScenario& s) {
  AccelLinearityJobResult result;
  const PendulousAccelParameters& p = s.accelerometer.parameters;
  const double batch_s = s.test.record_s / s.batches;
  if (p.markov_sigma > 0.0 && p.markov_correlation_time > batch_s) {
    result.notes.push_back(fmt::format(
        "bias wander (Gauss-Markov σ {:.3g} ug, τ {:.3g} s) is slower than a batch ({:.3g} s): "
        "the linearity figures' σ includes it (the stated model), the fit figures' σ only "
        "through the Birge ratio",
        (p.markov_sigma * units::m_per_s2).in(units::ug), p.markov_correlation_time, batch_s));
  }
  result.record = Simulate(s, s.seed, false);
  const AccelLinearityReduction measured = Reduce(s, result.record);
  const AccelLinearityReduction truth = Reduce(s, Simulate(s, s.seed, true));
  result.figures = measured.ToFigures();
  const Figures truths = truth.ToFigures();
  CopyTruthsByName(result.figures, truths);
  AppendPrefixedNotes(result.notes, measured.linearity.quality_flags, "linearity");
  AppendPrefixedNotes(result.notes, measured.fit.quality_flags, "fit");
  return result;
}

JobOutput RunAccelLinearityScenario(const scenario::ScenarioDocument& doc,
                                    std::optional<std::uint64_t> seed) {
  AccelLinearityScenario scenario = ParseAccelLinearityScenario(doc);
  if (seed) scenario.seed = *seed;
  AccelLinearityJobResult result = RunAccelLinearityJob(scenario);
  JobOutput out = StartJobOutput(scenario.name, scenario.procedure, scenario.seed);
  out.notes = result.notes;
  out.summary = fmt::format(
      "site latitude {:.4f}°, seed {}, rung {}: multi-point tilt of a pendulous accelerometer "
      "(S = {:.4f} mA/g) at {} dial angles, tilt about {}",
      units::DegreesFromRadians(scenario.site.latitude_rad), scenario.seed,
      scenario.accelerometer.rung, scenario.accelerometer.parameters.ScaleFactorMilliampPerG(),
      scenario.test.Angles().size(), scenario.tilt_about_pa ? "PA" : "HA");
  out.figures = std::move(result.figures);
  out.record = std::move(result.record);
  return out;
}

}  // namespace gyrolab::jobs
