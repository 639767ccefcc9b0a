#pragma once
// Sine dwells of an accelerometer on the shaker (handbook p. 63, "Frequency Response" and
// "Capture Limits"): the accelerometer mounted on lab::Shaker with IA along the vibration
// axis (the sine direction d̂ = IA in case axes), one sine dwell per (frequency, amplitude) —
// settle, then record — one labelled segment each (positions 1, 2, ... in dwell order), run
// by procedures/catalog/vibration.h (one rig per dwell: the shaker's vibration is a
// fixture parameter). The record holds what a lab has:
//   table_acceleration_ia_mps2  the shaker's reference accelerometer along IA (input), m/s²
//   table_acceleration_sa_mps2  the same along the case's third axis (HA), m/s²
//   torquer_current             the feedback current through the readout resistor, A
//   pendulum_angle_rad          the pickoff monitor (the pendulum angle), rad
// and the truth channel true_bias_noise. Reductions: reduction/accel/frequency_response.h,
// reduction/accel/capture_limits.h.
#include <memory>
#include <string>
#include <vector>

#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/sim/system.h"

namespace gyrolab::procedures {

struct AccelSineDwell {
  double frequency_hz = 0.0;
  double amplitude = 0.0;  // peak acceleration along IA, m/s²
};

struct AccelShakerSineOptions {
  // Case IA and PA in the shaker table frame (NED): IA North, PA East, HA Down. IA and PA
  // horizontal: no 1 g offset in the current, and no gravity along PA to couple the pendulum
  // swing θ(t) into the sensed acceleration (g sin θ, eq 101's cross-axis path).
  records::GyroOrientation orientation{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)};
  std::vector<AccelSineDwell> dwells;  // in test order, ≥ 2
  double settle_s = 0.05;              // loop transient decays before recording
  double record_s = 0.1;               // a whole number of periods of every frequency
  double sample_rate_hz = 20000.0;     // > 4 × the highest frequency
  void Validate() const;               // ParameterError naming the field or dwell
};

// One dwell per frequency at `amplitude` (m/s²): the frequency-response test.
std::vector<AccelSineDwell> FrequencyResponseDwells(const std::vector<double>& frequencies_hz,
                                                    double amplitude);
// At each frequency, each amplitude of the staircase (m/s², increasing): the capture-limits
// test.
std::vector<AccelSineDwell> CaptureLimitDwells(const std::vector<double>& frequencies_hz,
                                               const std::vector<double>& amplitudes);

// Mounts `instrument` (ports of instruments/accel/captured_pendulous_accel.h) on a Shaker
// named "shaker" at `site` and runs the dwells (seed + index per dwell); the record's
// procedure is `procedure_name`. `run.readouts` and `run.truth` are replaced by the channels
// above.
records::TestRecord RunAccelShakerSineTest(const AccelShakerSineOptions& options,
                                           const std::shared_ptr<const sim::System>& instrument,
                                           const earth::Site& site, RunOptions run,
                                           const std::string& procedure_name);

}  // namespace gyrolab::procedures
