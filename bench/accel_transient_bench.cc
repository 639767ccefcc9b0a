// The accelerometer transient-response test (scenarios/accel_transient_response.toml's
// default): five releases off the stops through the rung-3 loop at 10 µs RK4 steps (0.26 s of
// simulated time, 26 k steps), recorded at 20 kHz, and the reduction of that record.
#include <benchmark/benchmark.h>

#include "gyrolab/jobs/accel/accel_transient_job.h"

namespace gyrolab {
namespace {

void BM_AccelTransientSimulate(benchmark::State& state) {
  const jobs::AccelTransientScenario s = jobs::DefaultAccelTransientScenario();
  std::size_t samples = 0;
  for (auto _ : state) {
    const records::TestRecord r = jobs::SimulateAccelTransient(s, false);
    samples = r.time_s.size();
    benchmark::DoNotOptimize(r.time_s.data());
  }
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_AccelTransientSimulate)->Unit(benchmark::kMillisecond);

void BM_AccelTransientReduce(benchmark::State& state) {
  const jobs::AccelTransientScenario s = jobs::DefaultAccelTransientScenario();
  const records::TestRecord r = jobs::SimulateAccelTransient(s, false);
  const auto options = jobs::TransientOptions(s);
  for (auto _ : state) {
    const auto red = reduction::accel::ReduceTransientResponse(r, options);
    benchmark::DoNotOptimize(red.response_time.value);
  }
}
BENCHMARK(BM_AccelTransientReduce)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gyrolab
