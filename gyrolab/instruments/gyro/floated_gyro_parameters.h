#pragma once
// Parameters of a floated single-degree-of-freedom rate-integrating gyro (handbook pp. 8-12),
// all SI. Case axes follow IEEE Std 528: input axis IA, output axis OA, spin reference axis
// SA with SA = IA × OA; the rotor's angular momentum H points along +SA, so a positive rate
// about +IA precesses the float positively about +OA (eq 34: Jθ̈ + Bθ̇ + Kθ = Hω).
//
// Drift model (eq 46): ω_d = R + U_s·a_i + U_i·a_s + S·a_i·a_s, with a_i, a_s the specific
// force along IA and SA. In the handbook's test vocabulary (eq 47-52):
//   mass_unbalance_ia = MU_IA per unit specific force, positive when +IA is heavy: U_i = +mu_ia
//   mass_unbalance_sa = MU_SA per unit specific force, positive when +SA is heavy: U_s = −mu_sa
// (a mass δ along +SA under gravity along −IA gives torque −mgδ about OA;
// docs/reference/models/floated-gyro.md).
#include <string>

#include "gyrolab/instruments/gyro/error_mechanisms.h"

namespace gyrolab::instruments {

// Synchronous hysteresis spin motor (eq 42): N = (2φ/p)·f·60 rev/min; H = I_wheel·Ω.
struct SpinMotor {
  int phases = 3;
  int poles = 6;
  double excitation_hz = 400.0;      // 400 cps: 24,000 rpm for 3 phases, 6 poles
  double wheel_inertia_kg_m2 = 0.0;  // about the spin axis

  double SpeedRpm() const;         // N = (2φ/p) f 60
  double SpinRate() const;         // Ω, rad/s
  double AngularMomentum() const;  // H = I·Ω, kg·m²/s
  void Validate(const std::string& where) const;
};

struct FloatedGyroParameters {
  std::string name = "floated gyro";
  SpinMotor motor;             // sets H
  double float_inertia = 0.0;  // J about OA, kg·m²
  double float_damping = 0.0;  // B, N·m·s/rad (fluid shear)
  double float_spring = 0.0;   // K, N·m/rad (flex-lead restraint; 0 for an ideal RIG)
  double stop_angle = 0.0;     // |θ| limit, rad (±2° floated, ±10° wide-angle)

  // Systematic drift, eq 46 (rad/s; per m/s²; per (m/s²)²).
  double fixed_drift = 0.0;        // R
  double mass_unbalance_ia = 0.0;  // MU_IA per unit specific force along SA
  double mass_unbalance_sa = 0.0;  // MU_SA per unit specific force along IA (see above)
  double anisoelastic = 0.0;       // S

  // Random drift: white rate noise (angle random walk N, rad/√s) and a first-order
  // Gauss-Markov rate (σ rad/s, correlation time s). Sampled every noise_period_s.
  double angle_random_walk = 0.0;
  double markov_sigma = 0.0;
  double markov_correlation_time = 1.0;
  double noise_period_s = 1e-3;
  // Turn-on to turn-on (day-to-day) bias: a constant drawn once per turn-on (each cold
  // restart), σ rad/s; 0 keeps the bias fixed. Applied by ModelEquationSampler (drift runs).
  double turn_on_bias_sigma = 0.0;

  // Capture electronics (rate mode, eq 43-45).
  double pickoff_gradient = 0.0;            // K_p, V/rad
  double pickoff_null_offset = 0.0;         // V at θ = 0
  double amplifier_gain = 0.0;              // A, A/V (transconductance at DC)
  double compensation_lead_s = 0.0;         // (τ_lead s + 1)/(τ_lag s + 1)
  double compensation_lag_s = 0.0;          // 0: no compensation network
  double torquer_scale_factor = 0.0;        // K_T, N·m/A: torque = K_T (i + k3 i³)
  double torquer_cubic_nonlinearity = 0.0;  // k3, 1/A²
  double current_limit = 0.0;               // amplifier saturation, A (0: none)

  // Precession-axis error torques of pp. 32-33 (friction, taut wire, flex leads, pickoff
  // reaction), applied by the float dynamics of rungs 2 and 3; all zero by default. The
  // anisoelastic suspension in it is for the vibration simulations (rung 1-3 use S above).
  GyroErrorMechanisms mechanisms;

  double AngularMomentum() const { return motor.AngularMomentum(); }
  // Torquer scale factor as the test engineer states it: K = K_T/H, rad/s per A (°/h/mA).
  double RateScaleFactor() const { return torquer_scale_factor / AngularMomentum(); }
  // Electrical spring A·K_p·K_T of the captured loop, N·m/rad (eq 43-45).
  double ElectricalSpring() const;
  // Characteristic time J/B, s (eq 41) and gyro gain H/B.
  double CharacteristicTime() const { return float_inertia / float_damping; }
  // Throws ParameterError naming the field, its value and the rule.
  void Validate() const;
};

// A navigation-grade floated rate-integrating gyro with the handbook's typical figures:
// 24,000 rpm (3-phase 6-pole motor at 400 cps), H = 1.0e6 g·cm²/s (p. 12), fixed drift
// 0.01 °/h, mass unbalance 0.015 °/h/g (IA) and 0.02 °/h/g (SA), characteristic time 2.5 ms,
// ±2° stops, random drift ARW 0.0005 °/√h plus a 0.003 °/h Gauss-Markov term (T_c = 5 s),
// i.e. short-term random drift of a few thousandths of a degree per hour (fig 17),
// torquer scale factor 0.6 °/h/mA, captured-loop natural frequency ≈ 50 Hz.
FloatedGyroParameters NavigationGradeFloatedGyro();

// The same gyro with ±10° stops, the wide-angle variant for strap-down use (p. 11).
FloatedGyroParameters WideAngleFloatedGyro();

}  // namespace gyrolab::instruments
