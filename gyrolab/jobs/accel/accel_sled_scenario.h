#pragma once
// The sled scenario ([scenario] procedure = "accel-sled"): a pulse-rebalanced accelerometer
// ([pulse_accelerometer], eq 101 coefficients injected) with IA along the track of a rocket
// sled ([sled]: thrust/coast/brake phases, IA pitch), the velocity measuring system ([vms]),
// the telemetry ([telemetry]: rate, readout) and the figure of merit ([figure_of_merit]).
// [site] gives latitude, gravity and the track heading (azimuth_deg). Keys in
// docs/accelerometer/accelerometer-sled-test.md and scenarios/accel_sled.toml.
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/earth/site.h"
#include "gyrolab/instruments/accel/pulse_rebalanced_accel.h"
#include "gyrolab/lab/sled.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

enum class SledReadout { kVernier, kCounts };

struct AccelSledScenario {
  std::string name = "sled test of a pulse-rebalanced accelerometer";
  std::uint64_t seed = 1;
  earth::Site site;
  lab::SledParameters sled;
  lab::VmsParameters vms;
  instruments::PulseRebalancedAccelParameters accelerometer;
  double telemetry_rate_hz = 100.0;
  SledReadout readout = SledReadout::kVernier;
  double boost_acceleration = 3 * 9.80665;  // m/s²
  double range_m = 5000 * 1852.0;
};

AccelSledScenario DefaultAccelSledScenario();
AccelSledScenario ParseAccelSledScenario(const scenario::ScenarioDocument& doc);
AccelSledScenario ParseAccelSledScenario(std::string_view text, const std::string& source);

}  // namespace gyrolab::jobs
