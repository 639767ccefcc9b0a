#include "gyrolab/sim/diagram.h"

#include <algorithm>
#include <functional>

#include "gyrolab/core/error.h"

namespace gyrolab::sim {

int Diagram::LeafIndex(std::string_view path) const {
  for (std::size_t i = 0; i < leaves_.size(); ++i) {
    if (leaves_[i].path == path) return static_cast<int>(i);
  }
  std::string list;
  for (const auto& leaf : leaves_) list += (list.empty() ? "" : ", ") + leaf.path;
  throw WiringError("diagram '" + name() + "' has no block '" + std::string(path) +
                    "' (blocks: " + list + ")");
}

std::pair<int, int> Diagram::OutputSignal(std::string_view signal) const {
  for (std::size_t i = 0; i < output_ports().size(); ++i) {
    if (output_ports()[i].name == signal) {
      const PortRef& ref = exported_outputs_[i];
      const Leaf& leaf = leaves_[static_cast<std::size_t>(ref.leaf)];
      return {leaf.output_offsets[static_cast<std::size_t>(ref.port)],
              leaf.block->output_ports()[static_cast<std::size_t>(ref.port)].size};
    }
  }
  const auto dot = signal.rfind('.');
  if (dot == std::string_view::npos) {
    throw WiringError("diagram '" + name() + "' has no output '" + std::string(signal) +
                      "'; name an exported output or 'block/path.port'");
  }
  const Leaf& leaf = leaves_[static_cast<std::size_t>(LeafIndex(signal.substr(0, dot)))];
  const int port = leaf.block->OutputIndex(signal.substr(dot + 1));
  return {leaf.output_offsets[static_cast<std::size_t>(port)],
          leaf.block->output_ports()[static_cast<std::size_t>(port)].size};
}

namespace {
template <class Evaluation>
void EvaluateOutputs(const std::vector<Evaluation>& leaves, double time_s, TimeNs grid_ns,
                     const double* xc, const double* xd, double* signals) {
  for (const Evaluation& e : leaves) {
    const BlockContext context(e.block, time_s, grid_ns, xc + e.xc_offset, xd + e.xd_offset,
                               signals, e.input_offsets);
    e.block->CalcOutputs(context, BlockOutputs(e.block, signals, e.output_offsets));
  }
}
}  // namespace

void Diagram::CalcContinuousOutputs(double time_s, TimeNs grid_ns, const double* xc,
                                    const double* xd, double* signals) const {
  EvaluateOutputs(continuous_outputs_, time_s, grid_ns, xc, xd, signals);
}

void Diagram::CalcOutputs(double time_s, TimeNs grid_ns, const double* xc, const double* xd,
                          double* signals) const {
  EvaluateOutputs(all_outputs_, time_s, grid_ns, xc, xd, signals);
}

void Diagram::CalcDerivatives(double time_s, TimeNs grid_ns, const double* xc, const double* xd,
                              const double* signals, double* xc_dot) const {
  for (const Evaluation& e : derivatives_) {
    const BlockContext context(e.block, time_s, grid_ns, xc + e.xc_offset, xd + e.xd_offset,
                               signals, e.input_offsets);
    e.block->CalcDerivatives(
        context, std::span<double>(xc_dot + e.xc_offset, static_cast<std::size_t>(e.xc_size)));
  }
}

// ---------------------------------------------------------------------------------------------

void DiagramBuilder::AddSystem(const std::shared_ptr<const System>& system) {
  if (built_) throw WiringError("DiagramBuilder '" + name_ + "': Add after Build");
  if (!system) throw WiringError("DiagramBuilder '" + name_ + "': Add of a null system");
  for (const auto& m : members_) {
    if (m.name == system->name()) {
      throw WiringError("diagram '" + name_ + "' already has a member named '" + m.name +
                        "'; give each block a unique name");
    }
  }
  Member member{system->name(), static_cast<int>(leaves_.size()), system, nullptr};
  if (auto diagram = std::dynamic_pointer_cast<const Diagram>(system)) {
    // Inline the sub-diagram: its leaves under "name/", its connections shifted.
    member.diagram = diagram;
    for (const auto& leaf : diagram->leaves()) {
      leaves_.emplace_back(leaf.block, system->name() + "/" + leaf.path);
    }
    for (const auto& c : diagram->connections()) {
      connections_.push_back({{c.from.leaf + member.first_leaf, c.from.port},
                              {c.to.leaf + member.first_leaf, c.to.port}});
    }
  } else if (auto block = std::dynamic_pointer_cast<const Block>(system)) {
    leaves_.emplace_back(block, system->name());
  } else {
    throw WiringError("'" + system->name() + "' is neither a Block nor a Diagram");
  }
  members_.push_back(std::move(member));
}

const DiagramBuilder::Member& DiagramBuilder::FindMember(std::string_view member) const {
  for (const auto& m : members_) {
    if (m.name == member) return m;
  }
  std::string list;
  for (const auto& m : members_) list += (list.empty() ? "" : ", ") + m.name;
  throw WiringError("diagram '" + name_ + "' has no member '" + std::string(member) +
                    "' (members: " + (list.empty() ? "none" : list) + ")");
}

PortRef DiagramBuilder::ResolveOutput(std::string_view member, std::string_view port) const {
  const Member& m = FindMember(member);
  const int index = m.system->OutputIndex(port);
  if (!m.diagram) return {m.first_leaf, index};
  PortRef inner = m.diagram->exported_outputs()[static_cast<std::size_t>(index)];
  return {inner.leaf + m.first_leaf, inner.port};
}

std::vector<PortRef> DiagramBuilder::ResolveInputs(std::string_view member,
                                                   std::string_view port) const {
  const Member& m = FindMember(member);
  const int index = m.system->InputIndex(port);
  if (!m.diagram) return {{m.first_leaf, index}};
  std::vector<PortRef> refs;
  for (const auto& inner : m.diagram->exported_inputs()[static_cast<std::size_t>(index)]) {
    refs.push_back({inner.leaf + m.first_leaf, inner.port});
  }
  return refs;
}

const PortSpec& DiagramBuilder::InputSpec(const PortRef& ref) const {
  return leaves_[static_cast<std::size_t>(ref.leaf)]
      .first->input_ports()[static_cast<std::size_t>(ref.port)];
}

const PortSpec& DiagramBuilder::OutputSpec(const PortRef& ref) const {
  return leaves_[static_cast<std::size_t>(ref.leaf)]
      .first->output_ports()[static_cast<std::size_t>(ref.port)];
}

std::string DiagramBuilder::Describe(const PortRef& ref, bool input) const {
  const auto& leaf = leaves_[static_cast<std::size_t>(ref.leaf)];
  const PortSpec& spec = input ? InputSpec(ref) : OutputSpec(ref);
  return "'" + name_ + "/" + leaf.second + "." + spec.name + "' (size " +
         std::to_string(spec.size) + ")";
}

void DiagramBuilder::Connect(std::string_view from, std::string_view from_port, std::string_view to,
                             std::string_view to_port) {
  const PortRef source = ResolveOutput(from, from_port);
  for (const PortRef& target : ResolveInputs(to, to_port)) {
    if (OutputSpec(source).size != InputSpec(target).size) {
      throw WiringError("size mismatch: output " + Describe(source, false) + " → input " +
                        Describe(target, true));
    }
    connections_.push_back({source, target});
  }
}

void DiagramBuilder::ExportInput(std::string_view to, std::string_view port, std::string name) {
  std::vector<PortRef> targets = ResolveInputs(to, port);
  for (auto& [exported, refs] : exported_inputs_) {
    if (exported != name) continue;
    for (const auto& t : targets) {
      if (InputSpec(t).size != InputSpec(refs.front()).size) {
        throw WiringError("exported input '" + name + "': size mismatch with " + Describe(t, true));
      }
    }
    refs.insert(refs.end(), targets.begin(), targets.end());
    return;
  }
  exported_inputs_.emplace_back(std::move(name), std::move(targets));
}

void DiagramBuilder::ExportOutput(std::string_view from, std::string_view port, std::string name) {
  for (const auto& [exported, ref] : exported_outputs_) {
    if (exported == name) {
      throw WiringError("diagram '" + name_ + "' exports output '" + name + "' twice");
    }
  }
  exported_outputs_.emplace_back(std::move(name), ResolveOutput(from, port));
}

std::shared_ptr<const Diagram> DiagramBuilder::Build() {
  if (built_) throw WiringError("DiagramBuilder '" + name_ + "': Build called twice");
  built_ = true;
  auto diagram = std::shared_ptr<Diagram>(new Diagram(name_));
  const std::size_t n = leaves_.size();

  // Each leaf input must have exactly one source: a connection or an exported input.
  std::vector<std::vector<int>> source_count(n);
  std::vector<std::vector<PortRef>> source_of(n);
  for (std::size_t i = 0; i < n; ++i) {
    source_count[i].assign(leaves_[i].first->input_ports().size(), 0);
    source_of[i].assign(leaves_[i].first->input_ports().size(), PortRef{});
  }
  for (const auto& c : connections_) {
    auto& count = source_count[static_cast<std::size_t>(c.to.leaf)];
    if (++count[static_cast<std::size_t>(c.to.port)] > 1) {
      throw WiringError("input " + Describe(c.to, true) +
                        " is connected more than once; an input takes one source (use a Summer)");
    }
    source_of[static_cast<std::size_t>(c.to.leaf)][static_cast<std::size_t>(c.to.port)] = c.from;
  }
  for (const auto& [exported, refs] : exported_inputs_) {
    for (const auto& t : refs) {
      if (++source_count[static_cast<std::size_t>(t.leaf)][static_cast<std::size_t>(t.port)] > 1) {
        throw WiringError("input " + Describe(t, true) + " is both connected and exported as '" +
                          exported + "'");
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t p = 0; p < source_count[i].size(); ++p) {
      if (source_count[i][p] == 0) {
        throw WiringError("input " + Describe({static_cast<int>(i), static_cast<int>(p)}, true) +
                          " is not connected; connect it or export it with ExportInput");
      }
    }
  }

  // Dependency order: leaf j before leaf i when j feeds a feedthrough input of i. Depth-first
  // search with colours finds a cycle (an algebraic loop) and reports it.
  std::vector<int> colour(n, 0);  // 0 unvisited, 1 on the stack, 2 done
  std::vector<int> stack;
  std::function<void(int)> visit = [&](int i) {
    colour[static_cast<std::size_t>(i)] = 1;
    stack.push_back(i);
    const auto& ports = leaves_[static_cast<std::size_t>(i)].first->input_ports();
    for (std::size_t p = 0; p < ports.size(); ++p) {
      const PortRef src = source_of[static_cast<std::size_t>(i)][p];
      if (!ports[p].feedthrough || src.leaf < 0) continue;
      const auto j = static_cast<std::size_t>(src.leaf);
      if (colour[j] == 1) {
        std::string loop;
        auto it = std::find(stack.begin(), stack.end(), src.leaf);
        for (; it != stack.end(); ++it)
          loop += leaves_[static_cast<std::size_t>(*it)].second + " → ";
        loop += leaves_[j].second;
        throw WiringError("algebraic loop in diagram '" + name_ + "': " + loop +
                          "; break it with a block whose output does not feed through "
                          "(integrator, state-space with D = 0, sample-hold)");
      }
      if (colour[j] == 0) visit(src.leaf);
    }
    stack.pop_back();
    colour[static_cast<std::size_t>(i)] = 2;
    diagram->order_.push_back(i);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (colour[i] == 0) visit(static_cast<int>(i));
  }

  // Leaves whose outputs can change between events: continuous state, explicit time
  // dependence, or a feedthrough input from such a leaf. In dependency order, so a leaf's
  // sources are classified before it.
  {
    std::vector<bool> active(n, false);
    for (int i : diagram->order_) {
      const auto& block = *leaves_[static_cast<std::size_t>(i)].first;
      bool is_active = block.continuous_state_size() > 0 || !block.time_invariant_outputs();
      const auto& ports = block.input_ports();
      for (std::size_t p = 0; p < ports.size() && !is_active; ++p) {
        const PortRef src = source_of[static_cast<std::size_t>(i)][p];
        if (ports[p].feedthrough && src.leaf >= 0 && active[static_cast<std::size_t>(src.leaf)]) {
          is_active = true;
        }
      }
      active[static_cast<std::size_t>(i)] = is_active;
      if (is_active) diagram->continuous_order_.push_back(i);
    }
  }

  // Offsets: states per leaf; signals = [exported inputs][leaf outputs].
  int xc = 0, xd = 0, signal = 0;
  for (const auto& [exported, refs] : exported_inputs_) {
    diagram->exported_input_offsets_.push_back(signal);
    signal += InputSpec(refs.front()).size;
  }
  for (std::size_t i = 0; i < n; ++i) {
    Diagram::Leaf leaf;
    leaf.block = leaves_[i].first;
    leaf.path = leaves_[i].second;
    leaf.xc_offset = xc;
    leaf.xd_offset = xd;
    xc += leaf.block->continuous_state_size();
    xd += leaf.block->discrete_state_size();
    for (const auto& out : leaf.block->output_ports()) {
      leaf.output_offsets.push_back(signal);
      signal += out.size;
    }
    leaf.input_offsets.assign(leaf.block->input_ports().size(), -1);
    if (leaf.block->continuous_state_size() > 0) {
      diagram->derivative_leaves_.push_back(static_cast<int>(i));
    }
    diagram->leaves_.push_back(std::move(leaf));
  }
  for (const auto& c : connections_) {
    diagram->leaves_[static_cast<std::size_t>(c.to.leaf)]
        .input_offsets[static_cast<std::size_t>(c.to.port)] =
        diagram->leaves_[static_cast<std::size_t>(c.from.leaf)]
            .output_offsets[static_cast<std::size_t>(c.from.port)];
  }
  for (std::size_t e = 0; e < exported_inputs_.size(); ++e) {
    const auto& [exported, refs] = exported_inputs_[e];
    diagram->AddInputPort(exported, InputSpec(refs.front()).size,
                          InputSpec(refs.front()).feedthrough);
    diagram->exported_inputs_.push_back(refs);
    for (const auto& t : refs) {
      diagram->leaves_[static_cast<std::size_t>(t.leaf)]
          .input_offsets[static_cast<std::size_t>(t.port)] = diagram->exported_input_offsets_[e];
    }
  }
  for (const auto& [exported, ref] : exported_outputs_) {
    diagram->AddOutputPort(exported, OutputSpec(ref).size);
    diagram->exported_outputs_.push_back(ref);
  }
  diagram->connections_ = connections_;
  auto evaluation = [&](int i) {
    const Diagram::Leaf& leaf = diagram->leaves_[static_cast<std::size_t>(i)];
    return Diagram::Evaluation{leaf.block.get(),
                               leaf.input_offsets.data(),
                               leaf.output_offsets.data(),
                               leaf.xc_offset,
                               leaf.xd_offset,
                               leaf.block->continuous_state_size()};
  };
  for (int i : diagram->order_) diagram->all_outputs_.push_back(evaluation(i));
  for (int i : diagram->continuous_order_) diagram->continuous_outputs_.push_back(evaluation(i));
  for (int i : diagram->derivative_leaves_) diagram->derivatives_.push_back(evaluation(i));
  diagram->xc_size_ = xc;
  diagram->xd_size_ = xd;
  diagram->signal_size_ = signal;
  return diagram;
}

}  // namespace gyrolab::sim
