// File → drift statistics and Welch PSD (`gyrolab drift`, `gyrolab psd`), streamed
// (jobs/series/rate_stream.h: a pass per statistic over the file, bounded memory) and in memory
// (LoadAnalysisInput + DescribeDrift/DescribeWindows/Autocorrelation, WelchPsd). Drift: the
// whole record, 20 batch means, 1 h and 8 h windows, autocorrelation to 1e5 lags (the CLI's
// work); PSD: Hann, 4096-sample segments, 50 % overlap. Counters:
//   bytes_per_second  file bytes / wall time     samples_per_s  samples / wall time
//   peak_anon_MiB     the largest growth of resident anonymous memory during an iteration
// Files: raw f64 rate samples at 100 Hz in $TMPDIR or /tmp (removed at exit): 1e8 samples
// (800 MB) streamed, 1e7 both paths (the in-memory autocorrelation alone needs ~64 B/sample).
// GYROLAB_DRIFT_BENCH_SAMPLES overrides the large count (a small disk).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "gyrolab/core/memory.h"
#include "gyrolab/jobs/series/rate_stream.h"
#include "gyrolab/reduction/series/drift/autocorrelation.h"
#include "gyrolab/reduction/series/drift/drift_statistics.h"
#include "gyrolab/reduction/series/drift/psd.h"

namespace gyrolab::io {
namespace {

namespace d = reduction::drift;

constexpr double kRateHz = 100.0;

std::size_t LargeSamples() {
  const char* env = std::getenv("GYROLAB_DRIFT_BENCH_SAMPLES");
  return env != nullptr ? static_cast<std::size_t>(std::atof(env)) : 100'000'000;
}

// f64 files of n samples: bias + uniform white noise + a slow random walk (splitmix64).
class Files {
 public:
  Files() {
    std::string name = DefaultScratchDirectory() + "/gyrolab_drift_bench_XXXXXX";
    dir_ = mkdtemp(name.data());
  }
  ~Files() { std::filesystem::remove_all(dir_); }
  const std::string& Get(std::size_t n) {
    auto& path = paths_[n];
    if (!path.empty()) return path;
    path = dir_ + "/rate_" + std::to_string(n) + ".f64";
    std::ofstream out(path, std::ios::binary);
    std::vector<double> piece(1 << 16);
    std::uint64_t state = 1;
    double walk = 0.0;
    for (std::size_t k = 0; k < n; k += piece.size()) {
      const std::size_t count = std::min(piece.size(), n - k);
      for (std::size_t i = 0; i < count; ++i) {
        state += 0x9E3779B97F4A7C15ull;
        std::uint64_t z = state;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        const double u = static_cast<double>(z >> 11) * 0x1.0p-53 - 0.5;
        walk += 1e-5 * u;
        piece[i] = 0.01 + 0.05 * u + walk;
      }
      out.write(reinterpret_cast<const char*>(piece.data()),
                static_cast<std::streamsize>(count * sizeof(double)));
    }
    return path;
  }

 private:
  std::string dir_;
  std::map<std::size_t, std::string> paths_;
};

Files& BenchFiles() {
  static Files files;
  return files;
}

SeriesReadOptions Read() {
  SeriesReadOptions o;
  o.format = SeriesFormat::kFloat64;
  return o;
}

AnalysisOptions Analysis() {
  AnalysisOptions o;
  o.kind = DataKind::kRate;
  o.unit = "deg/h";
  o.sample_rate_hz = kRateHz;
  return o;
}

std::vector<double> WindowsS(std::size_t n) {
  return {static_cast<double>(n) / kRateHz / 20.0 * (1.0 - 1e-12), 3600.0, 8 * 3600.0};
}

std::size_t MaxLag(std::size_t n) { return std::min<std::size_t>(n / 4, 100'000); }

void Drift(const std::string& path, std::size_t n, bool streamed) {
  if (streamed) {
    const jobs::RateStream in(path, Read(), Analysis());
    std::vector<std::size_t> lengths;
    for (double w : WindowsS(n)) lengths.push_back(d::WindowSamples(w, in.tau0_s()));
    const jobs::StreamedDrift s = jobs::DescribeDriftStream(in, 0.0, lengths, MaxLag(n));
    benchmark::DoNotOptimize(s.psi.data());
  } else {
    const AnalysisInput in = LoadAnalysisInput(path, Read(), Analysis());
    const d::DriftStatistics s = d::DescribeDrift(in.rate, in.tau0_s);
    benchmark::DoNotOptimize(s.sigma);
    for (double w : WindowsS(n)) {
      benchmark::DoNotOptimize(d::DescribeWindows(in.rate, in.tau0_s, w).data());
    }
    benchmark::DoNotOptimize(d::Autocorrelation(in.rate, MaxLag(n)).data());
  }
}

void Psd(const std::string& path, bool streamed) {
  if (streamed) {
    const jobs::RateStream in(path, Read(), Analysis());
    d::WelchStream welch(in.size(), 1.0 / in.tau0_s());
    in.ForEach([&](std::span<double> r) { welch.Add(r); });
    benchmark::DoNotOptimize(welch.Finish().density.data());
  } else {
    const AnalysisInput in = LoadAnalysisInput(path, Read(), Analysis());
    benchmark::DoNotOptimize(d::WelchPsd(in.rate, 1.0 / in.tau0_s).density.data());
  }
}

void Run(benchmark::State& state, bool drift, bool streamed) {
  const std::size_t n =
      state.range(0) == 0 ? LargeSamples() : static_cast<std::size_t>(state.range(0));
  const std::string& path = BenchFiles().Get(n);
  std::size_t peak = 0;
  for (auto _ : state) {
    const std::size_t before = ResidentAnonymousBytes();
    AnonymousMemoryPeak sampler;
    if (drift) {
      Drift(path, n, streamed);
    } else {
      Psd(path, streamed);
    }
    const std::size_t top = sampler.Stop();
    peak = std::max(peak, top > before ? top - before : 0);
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(n * sizeof(double)));
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["peak_anon_MiB"] = static_cast<double>(peak) / (1 << 20);
  state.SetLabel(std::string(streamed ? "streamed f64 " : "in memory f64 ") + std::to_string(n));
}

void BM_DriftStreamed(benchmark::State& state) { Run(state, true, true); }
void BM_DriftInMemory(benchmark::State& state) { Run(state, true, false); }
void BM_PsdStreamed(benchmark::State& state) { Run(state, false, true); }
void BM_PsdInMemory(benchmark::State& state) { Run(state, false, false); }

// Arg 0: the large file (1e8 samples or GYROLAB_DRIFT_BENCH_SAMPLES).
BENCHMARK(BM_DriftStreamed)
    ->Arg(10'000'000)
    ->Arg(0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(BM_DriftInMemory)
    ->Arg(10'000'000)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(BM_PsdStreamed)
    ->Arg(10'000'000)
    ->Arg(0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(BM_PsdInMemory)->Arg(10'000'000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace gyrolab::io
