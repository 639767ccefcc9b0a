#include "gyrolab/jobs/acceptance/acceptance_limits.h"

#include <cmath>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "gyrolab/core/error.h"

namespace gyrolab::jobs {
namespace {

std::string LimitText(const AcceptanceLimit& l) {
  if (l.low && l.high && *l.low == -*l.high) return fmt::format("|x| ≤ {:g}", *l.high);
  if (l.low && l.high) return fmt::format("{:g} … {:g}", *l.low, *l.high);
  if (l.low) return fmt::format("≥ {:g}", *l.low);
  return fmt::format("≤ {:g}", *l.high);
}

}  // namespace

void AppendPrefixed(Figures& to, const Figures& from, const std::string& prefix) {
  for (Figure f : from) {
    f.name = prefix + "." + f.name;
    to.push_back(std::move(f));
  }
}

void AppendPrefixedNotes(std::vector<std::string>& to, const std::vector<std::string>& from,
                         const std::string& prefix) {
  for (const auto& note : from) to.push_back(prefix + ": " + note);
}

AcceptanceLimit BuiltInLimit(std::string figure, std::optional<double> low,
                             std::optional<double> high) {
  return {std::move(figure), low, high, "built-in limits: "};
}

std::vector<AcceptanceVerdict> JudgeLimits(const Figures& figures,
                                           const std::vector<AcceptanceLimit>& limits) {
  std::vector<AcceptanceVerdict> verdicts;
  for (const AcceptanceLimit& limit : limits) {
    const Figure* found = nullptr;
    for (const Figure& f : figures) {
      if (f.name == limit.figure) found = &f;
    }
    if (found == nullptr) {
      throw ConfigError(limit.where + "limits: no test produced figure '" + limit.figure +
                        "'; check the name (the report lists every figure) or enable its test");
    }
    const bool pass = std::isfinite(found->value) && (!limit.low || found->value >= *limit.low) &&
                      (!limit.high || found->value <= *limit.high);
    verdicts.push_back({found, limit, pass});
  }
  return verdicts;
}

bool AllPass(const std::vector<AcceptanceVerdict>& verdicts) {
  for (const auto& v : verdicts) {
    if (!v.pass) return false;
  }
  return true;
}

std::string VerdictTable(const std::vector<AcceptanceVerdict>& verdicts) {
  std::size_t failed = 0;
  for (const auto& v : verdicts) failed += v.pass ? 0 : 1;
  std::string text = fmt::format("acceptance: {} ({} limits, {} failed)\n",
                                 failed == 0 ? "PASS" : "FAIL", verdicts.size(), failed);
  text += fmt::format("  {:<32} {:>14} {:>12}  {:<10} {:<18} {}\n", "figure", "value", "±1σ",
                      "unit", "limit", "result");
  for (const auto& v : verdicts) {
    text += fmt::format("  {:<32} {:>14.6g} {:>12.3g}  {:<10} {:<18} {}\n", v.figure->name,
                        v.figure->value, v.figure->uncertainty, v.figure->unit, LimitText(v.limit),
                        v.pass ? "pass" : "FAIL");
  }
  return text;
}

nlohmann::json VerdictsJson(const std::vector<AcceptanceVerdict>& verdicts) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& v : verdicts) {
    list.push_back({{"figure", v.figure->name},
                    {"value", v.figure->value},
                    {"unit", v.figure->unit},
                    {"min", v.limit.low ? nlohmann::json(*v.limit.low) : nlohmann::json()},
                    {"max", v.limit.high ? nlohmann::json(*v.limit.high) : nlohmann::json()},
                    {"pass", v.pass}});
  }
  return {{"pass", AllPass(verdicts)}, {"limits", list}};
}

std::optional<std::vector<AcceptanceLimit>> ReadLimits(const toml::table& root,
                                                       scenario::TomlTableReader& top) {
  scenario::TomlTableReader limits = top.Table("limits");
  const toml::table* table = root["limits"].as_table();
  if (table == nullptr) return std::nullopt;
  std::vector<AcceptanceLimit> out;
  for (const auto& [key, node] : *table) {
    const std::string name(key.str());
    const std::string where = limits.Where(name);
    scenario::TomlTableReader entry = limits.Table(name);
    AcceptanceLimit limit{name, entry.Number("min"), entry.Number("max"), where};
    if (auto m = entry.Number("max_abs")) {
      if (limit.low || limit.high) entry.Fail("max_abs", "give max_abs or min/max, not both");
      if (*m < 0) entry.Fail("max_abs", "must be >= 0");
      limit.low = -*m;
      limit.high = *m;
    }
    entry.Finish();
    if (!limit.low && !limit.high) entry.Fail("", "give min, max or max_abs");
    if (limit.low && limit.high && *limit.low > *limit.high) entry.Fail("min", "must be <= max");
    out.push_back(limit);
  }
  return out;
}

}  // namespace gyrolab::jobs
