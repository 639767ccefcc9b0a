#pragma once
// The out-of-core path to `gyrolab drift` and `gyrolab psd`: the rate-type samples y of a
// series file (AnalysisInput::rate, analysis_input.h), delivered in chunks, once per pass
// over the file, in bounded memory (streamed_input.h does the same for the Allan family's x).
//
//   construction  the first pass: counts the samples, writes a time column to an unlinked
//                 scratch file and checks it (CheckTiming, the gap policy), sets the sample
//                 rate when none is given. Skipped for raw and HDF5 files, whose size gives
//                 the count and which have no time column.
//   ForEach       one more pass: SeriesChunkReader's chunks converted to SI rates with
//                 PrepareAnalysisInput's arithmetic, bit for bit (rate kinds v·si, increments
//                 v·si/τ0, angle and phase (x_{k+1} − x_k)/τ0 with x = v·si, the last x of a
//                 chunk carried to the next).
// Resident: one chunk of samples (resident_samples(); chunk_bytes of file) plus the chunk
// reader's buffer. Gyrolab test records (--format record) are read whole (LoadAnalysisInput).
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "gyrolab/io/analysis_input.h"
#include "gyrolab/io/streamed_input.h"
#include "gyrolab/reduction/series/drift/drift_statistics.h"

namespace gyrolab::jobs {

class RateStream {
 public:
  // Throws LoadAnalysisInput's InputErrors (units, sample rate, timing, fewer than 2 samples).
  RateStream(std::string path, const io::SeriesReadOptions& read,
             const io::AnalysisOptions& analysis, const io::StreamOptions& options = {});

  // One pass over the file: `consume` receives every rate, SI, in order, in chunks (a chunk may
  // be modified in place).
  void ForEach(const std::function<void(std::span<double>)>& consume) const;

  std::size_t size() const { return rates_; }  // rates (samples − 1 for angle and phase)
  double tau0_s() const { return tau0_s_; }
  const units::NamedUnit& output_unit() const { return units_.output; }
  const units::NamedUnit& integrated_unit() const { return units_.integrated; }
  const std::vector<std::string>& notes() const { return notes_; }
  bool is_gyro() const { return io::IsGyro(analysis_.kind); }
  // The largest chunk handed to `consume` so far, samples.
  std::size_t resident_samples() const { return peak_; }

 private:
  std::string path_;
  io::SeriesReadOptions read_;
  io::AnalysisOptions analysis_;
  io::StreamOptions options_;
  io::AnalysisUnits units_;
  std::size_t rates_ = 0;
  double tau0_s_ = 0.0;
  std::vector<std::string> notes_;
  mutable std::size_t peak_ = 0;
};

// The handbook drift statistics of a streamed record (drift_statistics.h, autocorrelation.h):
// `offset` (e.g. the earth rate along the input axis, SI) subtracted from every rate, then
// three passes (DriftStatisticsStream) with the autocorrelation's lags 0 … max_lag in the
// second (its mean from the first). `window_samples`: window lengths (WindowSamples);
// `intervals`: sample ranges described each as one record (IntervalSamples).
struct StreamedDrift {
  reduction::drift::DriftStatistics whole;
  std::vector<std::vector<reduction::drift::DriftStatistics>> windows;  // per window length
  std::vector<double> psi;                                              // Ψ(k·τ0)
  std::vector<reduction::drift::DriftStatistics> intervals;             // per interval
};
StreamedDrift DescribeDriftStream(const RateStream& in, double offset,
                                  const std::vector<std::size_t>& window_samples,
                                  std::size_t max_lag,
                                  const std::vector<reduction::drift::SampleRange>& intervals = {});

}  // namespace gyrolab::jobs
