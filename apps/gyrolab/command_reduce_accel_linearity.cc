// gyrolab reduce accel-linearity --input FILE [--tilt-axis hinge|pendulous] [--latitude DEG]
//   [--gravity MPS2] [--batches N] [--current-limit-mA MA] [--dial-offset-sigma-arcsec S]
//   [--dial-eccentricity-sigma-arcsec S] [--json] [--out DIR]
// gyrolab reduce accel-centrifuge --input FILE --radius M [--radius-sigma M]
//   [--rate-sigma DEG_PER_S] [--latitude DEG] [--gravity MPS2] [--batches N] [--json] [--out DIR]
// gyrolab reduce accel-added-weight --input FILE [--load-factor-sigma-ppm PPM]
//   [--current-limit-mA MA] [--latitude DEG] [--gravity MPS2] [--batches N] [--json] [--out DIR]
// gyrolab reduce accel-threshold --input FILE --scale-factor MA_PER_G [--base-tilt-deg DEG]
//   [--fraction F] [--current-limit-mA MA] [--latitude DEG] [--gravity MPS2] [--batches N]
//   [--json] [--out DIR]                    (docs/accelerometer/accelerometer-threshold.md)
// docs/accelerometer/accelerometer-linearity.md.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/accel/added_weight_record.h"
#include "gyrolab/reduction/accel/high_g.h"
#include "gyrolab/reduction/accel/linearity.h"
#include "gyrolab/reduction/accel/model_fit.h"
#include "gyrolab/reduction/accel/threshold.h"
#include "gyrolab/reduction/accel/tilt_model_fit.h"
#include "gyrolab/reduction/gyro/six_position_rate.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

namespace ra = gyrolab::reduction::accel;

struct AccelCliOptions {
  std::string input, out, tilt_axis = "hinge";
  double latitude_deg = std::nan("");
  double gravity_mps2 = 0.0;
  double radius_m = std::nan("");
  double radius_sigma_m = 0.0;
  double rate_sigma_deg_per_s = 0.0;
  double current_limit_mA = 0.0;
  double dial_offset_sigma_arcsec = 0.0;
  double dial_eccentricity_sigma_arcsec = 0.0;
  double load_factor_sigma_ppm = 0.0;
  double scale_factor_mA_per_g = std::nan("");
  double base_tilt_deg = 0.0;
  double fraction = 0.5;
  int batches = 10;
  bool json = false;
};

records::TestRecord Load(const AccelCliOptions& o) {
  const bool latitude_given = !std::isnan(o.latitude_deg);
  records::TestRecord record = records::LoadRecordCsv(o.input, latitude_given);
  if (latitude_given) {
    if (!(o.latitude_deg >= -90.0 && o.latitude_deg <= 90.0)) {
      throw InputError("--latitude " + std::to_string(o.latitude_deg) +
                       ": must be within [-90, 90] degrees north");
    }
    record.site.latitude_rad = (o.latitude_deg * units::deg).si();
  }
  if (o.gravity_mps2 != 0.0) record.site.gravity_mps2 = o.gravity_mps2;
  record.site.Validate();
  if (record.source.empty()) record.source = o.input;
  return record;
}

