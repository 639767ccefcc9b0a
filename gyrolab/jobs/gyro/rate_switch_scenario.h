#pragma once
// Scenario of the rate-switch tests (procedure "rate-switch", handbook p. 7): a rate switch
// on the oscillating table at a site, IA E and OA Up so that neither the earth rate nor the
// mass unbalance reaches the gimbal. Sections: [scenario], [site], [rate_switch],
// [procedure], [simulation]. Keys carry their units; unknown keys are errors. Key list:
// docs/gyro/dynamic-tests.md ("Rate-switch tests").
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/instruments/gyro/rate_gyro_parameters.h"
#include "gyrolab/lab/oscillating_table.h"
#include "gyrolab/procedures/catalog/rate_switch.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct RateSwitchScenario {
  std::string name = "rate-switch test of a 12 deg/min rate switch";
  std::uint64_t seed = 1;
  instruments::RateSwitchParameters rate_switch;
  lab::OscillatingTableParameters table;  // holds the site; IA E, OA Up
  procedures::RateSwitchTestOptions procedure;
  sim::SimulatorOptions simulator;
};

// The typical 12 °/min switch (instruments::TypicalRateSwitch) at the test lab (40.88° N),
// RK4 at 50 µs.
RateSwitchScenario DefaultRateSwitchScenario();

// Throws ConfigError "file:line:column: key: what is wrong" (also for a prescribed rate that
// does not close the switch or a ramp that never reaches the close rate).
RateSwitchScenario ParseRateSwitchScenario(const scenario::ScenarioDocument& doc);
RateSwitchScenario ParseRateSwitchScenario(std::string_view text, const std::string& source);

}  // namespace gyrolab::jobs
