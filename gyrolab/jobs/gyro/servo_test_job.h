#pragma once
// The six-position servo test job, end to end: scenario → uncaptured gyro (rung 2) on a servo
// table slaved to its pickoff → SixPositionServoTest (with a turn-on bias per series) →
// TestRecord → ReduceServoTest → figures with truth.
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/gyro/servo_test_scenario.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/gyro/servo.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct ServoTestJobResult {
  records::TestRecord record;
  reduction::ServoTestResult reduction;
  std::vector<double> turn_on_bias_rad_per_s;  // injected, one per series
  Figures figures;                             // with truth
};

ServoTestJobResult RunServoTestJob(const ServoTestScenario& scenario);

// Truth of the servo figures: MU_IA = mu_ia·g, MU_SA = mu_sa·g (g local), every restraint
// = R + mean turn-on bias + K_spring·V₀/(K_p·H) (the flex-lead spring at the float's rest angle
// −V₀/K_p). In deg/h by figure name.
void AttachServoTestTruth(const instruments::FloatedGyroParameters& gyro, const earth::Site& site,
                          const std::vector<double>& turn_on_bias_rad_per_s, Figures& figures);

}  // namespace gyrolab::jobs

#include <optional>
#include <string_view>

#include "gyrolab/jobs/job_registry.h"

namespace gyrolab::jobs {

// `gyrolab run` entries (scenario_jobs.cc): parse, apply the seed override, run, summarise.
JobOutput RunServoTestScenario(const scenario::ScenarioDocument& doc,
                               std::optional<std::uint64_t> seed);
JobOutput RunTorquerLinearityScenario(const scenario::ScenarioDocument& doc,
                                      std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
