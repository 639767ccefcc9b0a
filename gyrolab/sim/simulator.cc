#include "gyrolab/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "gyrolab/core/contracts.h"

namespace gyrolab::sim {

void SimulatorOptions::Validate() const {
  Require(step_ns > 0, "SimulatorOptions.step_ns = " + std::to_string(step_ns), "must be > 0 ns");
  Require(max_step_ns >= step_ns || integrator == Integrator::kRungeKutta4,
          "SimulatorOptions.max_step_ns", "must be >= step_ns");
  Require(relative_tolerance > 0 && absolute_tolerance > 0, "SimulatorOptions tolerances",
          "relative_tolerance and absolute_tolerance must be > 0");
}

Simulator::Simulator(std::shared_ptr<const Diagram> diagram, const SimulatorOptions& options,
                     std::uint64_t seed)
    : diagram_(std::move(diagram)), options_(options), context_(diagram_, seed) {
  options_.Validate();
  const auto n = diagram_->continuous_state_size();
  for (auto& k : k_) k = Eigen::VectorXd::Zero(n);
  x_trial_ = Eigen::VectorXd::Zero(n);
  xd_next_ = Eigen::VectorXd::Zero(diagram_->discrete_state_size());
  dp_step_ns_ = options_.step_ns;
  for (std::size_t i = 0; i < diagram_->leaves().size(); ++i) {
    const Block& block = *diagram_->leaves()[i].block;
    if (block.discrete_period_ns() > 0) schedule_.push_back({static_cast<int>(i), 0});
  }
}

SignalLog& Simulator::AddLog(std::string_view signal, TimeNs period_ns) {
  Require(period_ns > 0, "log period of '" + std::string(signal) + "'", "must be > 0 ns");
  const auto [offset, size] = diagram_->OutputSignal(signal);
  logs_.push_back({SignalLog(std::string(signal), size, period_ns), offset, context_.time_ns()});
  if (initialized_) {
    // A log added mid-run takes its first sample now.
    const double* xc = context_.continuous_state().data();
    diagram_->CalcOutputs(context_.time_s(), context_.time_ns(), xc,
                          context_.discrete_state().data(), context_.mutable_signals().data());
    logs_.back().log.Append(context_.time_ns(), context_.signals().data() + offset);
    logs_.back().next_ns += period_ns;
  }
  return logs_.back().log;
}

void Simulator::Initialize() {
  const TimeNs now = context_.time_ns();
  for (auto& s : schedule_) {
    const Block& block = *diagram_->leaves()[static_cast<std::size_t>(s.leaf)].block;
    const TimeNs period = block.discrete_period_ns();
    const TimeNs offset = block.discrete_offset_ns();
    // First grid time offset + k·period at or after now.
    const TimeNs k = now <= offset ? 0 : (now - offset + period - 1) / period;
    s.next_ns = offset + k * period;
  }
  for (auto& l : logs_) l.next_ns = std::max(l.next_ns, now);
  initialized_ = true;
  ProcessEventsAtCurrentTime();
}

TimeNs Simulator::NextEventTime() const {
  TimeNs next = std::numeric_limits<TimeNs>::max();
  for (const auto& s : schedule_) next = std::min(next, s.next_ns);
  for (const auto& l : logs_) next = std::min(next, l.next_ns);
  return next;
}

void Simulator::ProcessEventsAtCurrentTime() {
  const TimeNs now = context_.time_ns();
  const double t = NsToSeconds(now);
  double* xd = context_.discrete_state().data();
  double* signals = context_.mutable_signals().data();
  const double* xc = context_.continuous_state().data();
  bool due = false;
  for (const auto& s : schedule_) due = due || s.next_ns == now;
  if (due) {
    // All due updates see the same pre-update outputs and states.
    diagram_->CalcOutputs(t, now, xc, xd, signals);
    xd_next_ = context_.discrete_state();
    for (auto& s : schedule_) {
      if (s.next_ns != now) continue;
      const auto& leaf = diagram_->leaves()[static_cast<std::size_t>(s.leaf)];
      const Block& block = *leaf.block;
      const BlockContext context(&block, t, now, xc + leaf.xc_offset, xd + leaf.xd_offset, signals,
                                 leaf.input_offsets.data());
      block.DiscreteUpdate(context,
                           std::span<double>(xd_next_.data() + leaf.xd_offset,
                                             static_cast<std::size_t>(block.discrete_state_size())),
                           context_.random_stream(s.leaf));
      s.next_ns += block.discrete_period_ns();
    }
    context_.discrete_state() = xd_next_;
    EvaluateAll();
  }
  bool log_due = false;
  for (const auto& l : logs_) log_due = log_due || l.next_ns == now;
  if (log_due) {
    // After discrete updates the outputs were just evaluated (EvaluateAll).
    if (!due) diagram_->CalcOutputs(t, now, xc, xd, signals);
    for (auto& l : logs_) {
      if (l.next_ns != now) continue;
      for (int i = 0; i < l.log.size(); ++i) {
        if (!std::isfinite(signals[l.offset + i])) {
          throw SimulationError("non-finite value in signal '" + l.log.signal() +
                                "' at t = " + std::to_string(t) + " s");
        }
      }
      l.log.Append(now, signals + l.offset);
      l.next_ns += l.log.period_ns();
    }
  }
}

void Simulator::Derivatives(double t, TimeNs grid, const double* x, double* xdot) {
  const double* xd = context_.discrete_state().data();
  double* signals = context_.mutable_signals().data();
  // Piecewise-constant outputs were evaluated at the last event (EvaluateAll).
  diagram_->CalcContinuousOutputs(t, grid, x, xd, signals);
  diagram_->CalcDerivatives(t, grid, x, xd, signals, xdot);
}

void Simulator::StepRk4(TimeNs h_ns) {
  // Classical RK4: x⁺ = x + h/6 (k1 + 2k2 + 2k3 + k4).
  Eigen::VectorXd& x = context_.continuous_state();
  const TimeNs grid = context_.time_ns();
  const double t = NsToSeconds(grid);
  const double h = NsToSeconds(h_ns);
  // Plain loops: the state vectors are short, where Eigen's dynamic-size expression setup
  // costs more than the arithmetic.
  const Eigen::Index n = x.size();
  double* xs = x.data();
  double* xt = x_trial_.data();
  const double* k1 = k_[0].data();
  const double* k2 = k_[1].data();
  const double* k3 = k_[2].data();
  const double* k4 = k_[3].data();
  Derivatives(t, grid, xs, k_[0].data());
  for (Eigen::Index i = 0; i < n; ++i) xt[i] = xs[i] + 0.5 * h * k1[i];
  Derivatives(t + 0.5 * h, grid, xt, k_[1].data());
  for (Eigen::Index i = 0; i < n; ++i) xt[i] = xs[i] + 0.5 * h * k2[i];
  Derivatives(t + 0.5 * h, grid, xt, k_[2].data());
  for (Eigen::Index i = 0; i < n; ++i) xt[i] = xs[i] + h * k3[i];
  Derivatives(t + h, grid, xt, k_[3].data());
  for (Eigen::Index i = 0; i < n; ++i) {
    xs[i] += (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
}

double Simulator::TryDormandPrince(TimeNs h_ns) {
  // Dormand-Prince 5(4) tableau (Dormand & Prince 1980); the 5th-order solution is kept.
  static constexpr double c[7] = {0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1, 1};
  static constexpr double a[7][6] = {
      {0, 0, 0, 0, 0, 0},
      {1.0 / 5, 0, 0, 0, 0, 0},
      {3.0 / 40, 9.0 / 40, 0, 0, 0, 0},
      {44.0 / 45, -56.0 / 15, 32.0 / 9, 0, 0, 0},
      {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729, 0, 0},
      {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656, 0},
      {35.0 / 384, 0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
  // e = b5 − b4.
  static constexpr double e[7] = {71.0 / 57600,      0,          -71.0 / 16695, 71.0 / 1920,
                                  -17253.0 / 339200, 22.0 / 525, -1.0 / 40};
  Eigen::VectorXd& x = context_.continuous_state();
  const TimeNs grid = context_.time_ns();
  const double t = NsToSeconds(grid);
  const double h = NsToSeconds(h_ns);
  Derivatives(t, grid, x.data(), k_[0].data());
  for (int s = 1; s < 7; ++s) {
    x_trial_ = x;
    for (int j = 0; j < s; ++j) {
      if (a[s][j] != 0.0) x_trial_ += (h * a[s][j]) * k_[j];
    }
    Derivatives(t + c[s] * h, grid, x_trial_.data(), k_[s].data());
  }
  // x_trial_ holds the 5th-order solution (row 7 = b5, FSAL). Error estimate h·Σ e_i k_i.
  double sum = 0.0;
  const auto n = x.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    double err = 0.0;
    for (int s = 0; s < 7; ++s) err += e[s] * k_[s][i];
    err *= h;
    const double scale =
        options_.absolute_tolerance +
        options_.relative_tolerance * std::max(std::fabs(x[i]), std::fabs(x_trial_[i]));
    sum += (err / scale) * (err / scale);
  }
  const double norm = n > 0 ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
  if (norm <= 1.0) x = x_trial_;
  return norm;
}

void Simulator::CheckFinite() const {
  const Eigen::VectorXd& x = context_.continuous_state();
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (std::isfinite(x[i])) continue;
    for (const auto& leaf : diagram_->leaves()) {
      const int size = leaf.block->continuous_state_size();
      if (i < leaf.xc_offset || i >= leaf.xc_offset + size) continue;
      std::ostringstream state;
      for (int j = 0; j < size; ++j) state << (j ? ", " : "") << x[leaf.xc_offset + j];
      throw SimulationError(
          "non-finite continuous state at t = " + std::to_string(context_.time_s()) +
          " s in block '" + leaf.path + "' (state: [" + state.str() +
          "]); the model diverged — check its parameters and the step size");
    }
  }
}

void Simulator::EvaluateAll() {
  diagram_->CalcOutputs(context_.time_s(), context_.time_ns(), context_.continuous_state().data(),
                        context_.discrete_state().data(), context_.mutable_signals().data());
}

void Simulator::AdvanceTo(TimeNs end_ns) {
  if (end_ns < context_.time_ns()) {
    throw ParameterError("Simulator::AdvanceTo: end time is before the current time");
  }
  if (!initialized_) Initialize();
  // The context may have been edited (FixInput, states) since the last call.
  EvaluateAll();
  const bool has_state = diagram_->continuous_state_size() > 0;
  while (context_.time_ns() < end_ns) {
    const TimeNs now = context_.time_ns();
    const TimeNs next_event = NextEventTime();
    const TimeNs limit = std::min(end_ns, next_event);
    if (!has_state) {
      context_.set_time_ns(limit);
    } else if (options_.integrator == Integrator::kRungeKutta4) {
      const TimeNs h = std::min(options_.step_ns, limit - now);
      StepRk4(h);
      context_.set_time_ns(now + h);
      ++steps_;
    } else {
      // Adaptive: shrink on rejection, grow by the 5th-root rule (safety 0.9, factor 0.2-5).
      while (true) {
        const TimeNs h = std::min(dp_step_ns_, limit - now);
        const double norm = TryDormandPrince(h);
        const double factor = norm == 0.0 ? 5.0 : std::clamp(0.9 * std::pow(norm, -0.2), 0.2, 5.0);
        const TimeNs proposed =
            std::clamp(static_cast<TimeNs>(std::llround(static_cast<double>(h) * factor)),
                       TimeNs{1}, options_.max_step_ns);
        if (norm <= 1.0) {
          context_.set_time_ns(now + h);
          // A step clipped short by an event keeps the step size it was clipped from, unless
          // even the short step was near the tolerance.
          if (h == dp_step_ns_) {
            dp_step_ns_ = proposed;
          } else if (proposed < h) {
            dp_step_ns_ = std::min(dp_step_ns_, proposed);
          }
          ++steps_;
          break;
        }
        ++rejected_;
        if (h <= 1) {
          throw SimulationError(
              "Dormand-Prince step fell to 1 ns at t = " + std::to_string(context_.time_s()) +
              " s; the system is too stiff or discontinuous for the tolerance");
        }
        dp_step_ns_ = std::min(proposed, h - 1);
      }
    }
    if (has_state) CheckFinite();
    if (context_.time_ns() == next_event) ProcessEventsAtCurrentTime();
  }
}

std::span<const double> Simulator::Evaluate(std::string_view signal) {
  const auto [offset, size] = diagram_->OutputSignal(signal);
  diagram_->CalcOutputs(context_.time_s(), context_.time_ns(), context_.continuous_state().data(),
                        context_.discrete_state().data(), context_.mutable_signals().data());
  return {context_.signals().data() + offset, static_cast<std::size_t>(size)};
}

}  // namespace gyrolab::sim
