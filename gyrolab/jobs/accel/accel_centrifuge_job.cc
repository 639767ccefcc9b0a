#include "gyrolab/jobs/accel/accel_centrifuge_job.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/captured_pendulous_accel.h"
#include "gyrolab/jobs/acceptance/acceptance_limits.h"
#include "gyrolab/jobs/truth.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/reduction/gyro/six_position_rate.h"

namespace gyrolab::jobs {
namespace {

namespace ra = gyrolab::reduction::accel;
using instruments::PendulousAccelParameters;

// The rate ladder on the accelerometer mounted on the arm; `ideal`: no bias noise, no radius
// or rate errors of the machine (the truth run).
records::TestRecord Simulate(const AccelCentrifugeScenario& s, bool ideal) {
  PendulousAccelParameters instrument = s.accelerometer.parameters;
  lab::CentrifugeParameters arm = s.centrifuge;
  arm.site = s.site;
  if (ideal) {
    instrument.velocity_random_walk = instrument.markov_sigma = 0.0;
    arm.radius_error_m = arm.rate_scale_error = arm.rate_offset = 0.0;
  }
  const double meter_period_s = 1.0 / s.test.sample_rate_hz;
  const lab::TestRig rig =
      lab::Mount(instruments::BuildPendulousAccel(instrument, s.accelerometer.rung, "accel"),
                 std::make_shared<lab::Centrifuge>("centrifuge", arm), s.site,
                 {{"torquer_current", SecondsToNs(meter_period_s)}});
  procedures::RunOptions run;
  run.simulator = s.simulator;
  run.seed = s.seed;
  run.readouts = {{"torquer_current", 0, "torquer_current"},
                  {"centrifuge_rate", 0, "centrifuge_rate_rad_per_s"},
                  {"centrifuge_radius", 0, "centrifuge_radius_m"}};
  run.truth = {{"bias_noise", 0, "true_bias_noise"}};
  records::TestRecord record = procedures::Run(procedures::AccelCentrifugeTest(s.test), rig, run);
  record.source = ideal ? "simulation without noise" : "simulation";
  return record;
}

}  // namespace

ra::HighGResult ReduceAccelCentrifugeRecord(const records::TestRecord& record,
                                            const AccelCentrifugeScenario& s) {
  const records::Channel& rate = record.Readout("centrifuge_rate_rad_per_s");
  const records::Channel& current = record.Readout("torquer_current");
  const double g = s.site.LocalGravity();
  std::vector<ra::HighGPoint> points;
  std::vector<std::string> flags;
  for (const records::Segment& segment : record.segments) {
    double w = 0.0;
    for (std::size_t i = segment.begin; i < segment.end; ++i) w += rate.values[i];
    w /= static_cast<double>(segment.end - segment.begin);
    const reduction::PositionMean m =
        reduction::MeanCurrentOfSegment(current.values, segment, s.batches, flags);
    points.push_back(ra::CentrifugePoint(w, s.centrifuge.radius_m, g, s.rate_sigma,
                                         s.radius_sigma_m, {}, m.mean_current_A,
                                         std::isfinite(m.uncertainty_A) ? m.uncertainty_A : 0.0));
  }
  ra::HighGResult r = ra::ReduceHighG(points);
  r.fit.quality_flags.insert(r.fit.quality_flags.end(), flags.begin(), flags.end());
  return r;
}

AccelCentrifugeJobResult RunAccelCentrifugeJob(const AccelCentrifugeScenario& s) {
  AccelCentrifugeJobResult result;
  const PendulousAccelParameters& p = s.accelerometer.parameters;
  const double capacity = p.CaptureRange();
  const double top =
      s.levels_g.empty() ? 0.0 : *std::max_element(s.levels_g.begin(), s.levels_g.end());
  if (std::isfinite(capacity) && top * units::g0.si() > capacity) {
    throw ParameterError(fmt::format(
        "[test] levels_g: {:g} g exceeds the accelerometer's capture range {:.3g} g: lower the "
        "levels or raise [accelerometer] current_limit_mA",
        top, capacity / units::g0.si()));
  }
  result.record = Simulate(s, false);
  const ra::HighGResult measured = ReduceAccelCentrifugeRecord(result.record, s);
  const ra::HighGResult truth = ReduceAccelCentrifugeRecord(Simulate(s, true), s);
  Figures figures = measured.ToFigures();
  const Figures truths = truth.ToFigures();
  CopyTruthsByName(figures, truths, {"max_input"});
  AppendPrefixed(result.figures, figures, "centrifuge");
  AppendPrefixedNotes(result.notes, measured.fit.quality_flags, "centrifuge");
  return result;
}

JobOutput RunAccelCentrifugeScenario(const scenario::ScenarioDocument& doc,
                                     std::optional<std::uint64_t> seed) {
  AccelCentrifugeScenario scenario = ParseAccelCentrifugeScenario(doc);
  if (seed) scenario.seed = *seed;
  AccelCentrifugeJobResult result = RunAccelCentrifugeJob(scenario);
  JobOutput out = StartJobOutput(scenario.name, scenario.procedure, scenario.seed);
  out.notes = result.notes;
  out.summary = fmt::format(
      "site latitude {:.4f}°, seed {}, rung {}: centrifuge test of a pendulous accelerometer "
      "(S = {:.4f} mA/g), arm radius {:g} m, {} rates up to {:g} g",
      units::DegreesFromRadians(scenario.site.latitude_rad), scenario.seed,
      scenario.accelerometer.rung, scenario.accelerometer.parameters.ScaleFactorMilliampPerG(),
      scenario.centrifuge.radius_m, scenario.levels_g.size(),
      *std::max_element(scenario.levels_g.begin(), scenario.levels_g.end()));
  out.details["radius_m"] = scenario.centrifuge.radius_m;
  out.figures = std::move(result.figures);
  out.record = std::move(result.record);
  return out;
}

}  // namespace gyrolab::jobs
