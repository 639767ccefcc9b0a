#pragma once
// The sled job: the pulse-rebalanced accelerometer mounted on the sled (lab::Mount), the run
// simulated through the pulse loop (RK4 at the clock period), telemetry logged at the
// telemetry rate (count × weight, plus the pickoff vernier when readout = "vernier"), VMS
// station passes from the closed-form kinematics with timing noise, then
// reduction::ReduceSledTest. Figures (reduction::SledReduction::ToFigures) carry the injected
// K0, ΔK1, K2, K3 and their boost velocity error and miss distance as truth.
#include <optional>
#include <string>
#include <string_view>

#include "gyrolab/io/accel_sled_scenario.h"
#include "gyrolab/io/scenario_jobs.h"
#include "gyrolab/reduction/accel/sled.h"

namespace gyrolab::io {

struct AccelSledJobResult {
  reduction::SledRecord record;
  reduction::SledReduction reduction;
  Figures figures;  // with truth
  long steps = 0;   // integrator steps taken
};

// The simulated sled record of `scenario` (telemetry and station passes).
reduction::SledRecord SimulateSledRun(const AccelSledScenario& scenario, long* steps = nullptr);
AccelSledJobResult RunAccelSledJob(const AccelSledScenario& scenario);

JobOutput RunAccelSledScenario(std::string_view text, const std::string& source,
                               std::optional<std::uint64_t> seed);

}  // namespace gyrolab::io
