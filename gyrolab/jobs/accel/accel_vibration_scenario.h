#pragma once
// The shaker scenario of an accelerometer: [scenario] procedure = "accel-vibration", the
// vibration-induced error test (Θ = 0, ±45° dwells over a frequency list, amplitudes) and the
// cross-axis vibration test (PA and HA dwells), handbook pp. 62-63. Keys and defaults:
// docs/accelerometer/accelerometer-vibration.md; shipped file: scenarios/accel_vibration.toml.
//
//   [scenario]      name, procedure, seed
//   [site]          as every scenario
//   [accelerometer] scenario/accel_sections.h (rung must be 3: the loop dynamics rectify)
//   [test]          angles_deg (Θ from IA toward PA), frequencies_hz, amplitudes_g (peak),
//                   cross_axis (bool), settle_s, record_s (whole cycles of every frequency),
//                   sample_rate_hz (> 4 × the highest frequency), batches
//   [simulation]    step_us (default 10 µs), ...
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/procedures/catalog/accel_vibration.h"
#include "gyrolab/scenario/accel_sections.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelVibrationScenario {
  std::string name = "vibration-induced error of an inertial-grade accelerometer";
  std::string procedure = "accel-vibration";
  std::uint64_t seed = 1;
  earth::Site site;
  scenario::AccelerometerSection accelerometer;
  procedures::AccelVibrationOptions test;
  int batches = 10;
  sim::SimulatorOptions simulator;
};

// InertialAccel() at rung 3 without its Gauss-Markov bias (re-drawn per dwell rig), 40.88° N,
// the procedure defaults, 10 µs RK4 steps.
AccelVibrationScenario DefaultAccelVibrationScenario();

// Throws ConfigError "file:line:column: key: what is wrong".
AccelVibrationScenario ParseAccelVibrationScenario(const scenario::ScenarioDocument& doc);
AccelVibrationScenario ParseAccelVibrationScenario(std::string_view text,
                                                   const std::string& source);

}  // namespace gyrolab::jobs
