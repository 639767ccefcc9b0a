// File → OADEV throughput of `gyrolab allan`'s two paths (io/streamed_input.h): the in-memory
// path (LoadAnalysisInput: the whole series, rates and x in memory) and the streamed one
// (StreamAnalysisInput: chunks → x in a mapped scratch file, prefix sums in scratch files too).
// Each iteration reads the file (warm in the page cache after the first), integrates it, builds
// a PhaseSeries and computes OADEV on its octave grid. Counters:
//   bytes_per_second  file bytes / wall time (Google Benchmark's MB/s)
//   samples_per_s     samples / wall time
//   peak_anon_MiB     the largest growth of resident anonymous memory (RssAnon) during an
//                     iteration: ~8-48 B × N in memory, a few chunks streamed
// Files (in $TMPDIR or /tmp, removed at exit): 2e7 samples raw and HDF5 (160 MB as f64),
// 5e6 text lines "time_s,rate" (~130 MB).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "gyrolab/core/memory.h"
#include "gyrolab/io/hdf5_series.h"
#include "gyrolab/io/streamed_input.h"
#include "gyrolab/reduction/series/allan/deviations.h"
#include "gyrolab/reduction/series/allan/tau_grid.h"

namespace gyrolab::io {
namespace {

namespace a = reduction::allan;

constexpr std::size_t kRawSamples = 20'000'000;
constexpr std::size_t kTextSamples = 5'000'000;
constexpr double kRateHz = 100.0;

// Rate samples in deg/h: bias + uniform white noise (splitmix64).
class Rates {
 public:
  double Next() {
    state_ += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return 0.01 + 0.05 * (static_cast<double>(z >> 11) * 0x1.0p-53 - 0.5);
  }

 private:
  std::uint64_t state_ = 1;
};

// The benchmark files, written once per process into a private directory removed at exit.
class Files {
 public:
  Files() {
    std::string name = DefaultScratchDirectory() + "/gyrolab_stream_bench_XXXXXX";
    dir_ = mkdtemp(name.data());
  }
  ~Files() { std::filesystem::remove_all(dir_); }

  const std::string& Get(SeriesFormat format) {
    auto& path = paths_[format];
    if (!path.empty()) return path;
    Rates rates;
    switch (format) {
      case SeriesFormat::kText: {
        path = dir_ + "/rate.csv";
        std::ofstream out(path);
        out << "time_s,rate_deg_per_h\n";
        for (std::size_t k = 0; k < kTextSamples; ++k) {
          out << fmt::format("{},{}\n", static_cast<double>(k) / kRateHz, rates.Next());
        }
        break;
      }
      case SeriesFormat::kFloat64:
        path = WriteRaw<double>(rates, "rate.f64");
        break;
      case SeriesFormat::kFloat32:
        path = WriteRaw<float>(rates, "rate.f32");
        break;
      case SeriesFormat::kInt32:
        path = WriteRaw<std::int32_t>(rates, "counts.i32");
        break;
      case SeriesFormat::kHdf5: {
        path = dir_ + "/rate.h5";
        std::vector<double> v(kRawSamples);
        for (double& x : v) x = rates.Next();
        WriteHdf5Series(path, "/rate_deg_per_h", v);
        break;
      }
      case SeriesFormat::kRecord:
        // A test record is read whole, never streamed: not a format of this benchmark.
        throw std::invalid_argument("stream_bench: --format record is not streamed");
    }
    return path;
  }
  const std::string& dir() const { return dir_; }

