#pragma once
// Rung 2: float dynamics about the output axis of a single-degree-of-freedom gyro
// (handbook eq 34-41):
//
//   J θ̈ + B θ̇ + K θ = H (ω_ia + ω_d + ω_r) + M_tg + M_err + M_stop
//
//   θ      float angle about OA relative to the case, rad          (state x0)
//   θ̇      float rate, rad/s                                       (state x1)
//   J, B, K  float inertia, fluid damping, restraint spring (FloatedGyroParameters)
//   H      rotor angular momentum from the spin motor (eq 42)
//   ω_ia   case rate about IA, from input w_ib_c (3: IA, OA, SA components)
//   ω_d    systematic drift of eq 46 from input f_ib_c (3: IA, OA, SA components)
//   ω_r    random drift rate, input random_drift (rad/s)
//   M_tg   torque generator (torquer) torque about OA, input torque (N·m)
//   M_err  error torques of p.mechanisms (friction, taut wire, flex leads, pickoff reaction;
//          FloatErrorTorque, docs/gyro/error-mechanisms.md), zero by default, and pivot stiction
//          −M_s sat((θ − a)/z) with the pivot's anchor a as state x2 (only when M_s > 0):
//          ȧ = θ̇ while sliding (|θ − a| = z, moving outward), 0 while stuck
//   M_stop spring stops at ±stop_angle: a stiff contact K_s(|θ|−θ_s), K_s = J(2π·200 Hz)²,
//          critically damped, acting only beyond the stop.
// Outputs: theta (rad). No input feeds through.
// Not modelled: cross-coupling of OA/SA rates (θ·ω_sa), anisoinertia, nutation (3-DOF rotor).
// Open loop with K = 0: θ̇ → (H/B) ω with time constant J/B (eq 39-41).
#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::instruments {

class FloatDynamics final : public sim::Block {
 public:
  FloatDynamics(std::string name, const FloatedGyroParameters& parameters);

  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override;

 private:
  FloatedGyroParameters p_;
  double h_, inv_j_, stop_stiffness_, stop_damping_;
  sim::InputPort w_ib_c_in_, f_ib_c_in_, torque_in_, random_drift_in_;
  sim::OutputPort theta_out_;
};

}  // namespace gyrolab::instruments
