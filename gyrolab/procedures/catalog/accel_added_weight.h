#pragma once
// The accelerometer added-weight high-g test (handbook p. 61) on lab::AddedWeightRig: at each
// dial angle α (tilt about HA) the pendulum carries weights multiplying its pendulosity by
// n = 1, n_2, ... (an input of n·g sin α along IA), each position settled and recorded as
// one segment numbered 1, 2, ...:
//   per (α, n): dial_angle = α; load_factor = n; settle; record
// The rig's readouts (angle → head_angle_rad, load_factor) are recorded with the current.
#include <vector>

#include "gyrolab/core/constants.h"
#include "gyrolab/procedures/procedure.h"

namespace gyrolab::procedures {

struct AccelAddedWeightOptions {
  std::vector<double> load_factors{1, 2, 3, 4, 6, 8};         // n ≥ 1 (at least one)
  std::vector<double> dial_angles_rad{kPi / 2, 3 * kPi / 2};  // IA up, down
  double settle_s = 1.0;
  double record_s = 10.0;
  double sample_rate_hz = 10.0;
  void Validate() const;
};

Procedure AccelAddedWeightTest(const AccelAddedWeightOptions& options = {});

}  // namespace gyrolab::procedures
