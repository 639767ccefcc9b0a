#pragma once
// The sled job: the pulse-rebalanced accelerometer mounted on the sled (lab::Mount), the run
// simulated through the pulse loop (RK4 at the clock period), telemetry logged at the
// telemetry rate (count × weight, plus the pickoff vernier when readout = "vernier"), VMS
// station passes from the closed-form kinematics with timing noise, then
// reduction::ReduceSledTest. Figures (reduction::SledReduction::ToFigures) carry the injected
// K0, ΔK1, K2, K3 and their boost velocity error and miss distance as truth.
// Counted telemetry (readout = "counts") is reduced with velocity_quantum = the pulse weight.
// Cross-axis terms (M0, M1, N0, N1) are not fitted: on the sled f_PA = 0 and
// f_HA = f·tan θ − g/cos θ, so they are absorbed (SledApparentCoefficients) and the K truth
// is the apparent coefficient. The job's record (sled_record.csv under --out) reduces again
// with `gyrolab reduce accel-sled` and the arguments in SledReduceArguments.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/jobs/accel/accel_sled_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/reduction/accel/sled.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelSledJobResult {
  reduction::SledRecord record;
  reduction::SledReduction reduction;
  Figures figures;  // with truth
  long steps = 0;   // integrator steps taken
};

// The reduction options of the scenario's run.
reduction::SledReductionOptions SledReductionOptionsOf(const AccelSledScenario& scenario);
// The `gyrolab reduce accel-sled` arguments (after --input FILE) that reproduce the run's
// reduction from its record.
std::vector<std::string> SledReduceArguments(const AccelSledScenario& scenario);

// The simulated sled record of `scenario` (telemetry and station passes).
reduction::SledRecord SimulateSledRun(const AccelSledScenario& scenario, long* steps = nullptr);
AccelSledJobResult RunAccelSledJob(const AccelSledScenario& scenario);

JobOutput RunAccelSledScenario(const scenario::ScenarioDocument& doc,
                               std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
