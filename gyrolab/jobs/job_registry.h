#pragma once
// `gyrolab run FILE`: every scenario file names its procedure ([scenario] procedure = "..."),
// and this table maps the name to the job that parses the file, simulates, reduces and
// attaches truth. Add a job by adding one row to ScenarioJobs() (scenario_jobs.cc).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"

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

// Runs the scenario in `text` (`source` names it in messages); `seed` overrides its seed.
using JobRunner = JobOutput (*)(std::string_view text, const std::string& source,
                                std::optional<std::uint64_t> seed);

struct ScenarioJob {
  std::string_view procedure;    // the [scenario] procedure value
  std::string_view description;  // one line for `gyrolab run --help` and messages
  JobRunner run;
};

std::span<const ScenarioJob> ScenarioJobs();

// Dispatches on [scenario] procedure (absent: "six-position-rate", as version-1 files); a
// ConfigError naming the key's line and the known procedures when it is unknown.
JobOutput RunScenarioText(std::string_view text, const std::string& source,
                          std::optional<std::uint64_t> seed);
JobOutput RunScenarioFile(const std::string& path, std::optional<std::uint64_t> seed);
// The built-in main job (`gyrolab run` without a file): the acceptance test of one gyro
// (acceptance_job.h).
JobOutput RunDefaultJob(std::optional<std::uint64_t> seed);

}  // namespace gyrolab::jobs
