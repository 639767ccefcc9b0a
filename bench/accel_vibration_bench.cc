// The accelerometer vibration test on the shaker, simulated and reduced
// (jobs/accel/accel_vibration_job.h): the default scenario (scenarios/accel_vibration.toml: 41
// dwells of 0.12 s, Θ = 0, ±45° and the PA, HA cross-axis dwells at 8 frequencies, rung-3 loop at
// 10 µs RK4 steps: 0.49 M steps) and one dwell sequence of 8 frequencies at Θ = 45°.
#include <benchmark/benchmark.h>

#include "gyrolab/jobs/accel/accel_vibration_job.h"

namespace gyrolab {
namespace {

void BM_AccelVibrationJob(benchmark::State& state) {
  jobs::AccelVibrationScenario s = jobs::DefaultAccelVibrationScenario();
  if (state.range(0) == 1) {
    s.test.angles_rad = {0.7853981633974483};
    s.test.cross_axis = false;
  }
  for (auto _ : state) {
    const jobs::AccelVibrationJobResult r = jobs::RunAccelVibrationJob(s);
    benchmark::DoNotOptimize(r.figures.size());
  }
}
BENCHMARK(BM_AccelVibrationJob)
    ->ArgName("one_angle")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace
}  // namespace gyrolab
