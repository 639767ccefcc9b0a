#include "gyrolab/jobs/gyro/six_position_job.h"

#include "gyrolab/core/units.h"
#include "gyrolab/instruments/gyro/captured_gyro.h"
#include "gyrolab/lab/rig.h"
#include "gyrolab/procedures/run.h"

namespace gyrolab::jobs {

namespace u = gyrolab::units;

void AttachSixPositionTruth(const instruments::FloatedGyroParameters& gyro, const earth::Site& site,
                            Figures& figures) {
  const double g = site.LocalGravity();
  const double drift_unit = (1.0 * u::deg_per_h).si();
  for (Figure& f : figures) {
    if (f.name == "K") {
      f.truth = gyro.RateScaleFactor() / (u::deg_per_h / u::mA).si();
    } else if (f.name == "R_OAV" || f.name == "R_SAV" || f.name == "R_IAV") {
      f.truth = gyro.fixed_drift / drift_unit;
    } else if (f.name == "MU_IA") {
      f.truth = gyro.mass_unbalance_ia * g / drift_unit;
    } else if (f.name == "MU_SA") {
      f.truth = gyro.mass_unbalance_sa * g / drift_unit;
    }
  }
}

SixPositionJobResult RunSixPositionJob(const SixPositionScenario& scenario) {
  const auto gyro = instruments::BuildCapturedFloatedGyro(scenario.gyro, "gyro");
  // The capture current is read by an integrating meter at the record's sample period.
  const TimeNs sample_period = SecondsToNs(1.0 / scenario.procedure.sample_rate_hz);
  const lab::TestRig rig =
      lab::MountOnTestStand(gyro, scenario.stand, {{"torquer_current", sample_period}});
  procedures::RunOptions run;
  run.simulator = scenario.simulator;
  run.seed = scenario.seed;
  SixPositionJobResult result;
  result.record = procedures::Run(procedures::SixPositionRateTest(scenario.procedure), rig, run);
  result.reduction = reduction::ReduceSixPositionRateTest(result.record, scenario.reduction);
  result.figures = result.reduction.ToFigures();
  AttachSixPositionTruth(scenario.gyro, scenario.stand.site, result.figures);
  return result;
}

}  // namespace gyrolab::jobs
