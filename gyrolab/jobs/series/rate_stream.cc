#include "gyrolab/jobs/series/rate_stream.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "gyrolab/core/error.h"
#include "gyrolab/core/memory.h"
#include "gyrolab/reduction/series/drift/autocorrelation.h"

namespace gyrolab::jobs {

RateStream::RateStream(std::string path, const io::SeriesReadOptions& read,
                       const io::AnalysisOptions& analysis, const io::StreamOptions& options)
    : path_(std::move(path)), read_(read), analysis_(analysis), options_(options) {
  if (read.format == io::SeriesFormat::kRecord) {
    throw InputError(path_ + ": a test record (--format record) is read whole, not streamed");
  }
  // What can be checked before reading: units, a given sample rate.
  units_ = io::ResolveAnalysisUnits(analysis.kind, analysis.unit, analysis.output_unit);
  if (analysis.sample_rate_hz != 0.0)
    io::ResolveSampleRate(analysis.sample_rate_hz, nullptr, path_);
  std::size_t samples = 0;
  std::optional<io::TimingReport> timing;
  if (read.format == io::SeriesFormat::kText) {
    // The counting pass, with the time column to a scratch file (CheckTiming needs all of it).
    io::SeriesChunkReader reader(path_, read, options.chunk_bytes);
    const std::string dir =
        options.scratch_dir.empty() ? DefaultScratchDirectory() : options.scratch_dir;
    std::optional<ScratchFile> times;
    while (reader.Next()) {
      samples += reader.values().size();
      if (!reader.time_s().empty()) {
        if (!times) times.emplace(dir);
        times->Append(reader.time_s().data(), reader.time_s().size_bytes());
      }
    }
    if (times) {
      const MappedRegion map = times->Map();
      timing = io::CheckTiming(map.as<double>());
      if (auto note = io::ApplyGapPolicy(*timing, map.as<double>(), analysis.gaps, path_);
          !note.empty()) {
        notes_.push_back(std::move(note));
      }
    }
  } else {
    // Raw and HDF5: the reader checks the file (size, dataset), whose size is the count.
    io::SeriesChunkReader reader(path_, read, options.chunk_bytes);
    samples = io::EstimateSeriesSamples(path_, read);
  }
  const double rate_hz =
      io::ResolveSampleRate(analysis.sample_rate_hz, timing ? &*timing : nullptr, path_);
  if (samples < 2) {
    throw InputError(path_ + ": " + std::to_string(samples) +
                     " sample(s); an analysis needs at least 2");
  }
  tau0_s_ = 1.0 / rate_hz;
  const bool differences =
      analysis.kind == io::DataKind::kAngle || analysis.kind == io::DataKind::kPhase;
  rates_ = differences ? samples - 1 : samples;
}

void RateStream::ForEach(const std::function<void(std::span<double>)>& consume) const {
  io::SeriesChunkReader reader(path_, read_, options_.chunk_bytes);
  const double si = units_.input.si;
  const double tau0 = tau0_s_;
  bool have_previous = false;
  double previous = 0.0;  // the last x of the previous chunk (angle, phase)
  while (reader.Next()) {
    const std::span<double> v = reader.values();
    std::size_t out = v.size();
    switch (analysis_.kind) {
      case io::DataKind::kRate:
      case io::DataKind::kSpecificForce:
      case io::DataKind::kFrequency:
        for (double& x : v) x = x * si;
        break;
      case io::DataKind::kIncrement:
      case io::DataKind::kVelocityIncrement:
        for (double& x : v) x = x * si / tau0;
        break;
      case io::DataKind::kAngle:
      case io::DataKind::kPhase:
        // In place: rate k overwrites sample k (or k + 1 in the first chunk), already read.
        out = 0;
        for (const double sample : v) {
          const double x = sample * si;
          if (have_previous) v[out++] = (x - previous) / tau0;
          previous = x;
          have_previous = true;
        }
        break;
    }
    if (out == 0) continue;
    peak_ = std::max(peak_, out);
    consume(v.first(out));
  }
}

StreamedDrift DescribeDriftStream(const RateStream& in, double offset,
                                  const std::vector<std::size_t>& window_samples,
                                  std::size_t max_lag,
                                  const std::vector<reduction::drift::SampleRange>& intervals) {
  namespace d = reduction::drift;
  const std::size_t n = in.size();
  d::DriftStatisticsStream stats(n, in.tau0_s(), window_samples, intervals);
  double mean = 0.0;  // Autocorrelation's plain mean
  std::optional<d::AutocorrelationStream> acf;
  for (int pass = 0; pass < d::DriftStatisticsStream::kPasses; ++pass) {
    in.ForEach([&](std::span<double> rate) {
      if (offset != 0.0) {
        for (double& x : rate) x -= offset;
      }
      stats.Add(rate);
      if (pass == 0) {
        for (double x : rate) mean += x;
      } else if (pass == 1) {
        acf->Add(rate);
      }
    });
    stats.EndPass();
    if (pass == 0) acf.emplace(n, mean / static_cast<double>(n), max_lag);
  }
  StreamedDrift out;
  out.whole = stats.Whole();
  for (std::size_t j = 0; j < window_samples.size(); ++j) out.windows.push_back(stats.Windows(j));
  out.psi = acf->Finish();
  for (std::size_t j = 0; j < intervals.size(); ++j) out.intervals.push_back(stats.Interval(j));
  return out;
}

}  // namespace gyrolab::jobs
