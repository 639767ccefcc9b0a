#include "gyrolab/jobs/gyro/rate_switch_job.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/second_order.h"
#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/rate_gyro.h"
#include "gyrolab/jobs/truth.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

// First time the unit step response reaches `level` (0 < level < 1): a scan in steps of
// 1e-3/ω_n to the first crossing, then bisection inside that step.
double FirstCrossing(double zeta, double wn, double level) {
  const double h = 1e-3 / wn;
  double lo = 0;
  while (second_order::StepResponse(zeta, wn, lo + h) < level) lo += h;
  double hi = lo + h;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (second_order::StepResponse(zeta, wn, mid) < level ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace

void AttachRateSwitchTruth(const instruments::RateSwitchParameters& sw,
                           const procedures::RateSwitchTestOptions& o, Figures& figures) {
  const double wn = sw.gimbal.NaturalFrequency(), zeta = sw.gimbal.DampingRatio();
  const double dpm = u::deg_per_min.si();
  SetTruth(figures, "prescribed_rate", o.prescribed_rate / dpm);
  SetTruth(figures, "t_close", FirstCrossing(zeta, wn, sw.close_rate / o.prescribed_rate) * 1e3);
  SetTruth(figures, "t_open",
           FirstCrossing(zeta, wn, 1.0 - sw.open_rate / o.prescribed_rate) * 1e3);
  SetTruth(figures, "rate_to_close", (sw.close_rate + 2 * zeta * o.ramp / wn) / dpm);
  const double gain = std::abs(
      second_order::FrequencyResponse(zeta, wn, 2 * std::numbers::pi * o.oscillation_frequency_hz));
  const double overshoot = zeta < 1 ? second_order::PeakOvershoot(zeta) : 0.0;
  if (o.oscillation_rate_amplitude * std::max(gain, 1.0 + overshoot) < sw.close_rate) {
    SetTruth(figures, "oscillation_closures", 0.0);
  }
}

RateSwitchJobResult RunRateSwitchJob(const RateSwitchScenario& s) {
  const lab::TestRig rig =
      lab::Mount(instruments::BuildRateSwitch(s.rate_switch, "switch"),
                 std::make_shared<lab::OscillatingTable>("table", s.table), s.table.site);
  procedures::RunOptions run;
  run.simulator = s.simulator;
  run.seed = s.seed;
  run.readouts = {{"table_rate", 0, "table_rate_rad_per_s"}, {"contact", 0, "contact"}};
  run.truth = {{"float_angle", 0, "float_angle_rad"}};
  RateSwitchJobResult r;
  r.record = procedures::Run(procedures::RateSwitchTest(s.procedure), rig, run);
  for (auto& seg : r.record.segments) seg.orientation = {s.table.mount_ia, s.table.mount_oa};
  r.reduction = reduction::ReduceRateSwitchTest(r.record);
  r.figures = r.reduction.ToFigures();
  AttachRateSwitchTruth(s.rate_switch, s.procedure, r.figures);
  return r;
}

JobOutput RunRateSwitchScenario(const scenario::ScenarioDocument& doc,
                                std::optional<std::uint64_t> seed) {
  RateSwitchScenario s = ParseRateSwitchScenario(doc);
  if (seed) s.seed = *seed;
  RateSwitchJobResult r = RunRateSwitchJob(s);
  JobOutput out = StartJobOutput(s.name, "rate-switch", s.seed);
  out.figures = std::move(r.figures);
  out.notes = r.reduction.quality_flags;
  const auto& g = s.rate_switch.gimbal;
  out.summary = fmt::format(
      "{}: closes at {:.4g} deg/min, opens at {:.4g} deg/min, f_n {:.4g} Hz, zeta {:.3g}, "
      "seed {}, {} samples in {} segments",
      g.name, (s.rate_switch.close_rate * u::rad_per_s).in(u::deg_per_min),
      (s.rate_switch.open_rate * u::rad_per_s).in(u::deg_per_min),
      g.NaturalFrequency() / (2 * std::numbers::pi), g.DampingRatio(), s.seed,
      r.record.time_s.size(), r.record.segments.size());
  out.details["oscillation_peak_rate_deg_per_min"] =
      (r.reduction.oscillation_peak_rate * u::rad_per_s).in(u::deg_per_min);
  out.record = std::move(r.record);
  return out;
}

}  // namespace gyrolab::jobs
