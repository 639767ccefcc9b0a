// Capture limits of a captured accelerometer (capture_limits.h).
#include "gyrolab/reduction/accel/capture_limits.h"

#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/accel/sine_segment.h"

namespace gyrolab::reduction::accel {
namespace {

namespace u = gyrolab::units;

// The bracket of the first step of `steps` meeting `met`.
CaptureOnset Onset(const std::vector<CaptureStep>& steps, bool (*met)(const CaptureStep&)) {
  CaptureOnset o;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (met(steps[k])) {
      o.reached = true;
      o.first_step = steps[k].input_amplitude;
      if (k > 0) o.last_below = steps[k - 1].input_amplitude;
      break;
    }
  }
  return o;
}

// One staircase: criteria per step, brackets, extrapolations from the last linear step.
CaptureStaircase Staircase(const std::vector<SineSegment>& segs, const CaptureLimitsOptions& o,
                           std::vector<std::string>& flags) {
  CaptureStaircase c;
  double omega = 0;
  for (const SineSegment& s : segs) omega += s.omega;
  c.frequency_hz = omega / static_cast<double>(segs.size()) / kTwoPi;
  const double d_first = segs.front().current_offset;
  for (const SineSegment& s : segs) {
    CaptureStep st;
    st.label = s.label;
    st.input_amplitude = std::abs(s.input);
    st.peak_current = s.peak_current;
    st.current_amplitude = std::abs(s.current);
    st.current_offset = s.current_offset;
    st.distortion = s.distortion;
    st.peak_angle = s.peak_angle;
    st.clipped = s.peak_current >= (1.0 - o.current_tolerance) * o.current_limit;
    st.at_stops =
        s.has_angle && o.stop_angle > 0 && s.peak_angle >= (1.0 - o.angle_tolerance) * o.stop_angle;
    st.dc_shift =
        std::fabs(s.current_offset - d_first) > o.dc_shift_fraction * st.current_amplitude;
    c.steps.push_back(st);
  }
  c.amplifier = Onset(c.steps, [](const CaptureStep& s) { return s.clipped; });
  c.stops = Onset(c.steps, [](const CaptureStep& s) { return s.at_stops; });
  c.capture_loss = Onset(c.steps, [](const CaptureStep& s) { return s.at_stops || s.dc_shift; });
  // The last linear step: neither clipped nor at the stops.
  std::size_t last = segs.size();
  for (std::size_t k = 0; k < segs.size(); ++k) {
    if (c.steps[k].clipped || c.steps[k].at_stops) break;
    last = k;
  }
  const std::string tag = FrequencyTag(c.frequency_hz);
  if (last == segs.size()) {
    flags.push_back(tag +
                    ": the first step is already clipped or at the stops: start the "
                    "staircase lower for an extrapolated limit");
    return c;
  }
  const SineSegment& s = segs[last];
  const double rel = s.response_sigma / std::abs(s.response);
  const double a_amp = (o.current_limit - std::fabs(s.current_offset)) / std::abs(s.response);
  c.amplifier.extrapolated = {a_amp, rel * a_amp};
  if (s.has_angle && o.stop_angle > 0) {
    const double theta_per_a = std::abs(s.angle / s.input);
    const double a_stop = o.stop_angle / theta_per_a;
    if (a_stop < a_amp) {
      c.stops.extrapolated = {a_stop, rel * a_stop};
    } else {
      flags.push_back(fmt::format(
          "{}: the linear stop amplitude {:.4g} g is beyond the amplifier limit {:.4g} g: the "
          "stops are reached with the loop open (no extrapolated stop limit)",
          tag, a_stop / u::g0.si(), a_amp / u::g0.si()));
    }
  }
  if (!c.amplifier.reached && !c.stops.reached) {
    flags.push_back(tag + ": neither clipping nor the stops were reached: extend the staircase");
  }
  return c;
}

}  // namespace

std::string FrequencyTag(double frequency_hz) { return fmt::format("{:.4g}Hz", frequency_hz); }

void CaptureLimitsOptions::Validate() const {
  Require(!input_channel.empty(), "capture limits input_channel", "must not be empty");
  Require(!output_channel.empty(), "capture limits output_channel", "must not be empty");
  Require(std::isfinite(current_limit) && current_limit > 0, "capture limits current_limit",
          "must be finite and > 0: the amplifier's saturation current");
  Require(std::isfinite(stop_angle) && stop_angle >= 0, "capture limits stop_angle",
          "must be finite and >= 0 (0: stops not detected)");
  for (double v : {current_tolerance, angle_tolerance, dc_shift_fraction, frequency_tolerance}) {
    Require(v > 0 && v < 0.5, "capture limits tolerances", "must be in (0, 0.5)");
  }
}

