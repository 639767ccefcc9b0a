#pragma once
// Dividing-head test scenarios of an accelerometer: [scenario] procedure = "accel-tilt" (the
// four-point tilt and hinge-axis tests, optionally repeated from cold starts and at soak
// temperatures) and "accel-acceptance" (the same with [limits] judged pass/fail). Keys and
// defaults: docs/accelerometer/accelerometer-tilt-test.md; shipped files:
// scenarios/accel_tilt.toml, scenarios/accel_acceptance.toml.
//
//   [scenario]      name, procedure, seed
//   [site]          as every scenario (latitude_deg, gravity_mps2, ...)
//   [accelerometer] scenario/accel_sections.h (preset, eq 101 terms, demagnetizing, noise, ...)
//   [dividing_head] dial_error_offset_arcsec, dial_eccentricity_arcsec,
//                   dial_eccentricity_phase_deg, tilt_axis = "HA" | "PA"
//   [test]          settle_s, record_s, sample_rate_hz, batches, hinge (bool),
//                   cold_starts (four-point tests, day to day), soak_temperatures_K (array),
//                   continuous_stretches (0: no continuous zero run), step_deg
//   [simulation]    step_us, ...
//   [limits]        (accel-acceptance) limits on named figures,
//   jobs/acceptance/acceptance_limits.h; the
//                   built-in ones are the handbook's: |B1|, |B2|, |BD| < 0.0001 g, hinge
//                   axis error < 0.05 mrad, zero uncertainty < 0.1 mrad
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/jobs/acceptance/acceptance_limits.h"
#include "gyrolab/lab/dividing_head.h"
#include "gyrolab/procedures/catalog/accel_tilt.h"
#include "gyrolab/scenario/accel_sections.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelTiltScenario {
  std::string name = "dividing-head tests of an inertial-grade accelerometer";
  std::string procedure = "accel-tilt";
  std::uint64_t seed = 1;
  earth::Site site;
  scenario::AccelerometerSection accelerometer;
  lab::DividingHeadParameters head;  // site and geometry are set by the job
  bool tilt_about_pa = false;        // dividing-head axis along PA instead of HA
  procedures::DialTestOptions dial;
  int batches = 10;
  bool hinge = true;
  int cold_starts = 1;
  std::vector<double> soak_temperatures_K;
  int continuous_stretches = 0;
  double step_rad = 0.17453292519943295;
  sim::SimulatorOptions simulator;
  std::vector<AcceptanceLimit> limits;  // accel-acceptance only
};

// The inertial accelerometer (InertialAccel) at 40.88° N: four-point and hinge tests, 60 s
// per position at 10 Hz; acceptance: 5 cold starts, soaks at 334, 344, 354 K, a continuous
// run of 5 stretches, and the handbook's limits.
AccelTiltScenario DefaultAccelTiltScenario(bool acceptance);

// Throws ConfigError "file:line:column: key: what is wrong".
AccelTiltScenario ParseAccelTiltScenario(const scenario::ScenarioDocument& doc, bool acceptance);
AccelTiltScenario ParseAccelTiltScenario(std::string_view text, const std::string& source,
                                         bool acceptance);

}  // namespace gyrolab::jobs
