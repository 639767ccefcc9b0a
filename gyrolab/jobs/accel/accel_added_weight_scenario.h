#pragma once
// The added-weight scenario of an accelerometer: [scenario] procedure = "accel-added-weight",
// the high-g test with weights on the pendulum (handbook p. 61). Keys and defaults:
// docs/accelerometer/accelerometer-linearity.md ("Added weight"); shipped file:
// scenarios/accel_added_weight.toml.
//
//   [scenario], [site], [accelerometer], [simulation] as accel_linearity_scenario.h
//   [added_weight]  load_factor_error_ppm (the weights' true fractional error: truth),
//                   load_factor_sigma_ppm (what the lab believes of them: the input σ)
//   [test]          load_factors (n ≥ 1, at least 2 distinct), dial_angles_deg (tilt about
//                   HA; default 90, 270: IA up and down), settle_s, record_s,
//                   sample_rate_hz, batches
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/procedures/catalog/accel_added_weight.h"
#include "gyrolab/scenario/accel_sections.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelAddedWeightScenario {
  std::string name = "added-weight high-g test of an inertial-grade accelerometer";
  std::string procedure = "accel-added-weight";
  std::uint64_t seed = 1;
  earth::Site site;
  scenario::AccelerometerSection accelerometer;
  double load_factor_error = 0.0;  // ε_n, fraction (truth)
  double load_factor_sigma = 0.0;  // σ_n, fraction (believed)
  procedures::AccelAddedWeightOptions test;
  int batches = 10;
  sim::SimulatorOptions simulator;
};

// The inertial accelerometer, n = 1, 2, 3, 4, 6, 8 at IA up and down, 10 s per position.
AccelAddedWeightScenario DefaultAccelAddedWeightScenario();
// Throws ConfigError "file:line:column: key: what is wrong"; a load beyond the capture range
// names [test] load_factors.
AccelAddedWeightScenario ParseAccelAddedWeightScenario(const scenario::ScenarioDocument& doc);
AccelAddedWeightScenario ParseAccelAddedWeightScenario(std::string_view text,
                                                       const std::string& source);

}  // namespace gyrolab::jobs
