#include "gyrolab/jobs/gyro/rate_gyro_mass_unbalance_job.h"

#include <fmt/format.h>

#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/rate_gyro.h"
#include "gyrolab/jobs/truth.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"
#include "gyrolab/records/six_position.h"

namespace gyrolab::jobs {
namespace {

namespace u = gyrolab::units;

// The record CSV stores axes along N, E, S, W, Up, Down only (docs/reference/record-csv.md).
bool CardinalAxes(const records::TestRecord& record) {
  for (const auto& seg : record.segments) {
    if (!records::DirectionCode(seg.orientation.ia_n) ||
        !records::DirectionCode(seg.orientation.oa_n)) {
      return false;
    }
  }
  return true;
}

}  // namespace

RateGyroMassUnbalanceJobResult RunRateGyroMassUnbalanceJob(const RateGyroMassUnbalanceScenario& s) {
  const lab::TestRig rig =
      lab::MountOnTestStand(instruments::BuildRateGyro(s.gyro, "gyro"), s.stand);
  procedures::RunOptions run;
  run.simulator = s.simulator;
  run.seed = s.seed;
  run.readouts = {{"pickoff_voltage", 0, "pickoff_voltage_V"}};
  run.truth = {{"float_angle", 0, "float_angle_rad"}};
  RateGyroMassUnbalanceJobResult r;
  r.record = procedures::Run(procedures::RateGyroRotationTest(s.procedure), rig, run);
  reduction::RateGyroMassUnbalanceOptions options;
  options.sensitivity = s.Sensitivity();
  r.reduction = reduction::ReduceRateGyroMassUnbalance(r.record, options);
  r.figures = r.reduction.ToFigures();
  // MU_IA = U_i g, MU_SA = −U_s g = mu_sa g at the local gravity (reduction header).
  const double g = s.stand.site.LocalGravity(), unit = u::deg_per_s.si();
  SetTruth(r.figures, "MU_IA", s.gyro.mass_unbalance_ia * g / unit);
  SetTruth(r.figures, "MU_SA", s.gyro.mass_unbalance_sa * g / unit);
  SetTruth(r.figures, "V_null", s.gyro.pickoff_null_offset);
  return r;
}

JobOutput RunRateGyroMassUnbalanceScenario(const scenario::ScenarioDocument& doc,
                                           std::optional<std::uint64_t> seed) {
  RateGyroMassUnbalanceScenario s = ParseRateGyroMassUnbalanceScenario(doc);
  if (seed) s.seed = *seed;
  RateGyroMassUnbalanceJobResult r = RunRateGyroMassUnbalanceJob(s);
  JobOutput out = StartJobOutput(s.name, "rate-gyro-mass-unbalance", s.seed);
  out.figures = std::move(r.figures);
  if (s.gyro.friction_torque > 0) {
    out.notes.push_back(fmt::format(
        "the gimbal's Coulomb friction band ±{:.3g} deg/s limits the accuracy (systematic)",
        (s.gyro.FrictionThreshold() * u::rad_per_s).in(u::deg_per_s)));
  }
  out.summary = fmt::format(
      "{}: S {:.5g} V/(deg/s), latitude {:.4f}°, seed {}, {} positions, chi² {:.3g} / {} dof",
      s.gyro.name, s.Sensitivity() / (u::V / u::deg_per_s).si(),
      (s.stand.site.latitude_rad * u::rad).in(u::deg), s.seed, r.record.segments.size(),
      r.reduction.chi_square, r.reduction.degrees_of_freedom);
  out.details["sensitivity_V_per_deg_per_s"] = s.Sensitivity() / (u::V / u::deg_per_s).si();
  if (CardinalAxes(r.record)) {
    out.record = std::move(r.record);
  } else {
    out.notes.push_back(
        "no record.csv: the record CSV stores axes along N, E, S, W, Up, Down only; use "
        "positions = 4 for a lab-file record");
  }
  return out;
}

}  // namespace gyrolab::jobs
