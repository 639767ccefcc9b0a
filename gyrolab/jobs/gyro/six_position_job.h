#pragma once
// The six-position rate job, end to end: scenario → captured gyro (rung 3) on a test stand
// → six-position procedure → TestRecord → ReduceSixPositionRateTest → figures with truth.
#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/gyro/six_position_scenario.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/gyro/six_position_rate.h"

namespace gyrolab::jobs {

struct SixPositionJobResult {
  records::TestRecord record;
  reduction::SixPositionRateResult reduction;
  Figures figures;  // reduced figures with the injected truth attached
};

SixPositionJobResult RunSixPositionJob(const SixPositionScenario& scenario);

// What the six-position test should recover from `gyro` at `site` (handbook eq 47-55):
// K = K_T/H, the three restraints = R, MU_IA = mu_ia·g, MU_SA = mu_sa·g (g local), in the
// figures' engineering units, by figure name.
void AttachSixPositionTruth(const instruments::FloatedGyroParameters& gyro, const earth::Site& site,
                            Figures& figures);

}  // namespace gyrolab::jobs
