// gyrolab reduce accel-sled --input FILE [--ia-pitch-deg 0] [--gravity 9.80665]
//                           [--timing-error-us 0] [--survey-error-mm 0]
//                           [--boost-g 3] [--range-nmi 5000] [--velocity-quantum-cm-per-s 0]
//                           [--json] [--out DIR]
// Sled test (docs/accelerometer/accelerometer-sled-test.md): telemetered velocity against the VMS
// station passes → K0, dK1, K2, K3 with covariance and the ballistic-missile miss distance.
#include <memory>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/reduction/accel/sled.h"
#include "gyrolab/reduction/accel/sled_record.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

struct AccelSledCli {
  std::string input, out;
  double ia_pitch_deg = 0.0, gravity = 9.80665, timing_error_us = 0.0, survey_error_mm = 0.0;
  double boost_g = 3.0, range_nmi = 5000.0, velocity_quantum_cm_per_s = 0.0;
  bool json = false;
};

int RunAccelSledReduction(const AccelSledCli& o) {
  namespace u = gyrolab::units;
  reduction::SledReductionOptions options;
  options.ia_pitch = (o.ia_pitch_deg * u::deg).si();
  options.gravity = o.gravity;
  options.timing_error_s = (o.timing_error_us * u::us).si();
  options.survey_error_m = (o.survey_error_mm * u::mm).si();
  options.boost_acceleration = (o.boost_g * u::g0).si();
  options.range_m = (o.range_nmi * u::nmi).si();
  options.velocity_quantum = (o.velocity_quantum_cm_per_s * (u::cm / u::s)).si();
  try {
    options.Validate();
  } catch (const ParameterError& e) {
    throw InputError(std::string("reduce accel-sled options: ") + e.what());
  }
  const reduction::SledRecord record = reduction::LoadSledRecordCsv(o.input);
  reduction::SledReduction r;
  try {
    r = reduction::ReduceSledTest(record, options);
  } catch (const InputError& e) {
    throw InputError(o.input + ": " + e.what());
  } catch (const ReductionError& e) {
    throw ReductionError(o.input + ": " + e.what());
  }
  nlohmann::json doc = io::ResultDocument("reduce accel-sled", r.ToFigures());
  doc["input"] = o.input;
  doc["quality_flags"] = r.quality_flags;
  doc["stations"] = r.stations;
  return Emit(o.out, o.json, doc, r.Report());
}

}  // namespace

Action AddReduceAccelSledCommand(CLI::App& reduce) {
  auto o = std::make_shared<AccelSledCli>();
  auto* cmd = reduce.add_subcommand(
      "accel-sled", "Sled test: K0, dK1, K2, K3 from telemetry vs VMS stations, miss distance");
  cmd->add_option("--input", o->input, "sled record CSV: kind,time_s,value")->required();
  cmd->add_option("--ia-pitch-deg", o->ia_pitch_deg, "IA pitch above the track, degrees");
  cmd->add_option("--gravity", o->gravity, "local gravity, m/s²");
  cmd->add_option("--timing-error-us", o->timing_error_us, "VMS timing error 1σ, µs (weights)");
  cmd->add_option("--survey-error-mm", o->survey_error_mm, "station survey error 1σ, mm");
  cmd->add_option("--boost-g", o->boost_g, "figure of merit: boost specific force, g");
  cmd->add_option("--range-nmi", o->range_nmi, "figure of merit: range, nmi");
  cmd->add_option("--velocity-quantum-cm-per-s", o->velocity_quantum_cm_per_s,
                  "counted telemetry: velocity per count, cm/s (0: not quantised)");
  cmd->add_option("--out", o->out, "directory for result.json");
  cmd->add_flag("--json", o->json, "print one JSON document on stdout");
  return [o]() { return RunAccelSledReduction(*o); };
}

}  // namespace gyrolab::cli
