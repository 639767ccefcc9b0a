// Drift runs through the rung-1 model: one 8-hour run at 100 Hz (2.88 M samples of torquer
// current with ARW, Gauss-Markov drift and a turn-on bias) — the limit is 1 s — and
// the same run with its reduction (one-minute readings, handbook statistics, Allan noise fit).
#include <benchmark/benchmark.h>

#include "gyrolab/jobs/gyro/drift_run_job.h"

namespace gyrolab {
namespace {

jobs::DriftRunScenario OneEightHourRun() {
  jobs::DriftRunScenario s = jobs::DefaultDriftRunScenario();
  s.runs = 1;
  s.run_s = 8 * 3600.0;
  s.sample_rate_hz = 100.0;
  return s;
}

void BM_DriftRunSimulate8h100Hz(benchmark::State& state) {
  const jobs::DriftRunScenario s = OneEightHourRun();
  std::vector<double> bias;
  std::size_t samples = 0;
  for (auto _ : state) {
    const records::TestRecord r = jobs::SimulateDriftRuns(s, bias);
    samples += r.time_s.size();
    benchmark::DoNotOptimize(r.readouts.front().values.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(samples));
}
BENCHMARK(BM_DriftRunSimulate8h100Hz)->Unit(benchmark::kMillisecond);

void BM_DriftRunSimulateAndReduce8h100Hz(benchmark::State& state) {
  const jobs::DriftRunScenario s = OneEightHourRun();
  for (auto _ : state) {
    const jobs::DriftRunJobResult r = jobs::RunDriftRunJob(s);
    benchmark::DoNotOptimize(r.figures.data());
  }
}
BENCHMARK(BM_DriftRunSimulateAndReduce8h100Hz)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gyrolab
