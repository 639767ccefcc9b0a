#pragma once
// The [accelerometer] section of the counting-accelerometer job (procedure "accel-counting",
// jobs/accel/accel_counting_job.h): `type` selects the mechanism
// (instruments/accel/counting_accel.h), `preset = "typical"` its preset, then its own keys in
// engineering units. Strict like scenario/accel_sections.h: unknown keys, keys of another type and
// values out of range are a ConfigError "file:line:column: accelerometer.key: what is wrong". Keys
// (docs in docs/accelerometer/accelerometer-counting-tests.md, "Scenario keys"):
//
//   type = "vibrating_string" | "piga" | "pulse_rebalanced"  (required; "pendulous" is the
//          other accelerometer jobs' type), preset = "typical", name
//   all types:        velocity_random_walk_ug_per_sqrt_hz, noise_period_ms (noise on IA)
//   vibrating_string: proof_mass_g, string_mass_per_length_g_per_m, string_length_mm,
//                     rest_frequency_hz, sum_servo_bandwidth_hz (0: no servo)
//   piga:             pendulosity_g_cm, angular_momentum_g_cm2_per_s, float_damping_dyne_cm_s,
//                     gimbal_inertia_g_cm2, gimbal_servo_bandwidth_hz, gimbal_damping_ratio,
//                     encoder_counts_per_rev
//   pulse_rebalanced: gating = "binary" | "ternary", clock_hz, pulse_weight_cm_per_s,
//                     pulse_current_mA, deadband_cm_per_s, bias_ug, scale_factor_error_ppm,
//                     k2_ug_per_g2, k3_ug_per_g3
#include "gyrolab/instruments/accel/counting_accel.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::scenario {

// Reads [accelerometer] into `p` (the table is required) and validates it.
void ReadCountingAccelerometer(TomlTableReader t, instruments::CountingAccelParameters& p);

}  // namespace gyrolab::scenario
