#pragma once
// Diagram: blocks wired output → input, built and checked by DiagramBuilder. A Diagram is a
// System, so it can be added to another builder, which inlines its blocks under its name
// ("rig/gyro/float"). Once built it is immutable; all mutable data lives in a Context.
//
// Evaluation: the blocks are sorted so that every block whose output feeds a feedthrough
// input of another is evaluated first; all port values live in one flat signal buffer.
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gyrolab/core/time.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::sim {

struct PortRef {
  int leaf = -1;
  int port = -1;
};

struct Connection {
  PortRef from;  // an output port
  PortRef to;    // an input port
};

class Diagram : public System {
 public:
  struct Leaf {
    std::shared_ptr<const Block> block;
    std::string path;                // "rig/gyro/float"
    int xc_offset = 0;               // into the diagram's continuous state
    int xd_offset = 0;               // into the diagram's discrete state
    std::vector<int> input_offsets;  // into the signal buffer, per input port
    std::vector<int> output_offsets;
  };

  const std::vector<Leaf>& leaves() const { return leaves_; }
  const std::vector<int>& evaluation_order() const { return order_; }
  const std::vector<Connection>& connections() const { return connections_; }
  // Targets of each exported input (index = input port) and source of each exported output.
  const std::vector<std::vector<PortRef>>& exported_inputs() const { return exported_inputs_; }
  const std::vector<PortRef>& exported_outputs() const { return exported_outputs_; }

  int continuous_state_size() const { return xc_size_; }
  int discrete_state_size() const { return xd_size_; }
  int signal_size() const { return signal_size_; }
  // Signal-buffer offset of exported input `port` (exported inputs occupy the buffer's front;
  // a root diagram's inputs are set with Context::FixInput).
  int exported_input_offset(int port) const { return exported_input_offsets_[port]; }

  // Leaf index of the block at `path`; throws WiringError listing the paths.
  int LeafIndex(std::string_view path) const;
  // Signal-buffer offset and size of an output named either by an exported output name or by
  // "block/path.port". Throws WiringError when there is none.
  std::pair<int, int> OutputSignal(std::string_view name) const;

  // Evaluates every block's outputs at (t, x) into `signals`, in dependency order.
  void CalcOutputs(double time_s, TimeNs grid_ns, const double* xc, const double* xd,
                   double* signals) const;
  // Evaluates only the blocks whose outputs can change between events (continuous state, time
  // dependence, or fed through from such a block); the others' outputs in `signals` must be
  // current (from CalcOutputs after the last event).
  void CalcContinuousOutputs(double time_s, TimeNs grid_ns, const double* xc, const double* xd,
                             double* signals) const;
  // Leaves evaluated by CalcContinuousOutputs, in dependency order.
  const std::vector<int>& continuous_order() const { return continuous_order_; }
  // ẋ for every block with continuous state; `signals` must hold CalcOutputs at the same (t, x).
  void CalcDerivatives(double time_s, TimeNs grid_ns, const double* xc, const double* xd,
                       const double* signals, double* xc_dot) const;

 private:
  friend class DiagramBuilder;
  explicit Diagram(std::string name) : System(std::move(name)) {}

  std::vector<Leaf> leaves_;
  std::vector<int> order_;
  std::vector<int> continuous_order_;
  // Flattened per-leaf data for the evaluation loops (pointers into leaves_, which never
  // changes after Build): no shared_ptr or vector indirection on the hot path.
  struct Evaluation {
    const Block* block;
    const int* input_offsets;
    const int* output_offsets;
    int xc_offset, xd_offset, xc_size;
  };
  std::vector<Evaluation> all_outputs_, continuous_outputs_, derivatives_;
  std::vector<int> derivative_leaves_;
  std::vector<Connection> connections_;
  std::vector<std::vector<PortRef>> exported_inputs_;
  std::vector<PortRef> exported_outputs_;
  std::vector<int> exported_input_offsets_;
  int xc_size_ = 0;
  int xd_size_ = 0;
  int signal_size_ = 0;
};

// Builds a Diagram and checks its wiring. Build() rejects size mismatches, unconnected or
// doubly connected inputs, and algebraic loops (a cycle through feedthrough inputs), each
// with a message naming the blocks and ports.
class DiagramBuilder {
 public:
  explicit DiagramBuilder(std::string name) : name_(std::move(name)) {}

  // Adds a Block or a Diagram; names must be unique in this builder. Returns `system`.
  template <class T>
  std::shared_ptr<const T> Add(std::shared_ptr<const T> system) {
    AddSystem(system);
    return system;
  }
  template <class T>
  std::shared_ptr<const T> Add(std::shared_ptr<T> system) {
    return Add(std::shared_ptr<const T>(std::move(system)));
  }

  // Wires output `from_port` of `from` to input `to_port` of `to`.
  void Connect(std::string_view from, std::string_view from_port, std::string_view to,
               std::string_view to_port);
  // Makes input `port` of `to` an input `name` of the built diagram. Exporting several inputs
  // under one name fans the diagram input out to all of them.
  void ExportInput(std::string_view to, std::string_view port, std::string name);
  // Makes output `port` of `from` an output `name` of the built diagram.
  void ExportOutput(std::string_view from, std::string_view port, std::string name);

  std::shared_ptr<const Diagram> Build();

 private:
  struct Member {
    std::string name;
    int first_leaf = 0;  // a Block is one leaf; a Diagram contributes its leaves
    std::shared_ptr<const System> system;
    std::shared_ptr<const Diagram> diagram;  // null for a Block
  };

  void AddSystem(const std::shared_ptr<const System>& system);
  const Member& FindMember(std::string_view name) const;
  PortRef ResolveOutput(std::string_view member, std::string_view port) const;
  std::vector<PortRef> ResolveInputs(std::string_view member, std::string_view port) const;
  const PortSpec& InputSpec(const PortRef& ref) const;
  const PortSpec& OutputSpec(const PortRef& ref) const;
  std::string Describe(const PortRef& ref, bool input) const;

  std::string name_;
  std::vector<Member> members_;
  std::vector<std::pair<std::shared_ptr<const Block>, std::string>> leaves_;  // block, path
  std::vector<Connection> connections_;
  std::vector<std::pair<std::string, std::vector<PortRef>>> exported_inputs_;
  std::vector<std::pair<std::string, PortRef>> exported_outputs_;
  bool built_ = false;
};

}  // namespace gyrolab::sim
