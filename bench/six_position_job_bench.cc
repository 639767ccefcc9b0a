// Wall time of the main job — the acceptance test of one gyro (six-position rate test, tumble
// test, rate-table tests through the rung-3 loop, three 8-h drift runs on rung 1) — and of its
// six-position rate test alone (6 × 302 s at 100 µs RK4 steps, reduced).
#include <benchmark/benchmark.h>

#include "gyrolab/jobs/acceptance/acceptance_job.h"
#include "gyrolab/jobs/gyro/six_position_job.h"

namespace gyrolab {
namespace {

void BM_MainJobSixPositionRateTest(benchmark::State& state) {
  const auto scenario = jobs::DefaultSixPositionScenario();
  for (auto _ : state) {
    auto result = jobs::RunSixPositionJob(scenario);
    benchmark::DoNotOptimize(result.figures.data());
  }
}
BENCHMARK(BM_MainJobSixPositionRateTest)->Unit(benchmark::kSecond)->Iterations(3);

void BM_MainJobAcceptance(benchmark::State& state) {
  const auto scenario = jobs::DefaultAcceptanceScenario();
  for (auto _ : state) {
    auto result = jobs::RunAcceptance(scenario);
    benchmark::DoNotOptimize(result.figures.data());
  }
}
BENCHMARK(BM_MainJobAcceptance)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace gyrolab
