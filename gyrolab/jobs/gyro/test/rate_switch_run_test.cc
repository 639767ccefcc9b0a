// The rate-switch tests simulated end to end — the switch (instruments) on the oscillating
// table (lab), procedures::RateSwitchTest, ReduceRateSwitchTest — against the second-order
// closed forms (core/second_order.h).
#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/second_order.h"
#include "gyrolab/instruments/gyro/rate_gyro.h"
#include "gyrolab/lab/oscillating_table.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/catalog/rate_switch.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/reduction/gyro/rate_switch.h"

namespace gyrolab {
namespace {

double FirstReach(double zeta, double wn, double level) {
  double t = 0;
  while (second_order::StepResponse(zeta, wn, t) < level) t += 1e-6;
  return t;
}

TEST(RateSwitchRun, TimesToCloseAndOpenNoClosingAndRateToClose) {
  instruments::RateSwitchParameters sw = instruments::TypicalRateSwitch();
  sw.gimbal.friction_torque = 0.0;
  lab::OscillatingTableParameters table;
  table.site = earth::Site::AtDegrees(0.0);
  table.mount_ia = Eigen::Vector3d(0, 1, 0);   // IA E: no earth rate on IA at any latitude
  table.mount_oa = Eigen::Vector3d(0, 0, -1);  // OA Up: no mass-unbalance torque
  const lab::TestRig rig =
      lab::Mount(instruments::BuildRateSwitch(sw, "switch"),
                 std::make_shared<lab::OscillatingTable>("table", table), table.site);
  procedures::RunOptions run;
  run.simulator.step_ns = 50'000;
  run.readouts = {{"table_rate", 0, "table_rate_rad_per_s"}, {"contact", 0, "contact"}};
  run.truth = {{"float_angle", 0, "float_angle_rad"}};
  const procedures::RateSwitchTestOptions o;
  const auto record = procedures::Run(procedures::RateSwitchTest(o), rig, run);
  const auto res = reduction::ReduceRateSwitchTest(record);

  const double wn = sw.gimbal.NaturalFrequency(), zeta = sw.gimbal.DampingRatio();
  const double t_close = FirstReach(zeta, wn, sw.close_rate / o.prescribed_rate);
  const double t_open = FirstReach(zeta, wn, 1.0 - sw.open_rate / o.prescribed_rate);
  EXPECT_NEAR(res.prescribed_rate, o.prescribed_rate, 1e-12);
  // The contact is sampled every 0.1 ms and the record every 1 ms: within 3σ of ±√2·Δt/√12
  // plus the 0.1 ms contact sampling.
  EXPECT_NEAR(res.time_to_close.value, t_close, 3 * res.time_to_close.uncertainty + 1e-4);
  EXPECT_NEAR(res.time_to_open.value, t_open, 3 * res.time_to_open.uncertainty + 1e-4);
  EXPECT_EQ(res.oscillation_closures, 0);
  EXPECT_NEAR(res.oscillation_peak_rate, o.oscillation_rate_amplitude,
              1e-3 * o.oscillation_rate_amplitude);
  // On a ramp ρ the gimbal lags by 2ζ/ω_n: it closes when the table rate is ω_c + 2ζρ/ω_n.
  const double expected = sw.close_rate + 2 * zeta * o.ramp / wn;
  EXPECT_NEAR(res.rate_to_close.value, expected, 3 * res.rate_to_close.uncertainty + o.ramp * 1e-4);
  EXPECT_TRUE(res.quality_flags.empty());
}

TEST(RateSwitchRun, OscillationAboveTheCloseRateClosesTheContact) {
  instruments::RateSwitchParameters sw = instruments::TypicalRateSwitch();
  lab::OscillatingTableParameters table;
  table.mount_ia = Eigen::Vector3d(0, 1, 0);
  table.mount_oa = Eigen::Vector3d(0, 0, -1);
  const lab::TestRig rig =
      lab::Mount(instruments::BuildRateSwitch(sw, "switch"),
                 std::make_shared<lab::OscillatingTable>("table", table), table.site);
  procedures::RunOptions run;
  run.simulator.step_ns = 50'000;
  run.readouts = {{"table_rate", 0, "table_rate_rad_per_s"}, {"contact", 0, "contact"}};
  run.truth = {};
  procedures::RateSwitchTestOptions o;
  o.oscillation_rate_amplitude = 2.0 * sw.close_rate;
  const auto res =
      reduction::ReduceRateSwitchTest(procedures::Run(procedures::RateSwitchTest(o), rig, run));
  // Closes in both senses, twice per cycle over 2 cycles, the first at the start (the
  // oscillation starts at its peak rate).
  EXPECT_GE(res.oscillation_closures, 4);
  ASSERT_FALSE(res.quality_flags.empty());
}

}  // namespace
}  // namespace gyrolab
