// gyrolab run [SCENARIO.toml] [--out DIR] [--seed N] [--json]
#include <chrono>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "commands.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/records/csv.h"
#include "output.h"

namespace gyrolab::cli {

Action AddRunCommand(CLI::App& app) {
  struct Options {
    std::string scenario, out;
    std::int64_t seed = 0;
    bool seed_given = false, json = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "run",
      "Run a scenario (default: the six-position rate test of a navigation-grade "
      "floated gyro at 40.88° N) and print the recovered coefficients with truth");
  cmd->add_option("scenario", o->scenario, "scenario file (TOML); omit for the built-in job")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "directory for result.json and record.csv");
  cmd->add_option("--seed", o->seed, "random seed >= 0 (overrides the scenario's)")
      ->check(CLI::Range(std::int64_t{0}, std::numeric_limits<std::int64_t>::max()))
      ->each([o](const std::string&) { o->seed_given = true; });
  cmd->add_flag("--json", o->json, "print one JSON document on stdout");
  return [o]() {
    const auto start = std::chrono::steady_clock::now();
    const std::optional<std::uint64_t> seed =
        o->seed_given ? std::optional<std::uint64_t>(static_cast<std::uint64_t>(o->seed))
                      : std::nullopt;
    const jobs::JobOutput result =
        o->scenario.empty() ? jobs::RunDefaultJob(seed) : jobs::RunScenarioFile(o->scenario, seed);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    nlohmann::json doc = io::ResultDocument("run", result.figures);
    doc["scenario"] = o->scenario.empty() ? "built-in: " + result.name : o->scenario;
    doc["procedure"] = result.procedure;
    doc["seed"] = result.seed;
    doc["quality_flags"] = result.notes;
    for (const auto& [key, value] : result.details.items()) doc[key] = value;
    doc["wall_time_s"] = seconds;
    std::string csv_text;
    if (result.record) {
      std::ostringstream csv;
      records::WriteRecordCsv(*result.record, csv);
      csv_text = csv.str();
    }
    const std::string text = result.name + "\n" + result.summary + "\n\n" +
                             io::FiguresTable(result.figures) + "\n" + NoteLines(result.notes) +
                             fmt::format("finished in {:.2f} s\n", seconds);
    if (!result.record_file_name.empty()) {
      return Emit(o->out, o->json, doc, text, result.record_file_name, result.record_file_text);
    }
    return Emit(o->out, o->json, doc, text, result.record ? "record.csv" : "", csv_text);
  };
}

}  // namespace gyrolab::cli
