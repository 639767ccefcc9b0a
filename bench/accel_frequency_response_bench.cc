// The accelerometer frequency-response test on the shaker through the rung-3 captured loop
// (procedures/catalog/accel_frequency_response.h, reduction/accel/frequency_response.h): the
// shipped scenario's 14 frequencies, 20 Hz to 2 kHz, 0.15 s each at 10 µs RK4 steps (210 k
// steps), simulated and reduced.
#include <benchmark/benchmark.h>

#include "gyrolab/jobs/accel/accel_frequency_response_job.h"
#include "gyrolab/reduction/accel/frequency_response.h"

namespace gyrolab {
namespace {

void BM_AccelFrequencyResponse(benchmark::State& state) {
  jobs::AccelShakerScenario s =
      jobs::DefaultAccelShakerScenario(jobs::kAccelFrequencyResponseProcedure);
  s.frequencies_hz = {20, 50, 100, 200, 300, 400, 450, 500, 600, 700, 800, 1000, 1500, 2000};
  s.test.dwells = procedures::FrequencyResponseDwells(s.frequencies_hz, s.amplitude);
  for (auto _ : state) {
    const records::TestRecord record = jobs::SimulateAccelShakerTest(s);
    auto r = reduction::accel::ReduceAccelFrequencyResponse(record);
    benchmark::DoNotOptimize(r.natural_frequency.value);
  }
}
BENCHMARK(BM_AccelFrequencyResponse)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
}  // namespace gyrolab
