#include "gyrolab/io/accel_sled_job.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/units.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::io {
namespace {

namespace u = gyrolab::units;

reduction::SledReductionOptions ReductionOptions(const AccelSledScenario& s) {
  reduction::SledReductionOptions o;
  o.ia_pitch = s.sled.ia_pitch;
  o.gravity = s.site.LocalGravity();
  o.timing_error_s = s.vms.timing_error_s;
  o.survey_error_m = s.vms.survey_error_m;
  o.boost_acceleration = s.boost_acceleration;
  o.range_m = s.range_m;
  return o;
}

}  // namespace

reduction::SledRecord SimulateSledRun(const AccelSledScenario& s, long* steps) {
  auto sled = std::make_shared<lab::Sled>("sled", s.site, s.sled);
  const lab::TestRig rig =
      lab::Mount(instruments::BuildPulseRebalancedAccel(s.accelerometer), sled, s.site);
  sim::SimulatorOptions options;
  // RK4 at the clock period: the force is held over each update period and the pulse current
  // over each clock period, so every step integrates a constant right-hand side exactly.
  options.step_ns = static_cast<TimeNs>(std::llround(1e9 / s.accelerometer.clock_hz));
  sim::Simulator simulator(rig.diagram, options, s.seed);
  const TimeNs period = static_cast<TimeNs>(std::llround(1e9 / s.telemetry_rate_hz));
  const auto& telemetry =
      simulator.AddLog(s.readout == SledReadout::kVernier ? "fine_velocity" : "velocity", period);
  simulator.AdvanceTo(SecondsToNs(sled->profile().duration_s()));
  if (steps) *steps = simulator.steps_taken();
  reduction::SledRecord r;
  r.telemetry_velocity = telemetry.values();
  r.telemetry_time_s.reserve(telemetry.samples());
  for (TimeNs t : telemetry.times_ns()) r.telemetry_time_s.push_back(NsToSeconds(t));
  for (const lab::StationPass& p : lab::SimulateVms(sled->profile(), s.vms)) {
    r.station_position_m.push_back(p.position_m);
    r.station_time_s.push_back(p.time_s);
  }
  return r;
}

AccelSledJobResult RunAccelSledJob(const AccelSledScenario& s) {
  AccelSledJobResult out;
  out.record = SimulateSledRun(s, &out.steps);
  const reduction::SledReductionOptions options = ReductionOptions(s);
  out.reduction = reduction::ReduceSledTest(out.record, options);
  out.figures = out.reduction.ToFigures();
  // Truth: the injected coefficients and what they do to the boost.
  const auto& a = s.accelerometer;
  const double g = u::g0.si(), ug = u::ug.si();
  const double A = options.boost_acceleration;
  const double tb = out.reduction.ballistic.burnout_velocity / A;
  const double dv = tb * (a.bias + a.scale_error * A + a.k2 * A * A + a.k3 * A * A * A);
  for (Figure& f : out.figures) {
    if (f.name == "K0") f.truth = a.bias / ug;
    if (f.name == "dK1") f.truth = a.scale_error / 1e-6;
    if (f.name == "K2") f.truth = a.k2 / (ug / (g * g));
    if (f.name == "K3") f.truth = a.k3 / (ug / (g * g * g));
    if (f.name == "x0") f.truth = 0.0;
    if (f.name == "boost_velocity_error") f.truth = dv / u::ft_per_s.si();
    if (f.name == "miss_distance") {
      f.truth = dv * out.reduction.ballistic.range_per_velocity / u::nmi.si();
    }
  }
  return out;
}

JobOutput RunAccelSledScenario(std::string_view text, const std::string& source,
                               std::optional<std::uint64_t> seed) {
  AccelSledScenario scenario = ParseAccelSledScenario(text, source);
  if (seed) scenario.seed = scenario.vms.seed = *seed;
  AccelSledJobResult result = RunAccelSledJob(scenario);
  JobOutput out;
  out.name = scenario.name;
  out.procedure = "accel-sled";
  out.seed = scenario.seed;
  out.figures = std::move(result.figures);
  out.notes = result.reduction.quality_flags;
  if (scenario.readout == SledReadout::kCounts) {
    out.notes.push_back(fmt::format(
        "telemetry of pulse counts only: velocity quantised to {:.3g} m/s, the limit cycle's "
        "mean offset biases K0 and dK1",
        scenario.accelerometer.pulse_weight));
  }
  const lab::SledProfile profile(scenario.sled);
  out.summary = fmt::format(
      "{:.0f} s sled run, peak {:.0f} m/s over {:.1f} km, {} stations, telemetry {} Hz ({}), "
      "{} RK4 steps",
      profile.duration_s(),
      [&] {
        double v = 0;
        for (double t = 0; t < profile.duration_s(); t += 0.5) v = std::max(v, profile.Velocity(t));
        return v;
      }(),
      profile.Position(profile.duration_s()) / 1e3, result.reduction.stations,
      scenario.telemetry_rate_hz,
      scenario.readout == SledReadout::kVernier ? "count + vernier" : "counts", result.steps);
  out.details["sled"] = {{"stations", result.reduction.stations},
                         {"telemetry_samples", result.record.telemetry_time_s.size()},
                         {"iterations", result.reduction.iterations},
                         {"residual_rms_m", result.reduction.residual_rms_m}};
  return out;
}

}  // namespace gyrolab::io
