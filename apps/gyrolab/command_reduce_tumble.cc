// gyrolab reduce tumble --input FILE --scale-factor DEG_PER_H_PER_MA [--axis polar|equatorial]
//   [--latitude DEG] [--gravity MPS2] [--harmonics N] [--batches N] [--instantaneous-readout]
//   [--mu-ia DEG_PER_H --mu-sa DEG_PER_H] [--json] [--out DIR]
#include <cmath>
#include <memory>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/gyro/tumble.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

struct TumbleCliOptions {
  std::string input, out, axis;
  double latitude_deg = std::nan("");
  double gravity_mps2 = 0.0;
  double scale_factor = 0.0;  // deg/h/mA
  int harmonics = 4;
  int batches = 20;
  bool instantaneous = false;
  double mu_ia = std::nan(""), mu_sa = std::nan("");  // deg/h
  bool json = false;
};

int RunTumbleReduction(const TumbleCliOptions& o) {
  namespace u = gyrolab::units;
  const bool latitude_given = !std::isnan(o.latitude_deg);
  records::TestRecord record = records::LoadRecordCsv(o.input, latitude_given);
  if (latitude_given) {
    if (!(o.latitude_deg >= -90.0 && o.latitude_deg <= 90.0)) {
      throw InputError("--latitude " + std::to_string(o.latitude_deg) +
                       ": must be within [-90, 90] degrees north");
    }
    record.site.latitude_rad = (o.latitude_deg * u::deg).si();
  }
  if (o.gravity_mps2 != 0.0) record.site.gravity_mps2 = o.gravity_mps2;
  record.site.Validate();
  reduction::TumbleOptions options;
  if (!(o.scale_factor > 0 && std::isfinite(o.scale_factor))) {
    throw InputError("--scale-factor: must be > 0 deg/h/mA (the nominal torquer scale factor)");
  }
  options.scale_factor = (o.scale_factor * u::deg_per_h / u::mA).si();
  if (!o.axis.empty()) {
    options.configuration = reduction::TumbleConfigurationOf("tumble-" + o.axis);
  }
  options.harmonics = o.harmonics;
  options.batches = o.batches;
  options.integrating_readout = !o.instantaneous;
  if (std::isnan(o.mu_ia) != std::isnan(o.mu_sa)) {
    throw InputError("--mu-ia and --mu-sa: give both (the polar run's mass unbalance) or neither");
  }
  if (!std::isnan(o.mu_ia)) {
    const double g = record.site.LocalGravity();
    options.known_mass_unbalance =
        Eigen::Vector2d((o.mu_ia * u::deg_per_h).si() / g, -(o.mu_sa * u::deg_per_h).si() / g);
  }
  try {
    options.Validate();
  } catch (const ParameterError& e) {
    throw InputError(std::string("reduce tumble: ") + e.what());
  }
  const auto result = reduction::ReduceTumbleTest(record, options);
  nlohmann::json doc = io::ResultDocument("reduce tumble", result.ToFigures());
  doc["input"] = o.input;
  doc["quality_flags"] = result.quality_flags;
  return Emit(o.out, o.json, doc, result.Report());
}

}  // namespace

Action AddReduceTumbleCommand(CLI::App& reduce) {
  auto o = std::make_shared<TumbleCliOptions>();
  auto* cmd = reduce.add_subcommand(
      "tumble",
      "Tumble test (IEEE Std 517): harmonic fit vs table angle → R, MU_IA, MU_SA, S, K check");
  cmd->add_option("--input", o->input,
                  "record CSV: position (revolution/step), ia, oa, current_mA, "
                  "readout_table_angle_deg (docs/gyro/tumble-test.md)")
      ->required();
  cmd->add_option("--scale-factor", o->scale_factor, "nominal torquer scale factor, deg/h/mA")
      ->required();
  cmd->add_option("--axis", o->axis, "table axis (default: the file's procedure line)")
      ->check(CLI::IsMember({"polar", "equatorial"}));
  cmd->add_option("--latitude", o->latitude_deg,
                  "site latitude, degrees north (default: the file's latitude_deg)");
  cmd->add_option("--gravity", o->gravity_mps2, "local gravity, m/s² (default WGS84 normal)");
  cmd->add_option("--harmonics", o->harmonics, "highest harmonic fitted, 2-12")->default_val(4);
  cmd->add_option("--batches", o->batches, "batches per revolution or step for the uncertainty")
      ->default_val(20);
  cmd->add_flag("--instantaneous-readout", o->instantaneous,
                "current samples are instantaneous, not means over the sample interval");
  cmd->add_option("--mu-ia", o->mu_ia, "known MU_IA, deg/h (from a polar run)");
  cmd->add_option("--mu-sa", o->mu_sa, "known MU_SA, deg/h (from a polar run)");
  cmd->add_option("--out", o->out, "directory for result.json");
  cmd->add_flag("--json", o->json, "print one JSON document on stdout");
  return [o]() { return RunTumbleReduction(*o); };
}

}  // namespace gyrolab::cli
