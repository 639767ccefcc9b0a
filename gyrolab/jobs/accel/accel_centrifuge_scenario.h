#pragma once
// The centrifuge scenario of an accelerometer: [scenario] procedure = "accel-centrifuge", the
// precision centrifuge beyond 1 g (handbook p. 61). Keys and defaults:
// docs/accelerometer/accelerometer-linearity.md ("Scenarios"); shipped file:
// scenarios/accel_centrifuge.toml.
//
//   [scenario], [site], [accelerometer], [simulation] as accel_linearity_scenario.h
//   [centrifuge]    radius_m (> 0), radius_error_m, rate_scale_error_ppm,
//                   rate_offset_deg_per_s (the machine's errors: truth), radius_sigma_m,
//                   rate_sigma_deg_per_s (what the lab believes of them: the input σ)
//   [test]          levels_g (centripetal inputs, g0, each > 0; arm rate ω = sqrt(n g0 / r)),
//                   settle_s, record_s, sample_rate_hz, batches
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/lab/centrifuge.h"
#include "gyrolab/procedures/catalog/accel_centrifuge.h"
#include "gyrolab/scenario/accel_sections.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AccelCentrifugeScenario {
  std::string name = "centrifuge test of an inertial-grade accelerometer";
  std::string procedure = "accel-centrifuge";
  std::uint64_t seed = 1;
  earth::Site site;
  scenario::AccelerometerSection accelerometer;
  lab::CentrifugeParameters centrifuge;  // site is set by the job
  double radius_sigma_m = 0.0;
  double rate_sigma = 0.0;                          // rad/s
  std::vector<double> levels_g{1, 2, 4, 6, 8, 10};  // centripetal input, g0
  procedures::AccelCentrifugeOptions test;          // rates are set from levels_g
  int batches = 10;
  sim::SimulatorOptions simulator;
  // The commanded arm rates, rad/s: ω_k = sqrt(n_k g0 / r).
  std::vector<double> Rates() const;
};

// The inertial accelerometer on a 1 m arm, 1 to 10 g, 10 s per rate.
AccelCentrifugeScenario DefaultAccelCentrifugeScenario();
// Throws ConfigError; a radius of zero names [centrifuge] radius_m.
AccelCentrifugeScenario ParseAccelCentrifugeScenario(const scenario::ScenarioDocument& doc);
AccelCentrifugeScenario ParseAccelCentrifugeScenario(std::string_view text,
                                                     const std::string& source);

}  // namespace gyrolab::jobs
