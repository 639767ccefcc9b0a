// gyrolab reduce accel-tilt --input FILE [--current-limit-mA MA] [--batches N] [--gravity MPS2]
//                           [--json] [--out DIR]
// gyrolab reduce accel-hinge-axis --input FILE --scale-factor MA_PER_G [--scale-factor-sigma
//                           MA_PER_G] [...same options]
// Record format: docs/accelerometer/accelerometer-tilt-test.md (current_mA = force-coil current,
// readout_head_angle_deg = dial angle, one segment per dial position).
#include <cmath>
#include <memory>
#include <string>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/accel/four_point_tilt.h"
#include "gyrolab/reduction/accel/hinge_axis.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

namespace u = gyrolab::units;

struct AccelTiltCliOptions {
  std::string input, out;
  double gravity_mps2 = 0.0;
  double current_limit_mA = 0.0;
  double scale_factor_mA_per_g = std::nan("");
  double scale_factor_sigma = 0.0;
  int batches = 10;
  bool json = false;
};

void AddCommon(CLI::App* cmd, AccelTiltCliOptions& o) {
  cmd->add_option("--input", o.input,
                  "record CSV: position, current_mA, readout_head_angle_deg "
                  "(docs/accelerometer/accelerometer-tilt-test.md)")
      ->required();
  cmd->add_option("--gravity", o.gravity_mps2,
                  "local gravity, m/s² (default: the file's gravity_mps2, else WGS84 normal)");
  cmd->add_option("--current-limit-mA", o.current_limit_mA,
                  "force-coil saturation current, mA: segments reaching it are refused");
  cmd->add_option("--batches", o.batches, "batches per position for the uncertainty")
      ->default_val(10);
  cmd->add_option("--out", o.out, "directory for result.json");
  cmd->add_flag("--json", o.json, "print one JSON document on stdout");
}

reduction::DialRecordOptions RecordOptions(const AccelTiltCliOptions& o) {
  if (!(o.current_limit_mA >= 0 && std::isfinite(o.current_limit_mA))) {
    throw InputError("--current-limit-mA: must be >= 0 mA (0: no saturation check)");
  }
  if (o.batches < 2) throw InputError("--batches: must be >= 2");
  reduction::DialRecordOptions r;
  r.batches = o.batches;
  r.current_limit_A = (o.current_limit_mA * u::mA).si();
  return r;
}

records::TestRecord Load(const AccelTiltCliOptions& o) {
  // The tilt test needs no latitude (only local g): a latitude_deg line is read when present.
  records::TestRecord record = records::LoadRecordCsv(o.input, /*latitude_from_caller=*/true);
  if (o.gravity_mps2 != 0.0) {
    if (!(o.gravity_mps2 >= 9.0 && o.gravity_mps2 <= 10.0)) {
      throw InputError("--gravity " + std::to_string(o.gravity_mps2) + ": must be 9 to 10 m/s²");
    }
    record.site.gravity_mps2 = o.gravity_mps2;
  }
  record.site.Validate();
  return record;
}

int Finish(const AccelTiltCliOptions& o, const std::string& command, const Figures& figures,
           const std::vector<std::string>& flags, const std::string& report) {
  nlohmann::json doc = io::ResultDocument(command, figures);
  doc["input"] = o.input;
  doc["quality_flags"] = flags;
  return Emit(o.out, o.json, doc, report);
}

}  // namespace

ReduceSubcommands AddReduceAccelTiltCommands(CLI::App* reduce) {
  auto tilt = std::make_shared<AccelTiltCliOptions>();
  auto* tilt_cmd = reduce->add_subcommand(
      "accel-tilt",
      "Accelerometer four-point tilt test (pp. 56-58): B1, B2, bias discrepancy, axis error, S");
  AddCommon(tilt_cmd, *tilt);
  auto hinge = std::make_shared<AccelTiltCliOptions>();
  auto* hinge_cmd = reduce->add_subcommand(
      "accel-hinge-axis", "Accelerometer hinge axis error (p. 59): rotation about IA at zero g");
  AddCommon(hinge_cmd, *hinge);
  hinge_cmd
      ->add_option("--scale-factor", hinge->scale_factor_mA_per_g,
                   "scale factor S from the four-point test, mA/g")
      ->required();
  hinge_cmd->add_option("--scale-factor-sigma", hinge->scale_factor_sigma,
                        "its standard uncertainty, mA/g (default 0)");
  ReduceSubcommands out;
  out.parsed = [=]() { return tilt_cmd->parsed() || hinge_cmd->parsed(); };
  out.run = [=]() {
    if (tilt_cmd->parsed()) {
      const auto options = RecordOptions(*tilt);
      const auto result = reduction::ReduceFourPointTilt(Load(*tilt), options);
      return Finish(*tilt, "reduce accel-tilt", result.ToFigures(), result.quality_flags,
                    result.Report());
    }
    const AccelTiltCliOptions& o = *hinge;
    if (!(o.scale_factor_mA_per_g > 0 && std::isfinite(o.scale_factor_mA_per_g))) {
      throw InputError("--scale-factor: must be > 0 mA/g (the four-point test's S)");
    }
    if (!(o.scale_factor_sigma >= 0 && std::isfinite(o.scale_factor_sigma))) {
      throw InputError("--scale-factor-sigma: must be >= 0 mA/g");
    }
    reduction::HingeAxisOptions options;
    options.record = RecordOptions(o);
    const auto per_g = u::mA / u::g0;
    options.scale_factor = {(o.scale_factor_mA_per_g * per_g).si(),
                            (o.scale_factor_sigma * per_g).si()};
    const auto result = reduction::ReduceHingeAxis(Load(o), options);
    return Finish(o, "reduce accel-hinge-axis", result.ToFigures(), result.quality_flags,
                  result.Report());
  };
  return out;
}

}  // namespace gyrolab::cli
