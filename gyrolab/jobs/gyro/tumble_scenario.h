#pragma once
// The tumble test scenario (scenarios/tumble.toml, docs/gyro/tumble-test.md): gyro, tumble table
// (axis polar, equatorial or both in turn, with its errors), procedure, simulation, reduction.
// Unknown keys are errors.
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/lab/tumble_table.h"
#include "gyrolab/procedures/catalog/tumble.h"
#include "gyrolab/reduction/gyro/tumble.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct TumbleScenario {
  std::string name = "tumble test of a navigation-grade floated gyro";
  std::uint64_t seed = 1;
  instruments::FloatedGyroParameters gyro;
  lab::TumbleTableParameters table;  // holds the site; table.axis is ignored when both_axes
  bool both_axes = true;             // polar, then equatorial with the polar mass unbalance
  procedures::TumbleTestOptions procedure;
  sim::SimulatorOptions simulator;
  reduction::TumbleOptions reduction;  // scale_factor 0: the gyro's own K_T/H
};

// The navigation-grade gyro at 40.88° N, both axes, 2 revolutions each way at 6 °/s, 10 Hz
// integrating readout, RK4 at 200 µs.
TumbleScenario DefaultTumbleScenario();

// Throws ConfigError "file:line:column: key: what is wrong".
TumbleScenario ParseTumbleScenario(const scenario::ScenarioDocument& doc);
TumbleScenario ParseTumbleScenario(std::string_view text, const std::string& source);

}  // namespace gyrolab::jobs
