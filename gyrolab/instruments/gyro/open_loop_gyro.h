#pragma once
// The floated rate-integrating gyro NOT captured electrically, for open-loop (servo-table)
// tests (handbook p. 13): rung 2 float dynamics (eq 34-41) with its microsyn pickoff and a
// torquer driven from a lab current supply instead of the capture amplifier.
//
//   w_ib_c, f_ib_c ──► float (J, B, K, H, stops) ──θ──► pickoff V = K_p θ + V₀ ──► (to the table)
//   torquer_current_command i ──► DC torquer −K_T (i + k3 i³) ──► float
//   random drift (ARW + Gauss-Markov, as the captured gyro) + turn_on_bias ──► float
//
// A servo table slaved to pickoff_voltage (lab::ServoTable) turns the case about IA until the
// float rests: ω_ia + ω_d + ω_r + b − K (i + k3 i³) = 0, K = K_T/H, so the table rate measures
// the drift and, with a current, the torquer scale factor (p. 11).
// Inputs: w_ib_c (3), f_ib_c (3), torquer_current_command (A), turn_on_bias (rad/s, the
// change of fixed drift at each cold restart, set by the procedure in simulations).
// Outputs: pickoff_voltage (V), float_angle (rad), torquer_current (A, the supply's monitor),
// random_drift (rad/s, truth).
#include <memory>
#include <string>

#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::instruments {

std::shared_ptr<const sim::Diagram> BuildOpenLoopFloatedGyro(const FloatedGyroParameters& p,
                                                             const std::string& name = "gyro");

}  // namespace gyrolab::instruments
