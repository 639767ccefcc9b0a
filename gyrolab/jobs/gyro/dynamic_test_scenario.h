#pragma once
// Scenarios of the rate gyro's dynamic tests (procedures "frequency-response" and
// "step-response"): a spring-restrained rate gyro on the oscillating table at a site.
// Sections: [scenario], [site] (scenario_sections.h), [rate_gyro], [table], [procedure],
// [simulation]. Keys carry their units; unknown keys are errors. Key list:
// docs/gyro/dynamic-tests.md.
#include <cstdint>
#include <string>
#include <string_view>

#include "gyrolab/instruments/gyro/rate_gyro_parameters.h"
#include "gyrolab/lab/oscillating_table.h"
#include "gyrolab/procedures/catalog/dynamic_tests.h"
#include "gyrolab/scenario/toml_reader.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct DynamicTestScenario {
  std::string name;
  std::string procedure;  // "frequency-response" or "step-response"
  std::uint64_t seed = 1;
  instruments::RateGyroParameters gyro;
  lab::OscillatingTableParameters table;  // holds the site
  procedures::FrequencyResponseTestOptions frequency;
  procedures::StepResponseTestOptions step;
  sim::SimulatorOptions simulator;
};

// The typical rate gyro (instruments::TypicalRateGyro) IA Up, OA N on the table at the test
// lab (40.88° N), RK4 at 50 µs.
DynamicTestScenario DefaultDynamicTestScenario(const std::string& procedure);

// [rate_gyro] (keys in docs/gyro/dynamic-tests.md) over `g`; also read by the rate-gyro
// mass-unbalance scenario (rate_gyro_mass_unbalance_scenario.h).
void ReadRateGyro(scenario::TomlTableReader t, instruments::RateGyroParameters& g);

// The gimbal dynamics keys the rate gyro and the rate switch share: name,
// angular_momentum_g_cm2_per_s (H), natural_frequency_hz in (0, 2000) and damping_ratio in
// (0, 5), starting from the values of `g`.
struct RateGyroDynamics {
  double h;      // H, kg·m²/s
  double fn_hz;  // ω_n / 2π
  double zeta;   // fraction of critical
};
RateGyroDynamics ReadRateGyroDynamics(scenario::TomlTableReader& t,
                                      instruments::RateGyroParameters& g);
// With the spring K already in `g`: J = K/ω_n², B = 2ζ√(JK) (second-order gimbal, p. 7), the
// wheel inertia H/ω_spin, and the friction torque H·(friction threshold rate).
void SetRateGyroDynamics(const RateGyroDynamics& d, double friction_threshold,
                         instruments::RateGyroParameters& g);

// `procedure` is the dispatching [scenario] procedure. Throws ConfigError "file:line:column:
// key: what is wrong".
DynamicTestScenario ParseDynamicTestScenario(const scenario::ScenarioDocument& doc,
                                             const std::string& procedure);
DynamicTestScenario ParseDynamicTestScenario(std::string_view text, const std::string& source,
                                             const std::string& procedure);

}  // namespace gyrolab::jobs
