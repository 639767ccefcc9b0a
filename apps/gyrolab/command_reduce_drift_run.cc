// gyrolab reduce drift-run --input FILE --latitude DEG --scale-factor DEG_PER_H_PER_MA
//                          [--averaging-s 60] [--no-noise-fit] [--json] [--out DIR]
// Drift runs from a record CSV (docs/gyro/drift-runs.md): time_s, position (the run number), ia,
// oa, current_mA. The earth rate along IA of the first run's orientation is removed.
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_rate.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/gyro/drift_run.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

struct DriftRunCli {
  std::string input, out;
  double latitude_deg = std::nan("");
  double scale_factor = std::nan("");  // °/h/mA
  double averaging_s = 60.0;
  bool no_noise_fit = false;
  bool json = false;
};

int RunDriftRunReduction(const DriftRunCli& o) {
  namespace u = gyrolab::units;
  if (!(o.latitude_deg >= -90.0 && o.latitude_deg <= 90.0)) {
    throw InputError(
        fmt::format("--latitude {}: must be within [-90, 90] degrees north", o.latitude_deg));
  }
  if (!(o.scale_factor > 0)) {
    throw InputError(fmt::format("--scale-factor {}: must be > 0 deg/h/mA", o.scale_factor));
  }
  records::TestRecord record = records::LoadRecordCsv(o.input, /*latitude_from_caller=*/true);
  record.site.latitude_rad = (o.latitude_deg * u::deg).si();
  record.site.Validate();
  reduction::DriftRunOptions options;
  options.rate_scale_factor = (o.scale_factor * u::deg_per_h_per_mA).si();
  options.averaging_s = o.averaging_s;
  options.fit_noise = !o.no_noise_fit;
  if (!record.segments.empty()) {
    options.reference_rate =
        record.segments.front().orientation.ia_n.dot(earth::EarthRateNed(record.site.latitude_rad));
  }
  const reduction::DriftRunReduction r = reduction::ReduceDriftRun(record, options);
  nlohmann::json doc = io::ResultDocument("reduce drift-run", r.figures);
  doc["input"] = o.input;
  doc["quality_flags"] = r.notes;
  std::string report = fmt::format("drift runs: {} run(s), Δt = {} s, readings of {} s\n",
                                   r.runs.size(), r.sample_period_s, o.averaging_s);
  for (const Figure& f : r.figures) {
    report +=
        fmt::format("  {:<34} {:>14.6g} {:<12} ± {:.3g}\n", f.name, f.value, f.unit, f.uncertainty);
  }
  return Emit(o.out, o.json, doc, report);
}

}  // namespace

Action AddReduceDriftRunCommand(CLI::App& reduce) {
  auto o = std::make_shared<DriftRunCli>();
  auto* cmd = reduce.add_subcommand(
      "drift-run", "Drift runs: handbook statistics per run (eq 63-65), day-to-day, Allan noise");
  cmd->add_option("--input", o->input, "record CSV: time_s, position (run), ia, oa, current_mA")
      ->required();
  cmd->add_option("--latitude", o->latitude_deg, "site latitude, degrees north")->required();
  cmd->add_option("--scale-factor", o->scale_factor, "torquer scale factor K, deg/h/mA")
      ->required();
  cmd->add_option("--averaging-s", o->averaging_s, "reading interval, s")->default_val(60.0);
  cmd->add_flag("--no-noise-fit", o->no_noise_fit, "skip the Allan noise fit");
  cmd->add_option("--out", o->out, "directory for result.json");
  cmd->add_flag("--json", o->json, "print one JSON document on stdout");
  return [o]() { return RunDriftRunReduction(*o); };
}

}  // namespace gyrolab::cli
