#pragma once
// The rate gyro's mass-unbalance job, end to end: scenario → rate gyro (instruments) on the
// test stand (lab) → procedures::RateGyroRotationTest (360° about OA) → TestRecord →
// ReduceRateGyroMassUnbalance → figures with the injected unbalances as truth. Also the
// "rate-gyro-mass-unbalance" row of the scenario job table (scenario_jobs.cc).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/gyro/rate_gyro_mass_unbalance_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/gyro/rate_gyro_mass_unbalance.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

inline constexpr std::string_view kRateGyroMassUnbalanceDescription =
    "mass unbalance of a rate gyro from its pickoff null over a 360 deg turn about OA (p. 6)";

struct RateGyroMassUnbalanceJobResult {
  records::TestRecord record;
  reduction::RateGyroMassUnbalanceResult reduction;
  Figures figures;
};

RateGyroMassUnbalanceJobResult RunRateGyroMassUnbalanceJob(
    const RateGyroMassUnbalanceScenario& scenario);

JobOutput RunRateGyroMassUnbalanceScenario(const scenario::ScenarioDocument& doc,
                                           std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
