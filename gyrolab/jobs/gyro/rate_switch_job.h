#pragma once
// The rate-switch test job, end to end: scenario → rate switch (instruments) on the
// oscillating table (lab) → procedures::RateSwitchTest → TestRecord → ReduceRateSwitchTest →
// figures with the second-order closed-form truth. Also the "rate-switch" row of the
// scenario job table (scenario_jobs.cc).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "gyrolab/core/figure.h"
#include "gyrolab/jobs/gyro/rate_switch_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/gyro/rate_switch.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

inline constexpr std::string_view kRateSwitchDescription =
    "rate-switch tests on the oscillating table (p. 7): time to close/open, no closing under "
    "oscillation, rate to close";

struct RateSwitchJobResult {
  records::TestRecord record;
  reduction::RateSwitchTestResult reduction;
  Figures figures;
};

RateSwitchJobResult RunRateSwitchJob(const RateSwitchScenario& scenario);

// Truth of the figures for a frictionless gimbal θ/θ_∞ = unit step response y(t) (eq 27-33):
//   t_close: y(t) = ω_close/ω_p;  t_open: y(t) = 1 − ω_open/ω_p;
//   rate_to_close = ω_close + 2ζρ/ω_n (the ramp lag);  oscillation_closures = 0 when the peak
//   gimbal rate, A·max(|G(jω)|, 1 + M_p), stays below ω_close (no truth otherwise).
void AttachRateSwitchTruth(const instruments::RateSwitchParameters& rate_switch,
                           const procedures::RateSwitchTestOptions& procedure, Figures& figures);

JobOutput RunRateSwitchScenario(const scenario::ScenarioDocument& doc,
                                std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
