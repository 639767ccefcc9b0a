#pragma once
// The open-loop (servo-table) rig shared by the servo test and the torquer-linearity test:
// the uncaptured floated gyro (instruments/gyro/open_loop_gyro.h) on a lab::ServoTable slaved
// to its pickoff (FixtureFeedback pickoff_voltage → pickoff_voltage), and the probes the
// procedures record: the encoder angle as "table_angle_rad", the supply current as
// "torquer_current"; truth: the table rate, the case rate about IA and the random drift.
#include <vector>

#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/lab/servo_table.h"
#include "gyrolab/procedures/run.h"

namespace gyrolab::jobs {

// The servo table of the scenarios: a PI servo tuned to the gyro (lab::ServoForGyro) at
// `bandwidth_hz`, with the table's own errors from `errors` (rate gain and integral time
// are taken from the tuning).
lab::ServoTableParameters TunedServoTable(const instruments::FloatedGyroParameters& gyro,
                                          const earth::Site& site, double bandwidth_hz,
                                          const lab::ServoTableParameters& errors);

lab::TestRig MountOnServoTable(const instruments::FloatedGyroParameters& gyro,
                               const lab::ServoTableParameters& table);

// Readouts table_angle_rad and torquer_current; truth true_table_rate, true_input_rate,
// true_random_drift.
procedures::RunOptions ServoRunOptions(const sim::SimulatorOptions& simulator, std::uint64_t seed);

}  // namespace gyrolab::jobs
