// One sine-dwell segment of a shaker record (sine_segment.h).
#include "gyrolab/reduction/accel/sine_segment.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "gyrolab/core/error.h"
#include "gyrolab/reduction/common/sine_fit.h"

namespace gyrolab::reduction::accel {

SineSegment AnalyseSineSegment(const records::TestRecord& record, const records::Segment& segment,
                               const std::string& input_channel, const std::string& output_channel,
                               const std::string& angle_channel, const std::string& where,
                               std::size_t min_samples) {
  const std::size_t n = segment.end - segment.begin;
  const std::string name = where + ": segment '" + segment.label + "'";
  if (n < std::max<std::size_t>(min_samples, 4)) {
    throw ReductionError(name + " has " + std::to_string(n) + " sample(s): a sine dwell needs " +
                         std::to_string(min_samples) +
                         " or more samples over several whole cycles of its frequency");
  }
  const auto& a = record.Readout(input_channel).values;
  const auto& i = record.Readout(output_channel).values;
  const std::span<const double> t(record.time_s.data() + segment.begin, n);
  const std::span<const double> ia(a.data() + segment.begin, n);
  const std::span<const double> ii(i.data() + segment.begin, n);
  SineSegment s;
  s.label = segment.label;
  SineFit fa, fi;
  try {
    // The reference accelerometer sets the frequency; the current is fitted at it.
    fa = FitSine(t, ia);
    fi = FitSineKnownFrequency(t, ii, fa.omega);
  } catch (const ReductionError& e) {
    throw ReductionError(name + ": " + e.what() +
                         "; each segment must hold several whole cycles of one frequency");
  }
  s.omega = fa.omega;
  s.input = fa.phasor;
  s.input_sigma = fa.phasor_sigma;
  s.current = fi.phasor;
  s.current_sigma = fi.phasor_sigma;
  s.current_offset = fi.offset;
  for (double v : ii) s.peak_current = std::max(s.peak_current, std::fabs(v));
  s.distortion = std::abs(fi.phasor) > 0 ? fi.residual_rms / std::abs(fi.phasor) : 0.0;
  s.response = fi.phasor / fa.phasor;
  const double rel =
      std::hypot(fi.phasor_sigma / std::abs(fi.phasor), fa.phasor_sigma / std::abs(fa.phasor));
  s.response_sigma = std::abs(s.response) * rel;
  if (!angle_channel.empty()) {
    const auto& th = record.Readout(angle_channel).values;
    const std::span<const double> it(th.data() + segment.begin, n);
    s.has_angle = true;
    s.angle = FitSineKnownFrequency(t, it, fa.omega).phasor;
    for (double v : it) s.peak_angle = std::max(s.peak_angle, std::fabs(v));
  }
  return s;
}

}  // namespace gyrolab::reduction::accel
