#include "gyrolab/lab/rig.h"

#include <algorithm>

#include "gyrolab/lab/fixture.h"
#include "gyrolab/lab/integrating_meter.h"

namespace gyrolab::lab {

TestRig Mount(const std::shared_ptr<const sim::System>& instrument,
              const std::shared_ptr<const sim::System>& fixture, const earth::Site& site,
              const std::vector<MeterReadout>& meters,
              const std::vector<FixtureFeedback>& feedback) {
  sim::DiagramBuilder b("rig");
  b.Add(fixture);
  b.Add(instrument);
  const std::string& f = fixture->name();
  const std::string& u = instrument->name();
  b.Connect(f, kCaseRatePort, u, "w_ib_c");
  b.Connect(f, kCaseSpecificForcePort, u, "f_ib_c");
  for (const auto& link : feedback) b.Connect(u, link.instrument_output, f, link.fixture_input);
  // Instrument inputs other than the case inputs (a lab current supply, a turn-on bias) are
  // rig inputs under their own names, for Command steps.
  for (const auto& port : instrument->input_ports()) {
    if (port.name != "w_ib_c" && port.name != "f_ib_c") b.ExportInput(u, port.name, port.name);
  }
  std::string attitude_input;
  for (const auto& port : fixture->input_ports()) {
    const bool fed = std::any_of(feedback.begin(), feedback.end(), [&](const FixtureFeedback& l) {
      return l.fixture_input == port.name;
    });
    if (fed) continue;
    b.ExportInput(f, port.name, port.name);
    if (port.name == "case_attitude") attitude_input = port.name;
  }
  for (const auto& port : instrument->output_ports()) {
    const auto meter = std::find_if(meters.begin(), meters.end(),
                                    [&](const MeterReadout& m) { return m.signal == port.name; });
    if (meter == meters.end()) {
      b.ExportOutput(u, port.name, port.name);
      continue;
    }
    const std::string meter_name = port.name + "_meter";
    b.Add(std::make_shared<IntegratingMeter>(meter_name, meter->period_ns));
    b.Connect(u, port.name, meter_name, "u");
    b.ExportOutput(meter_name, "mean", port.name);
    b.ExportOutput(u, port.name, port.name + "_instantaneous");
  }
  for (const auto& port : fixture->output_ports()) {
    if (port.name == kCaseRatePort) {
      b.ExportOutput(f, port.name, "case_rate");
    } else if (port.name == kCaseSpecificForcePort) {
      b.ExportOutput(f, port.name, "case_specific_force");
    } else {
      b.ExportOutput(f, port.name, f + "_" + port.name);
    }
  }
  return {b.Build(), site, attitude_input};
}

TestRig MountOnTestStand(const std::shared_ptr<const sim::System>& instrument,
                         const TestStandParameters& stand,
                         const std::vector<MeterReadout>& meters) {
  return Mount(instrument, std::make_shared<TestStand>("stand", stand), stand.site, meters);
}

}  // namespace gyrolab::lab
