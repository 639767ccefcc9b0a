#pragma once
// Scenario of the rate gyro's mass-unbalance test (procedure "rate-gyro-mass-unbalance",
// handbook p. 6): a spring-restrained rate gyro on a test stand, its case turned through 360°
// about a horizontal OA. Sections: [scenario], [site], [rate_gyro] (as the dynamic tests,
// dynamic_test_scenario.h), [procedure], [reduction], [simulation]. Keys carry their units;
// unknown keys are errors. Key list: docs/gyro/dynamic-tests.md ("Mass unbalance").
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/instruments/gyro/rate_gyro_parameters.h"
#include "gyrolab/lab/test_stand.h"
#include "gyrolab/procedures/catalog/rate_gyro_rotation.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct RateGyroMassUnbalanceScenario {
  std::string name = "mass unbalance of a rate gyro by a 360 deg turn about OA";
  std::uint64_t seed = 1;
  instruments::RateGyroParameters gyro;
  lab::TestStandParameters stand;  // holds the site
  procedures::RateGyroRotationOptions procedure;
  // S used by the reduction, V per rad/s; 0: the gyro's linear K_p H/K (in the lab: from the
  // frequency- or step-response test).
  double sensitivity = 0.0;
  sim::SimulatorOptions simulator;
  double Sensitivity() const { return sensitivity > 0 ? sensitivity : gyro.VoltageSensitivity(); }
};

// The typical rate gyro (instruments::TypicalRateGyro) at the test lab (40.88° N), RK4 at
// 100 µs, 4 positions (IA N, Up, S, Down, OA E).
RateGyroMassUnbalanceScenario DefaultRateGyroMassUnbalanceScenario();

// Throws ConfigError "file:line:column: key: what is wrong".
RateGyroMassUnbalanceScenario ParseRateGyroMassUnbalanceScenario(
    const scenario::ScenarioDocument& doc);
RateGyroMassUnbalanceScenario ParseRateGyroMassUnbalanceScenario(std::string_view text,
                                                                 const std::string& source);

}  // namespace gyrolab::jobs
