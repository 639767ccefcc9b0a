#include "gyrolab/jobs/accel/accel_sled_job.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "gyrolab/core/units.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/reduction/accel/sled_record.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

}  // namespace

reduction::SledReductionOptions SledReductionOptionsOf(const AccelSledScenario& s) {
  reduction::SledReductionOptions o;
  o.ia_pitch = s.sled.ia_pitch;
  o.gravity = s.site.LocalGravity();
  o.timing_error_s = s.vms.timing_error_s;
  o.survey_error_m = s.vms.survey_error_m;
  o.velocity_quantum = s.readout == SledReadout::kCounts ? s.accelerometer.pulse_weight : 0.0;
  o.boost_acceleration = s.boost_acceleration;
  o.range_m = s.range_m;
  return o;
}

std::vector<std::string> SledReduceArguments(const AccelSledScenario& s) {
  const reduction::SledReductionOptions o = SledReductionOptionsOf(s);
  auto arg = [](double v) { return fmt::format("{:.17g}", v); };
  std::vector<std::string> a = {"--ia-pitch-deg",    arg(o.ia_pitch / u::deg.si()),
                                "--gravity",         arg(o.gravity),
                                "--timing-error-us", arg(o.timing_error_s / u::us.si()),
                                "--survey-error-mm", arg(o.survey_error_m / u::mm.si()),
                                "--boost-g",         arg(o.boost_acceleration / u::g0.si()),
                                "--range-nmi",       arg(o.range_m / u::nmi.si())};
  if (o.velocity_quantum > 0) {
    a.push_back("--velocity-quantum-cm-per-s");
    a.push_back(arg(o.velocity_quantum / (u::cm / u::s).si()));
  }
  return a;
}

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
  const reduction::SledReductionOptions options = SledReductionOptionsOf(s);
  out.reduction = reduction::ReduceSledTest(out.record, options);
  out.figures = out.reduction.ToFigures();
  // Truth: the injected coefficients with the cross-axis terms they absorb on the sled, and
  // what they do to the boost.
  const auto& a = s.accelerometer;
  reduction::SledCrossAxisTerms cross;
  cross.m0 = a.m0;
  cross.m1 = a.m1;
  cross.n0 = a.n0;
  cross.n1 = a.n1;
  const Eigen::Vector4d k =
      reduction::SledApparentCoefficients(Eigen::Vector4d(a.bias, a.scale_error, a.k2, a.k3), cross,
                                          s.sled.ia_pitch, s.sled.case_roll, options.gravity);
  const double g = u::g0.si(), ug = u::ug.si();
  const double A = options.boost_acceleration;
  const double tb = out.reduction.ballistic.burnout_velocity / A;
  const double dv = tb * (k[0] + k[1] * A + k[2] * A * A + k[3] * A * A * A);
  for (Figure& f : out.figures) {
    if (f.name == "K0") f.truth = k[0] / ug;
    if (f.name == "dK1") f.truth = k[1] / 1e-6;
    if (f.name == "K2") f.truth = k[2] / (ug / (g * g));
    if (f.name == "K3") f.truth = k[3] / (ug / (g * g * g));
    if (f.name == "x0") f.truth = 0.0;
    if (f.name == "boost_velocity_error") f.truth = dv / u::ft_per_s.si();
    if (f.name == "miss_distance") {
      f.truth = dv * out.reduction.ballistic.range_per_velocity / u::nmi.si();
    }
  }
  return out;
}

JobOutput RunAccelSledScenario(const scenario::ScenarioDocument& doc,
                               std::optional<std::uint64_t> seed) {
  AccelSledScenario scenario = ParseAccelSledScenario(doc);
  if (seed) scenario.seed = scenario.vms.seed = *seed;
  AccelSledJobResult result = RunAccelSledJob(scenario);
  JobOutput out = StartJobOutput(scenario.name, "accel-sled", scenario.seed);
  out.figures = std::move(result.figures);
  out.notes = result.reduction.quality_flags;
  if (scenario.readout == SledReadout::kCounts) {
    out.notes.push_back(fmt::format(
        "telemetry of pulse counts only: velocity quantised to {:.3g} m/s, reduced with the "
        "quantisation covariance (σ_q² = q²/12 per reading)",
        scenario.accelerometer.pulse_weight));
  }
  {
    std::ostringstream csv;
    csv << "# reduce: gyrolab reduce accel-sled --input sled_record.csv";
    for (const std::string& arg : SledReduceArguments(scenario)) csv << ' ' << arg;
    csv << '\n';
    reduction::WriteSledRecordCsv(result.record, csv);
    out.record_file_name = "sled_record.csv";
    out.record_file_text = csv.str();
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
                         {"residual_rms_m", result.reduction.residual_rms_m},
                         {"record", "sled_record.csv"},
                         {"reduce_arguments", SledReduceArguments(scenario)}};
  return out;
}

}  // namespace gyrolab::jobs
