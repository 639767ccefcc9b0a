#include "gyrolab/blocks/basic.h"

#include <algorithm>
#include <cmath>

#include "gyrolab/core/contracts.h"

namespace gyrolab::blocks {

Constant::Constant(std::string name, Eigen::VectorXd value)
    : Block(std::move(name)), value_(std::move(value)) {
  Require(value_.size() > 0 && value_.allFinite(), "Constant '" + this->name() + "'",
          "value must be non-empty and finite");
  DeclareTimeInvariantOutputs();
  y_out_ = DeclareOutputPort("y", static_cast<int>(value_.size()));
}

void Constant::CalcOutputs(const sim::BlockContext&, const sim::BlockOutputs& out) const {
  std::copy(value_.data(), value_.data() + value_.size(), out[y_out_].begin());
}

TimeFunction::TimeFunction(std::string name, int size, Function f)
    : Block(std::move(name)), f_(std::move(f)) {
  Require(static_cast<bool>(f_), "TimeFunction '" + this->name() + "'", "needs a function");
  y_out_ = DeclareOutputPort("y", size);
}

void TimeFunction::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  f_(c.time_s(), out[y_out_]);
}

Gain::Gain(std::string name, Eigen::MatrixXd gain)
    : Block(std::move(name)), gain_(std::move(gain)) {
  Require(gain_.size() > 0 && gain_.allFinite(), "Gain '" + this->name() + "'",
          "gain must be non-empty and finite");
  u_in_ = DeclareInputPort("u", static_cast<int>(gain_.cols()));
  DeclareTimeInvariantOutputs();
  y_out_ = DeclareOutputPort("y", static_cast<int>(gain_.rows()));
}

Gain::Gain(std::string name, double gain, int size)
    : Gain(std::move(name), Eigen::MatrixXd::Identity(size, size) * gain) {}

void Gain::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const auto u = c.input(u_in_);
  Eigen::Map<const Eigen::VectorXd> in(u.data(), static_cast<Eigen::Index>(u.size()));
  Eigen::Map<Eigen::VectorXd> y(out[y_out_].data(), gain_.rows());
  y.noalias() = gain_ * in;
}

Summer::Summer(std::string name, std::vector<double> signs, int size)
    : Block(std::move(name)), signs_(std::move(signs)), size_(size) {
  Require(!signs_.empty(), "Summer '" + this->name() + "'", "needs at least one input");
  for (std::size_t i = 0; i < signs_.size(); ++i) {
    Require(signs_[i] == 1.0 || signs_[i] == -1.0, "Summer '" + this->name() + "' sign",
            "each sign must be +1 or -1");
    in_.push_back(DeclareInputPort("in" + std::to_string(i), size));
  }
  DeclareTimeInvariantOutputs();
  y_out_ = DeclareOutputPort("y", size);
}

void Summer::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  auto y = out[y_out_];
  std::fill(y.begin(), y.end(), 0.0);
  for (std::size_t i = 0; i < signs_.size(); ++i) {
    const auto u = c.input(in_[i]);
    for (int k = 0; k < size_; ++k)
      y[static_cast<std::size_t>(k)] += signs_[i] * u[static_cast<std::size_t>(k)];
  }
}

Integrator::Integrator(std::string name, int size, Eigen::VectorXd initial)
    : Block(std::move(name)), initial_(std::move(initial)) {
  if (initial_.size() == 0) initial_ = Eigen::VectorXd::Zero(size);
  Require(initial_.size() == size, "Integrator '" + this->name() + "'",
          "initial value must have the block's size");
  u_in_ = DeclareInputPort("u", size, /*feedthrough=*/false);
  DeclareTimeInvariantOutputs();
  y_out_ = DeclareOutputPort("y", size);
  DeclareContinuousState(size);
}

void Integrator::SetInitialState(std::span<double> xc, std::span<double>) const {
  std::copy(initial_.data(), initial_.data() + initial_.size(), xc.begin());
}

void Integrator::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  std::copy(c.xc(), c.xc() + initial_.size(), out[y_out_].begin());
}

void Integrator::CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const {
  const auto u = c.input(u_in_);
  std::copy(u.begin(), u.end(), xdot.begin());
}

Saturation::Saturation(std::string name, double lower, double upper)
    : Block(std::move(name)), lower_(lower), upper_(upper) {
  Require(lower < upper, "Saturation '" + this->name() + "'", "lower limit must be < upper");
  u_in_ = DeclareInputPort("u");
  DeclareTimeInvariantOutputs();
  y_out_ = DeclareOutputPort("y");
}

void Saturation::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  out.scalar(y_out_) = std::clamp(c.scalar_input(u_in_), lower_, upper_);
}

Quantizer::Quantizer(std::string name, double quantum) : Block(std::move(name)), quantum_(quantum) {
  Require(quantum > 0 && std::isfinite(quantum), "Quantizer '" + this->name() + "'.quantum",
          "must be > 0");
  u_in_ = DeclareInputPort("u");
  DeclareTimeInvariantOutputs();
  y_out_ = DeclareOutputPort("y");
}

void Quantizer::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  out.scalar(y_out_) = quantum_ * std::round(c.scalar_input(u_in_) / quantum_);
}

SampleHold::SampleHold(std::string name, TimeNs period_ns, int size) : Block(std::move(name)) {
  u_in_ = DeclareInputPort("u", size, /*feedthrough=*/false);
  DeclareTimeInvariantOutputs();
  y_out_ = DeclareOutputPort("y", size);
  DeclareDiscreteState(size, period_ns);
}

void SampleHold::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  auto y = out[y_out_];
  std::copy(c.xd(), c.xd() + y.size(), y.begin());
}

void SampleHold::DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                                RandomStream*) const {
  const auto u = c.input(u_in_);
  std::copy(u.begin(), u.end(), xd_next.begin());
}

}  // namespace gyrolab::blocks
