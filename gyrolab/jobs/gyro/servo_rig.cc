#include "gyrolab/jobs/gyro/servo_rig.h"

#include "gyrolab/instruments/gyro/open_loop_gyro.h"

namespace gyrolab::jobs {

lab::ServoTableParameters TunedServoTable(const instruments::FloatedGyroParameters& gyro,
                                          const earth::Site& site, double bandwidth_hz,
                                          const lab::ServoTableParameters& errors) {
  const lab::ServoTableParameters tuned = lab::ServoForGyro(
      site, gyro.AngularMomentum() / gyro.float_damping, gyro.pickoff_gradient, bandwidth_hz);
  lab::ServoTableParameters p = errors;
  p.site = site;
  p.rate_gain = tuned.rate_gain;
  p.integral_time_s = tuned.integral_time_s;
  return p;
}

lab::TestRig MountOnServoTable(const instruments::FloatedGyroParameters& gyro,
                               const lab::ServoTableParameters& table) {
  return lab::Mount(instruments::BuildOpenLoopFloatedGyro(gyro),
                    std::make_shared<lab::ServoTable>("servo_table", table), table.site, {},
                    {{"pickoff_voltage", "pickoff_voltage"}});
}

procedures::RunOptions ServoRunOptions(const sim::SimulatorOptions& simulator, std::uint64_t seed) {
  procedures::RunOptions options;
  options.simulator = simulator;
  options.seed = seed;
  options.readouts = {{"servo_table_table_angle", 0, "table_angle_rad"},
                      {"torquer_current", 0, "torquer_current"}};
  options.truth = {{"servo_table_table_rate", 0, "true_table_rate"},
                   {"case_rate", 0, "true_input_rate"},
                   {"random_drift", 0, "true_random_drift"}};
  return options;
}

}  // namespace gyrolab::jobs
