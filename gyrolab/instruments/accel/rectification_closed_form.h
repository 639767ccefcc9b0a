#pragma once
// Closed form of the vibration-induced error of the captured pendulous accelerometer
// (captured_pendulous_accel.h; handbook pp. 62-63, "Vibration-Induced Errors", "Cross Axis
// Vibration Effects"), second order in the vibration amplitude.
// docs/accelerometer/accelerometer-vibration.md derives it.
//
// Input: a steady specific force f̄ (case axes IA, PA, HA; 1 g along IA in the handbook's test)
// plus the sine a(t) = A d̂ sin ωt (d̂ = (cos Θ, sin Θ, 0) for vibration inclined at Θ from IA
// toward PA). The reported induced error is the change of the mean coil current from the
// vibration-off reference, in units of the steady input:  ΔE = (Ī − Ī_ref)/Ī_ref · |f̄|.
//
//   ΔE = ½ A² [ d_i'² (c_nl + c_dm |h|²) + d_i' d_p (c_tr Re h + c_ae) ]
//
//   h(ω) = H_I(jω)/H_I(0), H_I = CapturedLoopTransferFunction (I/a)
//   d_i' = d_i + (γ + θ̄) d_p + β d_h   the effective IA component (axis error γ, hang-off θ̄,
//                                      hinge axis error β)
//   E' = 1 + ΔK1 + 2 K2 ā + 3 K3 ā²    slope of eq 101 at the steady sensed input ā
//   c = K_T' + K_h/(Q A),  c' = c − 2 K_T' ε Ī_ref,  s = (|f̄|/Ē)(c − K_T' ε Ī_ref)/c'
//                                      (Ē the sensed steady input: ΔĪ in units of Ī_ref/|f̄|)
//   c_nl = s (K2 + 3 K3 ā)                           eq 101 rectification (flat)
//   c_tr = s E'² H_θ(0),  H_θ(0) = m l/(K_h + Q A K_T'(1 − 2εĪ))   torque rectification: the PA
//          vibration times the pendulum's angle oscillation, ⟨θ̃ a_p⟩ = ½A² d_i d_p E' Re H_θ;
//          as a torque m l ⟨θ̃ a_p⟩ = (m l A)²/(2K) sin Θ cos Θ cos Ψ |h| at K = K_e + K_h:
//          the handbook's T_R = F0² L² M/(2K) sin Θ cos Θ cos Ψ with F0 = m A and M = 1
//   c_dm = K_T' ε E'² S'² |f̄|/(c' Ī_ref) + c_geo,  S' = H_I(0): the demagnetizing coil
//          torque K_T'(1 − ε i) i rectifies ε ⟨ĩ²⟩ = ε |S' E' A d_i' h|²/2 (the current rises
//          for ε > 0), present for vibration along IA; c_geo = −½ s E'³ H_θ(0)² ā is the
//          cos θ of the sensed direction, ⟨θ̃²⟩ (|h|² like the demagnetizing part, ~1e-4 of it)
//   c_ae = s m (C1 − C2)/l                           anisoelastic torque m² (C1 − C2) a_i a_p
// Units: c in 1/(m/s²) (µg per g² at the edge), A m/s², ΔE m/s².
// Not modelled: amplitude terms above second order (relative O(H_θ(0) A, ε S A), ≤ 5e-4 at
// 10 g for InertialAccel()), the threshold dead band, stops and current limits, M0, M1, N0,
// N1 (zero mean under a single-axis sine at steady 1 g along IA except via M1 a_p a_i with
// d_i d_p ≠ 0: added to c_ae as s M1), the bias noise, a pickoff null offset V0.
#include <complex>

#include <Eigen/Core>

#include "gyrolab/instruments/accel/accel_parameters.h"

namespace gyrolab::instruments {

struct RectificationCoefficients {
  double nonlinearity = 0.0;          // c_nl, 1/(m/s²)
  double demagnetizing = 0.0;         // c_dm (with c_geo), 1/(m/s²)
  double torque_rectification = 0.0;  // c_tr, 1/(m/s²)
  double anisoelastic = 0.0;          // c_ae (with M1), 1/(m/s²)
  double reference_current = 0.0;     // Ī_ref, A
  double hang_off = 0.0;              // θ̄, rad
};

// The coefficients at the steady specific force f̄ (case axes, m/s²).
RectificationCoefficients VibrationRectificationCoefficients(const PendulousAccelParameters& p,
                                                             const Eigen::Vector3d& f_static);

// h(f) = H_I(j 2π f)/H_I(0) of the linear loop.
std::complex<double> NormalizedLoopResponse(const PendulousAccelParameters& p, double frequency_hz);

// ΔE (m/s²) for the sine A sin(2π f t) along the unit vector `direction` (case axes).
double InducedError(const PendulousAccelParameters& p, const RectificationCoefficients& c,
                    double amplitude, const Eigen::Vector3d& direction, double frequency_hz);

}  // namespace gyrolab::instruments
