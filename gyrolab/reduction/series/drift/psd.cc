#include "gyrolab/reduction/series/drift/psd.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include <unsupported/Eigen/FFT>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"

namespace gyrolab::reduction::drift {

void WelchOptions::Validate() const {
  Require(segment_length >= 8, "PSD segment length", "must be at least 8 samples");
  Require(overlap >= 0 && overlap < 1, "PSD overlap", "must be in [0, 1)");
}

namespace {

// Segment length and step of a record of `samples` (the segment clipped to the record).
std::size_t SegmentLength(const WelchOptions& options, std::size_t samples) {
  options.Validate();
  if (samples < 8) throw InputError("PSD needs at least 8 samples");
  return std::min(options.segment_length, samples);
}

std::size_t SegmentStep(const WelchOptions& options, std::size_t length) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(
                                      static_cast<double>(length) * (1.0 - options.overlap))));
}

void CheckRate(double sample_rate_hz) {
  Require(sample_rate_hz > 0 && std::isfinite(sample_rate_hz), "PSD sample rate", "must be > 0 Hz");
}

}  // namespace

WelchAverager::WelchAverager(std::size_t length, Window window)
    : window_(length, 1.0), sum_(length / 2 + 1, 0.0), segment_(length) {
  if (window == Window::kHann) {
    for (std::size_t i = 0; i < length; ++i) {
      window_[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) /
                                        static_cast<double>(length));
    }
  }
  for (double w : window_) window_power_ += w * w;
}

void WelchAverager::AddSegment(std::span<const double> record, std::size_t first) {
  const std::size_t length = window_.size();
  double mean = 0.0;
  for (std::size_t i = 0; i < length; ++i) mean += record[i];
  mean /= static_cast<double>(length);
  for (std::size_t i = 0; i < length; ++i) {
    const double x = record[i];
    if (!std::isfinite(x)) {
      throw InputError("PSD sample " + std::to_string(first + i) + " is not finite");
    }
    segment_[i] = (x - mean) * window_[i];
  }
  fft_.fwd(spectrum_, segment_);
  for (std::size_t k = 0; k < sum_.size(); ++k) sum_[k] += std::norm(spectrum_[k]);
  ++segments_;
}

Spectrum WelchAverager::Finish(double sample_rate_hz) const {
  const std::size_t length = window_.size();
  const std::size_t bins = sum_.size();
  Spectrum s;
  s.segments = segments_;
  s.density = sum_;
  const double scale = 1.0 / (sample_rate_hz * window_power_ * static_cast<double>(segments_));
  s.frequency_hz.resize(bins);
  s.resolution_hz = sample_rate_hz / static_cast<double>(length);
  for (std::size_t k = 0; k < bins; ++k) {
    const bool edge = k == 0 || (length % 2 == 0 && k == bins - 1);
    s.density[k] *= scale * (edge ? 1.0 : 2.0);
    s.frequency_hz[k] = static_cast<double>(k) * s.resolution_hz;
  }
  return s;
}

Spectrum WelchPsd(std::span<const double> record, double sample_rate_hz,
                  const WelchOptions& options) {
  options.Validate();
  CheckRate(sample_rate_hz);
  const std::size_t length = SegmentLength(options, record.size());
  const std::size_t step = SegmentStep(options, length);
  WelchAverager averager(length, options.window);
  for (std::size_t start = 0; start + length <= record.size(); start += step) {
    averager.AddSegment(record.subspan(start, length), start);
  }
  return averager.Finish(sample_rate_hz);
}

WelchStream::WelchStream(std::size_t samples, double sample_rate_hz, const WelchOptions& options)
    : sample_rate_hz_(sample_rate_hz),
      step_(SegmentStep(options, SegmentLength(options, samples))),
      averager_(SegmentLength(options, samples), options.window) {
  CheckRate(sample_rate_hz);
}

void WelchStream::Add(std::span<const double> chunk) {
  const std::size_t length = averager_.length();
  pending_.insert(pending_.end(), chunk.begin(), chunk.end());
  peak_ = std::max(peak_, pending_.size());
  std::size_t offset = 0;
  while (offset + length <= pending_.size()) {
    averager_.AddSegment(std::span<const double>(pending_).subspan(offset, length),
                         start_ + offset);
    offset += step_;
  }
  // Keep the samples from the next segment's start on (step ≤ length: it lies in the buffer).
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<long>(offset));
  start_ += offset;
}

Spectrum WelchStream::Finish() const { return averager_.Finish(sample_rate_hz_); }

}  // namespace gyrolab::reduction::drift
