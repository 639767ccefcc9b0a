#pragma once
// Rung 1 of the accelerometer: the model equation (handbook eq 101) and the static capture of
// the force-balance pendulous loop (the steady state of rung 3, captured_pendulous_accel.h),
// as functions and as a diagram.
//
//   eq 101      ΔV-rate = K0 + ΔK1 A_i + K2 A_i² + K3 A_i³ + [M0 A_j + M1 A_j A_i + N0 A_k
//               + N1 A_k A_i],  A_i, A_j, A_k along IA, PA, HA
//   sensed      E(f, θ) of accel_parameters.h on a_s = s(θ)·f (axis, hinge axis, hang-off)
//   capture     K_h θ + K_T'(1 − ε i) i = m l E(f, θ),  i = A·DZ(Q θ + V0)   (G(0) = 1)
//               solved for θ by safeguarded Newton to machine precision
//
// The current follows the input instantly: no pendulum dynamics, loop bandwidth, stops or
// amplifier saturation (rung 3). Read it through an integrating meter, as in the lab.
#include <memory>
#include <string>

#include <Eigen/Core>

#include "gyrolab/instruments/accel/accel_parameters.h"
#include "gyrolab/sim/block.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::instruments {

// Eq 101 itself with the coefficients of `p` (K0 = p.bias, no temperature, no noise), on
// acceleration components a_i, a_j, a_k (m/s²) along the instrument's IA, PA, HA:
//   K0 + (1 + ΔK1) a_i + K2 a_i² + K3 a_i³ + M0 a_j + M1 a_j a_i + N0 a_k + N1 a_k a_i.
double ModelEquation101(const PendulousAccelParameters& p, double a_i, double a_j, double a_k);

// Sensitive direction s(θ) = (cos β cos(γ + θ), cos β sin(γ + θ), sin β) in case axes.
Eigen::Vector3d SensitiveAxis(const PendulousAccelParameters& p, double pendulum_angle);

// E(f, θ): eq 101 on a_s = s(θ)·f with the operating-point bias K0 + k_b ΔT and the bias
// noise n (m/s²); f = f_ib_c in case axes (m/s²). dE/dθ into *slope when given.
double SensedAcceleration(const PendulousAccelParameters& p, const Eigen::Vector3d& f_ib_c,
                          double pendulum_angle, double bias_noise = 0.0, double* slope = nullptr);

// Force-coil torque K_T'(1 − ε i) i, N·m, at the operating point.
double CoilTorque(const PendulousAccelParameters& p, double current);

// Coil current command A·DZ(Q θ + V0) of the loop at DC (G(0) = 1), A; DZ is the threshold
// dead band ±Q θ_th: DZ(v) = v ∓ Q θ_th outside, 0 inside.
double DcLoopCurrent(const PendulousAccelParameters& p, double pendulum_angle);

// The static capture: pendulum angle θ (the hang-off, rad) and force-coil current (A).
struct StaticCapture {
  double pendulum_angle = 0.0;
  double current = 0.0;
};
StaticCapture SolveStaticCapture(const PendulousAccelParameters& p, const Eigen::Vector3d& f_ib_c,
                                 double bias_noise = 0.0);

// Force-coil current (A) and indicated acceleration current / S (m/s², S = ScaleFactor()).
double ForceCoilCurrent(const PendulousAccelParameters& p, const Eigen::Vector3d& f_ib_c);
double IndicatedAcceleration(const PendulousAccelParameters& p, const Eigen::Vector3d& f_ib_c);

// The eq 101 coefficients of the indicated acceleration i/S that the physical parameters
// produce (the truth a tilt or linearity reduction should recover), expanded in the small
// errors. With g_s = (K_e + K_h)/(K_e' + K_h) the operating-point scale change (K_e' with
// K_T'), κ = K_T'/(K_T' + K_h/QA), k1 = 1 + ΔK1, h = g_s k1 b the hang-off per a_i
// (b = HangOffPerAcceleration()), and γ' = γ − K_e'/(K_e' + K_h)·V0/Q (the pickoff null
// offset moves the pendulum null):
//   k0 = g_s (K0 + k_b ΔT + K_h V0/(Q m l)),     dk1 = g_s k1 cos β cos γ' − 1,
//   k2 = g_s K2 + εκ g_s² S − g_s k1 cos β sin γ' h,
//   k3 = g_s K3 + 2 (εκ)² g_s³ S² − g_s k1 cos β cos γ' h²/2,
//   m0 = g_s (M0 + k1 cos β (sin γ' + cos γ' g_s b K0')),  K0' = K0 + k_b ΔT (the bias's
//        own hang-off),  m1 = g_s (M1 + k1 cos β cos γ' h),
//   n0 = g_s (N0 + k1 sin β),         n1 = g_s N1.
// Not included: bias noise; the products of two small errors outside eq 101, chiefly the
// hang-off of the PA coupling ≈ b·m0·a_j² (below 1e-8 g within ±1 g for InertialAccel() with
// threshold 0: 4.8e-9 g at γ = 20 arcsec); and the threshold dead band, which is not small
// against that: outside the band the indicated acceleration is a − a_th sign a and the pendulum
// stands θ_th = m l a_th/K_h (ThresholdAngle()) further over, turning s toward PA by
// θ_th sign a. In a four-point tilt with opposite-sign zero-g readings this moves γ by −a_th/g
// and B1 by θ_th g (3e-7 rad and 7.5e-8 g for the preset's 3e-7 g; test
// effective_coefficients_test.cc). Compare with threshold 0, or add these.
struct AccelModelCoefficients {
  double k0 = 0.0;   // m/s²
  double dk1 = 0.0;  // dimensionless
  double k2 = 0.0;   // 1/(m/s²)
  double k3 = 0.0;   // 1/(m/s²)²
  double m0 = 0.0;   // dimensionless
  double m1 = 0.0;   // 1/(m/s²)
  double n0 = 0.0;   // dimensionless
  double n1 = 0.0;   // 1/(m/s²)
  // k0 + (1 + dk1) a_i + k2 a_i² + k3 a_i³ + m0 a_j + m1 a_j a_i + n0 a_k + n1 a_k a_i.
  double Evaluate(const Eigen::Vector3d& f_ib_c) const;
};
AccelModelCoefficients EffectiveCoefficients(const PendulousAccelParameters& p);

// The static capture as a block: inputs w_ib_c (3, unused: no angular-rate effect at rung
// 1), f_ib_c (3), bias_noise (1); outputs torquer_current (A), pendulum_angle (rad).
class ModelEquationAccelCapture final : public sim::Block {
 public:
  ModelEquationAccelCapture(std::string name, const PendulousAccelParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

 private:
  PendulousAccelParameters p_;
  sim::InputPort w_ib_c_in_, f_ib_c_in_, bias_noise_in_;
  sim::OutputPort torquer_current_out_, pendulum_angle_out_;
};

// Rung 1 as a diagram: inputs w_ib_c (3), f_ib_c (3) in case axes (IA, PA, HA); outputs
// torquer_current (A, the force-coil current, read out as current_mA), pendulum_angle (rad)
// and bias_noise (m/s², the injected noise: truth). Validates `p`.
std::shared_ptr<const sim::Diagram> BuildModelEquationAccel(const PendulousAccelParameters& p,
                                                            const std::string& name = "accel");

}  // namespace gyrolab::instruments
