// gyrolab reduce frequency-response --input FILE [--angle-channel C] [--output-channel C]
// gyrolab reduce step-response --input FILE [--rate-channel C] [--output-channel C] [--band %]
// Rate-gyro dynamic tests from a record CSV (docs/gyro/dynamic-tests.md, "Lab files").
#include <memory>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/gyro/frequency_response.h"
#include "gyrolab/reduction/gyro/step_response.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

struct DynamicOptions {
  std::string input, out;
  std::string angle_channel = "table_angle_rad";
  std::string rate_channel = "table_rate_rad_per_s";
  std::string output_channel = "pickoff_voltage_V";
  double band_percent = 2.0;
  bool json = false;
};

void AddCommon(CLI::App* cmd, DynamicOptions& o) {
  cmd->add_option("--input", o.input,
                  "record CSV with time_s, position, ia, oa and readout_ columns "
                  "(docs/gyro/dynamic-tests.md)")
      ->required();
  cmd->add_option("--output-channel", o.output_channel, "gyro output readout channel (V)")
      ->default_val(o.output_channel);
  cmd->add_option("--out", o.out, "directory for result.json");
  cmd->add_flag("--json", o.json, "print one JSON document on stdout");
}

int Finish(const DynamicOptions& o, const std::string& command, const Figures& figures,
           const std::vector<std::string>& flags, const std::string& report) {
  nlohmann::json doc = io::ResultDocument(command, figures);
  doc["input"] = o.input;
  doc["quality_flags"] = flags;
  return Emit(o.out, o.json, doc, report);
}

}  // namespace

DynamicReduceAction AddReduceDynamicCommands(CLI::App& reduce) {
  auto fo = std::make_shared<DynamicOptions>();
  auto* freq = reduce.add_subcommand(
      "frequency-response",
      "Rate gyro frequency response on an oscillating table: S, f_n, zeta, J/B");
  AddCommon(freq, *fo);
  freq->add_option("--angle-channel", fo->angle_channel, "table encoder angle channel (rad)")
      ->default_val(fo->angle_channel);
  auto so = std::make_shared<DynamicOptions>();
  auto* step = reduce.add_subcommand(
      "step-response", "Rate gyro step response: response, rise, settling times, overshoots");
  AddCommon(step, *so);
  step->add_option("--rate-channel", so->rate_channel, "table rate channel (rad/s)")
      ->default_val(so->rate_channel);
  step->add_option("--band", so->band_percent, "settling band, percent of the step")
      ->default_val(2.0);
  return [=]() -> int {
    const DynamicOptions& o = freq->parsed() ? *fo : *so;
    if (!freq->parsed() && !step->parsed()) return -1;
    try {
      const records::TestRecord record = records::LoadRecordCsv(o.input, true);
      if (freq->parsed()) {
        reduction::FrequencyResponseOptions options;
        options.angle_channel = o.angle_channel;
        options.output_channel = o.output_channel;
        const auto r = reduction::ReduceFrequencyResponse(record, options);
        return Finish(o, "reduce frequency-response", r.ToFigures(), r.quality_flags, r.Report());
      }
      reduction::StepResponseOptions options;
      options.rate_channel = o.rate_channel;
      options.output_channel = o.output_channel;
      options.settling_band = o.band_percent / 100.0;
      try {
        options.Validate();
      } catch (const ParameterError& e) {
        throw InputError("--band " + std::to_string(o.band_percent) + ": " + e.what());
      }
      const auto r = reduction::ReduceStepResponse(record, options);
      return Finish(o, "reduce step-response", r.ToFigures(), r.quality_flags, r.Report());
    } catch (const ReductionError& e) {
      const std::string what = e.what();
      // Messages from the reductions already start with the record's source (the path).
      throw ReductionError(what.rfind(o.input, 0) == 0 ? what : o.input + ": " + what);
    }
  };
}

}  // namespace gyrolab::cli
