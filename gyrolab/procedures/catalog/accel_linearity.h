#pragma once
// The accelerometer multi-point tilt (linearity) test on lab::DividingHead (handbook pp. 56,
// 60): the head, axis along the case HA (lab::HingeAxisTiltGeometry()), is set to each dial
// angle in turn, allowed to settle and the force-coil current recorded. One segment per angle,
// numbered 1, 2, ... in order; the head's angle readout (head_angle) is recorded with it.
//   per angle k: dial_angle = α_k; settle; record
#include <string>
#include <vector>

#include "gyrolab/procedures/procedure.h"

namespace gyrolab::procedures {

struct AccelLinearityOptions {
  std::vector<double> angles_rad;  // default (empty): every 15° from 0 to 345°
  double settle_s = 2.0;
  double record_s = 10.0;
  double sample_rate_hz = 10.0;
  // Throws ParameterError: non-positive durations, a record that is not a whole number of
  // samples, non-finite or duplicated angles (modulo 360°).
  void Validate() const;
  std::vector<double> Angles() const;  // angles_rad or the default set
};

Procedure AccelLinearityTest(const AccelLinearityOptions& options = {});

// Throws ParameterError naming `where`: non-positive times, a record that is not a whole
// number of samples (shared by the accelerometer procedures).
void ValidateAccelTiming(const std::string& where, double settle_s, double record_s,
                         double sample_rate_hz);

}  // namespace gyrolab::procedures
