// gyrolab reduce rate-switch --input FILE [--rate-channel C] [--contact-channel C]
//                            [--json] [--out DIR]
// gyrolab reduce rate-gyro-mass-unbalance --input FILE --sensitivity V_PER_DEG_PER_S
//                            [--output-channel C] [--latitude DEG] [--json] [--out DIR]
// Record formats: docs/gyro/dynamic-tests.md ("Rate-switch tests", "Mass unbalance of a rate
// gyro"): the table rate as readout_table_rate_deg_per_s, the contact as readout_contact_si
// (0 open, 1 closed); the pickoff as readout_pickoff_voltage_V with ia/oa per position.
#include <cmath>
#include <memory>
#include <string>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/gyro/rate_gyro_mass_unbalance.h"
#include "gyrolab/reduction/gyro/rate_switch.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

struct RateSwitchReduceOptions {
  std::string input, out;
  std::string rate_channel = "table_rate_rad_per_s";
  std::string contact_channel = "contact";
  std::string output_channel = "pickoff_voltage_V";
  double latitude_deg = std::nan("");
  double sensitivity = std::nan("");  // V per deg/s
  bool json = false;
};

void AddCommon(CLI::App* cmd, RateSwitchReduceOptions& o, const char* columns) {
  cmd->add_option("--input", o.input, columns)->required();
  cmd->add_option("--out", o.out, "directory for result.json");
  cmd->add_flag("--json", o.json, "print one JSON document on stdout");
}

int Finish(const RateSwitchReduceOptions& o, const std::string& command, const Figures& figures,
           const std::vector<std::string>& flags, const std::string& report) {
  nlohmann::json doc = io::ResultDocument(command, figures);
  doc["input"] = o.input;
  doc["quality_flags"] = flags;
  return Emit(o.out, o.json, doc, report);
}

// Reduction messages that do not start with the file name get it prepended.
[[noreturn]] void Rethrow(const RateSwitchReduceOptions& o, const ReductionError& e) {
  const std::string what = e.what();
  throw ReductionError(what.rfind(o.input, 0) == 0 ? what : o.input + ": " + what);
}

int RunRateSwitch(const RateSwitchReduceOptions& o) {
  try {
    const records::TestRecord record = records::LoadRecordCsv(o.input, true);
    reduction::RateSwitchTestOptions options;
    options.rate_channel = o.rate_channel;
    options.contact_channel = o.contact_channel;
    const auto r = reduction::ReduceRateSwitchTest(record, options);
    return Finish(o, "reduce rate-switch", r.ToFigures(), r.quality_flags, r.Report());
  } catch (const ReductionError& e) {
    Rethrow(o, e);
  }
}

int RunMassUnbalance(const RateSwitchReduceOptions& o) {
  if (!(o.sensitivity > 0 && std::isfinite(o.sensitivity))) {
    throw InputError("--sensitivity " + std::to_string(o.sensitivity) +
                     ": must be > 0 V per deg/s (from the frequency- or step-response test)");
  }
  const bool from_caller = !std::isnan(o.latitude_deg);
  if (from_caller && !(o.latitude_deg >= -90.0 && o.latitude_deg <= 90.0)) {
    throw InputError("--latitude " + std::to_string(o.latitude_deg) +
                     ": must be within [-90, 90] degrees north");
  }
  try {
    records::TestRecord record = records::LoadRecordCsv(o.input, from_caller);
    if (from_caller) record.site.latitude_rad = (o.latitude_deg * units::deg).si();
    record.site.Validate();
    reduction::RateGyroMassUnbalanceOptions options;
    options.output_channel = o.output_channel;
    options.sensitivity = o.sensitivity * (units::V / units::deg_per_s).si();
    const auto r = reduction::ReduceRateGyroMassUnbalance(record, options);
    return Finish(o, "reduce rate-gyro-mass-unbalance", r.ToFigures(), {}, r.Report());
  } catch (const ReductionError& e) {
    Rethrow(o, e);
  }
}

}  // namespace

ReduceSubcommands AddReduceRateSwitchCommands(CLI::App* reduce) {
  auto sw = std::make_shared<RateSwitchReduceOptions>();
  auto* sw_cmd = reduce->add_subcommand(
      "rate-switch",
      "Rate-switch tests (p. 7): time to close/open, closings under oscillation, rate to close");
  AddCommon(sw_cmd, *sw,
            "record CSV: time_s, position 1-4, readout_table_rate_deg_per_s, readout_contact_si "
            "(docs/gyro/dynamic-tests.md)");
  sw_cmd->add_option("--rate-channel", sw->rate_channel, "table rate channel (rad/s)")
      ->default_val(sw->rate_channel);
  sw_cmd->add_option("--contact-channel", sw->contact_channel, "contact channel (0 open, 1 closed)")
      ->default_val(sw->contact_channel);
  auto mu = std::make_shared<RateSwitchReduceOptions>();
  auto* mu_cmd = reduce->add_subcommand(
      "rate-gyro-mass-unbalance",
      "Rate-gyro mass unbalance from a 360 deg turn about OA (p. 6): MU_IA, MU_SA, null");
  AddCommon(mu_cmd, *mu,
            "record CSV: time_s, position, ia, oa, readout_pickoff_voltage_V "
            "(docs/gyro/dynamic-tests.md)");
  mu_cmd
      ->add_option("--sensitivity", mu->sensitivity,
                   "the gyro's voltage sensitivity S, V per deg/s (frequency-response test)")
      ->required();
  mu_cmd->add_option("--output-channel", mu->output_channel, "gyro output channel (V)")
      ->default_val(mu->output_channel);
  mu_cmd->add_option("--latitude", mu->latitude_deg,
                     "site latitude, degrees north (default: the file's latitude_deg)");
  ReduceSubcommands out;
  out.parsed = [=]() { return sw_cmd->parsed() || mu_cmd->parsed(); };
  out.run = [=]() { return sw_cmd->parsed() ? RunRateSwitch(*sw) : RunMassUnbalance(*mu); };
  return out;
}

}  // namespace gyrolab::cli