 private:
  template <class T>
  std::string WriteRaw(Rates& rates, const std::string& name) {
    const std::string path = dir_ + "/" + name;
    std::ofstream out(path, std::ios::binary);
    std::vector<T> piece(1 << 16);
    for (std::size_t k = 0; k < kRawSamples; k += piece.size()) {
      for (T& x : piece) {
        // i32: counts of 1e-6 deg/h (read with --scale 1e-6).
        if constexpr (std::is_integral_v<T>) {
          x = static_cast<T>(std::lround(rates.Next() * 1e6));
        } else {
          x = static_cast<T>(rates.Next());
        }
      }
      out.write(reinterpret_cast<const char*>(piece.data()),
                static_cast<std::streamsize>(piece.size() * sizeof(T)));
    }
    return path;
  }
  std::string dir_;
  std::map<SeriesFormat, std::string> paths_;
};

Files& BenchFiles() {
  static Files files;
  return files;
}

SeriesReadOptions ReadOptions(SeriesFormat format) {
  SeriesReadOptions o;
  o.format = format;
  o.column = format == SeriesFormat::kText   ? "rate_deg_per_h"
             : format == SeriesFormat::kHdf5 ? "/rate_deg_per_h"
                                             : "";
  o.scale = format == SeriesFormat::kInt32 ? 1e-6 : 1.0;
  return o;
}

// One iteration's OADEV (and MDEV with `mdev`) on the octave grid of x.
std::size_t Oadev(std::span<const double> x, double tau0, const ArrayStorage& storage, bool mdev) {
  const a::PhaseSeries series(x, tau0, storage);
  std::vector<a::AllanRequest> requests = {
      {a::Statistic::kOadev,
       a::AveragingFactors(a::TauGrid::kOctave, a::Statistic::kOadev, x.size())}};
  if (mdev) {
    requests.push_back({a::Statistic::kMdev,
                        a::AveragingFactors(a::TauGrid::kOctave, a::Statistic::kMdev, x.size())});
  }
  const auto results = series.Compute(requests);
  benchmark::DoNotOptimize(results.data());
  return results.front().size();
}

void FileToOadev(benchmark::State& state, bool streamed, bool mdev) {
  const auto format = static_cast<SeriesFormat>(state.range(0));
  const std::string& path = BenchFiles().Get(format);
  const SeriesReadOptions read = ReadOptions(format);
  AnalysisOptions analysis;
  analysis.kind = DataKind::kRate;
  analysis.unit = "deg/h";
  analysis.sample_rate_hz = format == SeriesFormat::kText ? 0.0 : kRateHz;  // text: time column
  std::size_t peak = 0, samples = 0;
  for (auto _ : state) {
    const std::size_t before = ResidentAnonymousBytes();
    AnonymousMemoryPeak sampler;
    if (streamed) {
      const StreamedInput in = StreamAnalysisInput(path, read, analysis, {BenchFiles().dir()});
      Oadev(in.phase(), in.tau0_s, in.storage, mdev);
      samples = in.samples;
    } else {
      const AnalysisInput in = LoadAnalysisInput(path, read, analysis);
      Oadev(in.phase, in.tau0_s, {}, mdev);
      samples = in.rate.size();
    }
    const std::size_t top = sampler.Stop();
    peak = std::max(peak, top > before ? top - before : 0);
  }
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  state.SetBytesProcessed(state.iterations() * bytes);
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(samples), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["peak_anon_MiB"] = static_cast<double>(peak) / (1 << 20);
  state.SetLabel(std::string(streamed ? "streamed " : "in memory ") +
                 (format == SeriesFormat::kText      ? "text"
                  : format == SeriesFormat::kFloat64 ? "f64"
                  : format == SeriesFormat::kFloat32 ? "f32"
                  : format == SeriesFormat::kInt32   ? "i32"
                                                     : "hdf5"));
}

void BM_StreamedFileToOadev(benchmark::State& state) { FileToOadev(state, true, false); }
void BM_InMemoryFileToOadev(benchmark::State& state) { FileToOadev(state, false, false); }
// With MDEV: the prefix sums (12 B/sample) in scratch files vs anonymous memory.
void BM_StreamedFileToOadevMdev(benchmark::State& state) { FileToOadev(state, true, true); }
void BM_InMemoryFileToOadevMdev(benchmark::State& state) { FileToOadev(state, false, true); }

#define GYROLAB_STREAM_FORMATS(fn)                    \
  BENCHMARK(fn)                                       \
      ->Arg(static_cast<int>(SeriesFormat::kText))    \
      ->Arg(static_cast<int>(SeriesFormat::kFloat64)) \
      ->Arg(static_cast<int>(SeriesFormat::kFloat32)) \
      ->Arg(static_cast<int>(SeriesFormat::kInt32))   \
      ->Arg(static_cast<int>(SeriesFormat::kHdf5))    \
      ->Iterations(3)                                 \
      ->Unit(benchmark::kMillisecond)                 \
      ->UseRealTime()
GYROLAB_STREAM_FORMATS(BM_StreamedFileToOadev);
GYROLAB_STREAM_FORMATS(BM_InMemoryFileToOadev);
BENCHMARK(BM_StreamedFileToOadevMdev)
    ->Arg(static_cast<int>(SeriesFormat::kFloat64))
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_InMemoryFileToOadevMdev)
    ->Arg(static_cast<int>(SeriesFormat::kFloat64))
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace gyrolab::io
