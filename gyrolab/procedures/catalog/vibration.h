#pragma once
// Vibration test on the shaker (handbook pp. 33-35): the gyro is mounted on lab::Shaker
// through lab::Mount in one orientation and its torquer current is recorded with the
// vibration off (the reference) and at each vibration level (sine at several frequencies and
// amplitudes, random from a PSD), one segment per level, numbered 1, 2, ... in level order.
// The shaker's vibration is a parameter of the fixture (not a command input), so each level
// runs the same one-level procedure (MoveTo, Dwell, Record) on its own rig; RunVibrationTest
// joins the records, times continuing from level to level. The shaker's control
// accelerometer a_vib is recorded along IA and SA (channels table_acceleration_ia_mps2,
// table_acceleration_sa_mps2), so a lab file carries its own vibration level ⟨a_i a_s⟩.
// The reduction is reduction/gyro/vibration_drift.h.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gyrolab/lab/rig.h"  // earth::Site through the lab layer
#include "gyrolab/lab/vibration_profile.h"
#include "gyrolab/procedures/procedure.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/sim/system.h"

namespace gyrolab::procedures {

struct VibrationLevel {
  std::string label;                        // e.g. "sine 5 g at 100 Hz"
  lab::VibrationProfileParameters profile;  // all parts zero: vibration off
};

struct VibrationTestOptions {
  records::GyroOrientation orientation;  // IA, OA in the shaker table frame (NED)
  std::vector<VibrationLevel> levels;    // ≥ 2; the reduction's reference is level 1 (off)
  double settle_s = 0.2;
  // A whole number of periods of every sine and of the random part's 2/Δf, so that the
  // sampled means of the rectified products are exact.
  double record_s = 1.0;
  double sample_rate_hz = 5000.0;  // > 4 × the highest vibration frequency (no aliasing of 2f)
  void Validate() const;           // ParameterError naming the field or level
};

// The procedure of level `index` (0-based): MoveTo, Dwell, Record as position index + 1.
Procedure VibrationLevelProcedure(const VibrationTestOptions& options, std::size_t index);

// Mounts `instrument` (inputs w_ib_c, f_ib_c) on a Shaker named "shaker" at `site` for each
// level, runs VibrationLevelProcedure with `run` (seed + index per level: independent noise),
// adds the control-accelerometer readouts and joins the records (procedure "vibration").
records::TestRecord RunVibrationTest(const VibrationTestOptions& options,
                                     const std::shared_ptr<const sim::System>& instrument,
                                     const earth::Site& site, RunOptions run);

}  // namespace gyrolab::procedures
