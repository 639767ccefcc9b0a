#pragma once
// Electronics of a captured (rate-mode) gyro loop, handbook pp. 9-12:
//   MicrosynPickoff  V = K_p θ + V_0              signal generator, V/rad, null offset V_0
//   DcTorquer        M = −K_T (i + k3 i³)         permanent-magnet torque generator; the
//                                                 minus sign closes the loop negatively: a
//                                                 positive current torques the float
//                                                 toward −OA
// The amplifier with its compensation network is blocks::MakeLeadLag (A·(τ₁s+1)/(τ₂s+1))
// followed by blocks::Saturation at the current limit.
// Ports: MicrosynPickoff input theta (rad), output voltage (V); DcTorquer input current (A),
// output torque (N·m). All size 1, feeding through.
#include "gyrolab/sim/block.h"

namespace gyrolab::instruments {

class MicrosynPickoff final : public sim::Block {
 public:
  MicrosynPickoff(std::string name, double gradient_v_per_rad, double null_offset_v);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

 private:
  double gradient_, offset_;
  sim::InputPort theta_in_;
  sim::OutputPort voltage_out_;
};

class DcTorquer final : public sim::Block {
 public:
  DcTorquer(std::string name, double scale_factor_n_m_per_a, double cubic_per_a2);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

 private:
  double scale_, cubic_;
  sim::InputPort current_in_;
  sim::OutputPort torque_out_;
};

}  // namespace gyrolab::instruments
