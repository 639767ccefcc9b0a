#pragma once
// The [accelerometer] scenario section (issue 5): a force-balance pendulous accelerometer
// (instruments/accel/accel_parameters.h) from a preset plus any parameter in engineering
// units, and the fidelity rung to simulate it at. Strict like scenario/sections.h: an
// unknown key or a value out of range is a ConfigError "file:line:column: accelerometer.key:
// what is wrong". Keys (all optional; docs/reference/models/accelerometer.md):
//
//   preset = "inertial" | "vertical-reference"     (default "inertial": InertialAccel())
//   type = "pendulous" (the only type here; the counting types: accel_counting_sections.h)
//   name, rung = 1 | 3
//   pendulum:   pendulous_mass_g, pendulum_length_cm, pendulum_inertia_g_cm2,
//               hinge_spring_dyne_cm_per_rad, damping_dyne_cm_s, stop_angle_deg
//   loop:       pickoff_gradient_V_per_rad, pickoff_null_offset_mV, amplifier_gain_A_per_V,
//               lead_time_1_ms, lead_time_2_ms, lag_time_1_ms, lag_time_2_ms (T1..T4, eq 88),
//               saturation_voltage_V, current_limit_mA
//   force coil: torquer_scale_factor_dyne_cm_per_mA, coil_resistance_ohm,
//               demagnetizing_ppm_per_mA | bias_discrepancy_ug (sets ε: B1 − B2 = −ε S g²)
//   eq 101:     bias_ug, scale_factor_error_ppm, k2_ug_per_g2, k3_ug_per_g3, m0_ug_per_g,
//               m1_ug_per_g2, n0_ug_per_g, n1_ug_per_g2, axis_error_arcsec,
//               hinge_axis_error_mrad, threshold_ug
//   structure:  compliance_anisotropy_um_per_N (C1 − C2, anisoelastic torque; rung 3)
//   operating:  reference_temperature_K, temperature_K, bias_tc_ug_per_K,
//               scale_factor_tc_ppm_per_K, magnet_ageing_ppm_per_year, age_days
//   noise:      velocity_random_walk_ug_per_sqrt_hz, markov_sigma_ug,
//               markov_correlation_time_s, noise_period_ms
//   turn-on:    turn_on_bias_sigma_ug, turn_on_scale_factor_sigma_ppm (σ of the bias and
//               scale-factor error drawn once per cold start, accel_turn_on.h)
//   derived:    scale_factor_mA_per_g (rescales K_T by S_old/S_new and A inversely: the loop
//               dynamics stay, S becomes the value given), applied after every other key.
#include "gyrolab/instruments/accel/accel_parameters.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::scenario {

struct AccelerometerSection {
  instruments::PendulousAccelParameters parameters = instruments::InertialAccel();
  int rung = 1;  // 1: model equation (BuildModelEquationAccel), 3: captured pendulous loop
};

// Reads [accelerometer] into `section` (unchanged when the table is absent) and validates it.
void ReadAccelerometer(TomlTableReader t, AccelerometerSection& section);

}  // namespace gyrolab::scenario
