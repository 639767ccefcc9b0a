#pragma once
// The six-position servo test (handbook pp. 13-14): the gyro, uncaptured, on a servo table
// slaved to its pickoff, mounted on a rotary tilt table. In each of the six servo positions
// (records/servo_positions.h) the table drifts through a precise angle, timed `timings` times;
// the six positions form a series, and the series are repeated with the gyro off for cooling
// in between (a cold restart: a new turn-on bias).
//
// Per series: [cooling dwell, turn-on bias command], then per position: MoveTo, settle
// (servo transient, not recorded), Record the table angle for record_s. The handbook torques
// the gyro back after each timing; here the table drifts on through `timings` consecutive
// precise angles, and the reduction accounts for the small turn of the case about IA
// (docs/gyro/servo-test.md). Segment numbers are 10·series + position.
#include <vector>

#include "gyrolab/procedures/procedure.h"

namespace gyrolab::procedures {

struct ServoTestOptions {
  int series = 5;                // series of six positions (day-to-day repeatability)
  double settle_s = 30.0;        // PI servo transient after each move (closed-loop ≈ 1 Hz)
  double record_s = 2400.0;      // per position: (timings + 1) precise angles and a margin
  double sample_rate_hz = 10.0;  // table-angle readout
  double cooling_s = 60.0;       // gyro off between series (simulated as a dwell)
  // Simulation only: the change of fixed drift at each turn-on (rad/s), one per series, sent
  // to the rig input "turn_on_bias"; empty: none (a lab sheet has no such step).
  std::vector<double> turn_on_bias_rad_per_s;
  void Validate() const;
};

// The record time per position that covers `timings` + 1 precise angles `precise_angle_rad`
// at the slowest servo table rate (ω_e·min(sin|λ|, cos λ) less `drift_margin_rad_per_s`),
// plus 10 %.
double ServoTestRecordTime(double precise_angle_rad, int timings, double latitude_rad,
                           double drift_margin_rad_per_s);

Procedure SixPositionServoTest(const ServoTestOptions& options = {});

}  // namespace gyrolab::procedures
