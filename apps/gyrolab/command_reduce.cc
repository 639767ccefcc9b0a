// gyrolab reduce six-position-rate --input FILE --latitude DEG [--json] [--out DIR]
// gyrolab reduce multi-position-rate --input FILE --latitude DEG [--json] [--out DIR]
#include <cmath>
#include <iostream>
#include <memory>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/gyro/multi_position_rate.h"
#include "gyrolab/reduction/gyro/six_position_rate.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

struct ReduceOptions {
  std::string input, out;
  double latitude_deg = std::nan("");
  double gravity_mps2 = 0.0;
  int batches = 10;
  bool json = false;
};

void AddCommon(CLI::App* cmd, ReduceOptions& o) {
  cmd->add_option("--input", o.input,
                  "record CSV: position, current_mA (docs/reference/record-csv.md)")
      ->required();
  cmd->add_option("--latitude", o.latitude_deg, "site latitude, degrees north")->required();
  cmd->add_option("--gravity", o.gravity_mps2, "local gravity, m/s² (default WGS84 normal)");
  cmd->add_option("--batches", o.batches, "batches per position for the uncertainty")
      ->default_val(10);
  cmd->add_option("--out", o.out, "directory for result.json");
  cmd->add_flag("--json", o.json, "print one JSON document on stdout");
}

records::TestRecord LoadWithSite(const ReduceOptions& o) {
  records::TestRecord record = records::LoadRecordCsv(o.input, /*latitude_from_caller=*/true);
  if (!(o.latitude_deg >= -90.0 && o.latitude_deg <= 90.0)) {
    throw InputError("--latitude " + std::to_string(o.latitude_deg) +
                     ": must be within [-90, 90] degrees north");
  }
  record.site.latitude_rad = (o.latitude_deg * units::deg).si();
  if (o.gravity_mps2 != 0.0) record.site.gravity_mps2 = o.gravity_mps2;
  record.site.Validate();
  return record;
}

int Finish(const ReduceOptions& o, const std::string& command, const Figures& figures,
           const std::vector<std::string>& flags, const std::string& report) {
  nlohmann::json doc = io::ResultDocument(command, figures);
  doc["input"] = o.input;
  doc["quality_flags"] = flags;
  return Emit(o.out, o.json, doc, report);
}

}  // namespace

static int RunReduction(const CLI::App* six_cmd, const ReduceOptions& six_options,
                        const ReduceOptions& multi_options) {
  if (six_cmd->parsed()) {
    const auto record = LoadWithSite(six_options);
    reduction::SixPositionRateOptions options;
    options.batches = six_options.batches;
    const auto result = reduction::ReduceSixPositionRateTest(record, options);
    return Finish(six_options, "reduce six-position-rate", result.ToFigures(), result.quality_flags,
                  result.Report());
  }
  const auto record = LoadWithSite(multi_options);
  reduction::MultiPositionRateOptions options;
  options.batches = multi_options.batches;
  const auto result = reduction::ReduceMultiPositionRateTest(record, options);
  return Finish(multi_options, "reduce multi-position-rate", result.ToFigures(),
                result.quality_flags, result.Report());
}

Action AddReduceCommand(CLI::App& app) {
  auto* reduce = app.add_subcommand("reduce", "Reduce a lab record (measured or simulated)");
  reduce->require_subcommand(1);
  auto six = std::make_shared<ReduceOptions>();
  auto* six_cmd = reduce->add_subcommand(
      "six-position-rate",
      "Six-position rate test (handbook eq 47-55): K, R_OAV, MU_IA, MU_SA, R_SAV, R_IAV");
  AddCommon(six_cmd, *six);
  auto multi = std::make_shared<ReduceOptions>();
  auto* multi_cmd = reduce->add_subcommand(
      "multi-position-rate",
      "Least-squares fit of K, R, MU_IA, MU_SA (and S) to any set of >= 4 positions");
  AddCommon(multi_cmd, *multi);
  const Action tumble = AddReduceTumbleCommand(*reduce);
  const auto rate_table = AddReduceRateTableCommand(*reduce);
  const Action drift_run = AddReduceDriftRunCommand(*reduce);
  const auto dynamic = AddReduceDynamicCommands(*reduce);
  const ReduceSubcommands servo = AddReduceServoCommands(reduce);
  const ReduceSubcommands accel_tilt = AddReduceAccelTiltCommands(reduce);
  const Action accel_linearity = AddReduceAccelLinearityCommands(*reduce);
  const ReduceSubcommands rate_switch = AddReduceRateSwitchCommands(reduce);
  const ReduceSubcommands vibration = AddReduceVibrationCommand(reduce);
  const Action accel_sled = AddReduceAccelSledCommand(*reduce);
  const Action accel_vibration = AddReduceAccelVibrationCommand(*reduce);
  const Action accel_counts = AddReduceAccelCountsCommand(*reduce);
  const ReduceSubcommands accel_shaker = AddReduceAccelShakerCommands(reduce);
  const Action accel_transient = AddReduceAccelTransientCommand(*reduce);
  return [=]() {
    if (reduce->got_subcommand("accel-counts")) return accel_counts();
    if (reduce->got_subcommand("accel-sled")) return accel_sled();
    if (reduce->got_subcommand("accel-vibration")) return accel_vibration();
    if (accel_shaker.parsed()) return accel_shaker.run();
    if (reduce->got_subcommand("accel-transient-response")) return accel_transient();
    if (const int rc = accel_linearity(); rc >= 0) return rc;
    if (servo.parsed()) return servo.run();
    if (accel_tilt.parsed()) return accel_tilt.run();
    if (rate_switch.parsed()) return rate_switch.run();
    if (vibration.parsed()) return vibration.run();
    if (const int rc = dynamic(); rc >= 0) return rc;
    if (reduce->got_subcommand("tumble")) return tumble();
    if (reduce->got_subcommand("drift-run")) return drift_run();
    if (const auto code = rate_table()) return *code;
    // A reduction that its data cannot determine is an input problem of that file.
    try {
      return RunReduction(six_cmd, *six, *multi);
    } catch (const ReductionError& e) {
      throw ReductionError((six_cmd->parsed() ? six->input : multi->input) + ": " + e.what());
    }
  };
}

}  // namespace gyrolab::cli
