#pragma once
// The acceptance test of one floated gyro — the built-in main job (`gyrolab run`): the same
// gyro at the same site through the six-position rate test (rung 3), the tumble test, polar and
// equatorial (rung 3), the rate-table tests (rung 3) and three 8-hour drift runs with cold
// restarts (rung 1), the six-position servo test (rung 2 on the servo table), reduced by the
// same code as lab files, every figure with its truth, and the figures the scenario limits
// judged pass or fail. The dynamic tests of p. 7 (frequency and step response) are tests of a
// spring-restrained rate gyro: they run on the scenario's [rate_gyro] (default the typical
// rate gyro), a shortened frequency set keeping the job under 30 s. Keys: docs/gyro/acceptance.md.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/earth/site.h"
#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/instruments/gyro/rate_gyro_parameters.h"
#include "gyrolab/jobs/acceptance/acceptance_limits.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct AcceptanceScenario {
  scenario::ScenarioHeader header{"acceptance test of a navigation-grade floated gyro",
                                  "gyro-acceptance", 1};
  instruments::FloatedGyroParameters gyro;
  earth::Site site;
  bool six_position = true, tumble = true, rate_table = true, drift_run = true;
  bool servo = true, frequency_response = true, step_response = true;
  instruments::RateGyroParameters rate_gyro;  // of the dynamic tests
  std::vector<AcceptanceLimit> limits;
};

// The navigation-grade floated gyro at the test lab (40.88° N) with its acceptance limits.
AcceptanceScenario DefaultAcceptanceScenario();
AcceptanceScenario ParseAcceptanceScenario(const scenario::ScenarioDocument& doc);
AcceptanceScenario ParseAcceptanceScenario(std::string_view text, const std::string& source);

struct AcceptanceResult {
  Figures figures;  // "<test>.<figure>", with truth
  std::vector<AcceptanceVerdict> verdicts;
  std::vector<std::string> notes;
  std::optional<records::TestRecord> six_position_record;
  bool pass() const;
};

// Throws ConfigError naming the limit when it names a figure no test produced.
AcceptanceResult RunAcceptance(const AcceptanceScenario& scenario);

// The verdict table for people: figure, value, unit, limit, PASS/FAIL.
std::string AcceptanceTable(const AcceptanceResult& result);

JobOutput RunAcceptanceJob(const scenario::ScenarioDocument& doc,
                           std::optional<std::uint64_t> seed);
JobOutput AcceptanceOutput(AcceptanceScenario scenario, std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
