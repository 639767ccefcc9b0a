// The accelerometer instruments' hot paths: the rung-1 static capture (one safeguarded Newton
// solve per reading) and RK4 steps of the rung-3 captured pendulous loop (500 Hz, 10 µs steps).
#include <cmath>

#include <benchmark/benchmark.h>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/instruments/accel/captured_pendulous_accel.h"
#include "gyrolab/instruments/accel/model_equation_accel.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab {
namespace {

// Rung-1 force-coil currents over a sweep of tilt angles (every error of the preset on).
void BM_AccelStaticCapture(benchmark::State& state) {
  const auto p = instruments::InertialAccel();
  int k = 0;
  for (auto _ : state) {
    const double a = 0.001 * (k++ % 6283);
    benchmark::DoNotOptimize(
        instruments::ForceCoilCurrent(p, 9.8 * Eigen::Vector3d(std::sin(a), std::cos(a), 0.1)));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AccelStaticCapture);

// RK4 steps of 10 µs through the captured loop (pendulum, pickoff, amplifier, current limit,
// force coil, bias noise held at 1 ms): 0.1 s of simulated time per iteration.
void BM_CapturedPendulousAccelRk4Steps(benchmark::State& state) {
  sim::DiagramBuilder b("bench");
  b.Add(instruments::BuildCapturedPendulousAccel(instruments::InertialAccel(), "accel"));
  b.Add(std::make_shared<blocks::Constant>("rate", Eigen::Vector3d::Zero()));
  b.Add(std::make_shared<blocks::Constant>("force", Eigen::Vector3d(6.0, 7.7, 0.0)));
  b.Connect("rate", "y", "accel", "w_ib_c");
  b.Connect("force", "y", "accel", "f_ib_c");
  sim::Simulator sim(b.Build(), {.step_ns = 10'000}, 1);
  TimeNs t = 0;
  for (auto _ : state) {
    t += 100'000'000;
    sim.AdvanceTo(t);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(sim.steps_taken()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CapturedPendulousAccelRk4Steps)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gyrolab
