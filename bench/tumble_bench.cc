// Wall time of the tumble test through the rung-3 capture loop: the default scenario (polar,
// then equatorial; 2 CCW + 2 CW revolutions of 60 s each at 200 µs RK4 steps) simulated and
// reduced. Issue 4 asks for under 10 s.
#include <benchmark/benchmark.h>

#include "gyrolab/jobs/gyro/tumble_job.h"

namespace gyrolab {
namespace {

void BM_TumbleTestRung3BothAxes(benchmark::State& state) {
  const auto scenario = jobs::DefaultTumbleScenario();
  for (auto _ : state) {
    auto runs = jobs::RunTumbleJob(scenario);
    benchmark::DoNotOptimize(runs.data());
  }
}
BENCHMARK(BM_TumbleTestRung3BothAxes)->Unit(benchmark::kSecond)->Iterations(2);

}  // namespace
}  // namespace gyrolab
