// The accelerometer shaker jobs (accel_frequency_response_job.h).
#include "gyrolab/jobs/accel/accel_frequency_response_job.h"
#include "gyrolab/jobs/truth.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/units.h"
#include "gyrolab/instruments/accel/captured_loop_response.h"
#include "gyrolab/instruments/accel/captured_pendulous_accel.h"
#include "gyrolab/jobs/acceptance/acceptance_limits.h"
#include "gyrolab/reduction/accel/capture_limits.h"
#include "gyrolab/reduction/accel/frequency_response.h"

namespace gyrolab::jobs {
namespace {

namespace ra = gyrolab::reduction::accel;
namespace u = gyrolab::units;

JobOutput FrequencyResponse(const AccelShakerScenario& s, const records::TestRecord& record) {
  const auto& p = s.accelerometer.parameters;
  const instruments::CapturedLoopResponse loop(p);
  ra::AccelFrequencyResponseOptions options;
  options.scale_factor = p.ScaleFactor();
  options.current_limit = p.CurrentCapacity();
  const ra::AccelFrequencyResponseResult r = ra::ReduceAccelFrequencyResponse(record, options);
  Figures figures = r.ToFigures();
  // Truth: the closed form at the test frequencies, its −3 dB frequency, and the loop's
  // S, f_n, ζ when G(s) = 1 (then T is exactly second order).
  const double s_static = p.ScaleFactor();
  auto db = [&](double f) {
    return 20.0 * std::log10(std::abs(loop.CurrentPerAcceleration(f)) / s_static);
  };
  double peak_db = db(s.frequencies_hz.front()), peak_f = s.frequencies_hz.front();
  for (double f : s.frequencies_hz) {
    if (db(f) > peak_db) peak_db = db(f), peak_f = f;
  }
  SetTruthIfFinite(figures, "flat_band_gain", db(s.frequencies_hz.front()));
  SetTruthIfFinite(figures, "resonant_rise", peak_db);
  SetTruthIfFinite(figures, "resonant_frequency", peak_f);
  SetTruthIfFinite(figures, "bandwidth", loop.BandwidthHz());
  const TransferFunction g = instruments::LagLeadNetwork(p);
  if (g.num.degree() == 0 && g.den.degree() == 0) {
    SetTruthIfFinite(figures, "S", loop.StaticScaleFactor() / u::mA_per_g.si());
    SetTruthIfFinite(figures, "f_n", p.LoopNaturalFrequency() / (2.0 * std::numbers::pi));
    SetTruthIfFinite(figures, "zeta", p.LoopDampingRatio());
  }
  JobOutput out;
  AppendPrefixed(out.figures, figures, "frequency_response");
  AppendPrefixedNotes(out.notes, r.quality_flags, "frequency_response");
  nlohmann::json points = nlohmann::json::array();
  for (const auto& q : r.points) {
    // The closed form at the fitted frequency.
    points.push_back(
        {{"label", q.label},
         {"frequency_hz", q.frequency_hz},
         {"input_g", q.input_amplitude / u::g0.si()},
         {"gain_mA_per_g", q.gain / u::mA_per_g.si()},
         {"gain_db", q.gain_db},
         {"gain_db_sigma", q.gain_db_sigma},
         {"phase_deg", units::DegreesFromRadians(q.phase_rad)},
         {"phase_sigma_deg", units::DegreesFromRadians(q.phase_sigma)},
         {"distortion", q.distortion},
         {"truth_gain_db", db(q.frequency_hz)},
         {"truth_phase_deg", units::DegreesFromRadians(loop.PhaseRad(q.frequency_hz))}});
  }
  out.details["points"] = points;
  out.details["scale_factor_mA_per_g"] = s_static / u::mA_per_g.si();
  return out;
}

JobOutput CaptureLimits(const AccelShakerScenario& s, const records::TestRecord& record) {
  const auto& p = s.accelerometer.parameters;
  const instruments::CapturedLoopResponse loop(p);
  ra::CaptureLimitsOptions options;
  options.current_limit = p.CurrentCapacity();
  options.stop_angle = p.stop_angle;
  const ra::CaptureLimitsResult r = ra::ReduceCaptureLimits(record, options);
  Figures figures = r.ToFigures();
  nlohmann::json staircases = nlohmann::json::array();
  for (const ra::CaptureStaircase& c : r.staircases) {
    // The closed form at the programmed frequency nearest the fitted one.
    const double f = *std::min_element(
        s.frequencies_hz.begin(), s.frequencies_hz.end(), [&](double a, double b) {
          return std::fabs(a - c.frequency_hz) < std::fabs(b - c.frequency_hz);
        });
    const std::string tag = ra::FrequencyTag(c.frequency_hz);
    const double a_amp = loop.AmplifierLimit(f) / u::g0.si();
    const double a_stop = loop.StopLimit(f) / u::g0.si();
    SetTruthIfFinite(figures, tag + ".amplifier_limit", a_amp);
    if (a_stop < a_amp) SetTruthIfFinite(figures, tag + ".stop_limit", a_stop);
    staircases.push_back(
        {{"frequency_hz", c.frequency_hz},
         {"truth_amplifier_limit_g", a_amp},
         {"linear_stop_limit_g", a_stop},
         {"amplifier_bracket_g",
          {c.amplifier.last_below / u::g0.si(), c.amplifier.first_step / u::g0.si()}},
         {"stop_bracket_g", {c.stops.last_below / u::g0.si(), c.stops.first_step / u::g0.si()}}});
  }
  JobOutput out;
  AppendPrefixed(out.figures, figures, "capture");
  AppendPrefixedNotes(out.notes, r.quality_flags, "capture");
  out.details["staircases"] = staircases;
  return out;
}

}  // namespace

records::TestRecord SimulateAccelShakerTest(const AccelShakerScenario& s) {
  procedures::RunOptions run;
  run.simulator = s.simulator;
  run.seed = s.seed;
  records::TestRecord record = procedures::RunAccelShakerSineTest(
      s.test, instruments::BuildPendulousAccel(s.accelerometer.parameters, 3, "accel"), s.site, run,
      s.procedure);
  record.source = "simulation";
  return record;
}

JobOutput RunAccelShakerJob(const AccelShakerScenario& s) {
  records::TestRecord record = SimulateAccelShakerTest(s);
  JobOutput out = s.capture_limits() ? CaptureLimits(s, record) : FrequencyResponse(s, record);
  const auto& p = s.accelerometer.parameters;
  out.name = s.name;
  out.procedure = s.procedure;
  out.seed = s.seed;
  out.summary = fmt::format(
      "site latitude {:.4f}°, seed {}, rung 3: {} of a pendulous accelerometer (S = {:.4f} mA/g, "
      "f_n = {:.4g} Hz, ζ = {:.3g}, i_max = {:.4g} mA), {} sine dwells from {:g} to {:g} Hz",
      units::DegreesFromRadians(s.site.latitude_rad), s.seed,
      s.capture_limits() ? "capture limits" : "frequency response", p.ScaleFactorMilliampPerG(),
      p.LoopNaturalFrequency() / (2.0 * std::numbers::pi), p.LoopDampingRatio(),
      p.CurrentCapacity() * 1e3, s.test.dwells.size(), s.frequencies_hz.front(),
      s.frequencies_hz.back());
  out.record = std::move(record);
  return out;
}

JobOutput RunAccelFrequencyResponseScenario(const scenario::ScenarioDocument& doc,
                                            std::optional<std::uint64_t> seed) {
  AccelShakerScenario s = ParseAccelShakerScenario(doc, kAccelFrequencyResponseProcedure);
  if (seed) s.seed = *seed;
  return RunAccelShakerJob(s);
}

JobOutput RunAccelCaptureLimitsScenario(const scenario::ScenarioDocument& doc,
                                        std::optional<std::uint64_t> seed) {
  AccelShakerScenario s = ParseAccelShakerScenario(doc, kAccelCaptureLimitsProcedure);
  if (seed) s.seed = *seed;
  return RunAccelShakerJob(s);
}

}  // namespace gyrolab::jobs
