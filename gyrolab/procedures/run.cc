#include "gyrolab/procedures/run.h"

#include <cmath>
#include <variant>

#include "gyrolab/core/contracts.h"
#include "gyrolab/lab/test_stand.h"

namespace gyrolab::procedures {

records::TestRecord Run(const Procedure& procedure, const lab::TestRig& rig,
                        const RunOptions& options) {
  procedure.Validate();
  sim::Simulator simulator(rig.diagram, options.simulator, options.seed);

  // One log per probe at the (common) record sample period, anchored at t = 0.
  TimeNs period_ns = 0;
  for (const Step& step : procedure.steps) {
    if (const auto* r = std::get_if<Record>(&step.action))
      period_ns = SecondsToNs(r->sample_period_s);
  }
  std::vector<sim::SignalLog*> readout_logs, truth_logs;
  for (const auto& p : options.readouts)
    readout_logs.push_back(&simulator.AddLog(p.signal, period_ns));
  for (const auto& p : options.truth) truth_logs.push_back(&simulator.AddLog(p.signal, period_ns));

  records::TestRecord record;
  record.procedure = procedure.name;
  record.site = rig.site;
  for (const auto& p : options.readouts) record.readouts.push_back({p.quantity, {}});
  for (const auto& p : options.truth) record.truth.push_back({p.quantity, {}});

  records::GyroOrientation orientation;
  for (const Step& step : procedure.steps) {
    const TimeNs start = simulator.context().time_ns();
    if (const auto* move = std::get_if<MoveTo>(&step.action)) {
      orientation = move->orientation;
      Require(!rig.attitude_input.empty(),
              "procedure '" + procedure.name + "' step '" + step.label + "'",
              "MoveTo needs a fixture with a case_attitude input (a test stand); command this "
              "fixture with Command steps");
      simulator.context().FixInput(
          rig.attitude_input, lab::TestStand::AttitudeCommand(orientation.ia_n, orientation.oa_n));
      continue;
    }
    if (const auto* command = std::get_if<Command>(&step.action)) {
      simulator.context().FixInput(
          command->input,
          Eigen::Map<const Eigen::VectorXd>(command->value.data(),
                                            static_cast<Eigen::Index>(command->value.size())));
      continue;
    }
    if (const auto* dwell = std::get_if<Dwell>(&step.action)) {
      simulator.AdvanceTo(start + SecondsToNs(dwell->duration_s));
      continue;
    }
    const auto& rec = std::get<Record>(step.action);
    const TimeNs end = start + SecondsToNs(rec.duration_s);
    simulator.AdvanceTo(end);
    // Samples at log times in [start, end).
    records::Segment segment;
    segment.label = step.label;
    segment.position = step.position;
    segment.orientation = orientation;
    segment.begin = record.time_s.size();
    const auto& times =
        readout_logs.empty() ? truth_logs.front()->times_ns() : readout_logs.front()->times_ns();
    std::size_t first = 0;
    while (first < times.size() && times[first] < start) ++first;
    std::size_t last = first;
    while (last < times.size() && times[last] < end) ++last;
    for (std::size_t k = first; k < last; ++k) record.time_s.push_back(NsToSeconds(times[k]));
    auto copy = [&](const std::vector<Probe>& probes, const std::vector<sim::SignalLog*>& logs,
                    std::vector<records::Channel>& channels) {
      for (std::size_t c = 0; c < probes.size(); ++c) {
        for (std::size_t k = first; k < last; ++k) {
          channels[c].values.push_back(
              logs[c]->sample(k)[static_cast<std::size_t>(probes[c].component)]);
        }
      }
    };
    copy(options.readouts, readout_logs, record.readouts);
    copy(options.truth, truth_logs, record.truth);
    segment.end = record.time_s.size();
    record.segments.push_back(std::move(segment));
  }
  record.Validate();
  return record;
}

}  // namespace gyrolab::procedures