CaptureLimitsResult ReduceCaptureLimits(const records::TestRecord& record,
                                        const CaptureLimitsOptions& o) {
  o.Validate();
  record.Validate();
  const std::string where = record.source.empty() ? "record" : record.source;
  if (record.time_s.empty()) {
    throw InputError(where + ": the capture-limits test needs sample times (column time_s)");
  }
  record.Readout(o.input_channel);
  record.Readout(o.output_channel);
  if (!o.angle_channel.empty()) record.Readout(o.angle_channel);
  if (record.segments.empty()) throw ReductionError(where + ": the record has no segments");
  CaptureLimitsResult r;
  std::vector<std::vector<SineSegment>> groups;
  for (const records::Segment& seg : record.segments) {
    SineSegment s =
        AnalyseSineSegment(record, seg, o.input_channel, o.output_channel, o.angle_channel, where);
    const bool same = !groups.empty() && std::fabs(s.omega - groups.back().front().omega) <=
                                             o.frequency_tolerance * s.omega;
    if (same) {
      const SineSegment& prev = groups.back().back();
      if (!(std::abs(s.input) > std::abs(prev.input))) {
        throw ReductionError(fmt::format(
            "{}: segment '{}' ({:.4g} g) does not step up from segment '{}' ({:.4g} g) at "
            "{:.4g} Hz; order each frequency's steps by increasing amplitude",
            where, s.label, std::abs(s.input) / u::g0.si(), prev.label,
            std::abs(prev.input) / u::g0.si(), s.omega / kTwoPi));
      }
      groups.back().push_back(std::move(s));
      continue;
    }
    for (const auto& g : groups) {
      if (std::fabs(s.omega - g.front().omega) <= o.frequency_tolerance * s.omega) {
        throw ReductionError(
            fmt::format("{}: segment '{}' returns to {:.4g} Hz after another frequency; keep each "
                        "frequency's steps together",
                        where, s.label, s.omega / kTwoPi));
      }
    }
    groups.push_back({std::move(s)});
  }
  for (const auto& g : groups) r.staircases.push_back(Staircase(g, o, r.quality_flags));
  return r;
}

Figures CaptureLimitsResult::ToFigures() const {
  const double g = u::g0.si();
  Figures f;
  for (const CaptureStaircase& c : staircases) {
    const std::string tag = FrequencyTag(c.frequency_hz);
    if (std::isfinite(c.amplifier.extrapolated.value)) {
      f.push_back({tag + ".amplifier_limit", c.amplifier.extrapolated.value / g, "g",
                   c.amplifier.extrapolated.uncertainty / g, std::nullopt,
                   "input amplitude at which the feedback current reaches i_max "
                   "(extrapolated from the last linear step)"});
    }
    if (c.amplifier.reached) {
      f.push_back({tag + ".amplifier_step", c.amplifier.first_step / g, "g", std::nan(""),
                   std::nullopt, "first step with the feedback current clipped"});
    }
    if (std::isfinite(c.stops.extrapolated.value)) {
      f.push_back({tag + ".stop_limit", c.stops.extrapolated.value / g, "g",
                   c.stops.extrapolated.uncertainty / g, std::nullopt,
                   "input amplitude at which the pendulum reaches its stops (extrapolated)"});
    }
    if (c.stops.reached) {
      f.push_back({tag + ".stop_step", c.stops.first_step / g, "g", std::nan(""), std::nullopt,
                   "first step with the pendulum at its stops"});
    }
    if (c.capture_loss.reached) {
      f.push_back({tag + ".capture_lost_step", c.capture_loss.first_step / g, "g", std::nan(""),
                   std::nullopt, "first step at the stops or with a DC shift of the current"});
    }
  }
  return f;
}

std::string CaptureLimitsResult::Report() const {
  std::string out = "accelerometer capture limits (sine amplitude staircases on the shaker)\n";
  out += FigureTable(ToFigures());
  for (const CaptureStaircase& c : staircases) {
    out +=
        fmt::format("  {:.6g} Hz\n  {:>10}  {:>12}  {:>12}  {:>10}  {:>11}  {}\n", c.frequency_hz,
                    "input (g)", "peak i (mA)", "offset (mA)", "distortion", "peak θ (°)", "state");
    for (const CaptureStep& s : c.steps) {
      std::string state = s.clipped ? "clipped" : "linear";
      if (s.at_stops) state += ", at stops";
      if (s.dc_shift) state += ", DC shift";
      out +=
          fmt::format("  {:>10.4g}  {:>12.5g}  {:>12.4g}  {:>10.3g}  {:>11.4g}  {}\n",
                      s.input_amplitude / u::g0.si(), s.peak_current * 1e3, s.current_offset * 1e3,
                      s.distortion, u::DegreesFromRadians(s.peak_angle), state);
    }
  }
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction::accel
