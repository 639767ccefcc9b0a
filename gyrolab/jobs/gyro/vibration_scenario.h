#pragma once
// The vibration scenario ([scenario] procedure = "vibration"): a gyro whose rotor sits on
// anisoelastic bearings ([bearings]) on a shaker ([vibration]: sine at an inclined angle,
// random from a PSD table, angular vibration for coning). The job simulates the anisoelastic
// rotor (static, sine, random) and the coning float and reports the drifts with the closed
// forms (eq 73, eq 74, eq 77) as truth. Keys in docs/gyro/error-mechanisms.md and
// scenarios/vibration.toml.
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/instruments/gyro/error_mechanisms.h"
#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/jobs/gyro/vibration_shaker_run.h"
#include "gyrolab/lab/vibration_profile.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct VibrationScenario {
  std::string name = "anisoelastic and rectified drift on a shaker";
  std::uint64_t seed = 1;
  instruments::FloatedGyroParameters gyro;
  instruments::AnisoelasticSuspension bearings;
  double static_load = 9.80665;            // m/s², static check of eq 73 at `angle`
  double angle = 0.7853981633974483;       // load direction from SA toward IA, rad
  lab::VibrationProfileParameters sine;    // linear sine part
  lab::VibrationProfileParameters random;  // PSD part
  lab::VibrationProfileParameters coning;  // angular part
  int average_periods = 20;
  ShakerTestSettings shaker_test;  // [shaker_test]: the gyro recorded on the shaker
};

VibrationScenario DefaultVibrationScenario();
VibrationScenario ParseVibrationScenario(const scenario::ScenarioDocument& doc);
VibrationScenario ParseVibrationScenario(std::string_view text, const std::string& source);

}  // namespace gyrolab::jobs
