#pragma once
// The counting-accelerometer scenario: [scenario] procedure = "accel-counting", the multi-point
// tilt on the dividing head of a vibrating-string accelerometer, a PIGA or a pulse-rebalanced
// accelerometer (handbook pp. 52-53, 56, 60). Keys and defaults:
// docs/accelerometer/accelerometer-counting-tests.md; shipped files:
// scenarios/accel_vibrating_string.toml, scenarios/accel_piga.toml,
// scenarios/accel_pulse_rebalanced.toml.
//
//   [scenario]      name, procedure, seed
//   [site]          as every scenario
//   [accelerometer] scenario/accel_counting_sections.h (type is required)
//   [dividing_head] as accel_linearity_scenario.h (dial errors; tilt_axis = "HA" | "PA")
//   [test]          step_deg (divides 90), settle_s, record_s, sample_rate_hz, batches
//   [simulation]    step_us, ... (default per type: VSA 50 µs for its 200 Hz sum servo, PIGA
//                   1 ms, pulse one clock period)
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/earth/site.h"
#include "gyrolab/instruments/accel/counting_accel.h"
#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/procedures/catalog/accel_linearity.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelCountingScenario {
  std::string name = "multi-point tilt of a counting accelerometer";
  std::string procedure = "accel-counting";
  std::uint64_t seed = 1;
  earth::Site site;
  instruments::CountingAccelParameters accelerometer;
  lab::DividingHeadParameters head;  // site and geometry are set by the job
  bool tilt_about_pa = false;
  procedures::AccelLinearityOptions test;  // the dwells: one per dial angle
  int batches = 10;
  sim::SimulatorOptions simulator;
};

// The typical pulse-rebalanced accelerometer at 40.88° N, every 15° about HA, 20 s dwells.
AccelCountingScenario DefaultAccelCountingScenario();
// Throws ConfigError "file:line:column: key: what is wrong".
AccelCountingScenario ParseAccelCountingScenario(const scenario::ScenarioDocument& doc);
AccelCountingScenario ParseAccelCountingScenario(std::string_view text, const std::string& source);

}  // namespace gyrolab::jobs
