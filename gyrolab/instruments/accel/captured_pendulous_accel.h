#pragma once
// Rung 3: the force-balance pendulous accelerometer with its capture loop (handbook fig
// 60-61, eq 88-89), parameters and sign conventions of accel_parameters.h:
//
//   f_ib_c ──► pendulum about HA (J, D, K_h, stops; torque m l E(f, θ) + bias noise) ──θ──►
//   pickoff Q θ + V0 (threshold dead band) ──V──► amplifier A·G(s) (eq 88) ──► current limit
//   min(i_max, V_sat/R) ──i──► force coil K_T'(1 − ε i) i ──► pendulum (restoring torque)
//
//   J θ̈ + D θ̇ + K_h θ = m l E(f, θ) − K_T'(1 − ε i) i + M_stop + m² (C1 − C2) f_IA f_PA
//   (the last: anisoelastic torque of a compliant structure, 0 by default, accel_parameters.h)
//   M_stop: stiff contact beyond ±stop_angle, K_s = 100 (K_e + K_h) (ω_s = 10 ω_n),
//           critically damped, acting only beyond the stop.
//
// Linearised (no errors, ε = 0, no limits) the closed loop is
//   I(s)/a(s) = m l Q A G(s) / (J s² + D s + K_h + Q A G(s) K_T),
// i.e. eq 89, I/a = Q A G/(s² + Q A G K_T/M), with D = K_h = 0, the mass M → J and the
// factor m l/J (for the linear mass of fig 61, force M a on mass M, that factor is 1). The
// steady state is rung 1 (model_equation_accel.h) exactly: G(0) = 1, θ̇ = 0.
//
// Diagram inputs: w_ib_c (3, unused: no angular-rate effects), f_ib_c (3), case axes IA, PA,
// HA. Outputs: torquer_current (A, the limited coil current, read as current_mA),
// current_command (A, the amplifier output before the limit: |command| > capacity means the
// loop saturates), pendulum_angle (rad), pickoff_voltage (V), bias_noise (m/s², truth).
// Not modelled: coil inductance, amplifier noise, angular-rate and anisoinertia torques.
//
// Test torque (optional, CapturedAccelOptions; handbook p. 63 "Transient Response"): an
// electrical torque τ_test (N·m about +HA, from a test coil apart from the force coil) added
// to the hinge balance,  J θ̈ + D θ̇ + K_h θ = m l E − τ_coil + τ_stop + τ_test.  Held above
// the loop's capacity K_T' i_max it forces the pendulum onto its stop (the loop saturates at
// ±i_max); set to 0 at t = 0 it releases the step of the transient-response test. Extra
// diagram input test_torque (1, N·m) and output restraint_torque (N·m, the same torque as
// the lab's recorder sees the restraint command).
#include <memory>
#include <string>

#include "gyrolab/core/linear_systems.h"
#include "gyrolab/instruments/accel/accel_parameters.h"
#include "gyrolab/sim/block.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::instruments {

// The pendulum about HA: states θ, θ̇; inputs w_ib_c, f_ib_c, coil_torque, bias_noise (none
// feeds through); output theta.
class PendulumDynamics final : public sim::Block {
 public:
  PendulumDynamics(std::string name, const PendulousAccelParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override;

 private:
  PendulousAccelParameters p_;
  double inv_j_, stop_stiffness_, stop_damping_, anisoelastic_;
  sim::InputPort w_ib_c_in_, f_ib_c_in_, coil_torque_in_, bias_noise_in_;
  sim::OutputPort theta_out_;
};

// Differential-transformer pickoff (demodulated): V = DZ(Q θ + V0), dead band ±Q θ_th.
class AccelPickoff final : public sim::Block {
 public:
  AccelPickoff(std::string name, const PendulousAccelParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

 private:
  double gradient_, offset_, band_;
  sim::InputPort theta_in_;
  sim::OutputPort voltage_out_;
};

// Permanent-magnet force coil: input current (A), output torque K_T'(1 − ε i) i (N·m).
class ForceCoil final : public sim::Block {
 public:
  ForceCoil(std::string name, const PendulousAccelParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

 private:
  PendulousAccelParameters p_;
  sim::InputPort current_in_;
  sim::OutputPort torque_out_;
};

// G(s) of eq 88: (T1 s + 1)(T2 s + 1)/((T3 s + 1)(T4 s + 1)), zero time constants dropped.
TransferFunction LagLeadNetwork(const PendulousAccelParameters& p);
// The linearised closed loop I(s)/a(s) = m l Q A G / (J s² + D s + K_h + Q A G K_T), A per
// m/s² (with the operating-point K_T').
TransferFunction CapturedLoopTransferFunction(const PendulousAccelParameters& p);

// Optional test inputs of the rung-3 diagram (defaults: the plain instrument).
struct CapturedAccelOptions {
  bool test_torque_input = false;  // add input test_torque and output restraint_torque
};

std::shared_ptr<const sim::Diagram> BuildCapturedPendulousAccel(
    const PendulousAccelParameters& p, const std::string& name = "accel",
    const CapturedAccelOptions& options = {});

// Rung 1 (BuildModelEquationAccel) or 3 (BuildCapturedPendulousAccel): the same ports.
// Throws ParameterError for another rung.
std::shared_ptr<const sim::Diagram> BuildPendulousAccel(const PendulousAccelParameters& p, int rung,
                                                        const std::string& name = "accel");

}  // namespace gyrolab::instruments
