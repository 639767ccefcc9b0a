#pragma once
// The transient-response scenario of an accelerometer: [scenario] procedure =
// "accel-transient-response" (handbook p. 63). Keys and defaults:
// docs/accelerometer/accelerometer-transient-response.md ("Scenario"); shipped file:
// scenarios/accel_transient_response.toml.
//
//   [scenario], [site], [simulation] as accel_centrifuge_scenario.h
//   [accelerometer]  as accel_sections.h; rung must be 3 (the captured loop: rung 1 has no
//                    dynamics), the default here
//   [test]           input = "release" | "tilt-step"; ia = "up" | "down" | "horizontal"
//                    (during the response; a tilt step starts from IA horizontal, so
//                    "horizontal" is refused for it); hold_torque_factor (release: the test
//                    torque in multiples of the loop's largest restoring torque plus 1 g's
//                    m l g, |factor| > 1, its sign picks the stop); settle_ms, hold_ms,
//                    response_ms, sample_rate_hz, repeats, settling_band_percent
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/earth/site.h"
#include "gyrolab/procedures/catalog/accel_transient_response.h"
#include "gyrolab/scenario/accel_sections.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelTransientScenario {
  std::string name = "transient response of an inertial-grade accelerometer";
  std::string procedure = "accel-transient-response";
  std::uint64_t seed = 1;
  earth::Site site;
  scenario::AccelerometerSection accelerometer;  // rung 3
  procedures::AccelTransientOptions test;        // hold_torque set from hold_torque_factor
  double hold_torque_factor = 1.5;
  double settling_band = 0.05;
  sim::SimulatorOptions simulator;
};

// The torque that holds the pendulum on its stop: factor × (min(K_T' i_max + K_h θ_stop,
// (K_e + K_h) θ_stop) + m l g0), N·m about +HA (the loop's largest restoring torque at the stop,
// plus 1 g).
double HoldTorque(const instruments::PendulousAccelParameters& p, double factor);

// The inertial preset at rung 3, IA up, released 5 times from the + stop, 20 kHz.
AccelTransientScenario DefaultAccelTransientScenario();
// Throws ConfigError naming the key.
AccelTransientScenario ParseAccelTransientScenario(const scenario::ScenarioDocument& doc);
AccelTransientScenario ParseAccelTransientScenario(std::string_view text,
                                                   const std::string& source);

}  // namespace gyrolab::jobs
