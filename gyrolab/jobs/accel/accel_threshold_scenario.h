#pragma once
// The threshold and sensitivity scenario of an accelerometer: [scenario] procedure =
// "accel-threshold", the loaded-beam method (handbook p. 62). Keys and defaults:
// docs/accelerometer/accelerometer-threshold.md; shipped file: scenarios/accel_threshold.toml.
//
//   [scenario], [site], [accelerometer], [simulation] as accel_linearity_scenario.h
//   [beam]  length_m, flexural_rigidity_N_m2 (E·I), rigidity_error_ppm (truth: the slope
//           readout uses the nominal E·I), sensitivity_base_tilt_deg (the beam root's tilt of
//           the sensitivity run, a large input g sin α0; 0: no sensitivity run)
//   [test]  trial_loads_g (the threshold run's trial masses, each hung from the null and
//           removed again: 0, m1, 0, m2, ...), sensitivity_loads_g (the same from the tilted
//           base), fraction (detection rule, IEEE 0.5), settle_s, record_s, sample_rate_hz,
//           batches
// The threshold run's base tilt nulls the instrument (the lab tilts the beam root until the
// output is zero; the job from the instrument's eq 101 coefficients).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/lab/loaded_beam.h"
#include "gyrolab/procedures/catalog/accel_threshold.h"
#include "gyrolab/scenario/accel_sections.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelThresholdScenario {
  std::string name = "threshold and sensitivity of a vertical-reference accelerometer";
  std::string procedure = "accel-threshold";
  std::uint64_t seed = 1;
  earth::Site site;
  scenario::AccelerometerSection accelerometer;
  lab::LoadedBeamParameters beam;  // site, geometry and base tilt are set by the job
  double sensitivity_base_tilt_rad = 0.5235987755982988;  // 30°: 0.5 g along IA
  std::vector<double> trial_loads_kg;
  std::vector<double> sensitivity_loads_kg;
  double fraction = 0.5;
  procedures::AccelThresholdOptions test;  // loads are set per run
  int batches = 10;
  sim::SimulatorOptions simulator;
};

// VerticalReferenceAccel() (threshold 5e-4 g) on a 0.5 m beam of E·I = 100 N·m² (12 mrad
// per kg), trial loads 200 ... 20 g, sensitivity from 30° with the same loads.
AccelThresholdScenario DefaultAccelThresholdScenario();
// Throws ConfigError "file:line:column: key: what is wrong".
AccelThresholdScenario ParseAccelThresholdScenario(const scenario::ScenarioDocument& doc);
AccelThresholdScenario ParseAccelThresholdScenario(std::string_view text,
                                                   const std::string& source);

}  // namespace gyrolab::jobs
