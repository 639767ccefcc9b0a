// gyrolab reduce accel-counts --input FILE --kind vsa|piga|pulse [--tilt-axis HA|PA]
//   [--encoder-counts-per-rev N] [--pulse-weight-cm-per-s W] [--latitude DEG] [--gravity MPS2]
//   [--batches N] [--count-channel NAME] [--json] [--out DIR]
// Multi-point tilt of a counting accelerometer
// (docs/accelerometer/accelerometer-counting-tests.md): the count over each dwell → count rate →
// scale factor, bias, K2, K3, linearity with σ; for the PIGA the device constant m l/H (the earth
// rate about IA added back from --latitude or the record's).
#include <cmath>
#include <memory>
#include <string>

#include "commands.h"
#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/accel/counting.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

namespace ra = gyrolab::reduction::accel;

struct AccelCountsCli {
  std::string input, out, kind, tilt_axis = "HA", count_channel = "count";
  double latitude_deg = std::nan("");
  double gravity_mps2 = 0.0;
  double encoder_counts_per_rev = 0.0;
  double pulse_weight_cm_per_s = 0.0;
  int batches = 10;
  bool json = false;
};

int RunAccelCounts(const AccelCountsCli& o) {
  ra::CountingOptions options;
  options.kind = ra::ParseCountingKind(o.kind);
  if (o.tilt_axis != "HA" && o.tilt_axis != "PA") {
    throw InputError("--tilt-axis '" + o.tilt_axis +
                     "': must be HA or PA (the case axis along the head axis)");
  }
  if (options.kind == ra::CountingKind::kPiga) {
    if (!(o.encoder_counts_per_rev >= 4 && std::isfinite(o.encoder_counts_per_rev))) {
      throw InputError(
          "--encoder-counts-per-rev: a PIGA record needs its gimbal encoder's counts per "
          "revolution (>= 4)");
    }
    options.encoder_quantum_rad = kTwoPi / o.encoder_counts_per_rev;
  }
  if (!(o.pulse_weight_cm_per_s >= 0 && std::isfinite(o.pulse_weight_cm_per_s))) {
    throw InputError("--pulse-weight-cm-per-s: must be >= 0 cm/s (0: no scale-error figure)");
  }
  options.nominal_pulse_weight = (o.pulse_weight_cm_per_s * units::cm / units::s).si();
  if (o.batches < 2) throw InputError("--batches: must be >= 2");

  const bool latitude_given = !std::isnan(o.latitude_deg);
  records::TestRecord record = records::LoadRecordCsv(o.input, latitude_given);
  if (latitude_given) {
    if (!(o.latitude_deg >= -90.0 && o.latitude_deg <= 90.0)) {
      throw InputError("--latitude: must be within [-90, 90] degrees north");
    }
    record.site.latitude_rad = (o.latitude_deg * units::deg).si();
  }
  if (o.gravity_mps2 != 0.0) record.site.gravity_mps2 = o.gravity_mps2;
  record.site.Validate();
  if (record.source.empty()) record.source = o.input;

  ra::CountingRecordOptions ro;
  ro.batches = o.batches;
  ro.count_channel = o.count_channel;
  std::vector<ra::CountingDwell> dwells =
      ra::CountingDwellsFromRecord(record, record.site.LocalGravity(), o.tilt_axis == "PA", ro);
  // The PIGA's gimbal also turns at −ω_IA (counting.h): add it back.
  if (options.kind == ra::CountingKind::kPiga) {
    for (ra::CountingDwell& d : dwells) {
      d.known_rate =
          ra::EarthRateAboutIa(record.site.latitude_rad, d.angle_rad) / options.encoder_quantum_rad;
    }
  }
  ra::CountingResult r;
  try {
    r = ra::ReduceCounting(dwells, options);
  } catch (const ReductionError& e) {
    throw ReductionError(o.input + ": " + e.what());
  }
  nlohmann::json doc = io::ResultDocument("reduce accel-counts", r.ToFigures());
  doc["input"] = o.input;
  doc["kind"] = ra::CountingKindName(options.kind);
  doc["quality_flags"] = r.quality_flags;
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t k = 0; k < dwells.size(); ++k) {
    rows.push_back({{"label", dwells[k].label},
                    {"angle_deg", units::DegreesFromRadians(dwells[k].angle_rad)},
                    {"counts", dwells[k].counts},
                    {"duration_s", dwells[k].duration_s},
                    {"rate_counts_per_s", r.rates[k]},
                    {"sigma_counts_per_s", r.sigmas[k]},
                    {"residual_counts_per_s", r.residuals[k]}});
  }
  doc["dwells"] = rows;
  return Emit(o.out, o.json, doc, r.Report());
}

}  // namespace

Action AddReduceAccelCountsCommand(CLI::App& reduce) {
  auto o = std::make_shared<AccelCountsCli>();
  auto* cmd = reduce.add_subcommand(
      "accel-counts",
      "Counting accelerometer tilt (VSA, PIGA, pulse rebalanced): scale factor, bias, K2, K3");
  cmd->add_option("--input", o->input,
                  "record CSV: time_s, position, readout_head_angle_deg, readout_count_si")
      ->required();
  cmd->add_option("--kind", o->kind, "vsa, piga or pulse")->required();
  cmd->add_option("--tilt-axis", o->tilt_axis, "case axis along the head axis: HA or PA");
  cmd->add_option("--encoder-counts-per-rev", o->encoder_counts_per_rev,
                  "PIGA: gimbal encoder counts per revolution (required for piga)");
  cmd->add_option("--pulse-weight-cm-per-s", o->pulse_weight_cm_per_s,
                  "pulse: nominal pulse weight, cm/s (gives the scale error)");
  cmd->add_option("--latitude", o->latitude_deg, "site latitude, degrees (default: the record's)");
  cmd->add_option("--gravity", o->gravity_mps2, "local gravity, m/s² (default: the record's)");
  cmd->add_option("--batches", o->batches, "batches per dwell for the noise σ (>= 2)");
  cmd->add_option("--count-channel", o->count_channel, "readout channel of the count");
  cmd->add_option("--out", o->out, "directory for result.json");
  cmd->add_flag("--json", o->json, "print one JSON document on stdout");
  return [o]() { return RunAccelCounts(*o); };
}

}  // namespace gyrolab::cli
