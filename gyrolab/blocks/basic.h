#pragma once
// Elementary blocks. Each is a thin adapter over its one-line equation.
//   Constant      y = c
//   TimeFunction  y = f(t)                       (a commanded input, e.g. a table rate profile)
//   Gain          y = K u                        (K a matrix, or a scalar times identity)
//   Summer        y = Σ s_i u_i, s_i = ±1
//   Integrator    ẋ = u, y = x                   (no feedthrough: breaks algebraic loops)
//   Saturation    y = clamp(u, lo, hi)
//   Quantizer     y = q·round(u/q)               (mid-tread)
//   SampleHold    y = u(t_k) held over [t_k, t_k + T)
// Ports: input "u" (Summer: "in0", "in1", ...), output "y"; the sizes follow the parameters.
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/sim/block.h"

namespace gyrolab::blocks {

class Constant final : public sim::Block {
 public:
  Constant(std::string name, Eigen::VectorXd value);
  void CalcOutputs(const sim::BlockContext&, const sim::BlockOutputs& out) const override;

 private:
  Eigen::VectorXd value_;
  sim::OutputPort y_out_;
};

class TimeFunction final : public sim::Block {
 public:
  // `f(t, y)` writes the output at time t (seconds) into y (size `size`). It must be pure.
  using Function = std::function<void(double t, std::span<double> y)>;
  TimeFunction(std::string name, int size, Function f);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

 private:
  Function f_;
  sim::OutputPort y_out_;
};

class Gain final : public sim::Block {
 public:
  Gain(std::string name, Eigen::MatrixXd gain);
  Gain(std::string name, double gain, int size = 1);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

 private:
  Eigen::MatrixXd gain_;
  sim::InputPort u_in_;
  sim::OutputPort y_out_;
};

class Summer final : public sim::Block {
 public:
  // Inputs "in0", "in1", ... with signs (+1 or −1), all of `size`.
  Summer(std::string name, std::vector<double> signs, int size = 1);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

 private:
  std::vector<double> signs_;
  int size_;
  std::vector<sim::InputPort> in_;  // in0, in1, ...
  sim::OutputPort y_out_;
};

class Integrator final : public sim::Block {
 public:
  Integrator(std::string name, int size = 1, Eigen::VectorXd initial = {});
  void SetInitialState(std::span<double> xc, std::span<double> xd) const override;
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override;

 private:
  Eigen::VectorXd initial_;
  sim::InputPort u_in_;
  sim::OutputPort y_out_;
};

class Saturation final : public sim::Block {
 public:
  Saturation(std::string name, double lower, double upper);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

 private:
  double lower_, upper_;
  sim::InputPort u_in_;
  sim::OutputPort y_out_;
};

class Quantizer final : public sim::Block {
 public:
  Quantizer(std::string name, double quantum);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

 private:
  double quantum_;
  sim::InputPort u_in_;
  sim::OutputPort y_out_;
};

class SampleHold final : public sim::Block {
 public:
  SampleHold(std::string name, TimeNs period_ns, int size = 1);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                      RandomStream*) const override;

 private:
  sim::InputPort u_in_;
  sim::OutputPort y_out_;
};

}  // namespace gyrolab::blocks
