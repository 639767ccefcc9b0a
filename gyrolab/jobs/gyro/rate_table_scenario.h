#pragma once
// The rate-table test scenario ([scenario] procedure = "rate-table"): the captured floated gyro
// (rung 3) mounted IA along the axis of a single-axis rate table with its own errors, the
// rate ladder and the threshold, resolution and input-limit series, the reduction's
// tolerances. Keys: docs/gyro/rate-table-tests.md; shipped file: scenarios/rate_table.toml.
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/lab/rate_table.h"
#include "gyrolab/procedures/catalog/rate_table.h"
#include "gyrolab/reduction/gyro/rate_table.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct RateTableScenario {
  std::string name = "rate-table tests of a navigation-grade floated gyro";
  std::uint64_t seed = 1;
  instruments::FloatedGyroParameters gyro;
  lab::RateTableParameters table;  // holds the site
  procedures::RateTableTestOptions procedure;
  sim::SimulatorOptions simulator;
  reduction::RateTableOptions reduction;
};

// The navigation-grade gyro (with a 0.01 /A² torquer cubic) on a vertical table at 40.88° N:
// ladder 25-200 °/h CW and CCW up and down, threshold steps 0.005-0.1 °/h, resolution steps
// at 100 °/h, input limit 210-260 °/h; 1 s settle + 10 s record per step at 10 Hz.
RateTableScenario DefaultRateTableScenario();

// The gyro's capture range for an input rate of `sign` about IA: the largest table rate the
// current limit holds, K (i_max + k3 i_max³) ∓ (earth rate along IA + bias drift), rad/s;
// +∞ without a current limit.
double CaptureRange(const RateTableScenario& scenario, int sign);

// Throws ConfigError "file:line:column: key: what is wrong" for unknown keys, wrong types,
// values out of range, and ladder/threshold/resolution rates outside the capture range.
RateTableScenario ParseRateTableScenario(const scenario::ScenarioDocument& doc);
RateTableScenario ParseRateTableScenario(std::string_view text, const std::string& source);

// Throws ParameterError when a ladder, threshold or resolution rate lies outside the gyro's
// capture range (the input-limit series may, and should, go past it).
void CheckCaptureRange(const RateTableScenario& scenario);

}  // namespace gyrolab::jobs
