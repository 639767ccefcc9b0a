#pragma once
// The linearity scenario of an accelerometer: [scenario] procedure = "accel-linearity", the
// multi-point tilt on the dividing head (handbook pp. 56, 60-61). Keys and defaults:
// docs/accelerometer/accelerometer-linearity.md ("Scenarios"); shipped file:
// scenarios/accel_linearity.toml.
//
//   [scenario]      name, procedure, seed
//   [site]          as every scenario
//   [accelerometer] scenario/accel_sections.h
//   [dividing_head] dial_error_offset_arcsec, dial_eccentricity_arcsec,
//                   dial_eccentricity_phase_deg, tilt_axis = "HA" | "PA"
//   [test]          step_deg (divides 360), settle_s, record_s, sample_rate_hz, batches
//   [simulation]    step_us, ...
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/procedures/catalog/accel_linearity.h"
#include "gyrolab/scenario/accel_sections.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelLinearityScenario {
  std::string name = "multi-point tilt (linearity) test of an inertial-grade accelerometer";
  std::string procedure = "accel-linearity";
  std::uint64_t seed = 1;
  earth::Site site;
  scenario::AccelerometerSection accelerometer;
  lab::DividingHeadParameters head;  // site and geometry are set by the job
  bool tilt_about_pa = false;        // dividing-head axis along PA instead of HA
  procedures::AccelLinearityOptions test;
  int batches = 10;
  sim::SimulatorOptions simulator;
};

// The inertial accelerometer at 40.88° N, every 15° over 360° about HA, 10 s per position.
AccelLinearityScenario DefaultAccelLinearityScenario();
// Throws ConfigError "file:line:column: key: what is wrong".
AccelLinearityScenario ParseAccelLinearityScenario(const scenario::ScenarioDocument& doc);
AccelLinearityScenario ParseAccelLinearityScenario(std::string_view text,
                                                   const std::string& source);

}  // namespace gyrolab::jobs
