// Wall time of the four-point tilt test on the dividing head, simulated and reduced: the
// procedure of procedures/catalog/accel_tilt.h (4 positions, 1 s settle + 60 s record at
// 10 Hz, 1 ms steps) through lab::Mount on lab::DividingHead "head", then
// reduction::ReduceFourPointTilt. The instrument is a stand-in eq-101 block (linear terms,
// static): the rung-1/rung-3 accelerometer of branch accel-instruments is not merged here,
// so this measures the fixture, simulator, meter and reduction cost, not the capture loop's.
// Issue 5 asks for under 5 s through the rung-3 loop.
#include <memory>

#include <benchmark/benchmark.h>

#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/catalog/accel_tilt.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/reduction/accel/four_point_tilt.h"
#include "gyrolab/sim/block.h"

namespace gyrolab {
namespace {

class StandInAccelerometer final : public sim::Block {
 public:
  explicit StandInAccelerometer(double g) : Block("accel"), g_(g) {
    DeclareInputPort("w_ib_c", 3);
    DeclareInputPort("f_ib_c", 3);
    DeclareTimeInvariantOutputs();
    DeclareOutputPort("torquer_current");
  }
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override {
    const auto f = c.input(1);
    out.scalar(0) = 1.5e-3 * (6e-5 + (f[0] + 4e-4 * f[1] - 3e-5 * f[2]) / g_);
  }

 private:
  double g_;
};

void BM_FourPointTiltStandInRung1(benchmark::State& state) {
  lab::DividingHeadParameters head;
  head.site = earth::Site::AtDegrees(40.88);
  head.geometry.axis_n = Eigen::Vector3d(0, 1, 0);
  head.geometry.case_ia_t = Eigen::Vector3d(1, 0, 0);
  head.geometry.case_oa_t = Eigen::Vector3d(0, 1, 0);
  const lab::TestRig rig =
      lab::Mount(std::make_shared<StandInAccelerometer>(head.site.LocalGravity()),
                 std::make_shared<lab::DividingHead>("head", head), head.site,
                 {{"torquer_current", SecondsToNs(0.1)}});
  const procedures::Procedure p = procedures::FourPointTiltTest();
  procedures::RunOptions run;
  run.simulator.step_ns = 1'000'000;
  run.readouts = {{"torquer_current", 0, "torquer_current"}, {"head_angle", 0, "head_angle_rad"}};
  run.truth = {};
  for (auto _ : state) {
    const auto record = procedures::Run(p, rig, run);
    auto result = reduction::ReduceFourPointTilt(record);
    benchmark::DoNotOptimize(result.scale_factor.value);
  }
}
BENCHMARK(BM_FourPointTiltStandInRung1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace gyrolab
