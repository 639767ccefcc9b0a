// Wall time of the shipped servo-table jobs: the six-position servo test (5 series × 6
// positions, rung-2 float on the PI servo table, RK4 at 1 ms) and the torquer-linearity
// ladder (11 levels), each simulated and reduced.
#include <benchmark/benchmark.h>

#include "gyrolab/jobs/gyro/servo_test_job.h"
#include "gyrolab/jobs/gyro/torquer_linearity_job.h"

namespace gyrolab {
namespace {

void BM_ServoTestJob(benchmark::State& state) {
  const auto scenario = jobs::DefaultServoTestScenario();
  for (auto _ : state) {
    auto result = jobs::RunServoTestJob(scenario);
    benchmark::DoNotOptimize(result.figures.data());
  }
}
BENCHMARK(BM_ServoTestJob)->Unit(benchmark::kSecond)->Iterations(2);

void BM_TorquerLinearityJob(benchmark::State& state) {
  const auto scenario = jobs::DefaultTorquerLinearityScenario();
  for (auto _ : state) {
    auto result = jobs::RunTorquerLinearityJob(scenario);
    benchmark::DoNotOptimize(result.figures.data());
  }
}
BENCHMARK(BM_TorquerLinearityJob)->Unit(benchmark::kSecond)->Iterations(2);

}  // namespace
}  // namespace gyrolab
