// The 10-minute sled run (scenarios/accel_sled.toml's default): 600 s through the
// pulse-rebalanced accelerometer's 2 kHz loop on the sled (1.2 M clock events), telemetry at
// 100 Hz — the limit is 5 s — and the sled-test reduction of that record.
#include <benchmark/benchmark.h>

#include "gyrolab/jobs/accel/accel_sled_job.h"

namespace gyrolab {
namespace {

void BM_SledRunSimulate10min(benchmark::State& state) {
  const jobs::AccelSledScenario s = jobs::DefaultAccelSledScenario();
  long steps = 0;
  for (auto _ : state) {
    const reduction::SledRecord r = jobs::SimulateSledRun(s, &steps);
    benchmark::DoNotOptimize(r.telemetry_velocity.data());
  }
  state.counters["rk4_steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_SledRunSimulate10min)->Unit(benchmark::kMillisecond);

void BM_SledReduction10min(benchmark::State& state) {
  const jobs::AccelSledScenario s = jobs::DefaultAccelSledScenario();
  const reduction::SledRecord r = jobs::SimulateSledRun(s);
  reduction::SledReductionOptions o;
  o.timing_error_s = s.vms.timing_error_s;
  for (auto _ : state) {
    const reduction::SledReduction red = reduction::ReduceSledTest(r, o);
    benchmark::DoNotOptimize(red.bias.value);
  }
}
BENCHMARK(BM_SledReduction10min)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gyrolab
