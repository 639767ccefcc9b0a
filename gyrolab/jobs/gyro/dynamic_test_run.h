#pragma once
// The dynamic-test rows of the scenario job table (scenario_jobs.cc): parse, run, and lay the
// result out as a JobOutput.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "gyrolab/jobs/job_registry.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

inline constexpr std::string_view kFrequencyResponseDescription =
    "frequency response of a rate gyro on the oscillating table (p. 7): S, f_n, zeta, J/B";
inline constexpr std::string_view kStepResponseDescription =
    "step response of a rate gyro (p. 7, eq 32): response, rise, settling times, overshoots";

JobOutput RunFrequencyResponseScenario(const scenario::ScenarioDocument& doc,
                                       std::optional<std::uint64_t> seed);
JobOutput RunStepResponseScenario(const scenario::ScenarioDocument& doc,
                                  std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