int RunLinearity(const AccelCliOptions& o) {
  const records::TestRecord record = Load(o);
  ra::TiltRecordOptions to;
  to.batches = o.batches;
  if (!(o.current_limit_mA >= 0 && std::isfinite(o.current_limit_mA))) {
    throw InputError("--current-limit-mA: must be >= 0 mA (0: no saturation check)");
  }
  to.current_limit_A = (o.current_limit_mA * units::mA).si();
  const std::vector<ra::TiltPoint> points = ra::TiltPointsFromRecord(record, to);
  const double g = record.site.LocalGravity();
  ra::LinearityResult lin;
  try {
    lin = ra::ReduceLinearity(points, g);
  } catch (const InputError& e) {
    throw InputError(o.input + ": " + e.what());
  }
  // The eq 101 fit over the same positions: the terms a tilt about HA (PA) determines, with
  // the dial's stated accuracy and the Birge ratio in its covariance.
  ra::TiltFitOptions fo;
  fo.tilt_about_pa = o.tilt_axis != "hinge";
  fo.dial_offset_sigma_rad = (o.dial_offset_sigma_arcsec * units::arcsec).si();
  fo.dial_eccentricity_sigma_rad = (o.dial_eccentricity_sigma_arcsec * units::arcsec).si();
  try {
    fo.Validate();
  } catch (const ParameterError& e) {
    throw InputError(
        std::string("--dial-offset-sigma-arcsec / --dial-eccentricity-sigma-arcsec: ") + e.what());
  }
  ra::ModelFitResult fit;
  try {
    fit = ra::FitTiltModelEquation(points, g, fo);
  } catch (const ReductionError& e) {
    throw ReductionError(o.input + ": " + e.what());
  }
  // Forms A/B and the harmonics with the same dial modes and the fit's position scatter.
  lin = ra::ReduceLinearity(ra::WithFitScatter(points, fit), g,
                            ra::DialCurrentModes(points, g, fo, fit));
  Figures figures = lin.ToFigures();
  for (Figure f : fit.ToFigures()) {
    f.name = "fit_" + f.name;
    figures.push_back(f);
  }
  nlohmann::json doc = io::ResultDocument("reduce accel-linearity", figures);
  doc["input"] = o.input;
  doc["tilt_axis"] = o.tilt_axis;
  std::vector<std::string> flags = lin.quality_flags;
  flags.insert(flags.end(), fit.quality_flags.begin(), fit.quality_flags.end());
  doc["quality_flags"] = flags;
  nlohmann::json pts = nlohmann::json::array();
  for (const ra::LinearityPoint& p : lin.points) {
    pts.push_back({{"angle_deg", (p.angle_rad * units::rad).in(units::deg)},
                   {"current_mA", p.current_A / units::mA.si()},
                   {"form_a_ug", p.form_a.value / units::ug.si()},
                   {"form_a_sigma_ug", p.form_a.uncertainty / units::ug.si()},
                   {"form_b_ug", p.form_b.value / units::ug.si()},
                   {"percent_of_g", p.percent_of_g}});
  }
  doc["points"] = pts;
  return Emit(o.out, o.json, doc, lin.Report() + fit.Report());
}

int RunCentrifuge(const AccelCliOptions& o) {
  if (!(std::isfinite(o.radius_m) && o.radius_m > 0)) {
    throw InputError("--radius " + std::to_string(o.radius_m) +
                     ": the centrifuge radius must be > 0 m (spin axis to proof mass)");
  }
  if (!(o.radius_sigma_m >= 0 && o.rate_sigma_deg_per_s >= 0)) {
    throw InputError("--radius-sigma and --rate-sigma must be >= 0");
  }
  const records::TestRecord record = Load(o);
  const std::string rate_name = "centrifuge_rate_rad_per_s";
  const records::Channel* rate = nullptr;
  for (const records::Channel& c : record.readouts)
    if (c.quantity == rate_name) rate = &c;
  if (!rate) {
    throw InputError(o.input +
                     ": no readout channel 'centrifuge_rate_rad_per_s': add the column "
                     "readout_centrifuge_rate_deg_per_s");
  }
  const records::Channel& current = record.Readout("torquer_current");
  if (record.segments.empty()) throw InputError(o.input + ": no segments (position column)");
  const double g = record.site.LocalGravity();
  const double rate_sigma = (o.rate_sigma_deg_per_s * units::deg_per_s).si();
  std::vector<ra::HighGPoint> points;
  std::vector<std::string> flags;
  for (const records::Segment& s : record.segments) {
    double w = 0.0;
    for (std::size_t i = s.begin; i < s.end; ++i) w += rate->values[i];
    w /= static_cast<double>(s.end - s.begin);
    const reduction::PositionMean m =
        reduction::MeanCurrentOfSegment(current.values, s, o.batches, flags);
    points.push_back(ra::CentrifugePoint(w, o.radius_m, g, rate_sigma, o.radius_sigma_m, {},
                                         m.mean_current_A,
                                         std::isfinite(m.uncertainty_A) ? m.uncertainty_A : 0.0));
  }
  ra::HighGResult r;
  try {
    r = ra::ReduceHighG(points);
  } catch (const ReductionError& e) {
    throw ReductionError(o.input + ": " + e.what());
  }
  nlohmann::json doc = io::ResultDocument("reduce accel-centrifuge", r.ToFigures());
  doc["input"] = o.input;
  doc["radius_m"] = o.radius_m;
  doc["quality_flags"] = r.fit.quality_flags;
  return Emit(o.out, o.json, doc, r.Report());
}

