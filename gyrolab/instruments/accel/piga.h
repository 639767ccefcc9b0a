#pragma once
// The pendulous integrating gyro accelerometer, PIGA (handbook p. 53, eq 95-100): a single-
// axis gyro with an intentional unbalance (pendulosity m·l) on its float, mounted in a
// gimbal turned about IA by a servo driven from the float pickoff. Derivation in
// docs/reference/models/accelerometer-types.md.
//
//   float (output axis, floated: J_f ≪ B·τ)   B θ̇ = m·l·f_IA − H·(ω + ω_IA)     eq 95-96
//   gimbal servo (about IA)                    J_g ω̇ = K_a θ − D_g ω
// with θ the float angle, ω the gimbal rate relative to the case, ω_IA the case's inertial
// rate about IA (the gyro senses the gimbal's inertial rate ω + ω_IA). At null (θ̇ = 0)
// m·l·a = ω·H (eq 98), ω = (m·l/H)·a (eq 99) and the gimbal angle Θ = ∫ω measures velocity,
//   Θ = (m·l/H)·V − ∫ω_IA dt − (B/H)·θ                     (exact: eq 100 plus the float's store)
// so the readout (H/(m·l))·Θ lags V by the float's bounded store (B/(m·l))·θ, θ → D_g·ω/K_a.
// ω/a is the standard second order (m·l/H)·ω_n²/(s² + 2ζω_n s + ω_n²) with
// ω_n² = K_a·H/(B·J_g), 2ζω_n = D_g/J_g.
// Inputs: w_ib_c (3), f_ib_c (3), case axes (neither feeds through).
// Outputs: gimbal_angle Θ (rad), gimbal_rate ω (rad/s), float_angle θ (rad),
// velocity (H/(m·l))·Θ (m/s, the readout), torquer_current K_a·θ/K_m (A, gimbal motor).
#include <memory>
#include <string>

#include "gyrolab/sim/block.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::instruments {

struct PigaParameters {
  double pendulosity = 2e-5;         // m·l, kg·m
  double angular_momentum = 1e-2;    // H, kg·m²/s
  double float_damping = 1e-3;       // B, N·m·s/rad
  double gimbal_inertia = 1e-3;      // J_g, kg·m²
  double servo_bandwidth_hz = 20.0;  // ω_n/2π of the loop (sets K_a)
  double servo_damping_ratio = 0.7;  // ζ (sets D_g)
  double motor_constant = 0.05;      // K_m, N·m/A of the gimbal torque motor
  void Validate() const;             // ParameterError naming the field for a value ≤ 0 (ζ ≤ 0)
  double ServoGain() const;          // K_a = ω_n² B J_g / H, N·m/rad
  double GimbalDamping() const;      // D_g = 2ζω_n J_g, N·m·s/rad
  // m·l/H, rad per m/s (eq 100).
  double AnglePerVelocity() const { return pendulosity / angular_momentum; }
};

// xc = (θ, ω, Θ).
class PigaLoop final : public sim::Block {
 public:
  PigaLoop(std::string name, const PigaParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override;

 private:
  PigaParameters p_;
  double k_a_, d_g_;
  sim::InputPort w_ib_c_in_, f_ib_c_in_;
  sim::OutputPort gimbal_angle_out_, gimbal_rate_out_, float_angle_out_, velocity_out_,
      torquer_current_out_;
};

std::shared_ptr<const sim::Diagram> BuildPiga(const PigaParameters& p,
                                              const std::string& name = "piga");

}  // namespace gyrolab::instruments
