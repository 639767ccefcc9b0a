#pragma once
// The six-position rate test scenario: which gyro, on which stand, at which site, run how,
// reduced how. Loaded from TOML (keys carry their units, unknown keys are errors) or the
// built-in default, which is also scenarios/six_position_rate.toml. Documented key by key in
// docs/reference/scenarios.md.
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/earth/site.h"
#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/lab/test_stand.h"
#include "gyrolab/procedures/catalog/six_position_rate.h"
#include "gyrolab/reduction/gyro/six_position_rate.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct SixPositionScenario {
  std::string name = "six-position rate test of a navigation-grade floated gyro";
  std::uint64_t seed = 1;
  instruments::FloatedGyroParameters gyro;
  lab::TestStandParameters stand;  // holds the site
  procedures::SixPositionRateTestOptions procedure;
  sim::SimulatorOptions simulator;
  reduction::SixPositionRateOptions reduction;
};

// The main job: the navigation-grade floated gyro at the test lab's latitude (40.88° N),
// captured through the rung-3 loop, 2 s settle + 60 s record per position at 100 Hz,
// RK4 at 100 µs.
SixPositionScenario DefaultSixPositionScenario();

// Throws ConfigError "file:line:column: key: what is wrong" for unknown keys, wrong types,
// values out of range.
SixPositionScenario ParseSixPositionScenario(const scenario::ScenarioDocument& doc);
SixPositionScenario ParseSixPositionScenario(std::string_view text, const std::string& source);
SixPositionScenario LoadSixPositionScenario(const std::string& path);

}  // namespace gyrolab::jobs
