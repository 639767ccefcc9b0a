// The accelerometer vibration job (accel_vibration_job.h).
#include "gyrolab/jobs/accel/accel_vibration_job.h"
#include "gyrolab/jobs/truth.h"

#include <cmath>
#include <memory>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/captured_pendulous_accel.h"
#include "gyrolab/instruments/accel/rectification_closed_form.h"
#include "gyrolab/procedures/run.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;
namespace ra = gyrolab::reduction::accel;

}  // namespace

records::TestRecord SimulateAccelVibration(const AccelVibrationScenario& s) {
  procedures::RunOptions run;
  run.simulator = s.simulator;
  run.seed = s.seed;
  run.readouts = {{"torquer_current", 0, "torquer_current"}};
  run.truth = {{"bias_noise", 0, "true_bias_noise"}};
  records::TestRecord record = procedures::RunAccelVibrationTest(
      s.test, instruments::BuildPendulousAccel(s.accelerometer.parameters, 3, "accel"), s.site,
      run);
  record.source = "simulation";
  return record;
}

ra::VibrationRectificationOptions AccelVibrationReductionOptions(const AccelVibrationScenario& s) {
  const instruments::PendulousAccelParameters& p = s.accelerometer.parameters;
  ra::VibrationRectificationOptions o;
  o.loop_natural_frequency_hz = p.LoopNaturalFrequency() / (2 * std::numbers::pi);
  o.loop_damping_ratio = p.LoopDampingRatio();
  o.batches = s.batches;
  return o;
}

AccelVibrationJobResult RunAccelVibrationJob(const AccelVibrationScenario& s) {
  const instruments::PendulousAccelParameters& p = s.accelerometer.parameters;
  AccelVibrationJobResult result;
  result.record = SimulateAccelVibration(s);
  result.reduced =
      ra::ReduceVibrationRectification(result.record, AccelVibrationReductionOptions(s));
  result.figures = result.reduced.ToFigures();

  // Closed-form truth at the steady 1 g along IA.
  const double g = s.site.LocalGravity();
  const Eigen::Vector3d f_static(g, 0, 0);
  const instruments::RectificationCoefficients c =
      instruments::VibrationRectificationCoefficients(p, f_static);
  const std::vector<procedures::VibrationLevel> levels = procedures::AccelVibrationLevels(s.test);
  const auto closed = [&](const ra::RectificationSegment& seg) {
    const auto& profile = levels.at(static_cast<std::size_t>(seg.position - 1)).profile;
    return instruments::InducedError(p, c, profile.sine_amplitude, profile.direction,
                                     profile.sine_frequency_hz);
  };
  Figures& f = result.figures;
  SetTruth(f, "reference_current", c.reference_current / u::mA.si());
  double worst = 0, worst_hz = 0;
  for (const ra::RectificationSegment& seg : result.reduced.segments) {
    const double e = closed(seg);
    SetTruth(f, fmt::format("error_{}", seg.position), e / u::ug.si());
    if (seg.axis == ra::VibrationAxis::kInPlane && std::fabs(e) > std::fabs(worst)) {
      worst = e;
      worst_hz = seg.frequency_hz;
    }
  }
  if (result.reduced.max_segment >= 0) {
    const auto& seg = result.reduced.segments[static_cast<std::size_t>(result.reduced.max_segment)];
    SetTruth(f, "max_error", closed(seg) / u::ug.si());
    SetTruth(f, "max_error_pt10k", 1e4 * closed(seg) / g);
    SetTruth(f, "max_error_frequency", worst_hz);
  }
  const double ug_g2 = u::ug_per_g2.si();
  SetTruth(f, "c_nl", c.nonlinearity / ug_g2);
  SetTruth(f, "c_dm", c.demagnetizing / ug_g2);
  SetTruth(f, "c_tr", c.torque_rectification / ug_g2);
  SetTruth(f, "c_ae", c.anisoelastic / ug_g2);
  const auto cross = [&](const char* name, int i) {
    if (i < 0) return;
    const auto& seg = result.reduced.segments[static_cast<std::size_t>(i)];
    SetTruth(f, name, 100.0 * closed(seg) * u::g0.si() / (seg.amplitude * seg.amplitude));
  };
  cross("cross_axis_pa", result.reduced.max_cross_pa);
  cross("cross_axis_ha", result.reduced.max_cross_ha);

  result.notes = result.reduced.quality_flags;
  // The handbook's sanity figures (p. 62): torque rectification at 45°, low frequency.
  const Eigen::Vector3d d45(std::sqrt(0.5), std::sqrt(0.5), 0);
  for (double a_g : {1.0, 10.0}) {
    instruments::RectificationCoefficients tr_only = c;
    tr_only.nonlinearity = tr_only.demagnetizing = tr_only.anisoelastic = 0;
    const double e = instruments::InducedError(p, tr_only, a_g * u::g0.si(), d45, 1.0);
    result.notes.push_back(fmt::format(
        "closed form: torque rectification at ±{:g} g peak, Θ = 45°, low frequency: {:.3g} "
        "parts in 10,000 (handbook p. 62, damping 0.7: {})",
        a_g, 1e4 * e / g, a_g == 1.0 ? "0.2" : "2"));
  }
  return result;
}

JobOutput RunAccelVibrationScenario(const scenario::ScenarioDocument& doc,
                                    std::optional<std::uint64_t> seed) {
  AccelVibrationScenario scenario = ParseAccelVibrationScenario(doc);
  if (seed) scenario.seed = *seed;
  AccelVibrationJobResult result = RunAccelVibrationJob(scenario);
  const auto& p = scenario.accelerometer.parameters;
  JobOutput out = StartJobOutput(scenario.name, scenario.procedure, scenario.seed);
  out.notes = result.notes;
  out.summary = fmt::format(
      "site latitude {:.4f}°, seed {}, rung 3: vibration-induced error of a pendulous "
      "accelerometer on the shaker (loop {:.4g} Hz, damping {:.3g}), {} dwells, 1 g along IA",
      u::DegreesFromRadians(scenario.site.latitude_rad), scenario.seed,
      p.LoopNaturalFrequency() / (2 * std::numbers::pi), p.LoopDampingRatio(),
      result.reduced.segments.size());
  out.details["loop_natural_frequency_hz"] = p.LoopNaturalFrequency() / (2 * std::numbers::pi);
  out.details["loop_damping_ratio"] = p.LoopDampingRatio();
  out.figures = std::move(result.figures);
  out.record = std::move(result.record);
  return out;
}

}  // namespace gyrolab::jobs
