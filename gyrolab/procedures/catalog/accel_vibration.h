#pragma once
// Vibration-induced error and cross-axis vibration tests of an accelerometer on the shaker
// (handbook pp. 62-63). The accelerometer is mounted IA up (1 g steady input, PA north, HA
// east) on lab::Shaker through lab::Mount and held there; the shaker's sine is inclined at Θ
// from IA toward PA (an inclined mounting block: d̂ = (cos Θ, sin Θ, 0) in case axes IA, PA,
// HA) or along HA for the second cross axis. Levels, numbered 1, 2, ... (segment position):
//   1            the reference: vibration off (the zero-frequency value of the current)
//   then         for each angle Θ, each amplitude, each frequency (a dwell sequence: the
//                "slow scan" of the handbook), a sine dwell
//   then         (cross_axis) PA (Θ = 90°) and HA dwells at every frequency, first amplitude
// Each level runs on its own rig through RunVibrationTest (vibration_test.h: MoveTo, settle,
// record, times continuing). Channels: torquer_current (A), the shaker's control
// accelerometer along IA, PA, HA (table_acceleration_{ia,pa,ha}_mps2); truth apart
// (true_bias_noise). The reduction is reduction/accel/vibration_rectification.h.
#include <memory>
#include <string>
#include <vector>

#include "gyrolab/procedures/catalog/vibration.h"

namespace gyrolab::procedures {

struct AccelVibrationOptions {
  std::vector<double> angles_rad = {0.0, 0.7853981633974483, -0.7853981633974483};  // Θ
  std::vector<double> frequencies_hz = {50, 100, 200, 300, 400, 500, 700, 1000};
  std::vector<double> amplitudes_mps2 = {49.03325};  // peak, 5 g
  bool cross_axis = true;                            // PA and HA dwells at amplitudes_mps2.front()
  double settle_s = 0.02;                            // the 500 Hz loop settles in ≪ 20 ms
  // Whole cycles of every frequency (record_s · f integer) and whole sample periods.
  double record_s = 0.1;
  double sample_rate_hz = 10000.0;  // > 4 × the highest frequency
  void Validate() const;            // ParameterError naming the field
};

// The levels (reference first) in the order above; labels name Θ (or the axis), A, f.
std::vector<VibrationLevel> AccelVibrationLevels(const AccelVibrationOptions& options);

// Runs the levels on `instrument` (inputs w_ib_c, f_ib_c; output torquer_current) at `site`
// and returns the joined record (procedure "accel-vibration").
records::TestRecord RunAccelVibrationTest(const AccelVibrationOptions& options,
                                          const std::shared_ptr<const sim::System>& instrument,
                                          const earth::Site& site, RunOptions run);

}  // namespace gyrolab::procedures
