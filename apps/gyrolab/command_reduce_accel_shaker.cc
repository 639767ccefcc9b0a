// gyrolab reduce accel-frequency-response --input FILE [--input-channel C] [--output-channel C]
//                                         [--scale-factor MA_PER_G] [--current-limit-mA MA]
// gyrolab reduce accel-capture-limits --input FILE --current-limit-mA MA [--stop-angle-deg DEG]
//                                     [--angle-channel C] [--input-channel C] [--output-channel C]
// Accelerometer shaker tests from a record CSV (docs/accelerometer/accelerometer-dynamic-tests.md).
#include <memory>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/accel/capture_limits.h"
#include "gyrolab/reduction/accel/frequency_response.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

namespace u = gyrolab::units;

struct AccelShakerCli {
  std::string input, out;
  std::string input_channel = "table_acceleration_ia_mps2";
  std::string output_channel = "torquer_current";
  std::string angle_channel = "pendulum_angle_rad";
  double scale_factor_mA_per_g = 0.0, current_limit_mA = 0.0, stop_angle_deg = 0.0;
  bool json = false;
};

void AddCommon(CLI::App* cmd, AccelShakerCli& o) {
  cmd->add_option(
         "--input", o.input,
         "record CSV: time_s, position, ia, oa, current_mA, "
         "readout_table_acceleration_ia_mps2 (docs/accelerometer/accelerometer-dynamic-tests.md)")
      ->required();
  cmd->add_option("--input-channel", o.input_channel, "shaker reference accelerometer (m/s²)")
      ->default_val(o.input_channel);
  cmd->add_option("--output-channel", o.output_channel, "feedback current channel (A)")
      ->default_val(o.output_channel);
  cmd->add_option("--out", o.out, "directory for result.json");
  cmd->add_flag("--json", o.json, "print one JSON document on stdout");
}

// Library messages from the reductions start with the record's source (the path) or not.
[[noreturn]] void Rethrow(const AccelShakerCli& o, const ReductionError& e) {
  const std::string what = e.what();
  throw ReductionError(what.rfind(o.input, 0) == 0 ? what : o.input + ": " + what);
}

template <class Options>
void ValidateOptions(const Options& options, const std::string& command) {
  try {
    options.Validate();
  } catch (const ParameterError& e) {
    throw InputError("reduce " + command + " options: " + e.what());
  }
}

int Finish(const AccelShakerCli& o, const std::string& command, const Figures& figures,
           const std::vector<std::string>& flags, const std::string& report) {
  nlohmann::json doc = io::ResultDocument(command, figures);
  doc["input"] = o.input;
  doc["quality_flags"] = flags;
  return Emit(o.out, o.json, doc, report);
}

int RunFrequencyResponse(const AccelShakerCli& o) {
  reduction::accel::AccelFrequencyResponseOptions options;
  options.input_channel = o.input_channel;
  options.output_channel = o.output_channel;
  options.scale_factor = (o.scale_factor_mA_per_g * u::mA_per_g).si();
  options.current_limit = (o.current_limit_mA * u::mA).si();
  ValidateOptions(options, "accel-frequency-response");
  const records::TestRecord record = records::LoadRecordCsv(o.input, true);
  try {
    const auto r = reduction::accel::ReduceAccelFrequencyResponse(record, options);
    return Finish(o, "reduce accel-frequency-response", r.ToFigures(), r.quality_flags, r.Report());
  } catch (const ReductionError& e) {
    Rethrow(o, e);
  }
}

int RunCaptureLimits(const AccelShakerCli& o) {
  reduction::accel::CaptureLimitsOptions options;
  options.input_channel = o.input_channel;
  options.output_channel = o.output_channel;
  options.angle_channel = o.angle_channel;
  options.current_limit = (o.current_limit_mA * u::mA).si();
  options.stop_angle = (o.stop_angle_deg * u::deg).si();
  ValidateOptions(options, "accel-capture-limits");
  const records::TestRecord record = records::LoadRecordCsv(o.input, true);
  try {
    const auto r = reduction::accel::ReduceCaptureLimits(record, options);
    return Finish(o, "reduce accel-capture-limits", r.ToFigures(), r.quality_flags, r.Report());
  } catch (const ReductionError& e) {
    Rethrow(o, e);
  }
}

}  // namespace

ReduceSubcommands AddReduceAccelShakerCommands(CLI::App* reduce) {
  auto fo = std::make_shared<AccelShakerCli>();
  auto* freq = reduce->add_subcommand(
      "accel-frequency-response",
      "Accelerometer frequency response on a shaker: dB, phase, resonant rise, bandwidth");
  AddCommon(freq, *fo);
  freq->add_option("--scale-factor", fo->scale_factor_mA_per_g,
                   "static scale factor for 0 dB, mA/g (0: the lowest frequency's gain)");
  freq->add_option("--current-limit-mA", fo->current_limit_mA,
                   "amplifier current limit, mA: refuse clipped segments (0: not checked)");
  auto co = std::make_shared<AccelShakerCli>();
  auto* cap = reduce->add_subcommand(
      "accel-capture-limits",
      "Accelerometer capture limits on a shaker: amplifier limiting and stops per frequency");
  AddCommon(cap, *co);
  cap->add_option("--current-limit-mA", co->current_limit_mA,
                  "amplifier saturation current, mA (the static measurement)")
      ->required();
  cap->add_option("--stop-angle-deg", co->stop_angle_deg,
                  "pendulum stop angle, degrees (0: stops not detected)");
  cap->add_option("--angle-channel", co->angle_channel,
                  "pickoff monitor channel (rad); empty: none")
      ->default_val(co->angle_channel);
  return {[=]() { return freq->parsed() || cap->parsed(); },
          [=]() { return freq->parsed() ? RunFrequencyResponse(*fo) : RunCaptureLimits(*co); }};
}

}  // namespace gyrolab::cli
