// gyrolab reduce accel-vibration --input FILE [--loop-frequency-hz F --loop-damping Z]
//                                [--batches N] [--latitude DEG] [--gravity MPS2] [--json]
//                                [--out DIR]
// Vibration-induced error and cross-axis vibration of an accelerometer on the shaker
// (docs/accelerometer/accelerometer-vibration.md): current_mA,
// readout_table_acceleration_{ia,pa,ha}_mps2 and time_s; one position per dwell, the vibration-off
// reference among them.
#include <cmath>
#include <memory>
#include <string>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/accel/vibration_rectification.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

namespace ra = gyrolab::reduction::accel;

struct AccelVibrationCli {
  std::string input, out;
  double loop_frequency_hz = 0.0, loop_damping = 0.0;
  double latitude_deg = std::nan(""), gravity_mps2 = 0.0;
  int batches = 10;
  bool json = false;
};

int RunAccelVibrationReduction(const AccelVibrationCli& o) {
  ra::VibrationRectificationOptions options;
  options.loop_natural_frequency_hz = o.loop_frequency_hz;
  options.loop_damping_ratio = o.loop_damping;
  options.batches = o.batches;
  try {
    options.Validate();
  } catch (const ParameterError& e) {
    throw InputError(std::string("reduce accel-vibration options: ") + e.what() +
                     " (--loop-frequency-hz, --loop-damping, --batches)");
  }
  const bool latitude_given = !std::isnan(o.latitude_deg);
  records::TestRecord record = records::LoadRecordCsv(o.input, latitude_given);
  if (latitude_given) {
    if (!(o.latitude_deg >= -90.0 && o.latitude_deg <= 90.0)) {
      throw InputError("--latitude " + std::to_string(o.latitude_deg) +
                       ": must be within [-90, 90] degrees north");
    }
    record.site.latitude_rad = (o.latitude_deg * units::deg).si();
  }
  if (o.gravity_mps2 != 0.0) record.site.gravity_mps2 = o.gravity_mps2;
  record.site.Validate();
  if (record.source.empty()) record.source = o.input;
  ra::VibrationRectificationResult r;
  try {
    r = ra::ReduceVibrationRectification(record, options);
  } catch (const ReductionError& e) {
    const std::string what = e.what();
    throw ReductionError(what.rfind(o.input, 0) == 0 ? what : o.input + ": " + what);
  } catch (const InputError& e) {
    const std::string what = e.what();
    throw InputError(what.rfind(o.input, 0) == 0 ? what : o.input + ": " + what);
  }
  nlohmann::json doc = io::ResultDocument("reduce accel-vibration", r.ToFigures());
  doc["input"] = o.input;
  doc["quality_flags"] = r.quality_flags;
  nlohmann::json dwells = nlohmann::json::array();
  for (const ra::RectificationSegment& s : r.segments) {
    dwells.push_back({{"position", s.position},
                      {"frequency_hz", s.frequency_hz},
                      {"amplitude_g", s.amplitude / units::g0.si()},
                      {"angle_deg", units::DegreesFromRadians(s.angle_rad)},
                      {"error_ug", s.error.value / units::ug.si()},
                      {"error_sigma_ug", s.error.uncertainty / units::ug.si()}});
  }
  doc["dwells"] = dwells;
  return Emit(o.out, o.json, doc, r.Report());
}

}  // namespace

Action AddReduceAccelVibrationCommand(CLI::App& reduce) {
  auto o = std::make_shared<AccelVibrationCli>();
  auto* cmd = reduce.add_subcommand(
      "accel-vibration",
      "Accelerometer vibration-induced error and cross-axis vibration on a shaker (pp. 62-63)");
  cmd->add_option("--input", o->input,
                  "record CSV: time_s, position, current_mA, "
                  "readout_table_acceleration_{ia,pa,ha}_mps2")
      ->required();
  cmd->add_option("--loop-frequency-hz", o->loop_frequency_hz,
                  "capture-loop natural frequency f_n (frequency-response test); 0: no "
                  "separation into the three causes");
  cmd->add_option("--loop-damping", o->loop_damping, "capture-loop damping ratio ζ (with f_n)");
  cmd->add_option("--batches", o->batches, "at most this many whole-cycle batches per dwell (σ)")
      ->default_val(10);
  cmd->add_option("--latitude", o->latitude_deg,
                  "site latitude, degrees north (default: the file's latitude_deg)");
  cmd->add_option("--gravity", o->gravity_mps2, "local gravity, m/s² (default WGS84 normal)");
  cmd->add_option("--out", o->out, "directory for result.json");
  cmd->add_flag("--json", o->json, "print one JSON document on stdout");
  return [o]() { return RunAccelVibrationReduction(*o); };
}

}  // namespace gyrolab::cli
