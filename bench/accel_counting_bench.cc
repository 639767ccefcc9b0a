// The counting-accelerometer tilt (procedure accel-counting) simulated and reduced with the
// defaults (24 dwells of 20 s + 2 s settle on the dividing head, 528 s simulated) through the
// VSA (50 µs steps for its sum servo: 10.6 M steps), the PIGA (1 ms: 0.5 M steps) and the
// pulse-rebalanced loop (one 2 kHz clock period: 1.1 M steps), reduction included
// (io::RunAccelCountingJob). Measured on the shared 2-core machine under load (CPU time, wall
// time in brackets): VSA 2.2 s (6.5 s), PIGA 0.13 s (0.39 s), pulse 0.43 s (1.3 s).
#include <string>

#include <benchmark/benchmark.h>

#include "gyrolab/jobs/accel/accel_counting_job.h"

namespace gyrolab {
namespace {

const char* const kTypes[] = {"vibrating_string", "piga", "pulse_rebalanced"};

void BM_AccelCountingTilt(benchmark::State& state) {
  const std::string type = kTypes[state.range(0)];
  const jobs::AccelCountingScenario s = jobs::ParseAccelCountingScenario(
      "[scenario]\nprocedure = \"accel-counting\"\n[accelerometer]\ntype = \"" + type + "\"\n",
      "bench");
  for (auto _ : state) {
    auto result = jobs::RunAccelCountingJob(s);
    benchmark::DoNotOptimize(result.figures);
  }
  state.SetLabel(type);
}
BENCHMARK(BM_AccelCountingTilt)->DenseRange(0, 2)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace gyrolab
