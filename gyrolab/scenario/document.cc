#include "gyrolab/scenario/document.h"

#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include "gyrolab/scenario/overrides.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::scenario {
namespace {

// Copies into `into` every entry of `defaults` it lacks, table by table.
void FillScenarioDefaults(toml::table& into, const toml::table& defaults) {
  for (auto&& [key, node] : defaults) {
    toml::node* existing = into.get(key);
    if (const toml::table* table = node.as_table()) {
      if (!existing) {
        toml::table copy;
        FillScenarioDefaults(copy, *table);
        if (!copy.empty()) into.insert(key, std::move(copy));
      } else if (toml::table* target = existing->as_table()) {
        FillScenarioDefaults(*target, *table);
      }
    } else if (!existing) {
      into.insert(key, node);
    }
  }
}

// A key as TOML writes it: bare when it can be, quoted otherwise ("tilt.B1").
std::string ScenarioKeyText(std::string_view key) {
  const bool bare = !key.empty() && key.find_first_not_of(
                                        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                        "0123456789_-") == std::string_view::npos;
  if (bare) return std::string(key);
  std::ostringstream out;
  out << toml::toml_formatter(toml::value<std::string>(std::string(key)));
  return out.str();
}

// The shortest text that reads back to the same double, always a TOML float ("200.0").
std::string ScenarioDoubleText(double value) {
  std::string text = fmt::format("{}", value);
  if (text.find_first_of(".eEin") == std::string::npos) text += ".0";
  return text;
}

void PrintScenarioValue(std::ostream& out, const toml::node& node) {
  if (const toml::table* table = node.as_table()) {
    out << "{ ";
    bool first = true;
    for (auto&& [key, value] : *table) {
      out << (first ? "" : ", ") << ScenarioKeyText(key.str()) << " = ";
      PrintScenarioValue(out, value);
      first = false;
    }
    out << (first ? "}" : " }");
  } else if (const toml::array* array = node.as_array()) {
    out << "[";
    for (std::size_t i = 0; i < array->size(); ++i) {
      out << (i ? ", " : "");
      PrintScenarioValue(out, *array->get(i));
    }
    out << "]";
  } else if (auto d = node.value_exact<double>()) {
    out << ScenarioDoubleText(*d);
  } else {
    node.visit([&out](const auto& v) { out << toml::toml_formatter(v); });
  }
}

// Key-value lines first, then each sub-table under its [dotted.header].
void PrintScenarioTable(std::ostream& out, const toml::table& table, const std::string& path) {
  for (auto&& [key, node] : table) {
    if (node.is_table() && !node.as_table()->is_inline()) continue;
    out << ScenarioKeyText(key.str()) << " = ";
    PrintScenarioValue(out, node);
    out << "\n";
  }
  for (auto&& [key, node] : table) {
    const toml::table* sub = node.as_table();
    if (!sub || sub->is_inline()) continue;
    const std::string name = (path.empty() ? "" : path + ".") + ScenarioKeyText(key.str());
    out << "\n[" << name << "]\n";
    PrintScenarioTable(out, *sub, name);
  }
}

}  // namespace

std::string ScenarioWithDefaults(const ScenarioDocument& doc) {
  toml::table complete = doc.root;
  FillScenarioDefaults(complete, *doc.defaults);
  std::ostringstream out;
  out << "# " << doc.source << " with every default filled in (gyrolab run --print-scenario)\n";
  PrintScenarioTable(out, complete, "");
  return out.str();
}

ScenarioDocument ParseScenarioDocument(std::string_view text, const std::string& source,
                                       const std::vector<std::string>& overrides) {
  ScenarioDocument doc{ParseToml(text, source), source};
  for (const std::string& assignment : overrides) ApplySetOverride(doc.root, assignment);
  return doc;
}

ScenarioDocument ReadScenarioDocument(const std::string& path,
                                      const std::vector<std::string>& overrides) {
  return ParseScenarioDocument(ReadScenarioText(path), path, overrides);
}

}  // namespace gyrolab::scenario