int RunAddedWeight(const AccelCliOptions& o) {
  if (!(o.current_limit_mA >= 0 && std::isfinite(o.current_limit_mA))) {
    throw InputError("--current-limit-mA: must be >= 0 mA (0: no saturation check)");
  }
  if (!(o.load_factor_sigma_ppm >= 0 && o.load_factor_sigma_ppm < 1e5)) {
    throw InputError("--load-factor-sigma-ppm: must be in [0, 1e5) ppm");
  }
  const records::TestRecord record = Load(o);
  ra::AddedWeightRecordOptions options;
  options.batches = o.batches;
  options.load_factor_sigma = (o.load_factor_sigma_ppm * units::ppm).si();
  options.current_limit_A = (o.current_limit_mA * units::mA).si();
  ra::HighGResult r;
  try {
    r = ra::ReduceAddedWeightRecord(record, record.site.LocalGravity(), options);
  } catch (const ReductionError& e) {
    throw ReductionError(o.input + ": " + e.what());
  }
  nlohmann::json doc = io::ResultDocument("reduce accel-added-weight", r.ToFigures());
  doc["input"] = o.input;
  doc["quality_flags"] = r.fit.quality_flags;
  return Emit(o.out, o.json, doc, r.Report());
}

int RunThreshold(const AccelCliOptions& o) {
  if (!(std::isfinite(o.scale_factor_mA_per_g) && o.scale_factor_mA_per_g != 0)) {
    throw InputError(
        "--scale-factor: give the accelerometer's scale factor in mA/g (from a "
        "tilt test), not 0");
  }
  if (!(std::isfinite(o.base_tilt_deg) && std::fabs(o.base_tilt_deg) < 90)) {
    throw InputError("--base-tilt-deg: must be within (-90, 90) degrees");
  }
  if (!(o.fraction > 0 && o.fraction < 1)) {
    throw InputError("--fraction: must be in (0, 1) (IEEE: 0.5)");
  }
  if (!(o.current_limit_mA >= 0 && std::isfinite(o.current_limit_mA))) {
    throw InputError("--current-limit-mA: must be >= 0 mA (0: no saturation check)");
  }
  const records::TestRecord record = Load(o);
  ra::ThresholdRecordOptions ro;
  ro.base_tilt_rad = (o.base_tilt_deg * units::deg).si();
  ro.batches = o.batches;
  ro.current_limit_A = (o.current_limit_mA * units::mA).si();
  ra::ThresholdOptions to;
  to.scale_factor = (o.scale_factor_mA_per_g * units::mA_per_g).si();
  to.fraction = o.fraction;
  ra::ThresholdResult r;
  try {
    r = ra::ReduceThreshold(ra::ThresholdPointsFromRecord(record, record.site.LocalGravity(), ro),
                            to);
  } catch (const ReductionError& e) {
    throw ReductionError(o.input + ": " + e.what());
  }
  nlohmann::json doc = io::ResultDocument("reduce accel-threshold", r.ToFigures());
  doc["input"] = o.input;
  doc["quality_flags"] = r.quality_flags;
  return Emit(o.out, o.json, doc, r.Report());
}

void Common(CLI::App* cmd, AccelCliOptions& o) {
  cmd->add_option("--latitude", o.latitude_deg,
                  "site latitude, degrees north (default: the file's latitude_deg)");
  cmd->add_option("--gravity", o.gravity_mps2, "local gravity, m/s² (default WGS84 normal)");
  cmd->add_option("--batches", o.batches, "batches per position for the uncertainty")
      ->default_val(10);
  cmd->add_option("--out", o.out, "directory for result.json");
  cmd->add_flag("--json", o.json, "print one JSON document on stdout");
}

}  // namespace

