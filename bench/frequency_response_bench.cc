// The rate gyro's frequency-response test: the simulation (12 frequencies, 2-100 Hz,
// ≈ 19 s of table motion at 50 µs RK4 steps, logged at 2 kHz) and the reduction alone.
#include <benchmark/benchmark.h>

#include "gyrolab/jobs/gyro/dynamic_test_job.h"

namespace gyrolab {
namespace {

void BM_FrequencyResponseJob(benchmark::State& state) {
  const auto scenario = jobs::DefaultDynamicTestScenario("frequency-response");
  for (auto _ : state) {
    auto result = jobs::RunFrequencyResponseJob(scenario);
    benchmark::DoNotOptimize(result.figures.data());
  }
}
BENCHMARK(BM_FrequencyResponseJob)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_FrequencyResponseReduction(benchmark::State& state) {
  const auto record =
      jobs::RunFrequencyResponseJob(jobs::DefaultDynamicTestScenario("frequency-response")).record;
  for (auto _ : state) {
    auto result = reduction::ReduceFrequencyResponse(record);
    benchmark::DoNotOptimize(result.points.data());
  }
}
BENCHMARK(BM_FrequencyResponseReduction)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gyrolab
