#include "gyrolab/io/servo_test_job.h"

#include <chrono>
#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/units.h"

namespace gyrolab::io {
namespace {

namespace u = gyrolab::units;

ServoTestScenario Short(bool noise) {
  ServoTestScenario s = DefaultServoTestScenario();
  s.procedure.series = noise ? 3 : 1;
  s.procedure.settle_s = 20.0;
  s.procedure.cooling_s = 1.0;
  s.reduction.precise_angle_rad = (0.005 * u::deg).si();
  if (!noise) {
    s.gyro.angle_random_walk = 0;
    s.gyro.markov_sigma = 0;
    s.turn_on_bias_sigma = 0;
    s.simulator.step_ns = 2'000'000;
  }
  return s;
}

TEST(ServoTestJob, RecoversMassUnbalanceAndRestraintExactlyWithNoiseOff) {
  const auto t0 = std::chrono::steady_clock::now();
  const ServoTestJobResult r = RunServoTestJob(Short(false));
  std::printf("noise-off servo job: %.2f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  ASSERT_EQ(r.record.segments.size(), 6u);
  for (const Figure& f : r.figures) {
    if (!f.truth) continue;
    EXPECT_NEAR(f.value, *f.truth, 2e-5) << f.name;
  }
  std::printf("%s", r.reduction.Report().c_str());
}

}  // namespace
}  // namespace gyrolab::io
