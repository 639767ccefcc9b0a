#pragma once
// The drift-run scenario ([scenario] procedure = "drift-run"): a gyro on a fixed stand, run
// `runs` times for `run_h` hours each with a cold restart between runs (each turn-on draws
// its bias, [gyro] turn_on_bias_sigma_deg_per_h), sampled at `sample_rate_hz` through the
// rung-1 model (ModelEquationSampler). Short-term: run_h = 1; long-term: run_h = 8;
// day-to-day: runs ≥ 2. Keys in docs/gyro/drift-runs.md and scenarios/drift_run.toml.
#include <cstdint>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "gyrolab/earth/site.h"
#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct DriftRunScenario {
  std::string name = "drift runs of a navigation-grade floated gyro";
  std::uint64_t seed = 1;
  instruments::FloatedGyroParameters gyro;
  earth::Site site;
  Eigen::Vector3d ia_n = -Eigen::Vector3d::UnitZ();  // stand position: IA up
  Eigen::Vector3d oa_n = Eigen::Vector3d::UnitX();   // OA north
  int runs = 3;
  double run_s = 8 * 3600.0;
  double sample_rate_hz = 100.0;
  double restart_interval_s = 24 * 3600.0;  // turn-on to turn-on (cold restart between)
  double averaging_s = 60.0;                // handbook one-minute readings
  bool fit_noise = true;
  bool keep_record = false;  // attach the full-rate record (record.csv under --out)
};

// The navigation-grade gyro with a 0.003 °/h turn-on bias σ, IA up and OA north at the test
// lab, three 8-hour runs at 100 Hz a day apart.
DriftRunScenario DefaultDriftRunScenario();
DriftRunScenario ParseDriftRunScenario(const scenario::ScenarioDocument& doc);
DriftRunScenario ParseDriftRunScenario(std::string_view text, const std::string& source);

}  // namespace gyrolab::jobs
