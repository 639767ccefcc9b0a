// Throughput of the Allan family (gyrolab/reduction/allan): a gyro's rate record of N samples
// (white rate noise on a bias, integrated to N + 1 angle points), octave grid of each statistic's
// Stable32 τ range. Counters:
//   sample_tau_per_s  N × (number of τ) / wall time (the figure of ../shared/design/
//                     performance-notes.md: a plain one-pass-per-τ kernel does 1.3-1.6e9)
//   terms_per_s       stencil terms of the definition / wall time (Σ over τ of the term
//                     count; MTOTDEV/HTOTDEV: 6m per subsequence, of which the kernel evaluates
//                     half by symmetry; Thêo1: m/2 per row)
// The PhaseSeries (validation, and for MDEV/TDEV its prefix sums) is prepared outside the
// timed loop; BM_AllanPrefixSums and BM_AllanMdevFromScratch time that preparation. Every
// statistic takes a second argument, the threads of the fused pass (0: every core), e.g.
// --benchmark_filter='BM_AllanOadev/n:100000000/threads:1/' for one core.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "gyrolab/reduction/series/allan/deviations.h"
#include "gyrolab/reduction/series/allan/kernels.h"
#include "gyrolab/reduction/series/allan/tau_grid.h"

namespace gyrolab::reduction::allan {
namespace {

// Rate samples: bias + white noise from a splitmix64 stream (uniform, variance 1/12), rad/s.
std::vector<double> GyroRate(std::size_t n) {
  std::vector<double> rate(n);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (double& r : rate) {
    state += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    const double u = static_cast<double>(z >> 11) * 0x1.0p-53 - 0.5;
    r = 7.3e-5 + 1e-4 * u;
  }
  return rate;
}

constexpr double kTau0 = 0.01;  // s, a 100 Hz gyro

// Angle records by N, built once per process (1e8 samples: 0.8 GB).
const std::vector<double>& Angle(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<std::vector<double>>> cache;
  auto& slot = cache[n];
  if (!slot) slot = std::make_unique<std::vector<double>>(PhaseFromFrequency(GyroRate(n), kTau0));
  return *slot;
}

// A prepared series per N (prefix sums built on first MDEV use and kept).
const PhaseSeries& Series(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<PhaseSeries>> cache;
  auto& slot = cache[n];
  if (!slot) slot = std::make_unique<PhaseSeries>(Angle(n), kTau0);
  return *slot;
}

// Counters per iteration (kIsIterationInvariantRate: × iterations / wall time);
// six_m_per_term counts 6m stencil terms per "#" term (MTOTDEV, HTOTDEV at m > 1).
void SetCounters(benchmark::State& state, std::size_t n, const std::vector<AllanPoint>& points,
                 bool six_m_per_term = false) {
  double terms = 0;
  for (const AllanPoint& p : points)
    terms += static_cast<double>(p.terms) * (six_m_per_term && p.m > 1 ? 6.0 * p.m : 1.0);
  state.counters["taus"] = static_cast<double>(points.size());
  state.counters["sample_tau_per_s"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(points.size()),
                         benchmark::Counter::kIsIterationInvariantRate);
  state.counters["terms_per_s"] =
      benchmark::Counter(terms, benchmark::Counter::kIsIterationInvariantRate);
}

// Sets the fused pass's threads from the benchmark's second argument for its lifetime.
class ThreadsFromArgument {
 public:
  explicit ThreadsFromArgument(const benchmark::State& state) {
    detail::SetFusedPassThreads(static_cast<std::size_t>(state.range(1)));
  }
  ~ThreadsFromArgument() { detail::SetFusedPassThreads(0); }
  ThreadsFromArgument(const ThreadsFromArgument&) = delete;
  ThreadsFromArgument& operator=(const ThreadsFromArgument&) = delete;
};

// One statistic on the octave grid of N rate samples (N + 1 phase points).
void RunOctave(benchmark::State& state, Statistic statistic) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const ThreadsFromArgument threads(state);
  const PhaseSeries& series = Series(n);
  const std::vector<int> m = AveragingFactors(TauGrid::kOctave, statistic, series.size());
  if (statistic == Statistic::kMdev || statistic == Statistic::kTdev ||
      statistic == Statistic::kMtotdev || statistic == Statistic::kTtotdev) {
    series.Compute(statistic, std::vector<int>{1});  // builds the prefix sums, untimed
  }
  std::vector<AllanPoint> points;
  for (auto _ : state) {
    points = series.Compute(statistic, m);
    benchmark::DoNotOptimize(points.data());
  }
  SetCounters(state, n, points,
              statistic == Statistic::kMtotdev || statistic == Statistic::kHtotdev);
}

void BM_AllanAdev(benchmark::State& s) { RunOctave(s, Statistic::kAdev); }
void BM_AllanOadev(benchmark::State& s) { RunOctave(s, Statistic::kOadev); }
void BM_AllanMdev(benchmark::State& s) { RunOctave(s, Statistic::kMdev); }
void BM_AllanTdev(benchmark::State& s) { RunOctave(s, Statistic::kTdev); }
void BM_AllanHdev(benchmark::State& s) { RunOctave(s, Statistic::kHdev); }
void BM_AllanOhdev(benchmark::State& s) { RunOctave(s, Statistic::kOhdev); }
void BM_AllanTotdev(benchmark::State& s) { RunOctave(s, Statistic::kTotdev); }
void BM_AllanMtotdev(benchmark::State& s) { RunOctave(s, Statistic::kMtotdev); }
void BM_AllanHtotdev(benchmark::State& s) { RunOctave(s, Statistic::kHtotdev); }
void BM_AllanTheo1(benchmark::State& s) { RunOctave(s, Statistic::kTheo1); }

// The seven O(N) statistics in one call (one fused pass for their shared stencils).
void BM_AllanSevenStatisticsFused(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const ThreadsFromArgument threads(state);
  const PhaseSeries& series = Series(n);
  std::vector<AllanRequest> requests;
  for (Statistic s : {Statistic::kAdev, Statistic::kOadev, Statistic::kMdev, Statistic::kTdev,
                      Statistic::kHdev, Statistic::kOhdev, Statistic::kTotdev})
    requests.push_back({s, AveragingFactors(TauGrid::kOctave, s, series.size())});
  series.Compute(Statistic::kMdev, std::vector<int>{1});
  std::vector<AllanPoint> all;
  for (auto _ : state) {
    auto results = series.Compute(requests);
    benchmark::DoNotOptimize(results.data());
    all.clear();
    for (auto& r : results) all.insert(all.end(), r.begin(), r.end());
  }
  SetCounters(state, n, all);
}

// Preparation: validation and prefix sums of a fresh PhaseSeries, first touch of 12 B/point.
void BM_AllanPrefixSums(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<double>& x = Angle(n);
  for (auto _ : state) {
    PhaseSeries series(x, kTau0);
    auto p = series.Compute(Statistic::kMdev, std::vector<int>{1});
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}

// The free function from scratch: validation + prefix sums + octave MDEV.
void BM_AllanMdevFromScratch(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<double>& x = Angle(n);
  const std::vector<int> m = AveragingFactors(TauGrid::kOctave, Statistic::kMdev, x.size());
  std::vector<AllanPoint> points;
  for (auto _ : state) {
    points = Mdev(x, kTau0, m);
    benchmark::DoNotOptimize(points.data());
  }
  SetCounters(state, n, points);
}

// Rate → angle with compensated summation (output first touch included).
void BM_AllanPhaseFromFrequency(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<double> rate = GyroRate(n);
  for (auto _ : state) {
    auto x = PhaseFromFrequency(rate, kTau0);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["points_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}

constexpr std::int64_t k1e6 = 1'000'000;
constexpr std::int64_t k1e8 = 100'000'000;

// The O(N) statistics at N = 1e6 (every core) and 1e8 (one core, two cores, every core).
#define GYROLAB_ALLAN_FUSED(fn)          \
  BENCHMARK(fn)                          \
      ->ArgNames({"n", "threads"})       \
      ->ArgsProduct({{k1e6}, {0}})       \
      ->ArgsProduct({{k1e8}, {1, 2, 0}}) \
      ->Unit(benchmark::kMillisecond)    \
      ->UseRealTime()
GYROLAB_ALLAN_FUSED(BM_AllanOadev);
GYROLAB_ALLAN_FUSED(BM_AllanAdev);
GYROLAB_ALLAN_FUSED(BM_AllanMdev);
GYROLAB_ALLAN_FUSED(BM_AllanTdev);
GYROLAB_ALLAN_FUSED(BM_AllanHdev);
GYROLAB_ALLAN_FUSED(BM_AllanOhdev);
GYROLAB_ALLAN_FUSED(BM_AllanTotdev);
GYROLAB_ALLAN_FUSED(BM_AllanSevenStatisticsFused);
#define GYROLAB_ALLAN_LINEAR(fn) \
  BENCHMARK(fn)->Arg(k1e6)->Arg(k1e8)->Unit(benchmark::kMillisecond)->UseRealTime()
GYROLAB_ALLAN_LINEAR(BM_AllanPrefixSums)->Iterations(3);
GYROLAB_ALLAN_LINEAR(BM_AllanMdevFromScratch)->Iterations(3);
GYROLAB_ALLAN_LINEAR(BM_AllanPhaseFromFrequency)->Iterations(3);

// The O(N·m) statistics (octave grid up to their Stable32 limit): N = 1e4 and 1e5; at 1e6 the
// largest τ alone costs ~1e11-1e12 terms.
#define GYROLAB_ALLAN_QUADRATIC(fn)           \
  BENCHMARK(fn)                               \
      ->ArgNames({"n", "threads"})            \
      ->ArgsProduct({{10'000, 100'000}, {0}}) \
      ->Unit(benchmark::kMillisecond)         \
      ->UseRealTime()
GYROLAB_ALLAN_QUADRATIC(BM_AllanMtotdev);
GYROLAB_ALLAN_QUADRATIC(BM_AllanHtotdev);
GYROLAB_ALLAN_QUADRATIC(BM_AllanTheo1);

}  // namespace
}  // namespace gyrolab::reduction::allan
