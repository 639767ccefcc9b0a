#pragma once
// The tumble test (IEEE Std 517 practice) on lab::TumbleTable: the captured gyro, OA along the
// table axis, is turned through whole revolutions, first increasing the table angle (CCW about
// +OA), then decreasing it (CW), and its capture current recorded against the table encoder.
//   continuous: table_rate = ±rate; settle; one Record segment per revolution
//   steps:      table_rate = 0; per step table_index = ±k·360°/n; settle; record
// Segments are numbered 1, 2, ... in order; labels say revolution/step and direction.
#include "gyrolab/procedures/procedure.h"

namespace gyrolab::procedures {

enum class TumbleMotion { kContinuous, kSteps };

struct TumbleTestOptions {
  TumbleMotion motion = TumbleMotion::kContinuous;
  double table_rate = 0.10471975511965977;  // rad/s (6 °/s: one revolution per minute)
  int revolutions = 2;                      // per direction
  bool both_directions = true;              // CCW then CW
  int steps_per_revolution = 12;            // steps mode
  double settle_s = 2.0;                    // after each direction change or step
  double step_record_s = 10.0;              // steps mode: record per step
  double sample_rate_hz = 10.0;
  // Throws ParameterError: non-positive values, a revolution that is not a whole number of
  // samples (2π/rate·sample rate), fewer than 5 steps.
  void Validate() const;
};

Procedure TumbleTest(const TumbleTestOptions& options = {});

}  // namespace gyrolab::procedures
