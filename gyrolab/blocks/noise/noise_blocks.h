#pragma once
// Noise sources, sampled and held on the integer-ns grid (random numbers are drawn only in
// discrete updates, from the block's own stream). Each draws a new value every `period`.
//
//   WhiteNoise   y_k = (N/√Δt)·w_k.  N is the √ of the two-sided PSD per Hz (IEEE Std 952),
//                e.g. angle random walk in rad/√s when y is a rate. Allan meaning (IEEE Std
//                952 C.1): σ_A(τ) = N/√τ for τ a multiple of Δt. The held sequence has, at
//                low frequency, two-sided PSD N² and one-sided PSD 2N²
//                (docs/reference/conventions.md).
//   RandomWalk   y_{k+1} = y_k + K·√Δt·w_k.  K per √s (rate random walk in rad/s/√s when y is a
//                rate). Allan meaning σ_A(τ) = K·√(τ/3).
//   GaussMarkov  first-order Gauss-Markov with standard deviation σ and correlation time T_c,
//                exact discretisation y_{k+1} = φ y_k + σ√(1−φ²) w_k, φ = exp(−Δt/T_c)
//                (DiscretiseGaussMarkov, gauss_markov.h);
//                autocorrelation σ² exp(−|τ|/T_c); starts in its stationary distribution.
// w_k are independent N(0, 1). Ports: output "y" (size 1); no inputs.
#include "gyrolab/sim/block.h"

namespace gyrolab::blocks {

class WhiteNoise final : public sim::Block {
 public:
  WhiteNoise(std::string name, double density, TimeNs period_ns);
  double held_sigma() const { return sigma_; }
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                      RandomStream* random) const override;

 private:
  double sigma_;
  sim::OutputPort y_out_;
};

class RandomWalk final : public sim::Block {
 public:
  RandomWalk(std::string name, double coefficient, TimeNs period_ns, double initial = 0.0);
  void SetInitialState(std::span<double> xc, std::span<double> xd) const override;
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                      RandomStream* random) const override;

 private:
  double step_sigma_;
  double initial_;
  sim::OutputPort y_out_;
};

class GaussMarkov final : public sim::Block {
 public:
  GaussMarkov(std::string name, double sigma, double correlation_time_s, TimeNs period_ns);
  double phi() const { return phi_; }
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                      RandomStream* random) const override;

 private:
  double sigma_;
  double phi_;
  double drive_sigma_;
  sim::OutputPort y_out_;
};

}  // namespace gyrolab::blocks
