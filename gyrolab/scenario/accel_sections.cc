#include "gyrolab/scenario/accel_sections.h"

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::scenario {
namespace u = gyrolab::units;

void ReadAccelerometer(TomlTableReader t, AccelerometerSection& section) {
  if (!t.present()) return;
  // The mechanism: these keys describe the pendulous one; the counting types have their own
  // job (accel_counting_sections.h).
  if (auto type = t.String("type"); type && *type != "pendulous") {
    t.Fail("type", "'" + *type +
                       "' is not run by this procedure: it takes type = \"pendulous\" (the "
                       "default); vibrating_string, piga and pulse_rebalanced are run by "
                       "procedure \"accel-counting\"");
  }
  instruments::PendulousAccelParameters& a = section.parameters;
  if (auto preset = t.String("preset")) {
    if (*preset == "inertial") {
      a = instruments::InertialAccel();
    } else if (*preset == "vertical-reference") {
      a = instruments::VerticalReferenceAccel();
    } else {
      t.Fail("preset", "unknown preset '" + *preset + "' (known: inertial, vertical-reference)");
    }
  }
  if (auto v = t.String("name", a.name)) a.name = *v;
  if (auto v = t.Integer("rung", section.rung)) {
    if (*v != 1 && *v != 3) {
      t.Fail("rung", "must be 1 (model equation) or 3 (captured pendulous loop)");
    }
    section.rung = static_cast<int>(*v);
  }
  // Pendulum.
  ReadSi(t, "pendulous_mass_g", u::gram, a.pendulous_mass, Rule::kPositive);
  ReadSi(t, "pendulum_length_cm", u::cm, a.pendulum_length, Rule::kPositive);
  ReadSi(t, "pendulum_inertia_g_cm2", u::g_cm2, a.pendulum_inertia, Rule::kPositive);
  ReadSi(t, "hinge_spring_dyne_cm_per_rad", u::dyne_cm_per_rad, a.hinge_spring, Rule::kNonNegative);
  ReadSi(t, "damping_dyne_cm_s", u::dyne_cm_s, a.damping, Rule::kNonNegative);
  ReadSi(t, "stop_angle_deg", u::deg, a.stop_angle, Rule::kPositive);
  // Pickoff and capture amplifier (eq 88).
  ReadSi(t, "pickoff_gradient_V_per_rad", u::V_per_rad, a.pickoff_gradient, Rule::kPositive);
  ReadSi(t, "pickoff_null_offset_mV", u::mV, a.pickoff_null_offset);
  ReadSi(t, "amplifier_gain_A_per_V", u::A / u::V, a.amplifier_gain, Rule::kPositive);
  ReadSi(t, "lead_time_1_ms", u::ms, a.lead_time_1, Rule::kNonNegative);
  ReadSi(t, "lead_time_2_ms", u::ms, a.lead_time_2, Rule::kNonNegative);
  ReadSi(t, "lag_time_1_ms", u::ms, a.lag_time_1, Rule::kNonNegative);
  ReadSi(t, "lag_time_2_ms", u::ms, a.lag_time_2, Rule::kNonNegative);
  ReadSi(t, "saturation_voltage_V", u::V, a.saturation_voltage, Rule::kNonNegative);
  ReadSi(t, "current_limit_mA", u::mA, a.current_limit, Rule::kNonNegative);
  // Force coil.
  ReadSi(t, "torquer_scale_factor_dyne_cm_per_mA", u::dyne_cm_per_mA, a.torquer_scale_factor,
         Rule::kPositive);
  ReadSi(t, "coil_resistance_ohm", u::ohm, a.coil_resistance, Rule::kNonNegative);
  ReadSi(t, "demagnetizing_ppm_per_mA", u::ppm_per_mA, a.demagnetizing);
  // Eq 101 and the axis errors.
  ReadSi(t, "bias_ug", u::ug, a.bias);
  ReadSi(t, "scale_factor_error_ppm", u::ppm, a.scale_factor_error);
  ReadSi(t, "k2_ug_per_g2", u::ug_per_g2, a.k2);
  ReadSi(t, "k3_ug_per_g3", u::ug_per_g3, a.k3);
  ReadSi(t, "m0_ug_per_g", u::ug_per_g, a.m0);
  ReadSi(t, "m1_ug_per_g2", u::ug_per_g2, a.m1);
  ReadSi(t, "n0_ug_per_g", u::ug_per_g, a.n0);
  ReadSi(t, "n1_ug_per_g2", u::ug_per_g2, a.n1);
  ReadSi(t, "axis_error_arcsec", u::arcsec, a.axis_error);
  ReadSi(t, "hinge_axis_error_mrad", u::mrad, a.hinge_axis_error);
  ReadSi(t, "threshold_ug", u::ug, a.threshold, Rule::kNonNegative);
  ReadSi(t, "compliance_anisotropy_um_per_N", 1e-3 * u::mm / u::N, a.compliance_anisotropy);
  // Operating point: temperature and magnet age.
  ReadSi(t, "reference_temperature_K", u::K, a.reference_temperature, Rule::kPositive);
  ReadSi(t, "temperature_K", u::K, a.temperature, Rule::kPositive);
  ReadSi(t, "bias_tc_ug_per_K", u::ug_per_K, a.bias_temperature_coefficient);
  ReadSi(t, "scale_factor_tc_ppm_per_K", u::ppm_per_K, a.scale_factor_temperature_coefficient);
  ReadSi(t, "magnet_ageing_ppm_per_year", u::ppm_per_year, a.magnet_ageing_rate);
  ReadSi(t, "age_days", u::day, a.age, Rule::kNonNegative);
  // Bias noise.
  ReadSi(t, "velocity_random_walk_ug_per_sqrt_hz", u::ug_per_sqrt_hz, a.velocity_random_walk,
         Rule::kNonNegative);
  ReadSi(t, "markov_sigma_ug", u::ug, a.markov_sigma, Rule::kNonNegative);
  ReadSi(t, "markov_correlation_time_s", u::s, a.markov_correlation_time, Rule::kPositive);
  ReadSi(t, "noise_period_ms", u::ms, a.noise_period_s, Rule::kPositive);
  // Turn-on errors, drawn once per cold start (instruments/accel/accel_turn_on.h).
  ReadSi(t, "turn_on_bias_sigma_ug", u::ug, a.turn_on_bias_sigma, Rule::kNonNegative);
  ReadSi(t, "turn_on_scale_factor_sigma_ppm", u::ppm, a.turn_on_scale_factor_sigma,
         Rule::kNonNegative);
  // Derived keys, after the physical ones they depend on.
  if (auto s = t.Number("scale_factor_mA_per_g")) {
    if (!(*s > 0)) t.Fail("scale_factor_mA_per_g", "must be > 0");
    // S = m l/(K_T (1 + K_h/K_e)) ∝ 1/K_T at fixed K_e = Q A K_T: scale K_T and A inversely.
    const double ratio = a.ScaleFactor() / (*s * u::mA_per_g).si();
    a.torquer_scale_factor *= ratio;
    a.amplifier_gain /= ratio;
  }
  if (auto bd = t.Number("bias_discrepancy_ug")) {
    // ε is derived here: its default is not part of the complete scenario.
    t.ForgetDefault("demagnetizing_ppm_per_mA");
    if (t.Number("demagnetizing_ppm_per_mA")) {
      t.Fail("bias_discrepancy_ug",
             "give either demagnetizing_ppm_per_mA or bias_discrepancy_ug, not both");
    }
    // BD = B1 − B2 = −ε S g² (docs/reference/models/accelerometer.md).
    const double g = u::g0.si();
    a.demagnetizing = -(*bd * u::ug).si() / (a.ScaleFactor() * g * g);
  }
  t.Finish();
  try {
    a.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(t.Where("") + "[accelerometer]: " + e.what());
  }
}

}  // namespace gyrolab::scenario
