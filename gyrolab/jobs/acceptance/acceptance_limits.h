#pragma once
// Acceptance limits shared by every acceptance job (gyro and accelerometer): a limit on one
// named figure, the verdicts of a set of figures against the limits, the verdict table and
// its JSON, and the [limits] table of a scenario:
//
//   [limits]
//   "six_position.K" = { min = 0.59, max = 0.61 }     # in the figure's unit
//   "tilt.B1_ug"     = { max_abs = 100 }
//
// A file with a [limits] table replaces the job's built-in limits.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gyrolab/core/figure.h"
#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::jobs {

// Appends `from` to `to` with names "<prefix>.<name>" (an acceptance job's report of several
// tests), and notes as "<prefix>: <note>".
void AppendPrefixed(Figures& to, const Figures& from, const std::string& prefix);
void AppendPrefixedNotes(std::vector<std::string>& to, const std::vector<std::string>& from,
                         const std::string& prefix);

// A limit on one figure, in the figure's unit: low ≤ value ≤ high (either may be absent).
struct AcceptanceLimit {
  std::string figure;  // e.g. "six_position.MU_IA"
  std::optional<double> low, high;
  std::string where;  // "file:line:column: " of the limit, for messages
};

// A built-in limit (where = "built-in limits: ").
AcceptanceLimit BuiltInLimit(std::string figure, std::optional<double> low,
                             std::optional<double> high);

struct AcceptanceVerdict {
  const Figure* figure = nullptr;  // points into the judged Figures
  AcceptanceLimit limit;
  bool pass = false;
};

// Judges `figures` (which must outlive the verdicts). Throws ConfigError naming the limit
// when it names a figure that is not in `figures`. A NaN value fails.
std::vector<AcceptanceVerdict> JudgeLimits(const Figures& figures,
                                           const std::vector<AcceptanceLimit>& limits);

bool AllPass(const std::vector<AcceptanceVerdict>& verdicts);

// For people: figure, value, ±1σ, unit, limit, pass/FAIL, under a PASS/FAIL headline.
std::string VerdictTable(const std::vector<AcceptanceVerdict>& verdicts);

// {"pass": bool, "limits": [{figure, value, unit, min, max, pass}, ...]}
nlohmann::json VerdictsJson(const std::vector<AcceptanceVerdict>& verdicts);

// The [limits] table of `root` (read through `top`), or nothing when the file has none.
// Throws ConfigError at the entry for a malformed limit.
std::optional<std::vector<AcceptanceLimit>> ReadLimits(const toml::table& root,
                                                       scenario::TomlTableReader& top);

}  // namespace gyrolab::jobs
