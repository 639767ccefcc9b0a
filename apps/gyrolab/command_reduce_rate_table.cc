// gyrolab reduce rate-table --input FILE --latitude DEG [--threshold-fraction F]
//                           [--limit-tolerance PCT] [--capture-tolerance PCT] [--json] [--out DIR]
// The record CSV: current_mA, readout_table_rate_deg_per_s (or _rad_per_s), position =
// 1000·series + step, ia/oa of the case (docs/gyro/rate-table-tests.md).
#include <cmath>
#include <memory>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/jobs/gyro/rate_table_job.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/gyro/rate_table.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

struct RateTableReduceOptions {
  std::string input, out;
  double latitude_deg = std::nan("");
  double gravity_mps2 = 0.0;
  double threshold_fraction = 0.5;
  double limit_tolerance_percent = 2.0;
  double capture_tolerance_percent = 5.0;
  bool json = false;
};

int Reduce(const RateTableReduceOptions& o) {
  reduction::RateTableOptions options;
  options.threshold_fraction = o.threshold_fraction;
  options.limit_tolerance = o.limit_tolerance_percent / 100.0;
  options.capture_tolerance = o.capture_tolerance_percent / 100.0;
  try {
    options.Validate();
  } catch (const ParameterError& e) {
    throw InputError(std::string("reduce rate-table options: ") + e.what());
  }
  records::TestRecord record = records::LoadRecordCsv(o.input, /*latitude_from_caller=*/true);
  if (!(o.latitude_deg >= -90.0 && o.latitude_deg <= 90.0)) {
    throw InputError("--latitude " + std::to_string(o.latitude_deg) +
                     ": must be within [-90, 90] degrees north");
  }
  record.site.latitude_rad = (o.latitude_deg * units::deg).si();
  if (o.gravity_mps2 != 0.0) record.site.gravity_mps2 = o.gravity_mps2;
  record.site.Validate();
  const reduction::RateTableResult result = reduction::ReduceRateTableTest(record, options);
  nlohmann::json doc = io::ResultDocument("reduce rate-table", result.ToFigures());
  doc["input"] = o.input;
  doc["quality_flags"] = result.quality_flags;
  doc["details"] = jobs::RateTableDetails(result);
  return Emit(o.out, o.json, doc, result.Report());
}

}  // namespace

std::function<std::optional<int>()> AddReduceRateTableCommand(CLI::App& reduce) {
  auto o = std::make_shared<RateTableReduceOptions>();
  auto* cmd = reduce.add_subcommand(
      "rate-table",
      "Rate-table tests: scale factor, non-linearity, asymmetry, hysteresis, threshold, "
      "resolution, input limits");
  cmd->add_option("--input", o->input,
                  "record CSV: position (1000·series + step), ia, oa, current_mA, "
                  "readout_table_rate_deg_per_s (docs/gyro/rate-table-tests.md)")
      ->required();
  cmd->add_option("--latitude", o->latitude_deg, "site latitude, degrees north")->required();
  cmd->add_option("--gravity", o->gravity_mps2, "local gravity, m/s² (default WGS84 normal)");
  cmd->add_option("--threshold-fraction", o->threshold_fraction,
                  "output fraction a threshold/resolution step must give (IEEE: 0.5)")
      ->default_val(0.5);
  cmd->add_option("--limit-tolerance", o->limit_tolerance_percent,
                  "input limit: largest deviation from the line, % of the rate")
      ->default_val(2.0);
  cmd->add_option("--capture-tolerance", o->capture_tolerance_percent,
                  "ladder: deviation, % of the rate, beyond which a step is outside the "
                  "capture range (an error)")
      ->default_val(5.0);
  cmd->add_option("--out", o->out, "directory for result.json");
  cmd->add_flag("--json", o->json, "print one JSON document on stdout");
  return [cmd, o]() -> std::optional<int> {
    if (!cmd->parsed()) return std::nullopt;
    return Reduce(*o);
  };
}

}  // namespace gyrolab::cli
