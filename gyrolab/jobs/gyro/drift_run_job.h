#pragma once
// The drift-run job: scenario → rung-1 gyro (ModelEquationSampler, one sampler per turn-on)
// on a fixed stand → TestRecord (one segment per run) → ReduceDriftRun → figures with truth.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/gyro/drift_run_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/gyro/drift_run.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct DriftRunJobResult {
  records::TestRecord record;
  reduction::DriftRunReduction reduction;
  std::vector<double> turn_on_bias;  // injected per run, rad/s
  Figures figures;                   // reduced, with truth
};

// Simulates the runs of `scenario` into a record: torquer_current at sample_rate_hz, runs
// restart_interval_s apart; fills turn_on_bias.
records::TestRecord SimulateDriftRuns(const DriftRunScenario& scenario,
                                      std::vector<double>& turn_on_bias);

DriftRunJobResult RunDriftRunJob(const DriftRunScenario& scenario);

// σ of the mean over τ of white rate noise N and a Gauss-Markov rate (σ_m, T_c):
//   σ² = N²/τ + 2σ_m² (T_c/τ)² (τ/T_c − 1 + e^{−τ/T_c})
double ExpectedReadingSigma(const instruments::FloatedGyroParameters& gyro, double tau_s);

// The `gyrolab run` entry of scenario_jobs.cc: parse, simulate, reduce; `seed` overrides.
JobOutput RunDriftRunScenario(const scenario::ScenarioDocument& doc,
                              std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
