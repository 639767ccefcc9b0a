#pragma once
// Rate-switch tests on the oscillating table (handbook p. 7; lab/oscillating_table.h):
//   segment 1  from rest, step the table to the prescribed rate: time to close
//   segment 2  step back to rest: time to open
//   segment 3  low-frequency oscillation with a peak rate below the close rate: no closing
//   segment 4  from rest, ramp the rate: rate to close
// Each segment records the table rate and the contact from before its command.
#include "gyrolab/procedures/procedure.h"

namespace gyrolab::procedures {

struct RateSwitchTestOptions {
  double prescribed_rate = 0.00698;            // rad/s (24 °/min: twice a 12 °/min switch)
  double hold_s = 2.0;                         // per step segment
  double oscillation_rate_amplitude = 0.0029;  // rad/s (10 °/min)
  double oscillation_frequency_hz = 0.2;
  double oscillation_s = 10.0;
  double ramp = 0.00175;  // rad/s² (6 °/min per s)
  double ramp_s = 5.0;
  double settle_s = 1.0;
  double sample_rate_hz = 1000.0;
  void Validate() const;
};

Procedure RateSwitchTest(const RateSwitchTestOptions& options = {});

}  // namespace gyrolab::procedures
