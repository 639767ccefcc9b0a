// gyrolab reduce accel-transient-response --input FILE [--channel C] [--input-channel C]
//                                         [--band PCT] [--json] [--out DIR]
// Transient response of an accelerometer (docs/accelerometer/accelerometer-transient-response.md):
// the feedback current through releases off the stops (or steps) → t_63, settling, overshoots,
// zeta, f_n.
#include <memory>
#include <string>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/accel/transient_response.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

struct AccelTransientCli {
  std::string input, out;
  std::string channel = "torquer_current";
  std::string input_channel = "restraint_torque_N_m";
  double band_percent = 5.0;
  bool json = false;
};

int RunAccelTransientReduction(const AccelTransientCli& o) {
  reduction::accel::TransientResponseOptions options;
  options.output_channel = o.channel;
  options.input_channel = o.input_channel;
  options.settling_band = o.band_percent / 100.0;
  try {
    options.Validate();
  } catch (const ParameterError& e) {
    throw InputError("reduce accel-transient-response --band " + std::to_string(o.band_percent) +
                     " / channels: " + e.what());
  }
  const records::TestRecord record = records::LoadRecordCsv(o.input, true);
  reduction::accel::TransientResponseResult r;
  try {
    r = reduction::accel::ReduceTransientResponse(record, options);
  } catch (const ReductionError& e) {
    const std::string what = e.what();
    // Messages from the reduction start with the record's source (the path) already.
    throw ReductionError(what.rfind(o.input, 0) == 0 ? what : o.input + ": " + what);
  }
  nlohmann::json doc = io::ResultDocument("reduce accel-transient-response", r.ToFigures());
  doc["input"] = o.input;
  doc["quality_flags"] = r.quality_flags;
  nlohmann::json releases = nlohmann::json::array();
  for (const auto& rep : r.repeats) {
    releases.push_back({{"t0_s", rep.release_time_s},
                        {"t_63_ms", rep.response_time.value * 1e3},
                        {"t_settle_ms", rep.settling_time.value * 1e3},
                        {"M_p_percent", rep.overshoot.value * 100},
                        {"overshoots", rep.overshoots}});
  }
  doc["releases"] = releases;
  return Emit(o.out, o.json, doc, r.Report());
}

}  // namespace

Action AddReduceAccelTransientCommand(CLI::App& reduce) {
  auto o = std::make_shared<AccelTransientCli>();
  auto* cmd = reduce.add_subcommand(
      "accel-transient-response",
      "Accelerometer transient response off the stops: t_63, settling, overshoots, zeta, f_n");
  cmd->add_option("--input", o->input,
                  "record CSV with time_s and readout columns (docs/reference/record-csv.md)")
      ->required();
  cmd->add_option("--channel", o->channel, "feedback current readout channel (A)")
      ->default_val(o->channel);
  cmd->add_option("--input-channel", o->input_channel,
                  "restraint (or applied input) channel whose step marks each release")
      ->default_val(o->input_channel);
  cmd->add_option("--band", o->band_percent, "settling band, percent of the applied input")
      ->default_val(5.0);
  cmd->add_option("--out", o->out, "directory for result.json");
  cmd->add_flag("--json", o->json, "print one JSON document on stdout");
  return [o]() { return RunAccelTransientReduction(*o); };
}

}  // namespace gyrolab::cli
