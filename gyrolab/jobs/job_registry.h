#pragma once
// `gyrolab run FILE`: every scenario file names its procedure ([scenario] procedure = "..."),
// and the job table maps the name to the Job that parses the scenario, simulates, reduces and
// attaches truth. A job is declared once, as one row of Jobs() (job_registry.cc): its name, a
// one-line description, the scenario file shipped for it, its parser and its runner.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"

namespace gyrolab::scenario {
struct ScenarioDocument;
}  // namespace gyrolab::scenario

namespace gyrolab::jobs {

struct JobOutput {
  std::string name;       // the scenario's name
  std::string procedure;  // e.g. "six-position-rate"
  std::uint64_t seed = 1;
  Figures figures;                            // reduced, each with its truth when simulated
  std::vector<std::string> notes;             // quality flags and remarks, one line each
  std::string summary;                        // one or two lines for people above the figures table
  std::optional<records::TestRecord> record;  // written as record.csv under --out
  // A record in a procedure's own format, written instead under --out as record_file_name
  // (e.g. the sled record `gyrolab reduce accel-sled --input` reads).
  std::string record_file_name, record_file_text;
  nlohmann::json details = nlohmann::json::object();  // job-specific JSON members
};

// The start of every job's output: which scenario ran, as which procedure, with which seed.
// Figures, notes, summary and record are the job's own.
JobOutput StartJobOutput(std::string name, std::string procedure, std::uint64_t seed);

struct Job {
  std::string_view procedure;    // the [scenario] procedure value
  std::string_view description;  // one line for `gyrolab run --list` and messages
  // The scenario files shipped for it, relative to the source tree, separated by spaces
  // ("scenarios/tumble.toml").
  std::string_view scenario_files;
  // Parses and validates `doc` without running it (ConfigError "where: key: what is wrong").
  void (*parse)(const scenario::ScenarioDocument& doc);
  // Parses `doc`, simulates, reduces and attaches truth; `seed` overrides the scenario's.
  JobOutput (*run)(const scenario::ScenarioDocument& doc, std::optional<std::uint64_t> seed);
};

// Every job, the default job's procedure ("gyro-acceptance", the built-in job) among them.
std::span<const Job> Jobs();
// The job of `procedure`, nullptr when there is none.
const Job* FindJob(std::string_view procedure);
// The job a document runs: its [scenario] procedure (absent: "six-position-rate", as version-1
// files); a ConfigError naming the key's line and the known procedures when it is unknown.
const Job& JobOfDocument(const scenario::ScenarioDocument& doc);
// The procedure of the built-in job (`gyrolab run` without a file).
inline constexpr std::string_view kDefaultJobProcedure = "gyro-acceptance";

JobOutput RunScenario(const scenario::ScenarioDocument& doc, std::optional<std::uint64_t> seed);
// `source` names the text in messages; `overrides` are "KEY=VALUE" (scenario/overrides.h).
JobOutput RunScenarioText(std::string_view text, const std::string& source,
                          std::optional<std::uint64_t> seed,
                          const std::vector<std::string>& overrides = {});
JobOutput RunScenarioFile(const std::string& path, std::optional<std::uint64_t> seed,
                          const std::vector<std::string>& overrides = {});
// The built-in main job (`gyrolab run` without a file): the acceptance test of one gyro
// (acceptance_job.h), with `overrides` applied to its default scenario.
JobOutput RunDefaultJob(std::optional<std::uint64_t> seed,
                        const std::vector<std::string>& overrides = {});

}  // namespace gyrolab::jobs
