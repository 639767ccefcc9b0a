#pragma once
// Block: a leaf of a simulation diagram. Immutable after construction (architecture principle
// 3): its parameters are fixed, its state lives in the simulator's Context, so RK4 trial
// evaluations are side-effect free, Monte Carlo copies contexts not blocks, and threads may
// share blocks.
//
// A block declares, in its constructor:
//  - input ports (with a feedthrough flag) and output ports of fixed size, keeping the
//    InputPort / OutputPort handles Declare…Port returns (sim/port.h) as members: CalcOutputs,
//    CalcDerivatives and DiscreteUpdate reach ports only through them;
//  - a continuous state x_c of fixed size, evolved by the simulator from CalcDerivatives;
//  - optionally a discrete state x_d updated every `period` ns on the integer-ns grid
//    (offset + k·period) by DiscreteUpdate. Random numbers are drawn only there
//    (sample-and-hold), from the block's own stream, never in CalcDerivatives.
#include <span>
#include <string>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/time.h"
#include "gyrolab/sim/port.h"
#include "gyrolab/sim/system.h"

namespace gyrolab {
// Declared only: blocks that draw include gyrolab/core/random.h (keeps pcg out of every block).
class RandomStream;
}  // namespace gyrolab

namespace gyrolab::sim {

// What a block sees when it is evaluated: time, its own states and its inputs, read through
// the block's own InputPort handles.
class BlockContext {
 public:
  BlockContext(const System* block, double time_s, TimeNs time_ns, const double* xc,
               const double* xd, const double* signals, const int* input_offsets)
      : block_(block),
        time_s_(time_s),
        time_ns_(time_ns),
        xc_(xc),
        xd_(xd),
        signals_(signals),
        input_offsets_(input_offsets) {}

  // The block being evaluated.
  const System* block() const { return block_; }
  // Time of this evaluation in seconds (RK stage times lie between grid points).
  double time_s() const { return time_s_; }
  // Time of the last grid point, ns (the discrete-update time inside DiscreteUpdate).
  TimeNs time_ns() const { return time_ns_; }
  const double* xc() const { return xc_; }
  const double* xd() const { return xd_; }
  std::span<const double> input(InputPort port) const {
    GYROLAB_ASSERT(port.owner() == block_);
    return {signals_ + input_offsets_[port.index()], static_cast<std::size_t>(port.size())};
  }
  double scalar_input(InputPort port) const {
    GYROLAB_ASSERT(port.owner() == block_ && port.size() == 1);
    return signals_[input_offsets_[port.index()]];
  }

 private:
  const System* block_;
  double time_s_;
  TimeNs time_ns_;
  const double* xc_;
  const double* xd_;
  const double* signals_;
  const int* input_offsets_;
};

// Where a block writes its outputs, through its own OutputPort handles.
class BlockOutputs {
 public:
  BlockOutputs(const System* block, double* signals, const int* output_offsets)
      : block_(block), signals_(signals), output_offsets_(output_offsets) {}
  // The block being evaluated.
  const System* block() const { return block_; }
  std::span<double> operator[](OutputPort port) const {
    GYROLAB_ASSERT(port.owner() == block_);
    return {signals_ + output_offsets_[port.index()], static_cast<std::size_t>(port.size())};
  }
  double& scalar(OutputPort port) const {
    GYROLAB_ASSERT(port.owner() == block_ && port.size() == 1);
    return signals_[output_offsets_[port.index()]];
  }

 private:
  const System* block_;
  double* signals_;
  const int* output_offsets_;
};

class Block : public System {
 public:
  using System::System;

  int continuous_state_size() const { return continuous_state_size_; }
  int discrete_state_size() const { return discrete_state_size_; }
  TimeNs discrete_period_ns() const { return discrete_period_ns_; }  // 0: no discrete update
  TimeNs discrete_offset_ns() const { return discrete_offset_ns_; }
  bool uses_random_stream() const { return uses_random_stream_; }
  // True when y = g(x_c, x_d, u) does not read time directly (see DeclareTimeInvariantOutputs).
  bool time_invariant_outputs() const { return time_invariant_outputs_; }

  // Initial states; default zero.
  virtual void SetInitialState(std::span<double> xc, std::span<double> xd) const;
  // y = g(t, x_c, x_d, u). Must not read inputs declared without feedthrough.
  virtual void CalcOutputs(const BlockContext& context, const BlockOutputs& outputs) const = 0;
  // ẋ_c = f(t, x_c, x_d, u). Deterministic: no random draws here.
  virtual void CalcDerivatives(const BlockContext& context, std::span<double> xc_dot) const;
  // x_d⁺ = h(t_k, x_c, x_d, u, w_k) at each grid time t_k; `random` is null unless the block
  // declared UseRandomStream().
  virtual void DiscreteUpdate(const BlockContext& context, std::span<double> xd_next,
                              RandomStream* random) const;

 protected:
  // Declares a named port and returns its handle; keep it as a member (set here, in the
  // constructor) and read or write the port only through it.
  InputPort DeclareInputPort(std::string port, int size = 1, bool feedthrough = true) {
    return {this, AddInputPort(std::move(port), size, feedthrough), size};
  }
  OutputPort DeclareOutputPort(std::string port, int size = 1) {
    return {this, AddOutputPort(std::move(port), size), size};
  }
  void DeclareContinuousState(int size);
  void DeclareDiscreteState(int size, TimeNs period_ns, TimeNs offset_ns = 0);
  void UseRandomStream() { uses_random_stream_ = true; }
  // Promise that CalcOutputs does not read context.time_s(): outputs change only through the
  // states and inputs. Blocks without continuous state whose feedthrough inputs are all
  // piecewise constant then have piecewise-constant outputs, and the simulator evaluates them
  // only at events, not at every Runge-Kutta stage.
  void DeclareTimeInvariantOutputs() { time_invariant_outputs_ = true; }

 private:
  int continuous_state_size_ = 0;
  int discrete_state_size_ = 0;
  TimeNs discrete_period_ns_ = 0;
  TimeNs discrete_offset_ns_ = 0;
  bool uses_random_stream_ = false;
  bool time_invariant_outputs_ = false;
};

}  // namespace gyrolab::sim
