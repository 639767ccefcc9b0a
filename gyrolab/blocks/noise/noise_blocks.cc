#include "gyrolab/blocks/noise/noise_blocks.h"

#include <cmath>

#include "gyrolab/blocks/noise/gauss_markov.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/random.h"

namespace gyrolab::blocks {
namespace {
void RequireNoisePeriod(const std::string& name, TimeNs period_ns) {
  Require(period_ns > 0, name + ".period", "must be > 0 ns");
}
}  // namespace

WhiteNoise::WhiteNoise(std::string name, double density, TimeNs period_ns)
    : Block(std::move(name)) {
  Require(density >= 0 && std::isfinite(density), this->name() + ".density", "must be >= 0");
  RequireNoisePeriod(this->name(), period_ns);
  // σ_held = N/√Δt so that the mean over τ has variance N²/τ.
  sigma_ = density / std::sqrt(NsToSeconds(period_ns));
  DeclareTimeInvariantOutputs();
  y_out_ = DeclareOutputPort("y");
  DeclareDiscreteState(1, period_ns);
  UseRandomStream();
}

void WhiteNoise::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  out.scalar(y_out_) = c.xd()[0];
}

void WhiteNoise::DiscreteUpdate(const sim::BlockContext&, std::span<double> xd_next,
                                RandomStream* random) const {
  xd_next[0] = sigma_ * random->Gaussian();
}

RandomWalk::RandomWalk(std::string name, double coefficient, TimeNs period_ns, double initial)
    : Block(std::move(name)), initial_(initial) {
  Require(coefficient >= 0 && std::isfinite(coefficient), this->name() + ".coefficient",
          "must be >= 0");
  RequireNoisePeriod(this->name(), period_ns);
  step_sigma_ = coefficient * std::sqrt(NsToSeconds(period_ns));
  DeclareTimeInvariantOutputs();
  y_out_ = DeclareOutputPort("y");
  DeclareDiscreteState(1, period_ns);
  UseRandomStream();
}

void RandomWalk::SetInitialState(std::span<double>, std::span<double> xd) const {
  xd[0] = initial_;
}

void RandomWalk::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  out.scalar(y_out_) = c.xd()[0];
}

void RandomWalk::DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                                RandomStream* random) const {
  // The value held over the first interval is the initial value.
  xd_next[0] = c.time_ns() == discrete_offset_ns() ? c.xd()[0]
                                                   : c.xd()[0] + step_sigma_ * random->Gaussian();
}

GaussMarkov::GaussMarkov(std::string name, double sigma, double correlation_time_s,
                         TimeNs period_ns)
    : Block(std::move(name)), sigma_(sigma) {
  Require(sigma >= 0 && std::isfinite(sigma), this->name() + ".sigma", "must be >= 0");
  Require(correlation_time_s > 0 && std::isfinite(correlation_time_s),
          this->name() + ".correlation_time", "must be > 0 s");
  RequireNoisePeriod(this->name(), period_ns);
  const GaussMarkovStep step =
      DiscretiseGaussMarkov(sigma, correlation_time_s, NsToSeconds(period_ns));
  phi_ = step.phi;
  drive_sigma_ = step.drive_sigma;
  // xd = [value, started flag].
  DeclareTimeInvariantOutputs();
  y_out_ = DeclareOutputPort("y");
  DeclareDiscreteState(2, period_ns);
  UseRandomStream();
}

void GaussMarkov::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  out.scalar(y_out_) = c.xd()[0];
}

void GaussMarkov::DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                                 RandomStream* random) const {
  const double w = random->Gaussian();
  if (c.xd()[1] == 0.0) {
    xd_next[0] = sigma_ * w;  // stationary start
    xd_next[1] = 1.0;
  } else {
    xd_next[0] = phi_ * c.xd()[0] + drive_sigma_ * w;
    xd_next[1] = 1.0;
  }
}

}  // namespace gyrolab::blocks
