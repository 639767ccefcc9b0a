#include "gyrolab/procedures/procedure.h"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/records/six_position.h"

namespace gyrolab::procedures {

void Procedure::Validate() const {
  Require(!steps.empty(), "procedure '" + name + "'", "has no steps");
  bool moved = false;
  double period = 0.0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Step& step = steps[i];
    const std::string where =
        "procedure '" + name + "' step " + std::to_string(i + 1) + " ('" + step.label + "')";
    if (const auto* move = std::get_if<MoveTo>(&step.action)) {
      const auto& o = move->orientation;
      Require(std::fabs(o.ia_n.norm() - 1) < 1e-9 && std::fabs(o.oa_n.norm() - 1) < 1e-9 &&
                  std::fabs(o.ia_n.dot(o.oa_n)) < 1e-9,
              where, "IA and OA must be orthogonal unit vectors");
      moved = true;
    } else if (const auto* command = std::get_if<Command>(&step.action)) {
      Require(!command->input.empty() && !command->value.empty(), where,
              "a command needs an input name and a value");
      for (double v : command->value)
        Require(std::isfinite(v), where, "command value must be finite");
      moved = true;
    } else if (const auto* dwell = std::get_if<Dwell>(&step.action)) {
      Require(dwell->duration_s > 0 && std::isfinite(dwell->duration_s), where,
              "dwell duration must be > 0 s");
    } else {
      const auto& record = std::get<Record>(step.action);
      Require(moved, where, "records before any MoveTo or Command: the fixture state is undefined");
      Require(record.duration_s > 0 && record.sample_period_s > 0 &&
                  std::isfinite(record.duration_s) && std::isfinite(record.sample_period_s),
              where, "record duration and sample period must be > 0 s");
      Require(period == 0.0 || period == record.sample_period_s, where,
              "every Record step must use the same sample period");
      period = record.sample_period_s;
      const double samples = record.duration_s / record.sample_period_s;
      Require(std::fabs(samples - std::round(samples)) < 1e-9 && samples >= 1, where,
              "duration must be a whole number (>= 1) of sample periods");
    }
  }
}

std::string Procedure::Describe() const {
  std::string sheet = "Procedure: " + name + "\n";
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Step& step = steps[i];
    std::string action;
    if (const auto* move = std::get_if<MoveTo>(&step.action)) {
      action = "move: " + records::OrientationLabel(move->orientation);
    } else if (const auto* command = std::get_if<Command>(&step.action)) {
      action = fmt::format("set {} = {:g}", command->input, fmt::join(command->value, ", "));
    } else if (const auto* dwell = std::get_if<Dwell>(&step.action)) {
      action = fmt::format("settle {:g} s", dwell->duration_s);
    } else {
      const auto& r = std::get<Record>(step.action);
      action = fmt::format("record {:g} s at {:g} Hz", r.duration_s, 1.0 / r.sample_period_s);
    }
    sheet += fmt::format("{:3d}. {:<40} {}\n", i + 1, step.label, action);
  }
  return sheet;
}

}  // namespace gyrolab::procedures
