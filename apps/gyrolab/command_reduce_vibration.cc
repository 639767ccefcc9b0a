// gyrolab reduce vibration --input FILE --scale-factor DEG_PER_H_PER_MA [--reference N]
//                          [--batches N] [--json] [--out DIR]
// Drift change under vibration from a shaker record (docs/gyro/error-mechanisms.md, "Vibration on
// the shaker"): current_mA, readout_table_acceleration_ia_mps2 and
// readout_table_acceleration_sa_mps2 (the shaker's control accelerometer), one position per
// vibration level, the reference (vibration off) numbered 1.
#include <cmath>
#include <memory>
#include <string>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/gyro/vibration_drift.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

struct VibrationReduceOptions {
  std::string input, out;
  double scale_factor = std::nan("");  // deg/h per mA
  int reference = 1;
  int batches = 10;
  bool json = false;
};

int RunVibration(const VibrationReduceOptions& o) {
  if (!(o.scale_factor > 0 && std::isfinite(o.scale_factor))) {
    throw InputError("--scale-factor " + std::to_string(o.scale_factor) +
                     ": must be > 0 deg/h per mA (from the six-position rate test)");
  }
  if (o.batches < 2) throw InputError("--batches " + std::to_string(o.batches) + ": must be >= 2");
  try {
    const records::TestRecord record = records::LoadRecordCsv(o.input, true);
    reduction::VibrationDriftOptions options;
    options.scale_factor = o.scale_factor * units::deg_per_h_per_mA.si();
    options.reference_position = o.reference;
    options.batches = o.batches;
    const auto r = reduction::ReduceVibrationDrift(record, options);
    nlohmann::json doc = io::ResultDocument("reduce vibration", r.ToFigures());
    doc["input"] = o.input;
    doc["quality_flags"] = r.quality_flags;
    return Emit(o.out, o.json, doc, r.Report());
  } catch (const ReductionError& e) {
    const std::string what = e.what();
    throw ReductionError(what.rfind(o.input, 0) == 0 ? what : o.input + ": " + what);
  }
}

}  // namespace

ReduceSubcommands AddReduceVibrationCommand(CLI::App* reduce) {
  auto o = std::make_shared<VibrationReduceOptions>();
  auto* cmd = reduce->add_subcommand(
      "vibration", "Drift change under vibration on a shaker (pp. 33-35): S vs <a_i a_s>");
  cmd->add_option("--input", o->input,
                  "record CSV: position, current_mA, readout_table_acceleration_ia_mps2, "
                  "readout_table_acceleration_sa_mps2 (docs/gyro/error-mechanisms.md)")
      ->required();
  cmd->add_option("--scale-factor", o->scale_factor,
                  "torquer scale factor K, deg/h per mA (six-position rate test)")
      ->required();
  cmd->add_option("--reference", o->reference, "position of the vibration-off segment")
      ->default_val(1);
  cmd->add_option("--batches", o->batches, "batches per segment for the uncertainty")
      ->default_val(10);
  cmd->add_option("--out", o->out, "directory for result.json");
  cmd->add_flag("--json", o->json, "print one JSON document on stdout");
  ReduceSubcommands out;
  out.parsed = [=]() { return cmd->parsed(); };
  out.run = [=]() { return RunVibration(*o); };
  return out;
}

}  // namespace gyrolab::cli