Action AddReduceAccelLinearityCommands(CLI::App& reduce) {
  auto lin = std::make_shared<AccelCliOptions>();
  auto* lin_cmd = reduce.add_subcommand(
      "accel-linearity",
      "Accelerometer multi-point tilt: linearity forms A and B, two-cycle error, eq 101 fit");
  lin_cmd
      ->add_option("--input", lin->input,
                   "record CSV: position, current_mA, readout_head_angle_deg "
                   "(docs/accelerometer/accelerometer-linearity.md)")
      ->required();
  lin_cmd->add_option("--tilt-axis", lin->tilt_axis, "dividing-head axis along the case's HA or PA")
      ->check(CLI::IsMember({"hinge", "pendulous"}))
      ->default_val("hinge");
  lin_cmd->add_option("--current-limit-mA", lin->current_limit_mA,
                      "force-coil saturation current, mA: positions reaching it are refused");
  lin_cmd->add_option("--dial-offset-sigma-arcsec", lin->dial_offset_sigma_arcsec,
                      "stated 1σ of the dial's constant angle error, arcsec (in the fit's σ)");
  lin_cmd->add_option("--dial-eccentricity-sigma-arcsec", lin->dial_eccentricity_sigma_arcsec,
                      "stated 1σ of the dial's once-per-turn angle error, arcsec");
  Common(lin_cmd, *lin);
  auto cen = std::make_shared<AccelCliOptions>();
  auto* cen_cmd = reduce.add_subcommand(
      "accel-centrifuge", "Accelerometer centrifuge test beyond 1 g: eq 101 K0, K1, K2, K3");
  cen_cmd
      ->add_option("--input", cen->input,
                   "record CSV: position, current_mA, readout_centrifuge_rate_deg_per_s")
      ->required();
  cen_cmd->add_option("--radius", cen->radius_m, "arm radius to the proof mass, m")->required();
  cen_cmd->add_option("--radius-sigma", cen->radius_sigma_m, "1σ of the radius, m");
  cen_cmd->add_option("--rate-sigma", cen->rate_sigma_deg_per_s, "1σ of the arm rate, deg/s");
  Common(cen_cmd, *cen);
  auto aw = std::make_shared<AccelCliOptions>();
  auto* aw_cmd = reduce.add_subcommand(
      "accel-added-weight", "Accelerometer added-weight test beyond 1 g: eq 101 K0, K1, K2, K3");
  aw_cmd
      ->add_option("--input", aw->input,
                   "record CSV: position, current_mA, readout_head_angle_deg, "
                   "readout_load_factor_si")
      ->required();
  aw_cmd->add_option("--load-factor-sigma-ppm", aw->load_factor_sigma_ppm,
                     "1σ of the weights' load factor, ppm of n (input uncertainty)");
  aw_cmd->add_option("--current-limit-mA", aw->current_limit_mA,
                     "force-coil saturation current, mA: positions reaching it are refused");
  Common(aw_cmd, *aw);
  auto th = std::make_shared<AccelCliOptions>();
  auto* th_cmd = reduce.add_subcommand(
      "accel-threshold", "Accelerometer threshold or sensitivity by the loaded-beam method");
  th_cmd
      ->add_option("--input", th->input,
                   "record CSV: position, current_mA, readout_beam_slope_rad (one load each)")
      ->required();
  th_cmd->add_option("--scale-factor", th->scale_factor_mA_per_g, "scale factor K1, mA/g")
      ->required();
  th_cmd->add_option("--base-tilt-deg", th->base_tilt_deg,
                     "tilt of the beam root about HA, deg (0: IA horizontal)");
  th_cmd->add_option("--fraction", th->fraction, "detection rule: output >= F of expected")
      ->default_val(0.5);
  th_cmd->add_option("--current-limit-mA", th->current_limit_mA,
                     "force-coil saturation current, mA: positions reaching it are refused");
  Common(th_cmd, *th);
  return [&reduce, lin, cen, aw, th]() {
    if (reduce.got_subcommand("accel-threshold")) return RunThreshold(*th);
    if (reduce.got_subcommand("accel-linearity")) return RunLinearity(*lin);
    if (reduce.got_subcommand("accel-centrifuge")) return RunCentrifuge(*cen);
    if (reduce.got_subcommand("accel-added-weight")) return RunAddedWeight(*aw);
    return -1;
  };
}

}  // namespace gyrolab::cli
