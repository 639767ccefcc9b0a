// gyrolab run [SCENARIO.toml] [--set KEY=VALUE]... [--out DIR] [--seed N] [--json]
// gyrolab run --list | gyrolab run [SCENARIO.toml] [--set KEY=VALUE]... --print-scenario
#include <chrono>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "commands.h"
#include "gyrolab/core/error.h"
#include "gyrolab/io/json_output.h"
#include "gyrolab/jobs/job_registry.h"
#include "gyrolab/jobs/scenario_print.h"
#include "gyrolab/records/csv.h"
#include "output.h"

namespace gyrolab::cli {
namespace {

// `gyrolab run --list`: procedure, description and scenario file(s) of every job.
int PrintJobList() {
  std::size_t width = 0;
  for (const jobs::Job& job : jobs::Jobs()) width = std::max(width, job.procedure.size());
  for (const jobs::Job& job : jobs::Jobs()) {
    std::cout << fmt::format("{:<{}}  {}\n{:<{}}  {}\n", job.procedure, width, job.description, "",
                             width, job.scenario_files);
  }
  std::cout << fmt::format(
      "\n`gyrolab run` without a scenario runs the built-in {} job; `gyrolab run FILE "
      "--print-scenario` prints a scenario with every default filled in.\n",
      jobs::kDefaultJobProcedure);
  return 0;
}

}  // namespace

Action AddRunCommand(CLI::App& app) {
  struct Options {
    std::string scenario, out;
    std::vector<std::string> sets;
    std::int64_t seed = 0;
    bool seed_given = false, json = false, list = false, print_scenario = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "run",
      "Run a scenario and print the recovered coefficients with truth. Without a scenario: the "
      "built-in job, the acceptance test of a navigation-grade floated gyro at 40.88° N "
      "(gyro-acceptance: six-position rate, tumble, rate-table, drift-run, servo and dynamic "
      "tests, judged against limits). `run --list` lists every job and its scenario file.");
  cmd->add_option("scenario", o->scenario, "scenario file (TOML); omit for the built-in job")
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", o->sets,
                  "KEY=VALUE: override one scenario key (repeatable), e.g. --set "
                  "gyro.fixed_drift_deg_per_h=0.1; VALUE is TOML, a bare word is a string")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_option("--out", o->out, "directory for result.json and record.csv");
  cmd->add_option("--seed", o->seed, "random seed >= 0 (overrides the scenario's)")
      ->check(CLI::Range(std::int64_t{0}, std::numeric_limits<std::int64_t>::max()))
      ->each([o](const std::string&) { o->seed_given = true; });
  cmd->add_flag("--json", o->json, "print one JSON document on stdout");
  cmd->add_flag("--list", o->list, "list every job: procedure, description, scenario file");
  cmd->add_flag("--print-scenario", o->print_scenario,
                "print the scenario (with --set applied) with every default filled in, as TOML "
                "that `run` reads back to the same result; runs nothing");
  return [o]() {
    if (o->list) {
      if (!o->scenario.empty() || !o->sets.empty() || o->print_scenario || o->json ||
          !o->out.empty() || o->seed_given) {
        throw ConfigError(
            "run --list: lists the jobs and takes no scenario or other option; "
            "run `gyrolab run --list` alone");
      }
      return PrintJobList();
    }
    if (o->print_scenario) {
      if (o->json || !o->out.empty() || o->seed_given) {
        throw ConfigError(
            "run --print-scenario: prints TOML on stdout and runs nothing, so --json, --out "
            "and --seed do not apply; give the seed as --set scenario.seed=N");
      }
      std::cout << jobs::PrintScenario(o->scenario, o->sets);
      return 0;
    }
    const auto start = std::chrono::steady_clock::now();
    const std::optional<std::uint64_t> seed =
        o->seed_given ? std::optional<std::uint64_t>(static_cast<std::uint64_t>(o->seed))
                      : std::nullopt;
    const jobs::JobOutput result = o->scenario.empty()
                                       ? jobs::RunDefaultJob(seed, o->sets)
                                       : jobs::RunScenarioFile(o->scenario, seed, o->sets);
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
