// Wall time of the rate-table job: the default scenario (75 rate steps × 11 s through the
// rung-3 capture loop on the rate table at 100 µs RK4 steps: 8.25 million steps) simulated and
// reduced, and the reduction alone on its record. Counters: simulated_s_per_s (recorded
// seconds of the test per second of wall time), samples_per_s (reduction throughput).
#include <benchmark/benchmark.h>

#include "gyrolab/jobs/gyro/rate_table_job.h"

namespace gyrolab {
namespace {

void BM_RateTableJob(benchmark::State& state) {
  const auto scenario = jobs::DefaultRateTableScenario();
  std::size_t samples = 0;
  for (auto _ : state) {
    auto result = jobs::RunRateTableJob(scenario);
    samples = result.record.time_s.size();
    benchmark::DoNotOptimize(result.figures.data());
  }
  const double recorded_s = static_cast<double>(samples) / scenario.procedure.sample_rate_hz;
  state.counters["simulated_s_per_s"] =
      benchmark::Counter(recorded_s, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RateTableJob)->Unit(benchmark::kSecond)->Iterations(2);

void BM_RateTableReduction(benchmark::State& state) {
  const auto result = jobs::RunRateTableJob(jobs::DefaultRateTableScenario());
  for (auto _ : state) {
    auto r = reduction::ReduceRateTableTest(result.record);
    benchmark::DoNotOptimize(r.K.value);
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(result.record.time_s.size()),
                         benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RateTableReduction)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gyrolab
