#pragma once
// Parameters of a spring-restrained single-degree-of-freedom rate gyro and of the rate switch
// built on the same gimbal (handbook pp. 5-7, eq 25-33), all SI. Case axes IA, OA, SA as for
// the floated gyro (docs/reference/frames.md): H along +SA, a rate about +IA precesses the gimbal
// about +OA, and the torsion bar holds it at θ = H ω / K (eq 31):
//
//   J θ̈ + B θ̇ + K θ = H ω_ia + M_u − M_f − M_stop                         (eq 25, 27)
//
//   M_u  mass-unbalance torque H (U_s a_i + U_i a_s), U_i = +mu_ia, U_s = −mu_sa as in
//        floated_gyro_parameters.h; zero mean when a rate gyro's OA is vertical (p. 6)
//   M_f  Coulomb bearing friction of magnitude friction_torque: the gimbal sticks while the
//        applied torque stays below it (the friction threshold, "resolution", p. 7)
//   M_stop  stops at ±stop_angle (≈ ±3°, p. 7)
// Pickoff (induction potentiometer, p. 7): V = V_0 + K_p θ (1 + ε (θ/θ_ε)²), a gradient of
// e.g. 4.5 V/deg with a linearity error ε = 0.25 % at θ_ε = 3°, plus white voltage noise.
#include <string>

#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"

namespace gyrolab::instruments {

struct RateGyroParameters {
  std::string name = "rate gyro";
  SpinMotor motor;                 // sets H (reused from the floated family)
  double gimbal_inertia = 0.0;     // J about OA, kg·m²
  double damping = 0.0;            // B, N·m·s/rad (silicone fluid damper)
  double spring = 0.0;             // K, N·m/rad (torsion bar: restraint and suspension)
  double stop_angle = 0.0;         // |θ| limit, rad
  double friction_torque = 0.0;    // Coulomb bearing friction, N·m (0: torsion-bar suspension)
  double mass_unbalance_ia = 0.0;  // rad/s per m/s² (as FloatedGyroParameters)
  double mass_unbalance_sa = 0.0;  // rad/s per m/s²

  double pickoff_gradient = 0.0;            // K_p, V/rad
  double pickoff_null_offset = 0.0;         // V_0, V
  double pickoff_nonlinearity = 0.0;        // ε, fraction of the linear output at θ_ε
  double pickoff_nonlinearity_angle = 0.0;  // θ_ε, rad (> 0 when ε ≠ 0)
  double pickoff_noise_density = 0.0;       // white voltage noise, V/√Hz (two-sided, as N)
  double noise_period_s = 1e-3;             // noise sample-and-hold period

  double AngularMomentum() const { return motor.AngularMomentum(); }
  double NaturalFrequency() const;  // ω_n = √(K/J), rad/s (eq 33)
  double DampingRatio() const;      // ζ = B / (2 √(J K))
  // Steady-state gimbal angle per unit input rate, H/K (eq 31), rad per rad/s.
  double AngleSensitivity() const { return AngularMomentum() / spring; }
  // Linear pickoff output per unit input rate, K_p H / K, V per rad/s.
  double VoltageSensitivity() const { return pickoff_gradient * AngleSensitivity(); }
  // Rate at which the gimbal reaches its stops, H⁻¹ K θ_stop, rad/s (input limit).
  double InputLimit() const { return spring * stop_angle / AngularMomentum(); }
  // Smallest rate that moves a stuck gimbal from rest, M_f/H, rad/s (threshold).
  double FrictionThreshold() const { return friction_torque / AngularMomentum(); }
  // Throws ParameterError naming the field, its value and the rule.
  void Validate() const;
};

// A typical aircraft/missile rate gyro: 24,000 rpm, H = 1.0e5 g·cm²/s, natural frequency
// 30 Hz, damping 50 % of critical, ±3° stops reached at ±60 °/s (K = H·60 °/s / 3°),
// pickoff 4.5 V/deg with 0.25 % non-linearity at 3°, friction threshold 0.01 °/s.
RateGyroParameters TypicalRateGyro();

// The rate switch of p. 7: the same gimbal with a single-pole contact in place of the pickoff.
// It closes when |θ| reaches H ω_close / K and opens again below H ω_open / K (hysteresis,
// ω_open < ω_close). Contacts are rated for contact_rating_A (½ A at 28 V DC); the switched
// load current must not exceed the rating.
struct RateSwitchParameters {
  RateGyroParameters gimbal;
  double close_rate = 0.0;        // ω_close, rad/s (e.g. 12 °/min)
  double open_rate = 0.0;         // ω_open, rad/s (< close_rate)
  double contact_rating_A = 0.5;  // maximum contact current, A
  double contact_voltage_V = 28.0;
  double load_current_A = 0.1;    // current through the closed contact, A
  double sample_period_s = 1e-4;  // contact state update (switch time resolution)
  double CloseAngle() const { return gimbal.AngleSensitivity() * close_rate; }
  double OpenAngle() const { return gimbal.AngleSensitivity() * open_rate; }
  void Validate() const;
};

// A 12 °/min rate switch (opens at 9 °/min) on a soft gimbal (natural frequency 5 Hz, 60 %
// of critical), contacts ½ A at 28 V DC carrying 0.1 A.
RateSwitchParameters TypicalRateSwitch();

}  // namespace gyrolab::instruments
