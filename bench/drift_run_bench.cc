// Drift runs through the rung-1 model: one 8-hour run at 100 Hz (2.88 M samples of torquer
// current with ARW, Gauss-Markov drift and a turn-on bias) — the limit is 1 s — and
// the same run with its reduction (one-minute readings, handbook statistics, Allan noise fit).
#include <benchmark/benchmark.h>

#include "gyrolab/io/drift_run_job.h"

namespace gyrolab {
namespace {

io::DriftRunScenario OneEightHourRun() {
  io::DriftRunScenario s = io::DefaultDriftRunScenario();
  s.runs = 1;
  s.run_s = 8 * 3600.0;
  s.sample_rate_hz = 100.0;
  return s;
}

void BM_DriftRunSimulate8h100Hz(benchmark::State& state) {
  const io::DriftRunScenario s = OneEightHourRun();
  std::vector<double> bias;
  std::size_t samples = 0;
  for (auto _ : state) {
    const records::TestRecord r = io::SimulateDriftRuns(s, bias);
    samples += r.time_s.size();
    benchmark::DoNotOptimize(r.readouts.front().values.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(samples));
}
BENCHMARK(BM_DriftRunSimulate8h100Hz)->Unit(benchmark::kMillisecond);

void BM_DriftRunSimulateAndReduce8h100Hz(benchmark::State& state) {
  const io::DriftRunScenario s = OneEightHourRun();
  for (auto _ : state) {
    const io::DriftRunJobResult r = io::RunDriftRunJob(s);
    benchmark::DoNotOptimize(r.figures.data());
  }
}
BENCHMARK(BM_DriftRunSimulateAndReduce8h100Hz)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gyrolab
