#pragma once
// StateSpace: ẋ = A x + B u, y = C x + D u (single input, single output or MIMO).
// Input feedthrough is declared only when D ≠ 0, so strictly proper systems break loops.
// Ports: input "u" (size = B columns), output "y" (size = C rows).
// TransferFunctionBlock realises N(s)/D(s) (polynomials in s, descending powers) through
// core/linear_systems Realize (controllable canonical form); LeadLag is
// gain·(τ_lead s + 1)/(τ_lag s + 1).
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/sim/block.h"

namespace gyrolab::blocks {

class StateSpace final : public sim::Block {
 public:
  StateSpace(std::string name, Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C,
             Eigen::MatrixXd D);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override;
  const Eigen::MatrixXd& A() const { return A_; }

 private:
  Eigen::MatrixXd A_, B_, C_, D_;
  // Row-major copies for the evaluation loops; n states, m inputs, p outputs.
  std::vector<double> a_, b_, c_, d_;
  int n_, m_, p_;
  bool feedthrough_;
  sim::InputPort u_in_;
  sim::OutputPort y_out_;
};

// N(s)/D(s), coefficients in descending powers of s ({J, B, K} is J s² + B s + K).
std::shared_ptr<StateSpace> MakeTransferFunction(std::string name, std::vector<double> numerator,
                                                 std::vector<double> denominator);
// gain·(τ_lead s + 1)/(τ_lag s + 1); τ_lag > 0, τ_lead ≥ 0.
std::shared_ptr<StateSpace> MakeLeadLag(std::string name, double gain, double lead_time_s,
                                        double lag_time_s);

}  // namespace gyrolab::blocks
