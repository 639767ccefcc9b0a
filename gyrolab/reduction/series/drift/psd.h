#pragma once
// Power spectral density by Welch's method (Welch 1967): the record is split into segments of
// `segment_length` samples overlapping by `overlap` (fraction), each detrended by its mean and
// windowed (Hann by default), and the periodograms averaged.
//
// Convention (printed with every result): ONE-SIDED density, so that ∫₀^{f_s/2} S(f) df equals
// the variance of the record:  S(f_k) = c_k |X_k|² / (f_s Σ w_i²), c_k = 2 for 0 < f_k < f_s/2
// and 1 at DC and Nyquist. Units: (input unit)²/Hz, e.g. (°/h)²/Hz for a rate in °/h. A white
// rate noise with angle random walk N has one-sided S = 2N² (its two-sided PSD, IEEE Std 952's
// convention, is N²), i.e. N = √(S/2).
#include <complex>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <unsupported/Eigen/FFT>

namespace gyrolab::reduction::drift {

enum class Window { kHann, kRectangular };

struct WelchOptions {
  std::size_t segment_length = 4096;  // samples; clipped to the record length
  double overlap = 0.5;               // [0, 1)
  Window window = Window::kHann;
  void Validate() const;
};

struct Spectrum {
  std::vector<double> frequency_hz;
  std::vector<double> density;  // one-sided, unit²/Hz
  std::size_t segments = 0;
  double resolution_hz = 0.0;
  std::string convention = "one-sided PSD, unit^2/Hz, Welch (mean-removed segments)";
};

Spectrum WelchPsd(std::span<const double> record, double sample_rate_hz,
                  const WelchOptions& options = {});

// The periodogram sum of WelchPsd, one segment at a time: both WelchPsd and WelchStream feed
// their segments through it, so the two give the same spectrum bit for bit.
class WelchAverager {
 public:
  // `length` samples per segment (≥ 8).
  WelchAverager(std::size_t length, Window window);
  // Adds the periodogram of `segment` (length samples; its mean removed here); `first` is the
  // index of segment[0] in the record, for the message of a non-finite sample.
  void AddSegment(std::span<const double> segment, std::size_t first);
  // The averaged, scaled one-sided density (at least one segment added).
  Spectrum Finish(double sample_rate_hz) const;
  std::size_t length() const { return window_.size(); }

 private:
  std::vector<double> window_;
  double window_power_ = 0.0;
  std::vector<double> sum_, segment_;
  std::vector<std::complex<double>> spectrum_;
  Eigen::FFT<double> fft_;
  std::size_t segments_ = 0;
};

// WelchPsd of a record that arrives in chunks (a file larger than memory): the same segments
// (start, start + step, …) from a buffer of at most length + chunk samples
// (resident_samples()). The segment length is min(segment_length, samples), so the number of
// samples must be known before the first chunk.
class WelchStream {
 public:
  WelchStream(std::size_t samples, double sample_rate_hz, const WelchOptions& options = {});
  void Add(std::span<const double> chunk);
  Spectrum Finish() const;  // after all `samples` samples were added
  // The largest number of samples the buffer held (memory bound: length + chunk).
  std::size_t resident_samples() const { return peak_; }

 private:
  double sample_rate_hz_;
  std::size_t step_;
  WelchAverager averager_;
  std::vector<double> pending_;  // samples from index `start_` on
  std::size_t start_ = 0, peak_ = 0;
};

}  // namespace gyrolab::reduction::drift
