#pragma once
// The shaker scenarios of an accelerometer (handbook p. 63): [scenario] procedure =
// "accel-frequency-response" (one sine dwell per test frequency at one amplitude) or
// "accel-capture-limits" (an amplitude staircase at each selected frequency). Keys and
// defaults: docs/accelerometer/accelerometer-dynamic-tests.md ("Scenarios"); shipped files:
// scenarios/accel_frequency_response.toml, scenarios/accel_capture_limits.toml.
//
//   [scenario], [site], [simulation] as accel_centrifuge_scenario.h
//   [accelerometer]  accel_sections.h; rung must be 3 (the captured loop: rung 1 has no
//                    dynamics), the default here
//   [test]           frequencies_hz (increasing, each > 0), amplitude_g (frequency response,
//                    > 0, not clipping at any frequency), amplitudes_g (capture limits,
//                    increasing), settle_s, record_s (a whole number of periods of every
//                    frequency), sample_rate_hz (> 4 × the highest frequency)
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/procedures/catalog/accel_frequency_response.h"
#include "gyrolab/scenario/accel_sections.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

inline constexpr std::string_view kAccelFrequencyResponseProcedure = "accel-frequency-response";
inline constexpr std::string_view kAccelCaptureLimitsProcedure = "accel-capture-limits";

struct AccelShakerScenario {
  std::string name;
  std::string procedure;  // one of the two above
  std::uint64_t seed = 1;
  earth::Site site;
  scenario::AccelerometerSection accelerometer;
  std::vector<double> frequencies_hz;
  double amplitude = 0.0;                   // frequency response, m/s²
  std::vector<double> amplitudes;           // capture-limits staircase, m/s²
  procedures::AccelShakerSineOptions test;  // dwells set from the above
  sim::SimulatorOptions simulator;
  bool capture_limits() const { return procedure == kAccelCaptureLimitsProcedure; }
};

// The inertial accelerometer at rung 3 with 10 µs steps; frequency response 20 Hz to 2 kHz at
// 1 g; capture limits at 20, 200, 500 Hz from 10 to 40 g (procedure decides).
AccelShakerScenario DefaultAccelShakerScenario(std::string_view procedure);
// Throws ConfigError at the key's line.
AccelShakerScenario ParseAccelShakerScenario(const scenario::ScenarioDocument& doc,
                                             std::string_view procedure);
AccelShakerScenario ParseAccelShakerScenario(std::string_view text, const std::string& source,
                                             std::string_view procedure);

}  // namespace gyrolab::jobs
