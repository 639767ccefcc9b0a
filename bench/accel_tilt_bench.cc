// The four-point tilt test on the dividing head, simulated and reduced: the procedure of
// procedures/catalog/accel_tilt.h through lab::Mount on lab::DividingHead "head", then
// reduction::ReduceFourPointTilt, on the accelerometer at rung 1 (60 s per position, 1 ms
// steps) and through the rung-3 captured pendulous loop (10 s per position, 10 µs RK4 steps:
// 4.4 M steps). Issue 5 asks for under 5 s through the rung-3 loop.
#include <memory>

#include <benchmark/benchmark.h>

#include "gyrolab/instruments/accel/captured_pendulous_accel.h"
#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/catalog/accel_tilt.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/reduction/accel/four_point_tilt.h"

namespace gyrolab {
namespace {

void BM_FourPointTilt(benchmark::State& state) {
  const int rung = static_cast<int>(state.range(0));
  lab::DividingHeadParameters head;
  head.site = earth::Site::AtDegrees(40.88);
  head.geometry.axis_n = Eigen::Vector3d(0, 1, 0);
  head.geometry.case_ia_t = Eigen::Vector3d(1, 0, 0);
  head.geometry.case_oa_t = Eigen::Vector3d(0, 1, 0);
  const lab::TestRig rig =
      lab::Mount(instruments::BuildPendulousAccel(instruments::InertialAccel(), rung, "accel"),
                 std::make_shared<lab::DividingHead>("head", head), head.site,
                 {{"torquer_current", SecondsToNs(0.1)}});
  procedures::DialTestOptions dial;
  dial.record_s = rung == 3 ? 10.0 : 60.0;
  const procedures::Procedure p = procedures::FourPointTiltTest(dial);
  procedures::RunOptions run;
  run.simulator.step_ns = rung == 3 ? 10'000 : 1'000'000;
  run.readouts = {{"torquer_current", 0, "torquer_current"}, {"head_angle", 0, "head_angle_rad"}};
  run.truth = {{"bias_noise", 0, "true_bias_noise"}};
  for (auto _ : state) {
    const auto record = procedures::Run(p, rig, run);
    auto result = reduction::ReduceFourPointTilt(record);
    benchmark::DoNotOptimize(result.scale_factor.value);
  }
}
BENCHMARK(BM_FourPointTilt)
    ->ArgName("rung")
    ->Arg(1)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace
}  // namespace gyrolab
