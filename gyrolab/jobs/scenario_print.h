#pragma once
// `gyrolab run [SCENARIO] --print-scenario`: the scenario as its job reads it — the file with
// every --set override applied and every default the job's parser asked for filled in — as
// TOML that `gyrolab run` reads back to the same result.
#include <string>
#include <vector>

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

// Parses `doc` with its job's parser (validating it as `run` would) and returns the complete
// scenario. Throws ConfigError as `run` does.
std::string PrintScenarioDocument(const scenario::ScenarioDocument& doc);
// The scenario file at `path` ("" for the built-in job) with `overrides` ("KEY=VALUE").
std::string PrintScenario(const std::string& path, const std::vector<std::string>& overrides);

}  // namespace gyrolab::jobs
