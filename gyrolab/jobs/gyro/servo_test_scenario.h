#pragma once
// The six-position servo test scenario (scenarios/servo_test.toml; keys in
// docs/gyro/servo-test.md): which gyro, on which servo table, at which site, how many series, which
// precise angle.
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/earth/site.h"
#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/lab/servo_table.h"
#include "gyrolab/procedures/catalog/servo.h"
#include "gyrolab/reduction/gyro/servo.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

inline constexpr std::string_view kServoTestProcedure = "six-position-servo";

struct ServoTestScenario {
  std::string name = "six-position servo test of a navigation-grade floated gyro";
  std::uint64_t seed = 1;
  instruments::FloatedGyroParameters gyro;
  earth::Site site;
  double servo_bandwidth_hz = 1.0;
  lab::ServoTableParameters table_errors;  // misalignment and encoder errors (truth)
  procedures::ServoTestOptions procedure;  // record_s follows from the precise angle
  double turn_on_bias_sigma = 0.0;         // rad/s: σ of the fixed-drift change per restart
  sim::SimulatorOptions simulator;
  reduction::ServoReductionOptions reduction;
};

// The navigation-grade gyro at 40.88° N, 1-Hz servo, 5 series, precise angle 0.01° (the
// handbook's 1° takes hours per position to simulate), 5 timings, turn-on bias σ 0.002 °/h.
ServoTestScenario DefaultServoTestScenario();

ServoTestScenario ParseServoTestScenario(const scenario::ScenarioDocument& doc);
ServoTestScenario ParseServoTestScenario(std::string_view text, const std::string& source);

}  // namespace gyrolab::jobs
