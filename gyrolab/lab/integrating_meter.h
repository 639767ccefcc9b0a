#pragma once
// IntegratingMeter: a lab readout that reports the mean of its input over each sample
// interval, like an integrating digital voltmeter reading the torquer current across a
// precision resistor:
//
//   q̇ = u,   at t_k:  ȳ_k = (q(t_k) − q(t_{k−1})) / T,  held over [t_k, t_k + T)
//
// So the value logged at t_k is the mean over [t_{k−1}, t_k); averaging rejects the capture
// loop's wide-band noise the way a lab instrument does (white rate noise of density N gives a
// reading whose mean over τ has σ = N/√τ exactly, not aliased). Input u, output mean.
#include "gyrolab/sim/block.h"

namespace gyrolab::lab {

class IntegratingMeter final : public sim::Block {
 public:
  IntegratingMeter(std::string name, TimeNs period_ns);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override;
  void DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                      RandomStream*) const override;

 private:
  double period_s_;
  sim::InputPort u_in_;
  sim::OutputPort mean_out_;
};

}  // namespace gyrolab::lab
