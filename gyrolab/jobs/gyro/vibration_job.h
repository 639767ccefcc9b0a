#pragma once
// The vibration job: the anisoelastic rotor under the shaker's static load, sine and random
// vibration (SimulateAnisoelasticTorque), and the coning float under its angular vibration
// (SimulateConingFloat); figures in °/h with the closed forms as truth:
//   static_anisoelastic_drift      eq 73 / H
//   sine_anisoelastic_drift        steady-state eq 74 (with damping) / H
//   random_anisoelastic_drift      Σ_k eq 74 over the PSD's components / H
//   rectified_drift                linear closed form −½ Re(θ̂ W_y*) (ConingRectifiedRate)
//   rectified_drift_eq77           eq 77 from the simulated Θ_peak and phase
//   anisoelastic_coefficient       S = m²(1/K_s − 1/K_i)/H, °/h/g² (derived, no truth)
// and, with [shaker_test] enabled, the gyro recorded on the shaker (vibration_shaker_test.h):
//   drift_off, drift_change_<k>, vibration_level_<k>, anisoelastic_coefficient_fit, and the
//   record (record.csv under --out) for `gyrolab reduce vibration`.
#include <optional>
#include <string>
#include <string_view>

#include "gyrolab/jobs/gyro/vibration_scenario.h"
#include "gyrolab/jobs/job_registry.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

Figures RunVibrationJob(const VibrationScenario& scenario);

JobOutput RunVibrationScenario(const scenario::ScenarioDocument& doc,
                               std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
