// gyrolab reduce servo-test --input FILE --precise-angle DEG [--timings N] [--latitude DEG]
//                           [--json] [--out DIR]
// gyrolab reduce torquer-linearity --input FILE [--latitude DEG] [--json] [--out DIR]
// Record formats: docs/gyro/servo-test.md (table angle as readout_table_angle_deg, the supply
// current as current_mA, segments numbered 10·series + position for the servo test).
#include <cmath>
#include <memory>
#include <string>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/gyro/servo.h"
#include "gyrolab/reduction/gyro/torquer_linearity.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

struct ServoReduceOptions {
  std::string input, out;
  double latitude_deg = std::nan("");
  double precise_angle_deg = std::nan("");
  int timings = 5;
  bool json = false;
};

void AddInputOptions(CLI::App* cmd, ServoReduceOptions& o) {
  cmd->add_option("--input", o.input,
                  "record CSV: time_s, position, ia, oa, readout_table_angle_deg "
                  "(docs/gyro/servo-test.md)")
      ->required();
  cmd->add_option("--latitude", o.latitude_deg,
                  "site latitude, degrees north (default: the file's latitude_deg)");
  cmd->add_option("--out", o.out, "directory for result.json");
  cmd->add_flag("--json", o.json, "print one JSON document on stdout");
}

records::TestRecord Load(const ServoReduceOptions& o) {
  const bool from_caller = !std::isnan(o.latitude_deg);
  records::TestRecord record = records::LoadRecordCsv(o.input, from_caller);
  if (from_caller) {
    if (!(o.latitude_deg >= -90.0 && o.latitude_deg <= 90.0)) {
      throw InputError("--latitude " + std::to_string(o.latitude_deg) +
                       ": must be within [-90, 90] degrees north");
    }
    record.site.latitude_rad = (o.latitude_deg * units::deg).si();
  }
  record.site.Validate();
  return record;
}

int Finish(const ServoReduceOptions& o, const std::string& command, const Figures& figures,
           const std::vector<std::string>& flags, const std::string& report) {
  nlohmann::json doc = io::ResultDocument(command, figures);
  doc["input"] = o.input;
  doc["quality_flags"] = flags;
  return Emit(o.out, o.json, doc, report);
}

}  // namespace

ReduceSubcommands AddReduceServoCommands(CLI::App* reduce) {
  auto servo = std::make_shared<ServoReduceOptions>();
  auto* servo_cmd = reduce->add_subcommand(
      "servo-test", "Six-position servo test (pp. 13-14): MU_IA, MU_SA, restraints, repeatability");
  AddInputOptions(servo_cmd, *servo);
  servo_cmd
      ->add_option("--precise-angle", servo->precise_angle_deg,
                   "the precise angle each timing drifts through, degrees")
      ->required();
  servo_cmd->add_option("--timings", servo->timings, "timings per position")->default_val(5);
  auto torquer = std::make_shared<ServoReduceOptions>();
  auto* torquer_cmd = reduce->add_subcommand(
      "torquer-linearity",
      "Torquer linearity by the servo-table method (p. 11): K, k3, non-linearity, asymmetry");
  AddInputOptions(torquer_cmd, *torquer);

  ReduceSubcommands out;
  out.parsed = [=]() { return servo_cmd->parsed() || torquer_cmd->parsed(); };
  out.run = [=]() {
    // Reduction messages name the file (record.source) and the segment already.
    const ServoReduceOptions& o = servo_cmd->parsed() ? *servo : *torquer;
    const records::TestRecord record = Load(o);
    if (servo_cmd->parsed()) {
      if (!(o.precise_angle_deg > 0 && o.precise_angle_deg < 57.0)) {
        throw InputError("--precise-angle " + std::to_string(o.precise_angle_deg) +
                         ": must be > 0 and below 57 degrees");
      }
      reduction::ServoReductionOptions options;
      options.precise_angle_rad = (o.precise_angle_deg * units::deg).si();
      options.timings = o.timings;
      const auto result = reduction::ReduceServoTest(record, options);
      return Finish(o, "reduce servo-test", result.ToFigures(), result.quality_flags,
                    result.Report());
    }
    const auto result = reduction::ReduceTorquerLinearity(record);
    return Finish(o, "reduce torquer-linearity", result.ToFigures(), result.quality_flags,
                  result.Report());
  };
  return out;
}

}  // namespace gyrolab::cli
