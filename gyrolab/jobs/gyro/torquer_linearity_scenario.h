#pragma once
// The torquer-linearity scenario (scenarios/torquer_linearity.toml; keys in
// docs/gyro/servo-test.md): the gyro on the servo table in one servo position, the torquer current
// stepped up and down about the null current by the same amounts (handbook p. 11).
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/earth/site.h"
#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/lab/servo_table.h"
#include "gyrolab/procedures/catalog/torquer_linearity.h"
#include "gyrolab/reduction/gyro/torquer_linearity.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

inline constexpr std::string_view kTorquerLinearityProcedure = "torquer-linearity";

struct TorquerLinearityScenario {
  std::string name = "torquer linearity of a navigation-grade floated gyro (servo table)";
  std::uint64_t seed = 1;
  instruments::FloatedGyroParameters gyro;
  earth::Site site;
  double servo_bandwidth_hz = 1.0;
  lab::ServoTableParameters table_errors;
  int position = 1;                               // servo position (records/servo_positions.h)
  procedures::TorquerLinearityOptions procedure;  // null current: set from the gyro if NaN
  sim::SimulatorOptions simulator;
  reduction::TorquerLinearityOptions reduction;
};

// The navigation-grade gyro with a cubic torquer non-linearity of 0.02 /A², IA up, steps of
// 5, 10, 20, 40, 80 mA about the null current, 20 s settle and 30 s record per level.
TorquerLinearityScenario DefaultTorquerLinearityScenario();

TorquerLinearityScenario ParseTorquerLinearityScenario(const scenario::ScenarioDocument& doc);
TorquerLinearityScenario ParseTorquerLinearityScenario(std::string_view text,
                                                       const std::string& source);

}  // namespace gyrolab::jobs
