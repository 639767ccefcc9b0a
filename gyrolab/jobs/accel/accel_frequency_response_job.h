#pragma once
// `gyrolab run` jobs "accel-frequency-response" and "accel-capture-limits"
// (accel_frequency_response_scenario.h): the accelerometer of [accelerometer] at rung 3
// (BuildPendulousAccel) mounted on lab::Shaker "shaker" (IA along the vibration, IA North,
// PA Up), the sine dwells of procedures/catalog/accel_frequency_response.h simulated and the
// record reduced as a lab file is (reduction/accel/frequency_response.h, capture_limits.h).
// Truth: the closed form of the linearised loop (instruments/accel/captured_loop_response.h):
// the dB and phase of T(jω), its −3 dB frequency, a_amp(ω) = i_max/|T(jω)| and
// a_stop(ω) = θ_stop/|Θ/a(jω)|; S, f_n, ζ of the loop when G(s) = 1.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "gyrolab/jobs/accel/accel_frequency_response_scenario.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/test_record.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

inline constexpr const char* kAccelFrequencyResponseDescription =
    "frequency response of an accelerometer on a shaker: dB, phase, resonant rise, bandwidth "
    "(p. 63)";
inline constexpr const char* kAccelCaptureLimitsDescription =
    "capture limits of an accelerometer on a shaker: amplifier limiting, stops (p. 63)";

// Simulates the scenario's dwells (the record as a lab has it).
records::TestRecord SimulateAccelShakerTest(const AccelShakerScenario& scenario);
// Simulates, reduces and attaches the closed-form truth.
JobOutput RunAccelShakerJob(const AccelShakerScenario& scenario);

JobOutput RunAccelFrequencyResponseScenario(const scenario::ScenarioDocument& doc,
                                            std::optional<std::uint64_t> seed);
JobOutput RunAccelCaptureLimitsScenario(const scenario::ScenarioDocument& doc,
                                        std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
