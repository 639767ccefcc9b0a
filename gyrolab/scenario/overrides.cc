#include "gyrolab/scenario/overrides.h"

#include <string>

#include "gyrolab/core/error.h"

namespace gyrolab::scenario {
namespace {

constexpr std::string_view kSetExample = "e.g. --set gyro.fixed_drift_deg_per_h=0.1";

std::string_view TrimSetText(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// A TOML basic string holding `text` exactly ("a\"b" for a"b).
std::string QuoteSetText(std::string_view text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

const char* SetNodeKind(const toml::node& node) {
  if (node.is_table()) return "a table";
  if (node.is_array()) return "an array";
  if (node.is_string()) return "a string";
  if (node.is_boolean()) return "a boolean";
  return "a number";
}

// Moves every key of `from` into `into`; `prefix` is the dotted path of `into` for messages.
void MergeSetTable(toml::table& into, toml::table& from, const std::string& prefix,
                   const std::string& origin) {
  for (auto&& [key, node] : from) {
    const std::string name =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    toml::node* existing = into.get(key);
    if (node.is_table()) {
      if (!existing) {
        into.insert_or_assign(key, std::move(node));
      } else if (toml::table* table = existing->as_table()) {
        MergeSetTable(*table, *node.as_table(), name, origin);
      } else {
        throw ConfigError(origin + ": " + name + " is " + SetNodeKind(*existing) +
                          " in the scenario, not a table; set " + name + " itself (--set " + name +
                          "=VALUE)");
      }
    } else {
      if (existing && existing->is_table()) {
        throw ConfigError(origin + ": " + name + " is a table ([" + name +
                          "]); set one of its keys instead (--set " + name + ".KEY=VALUE)");
      }
      into.insert_or_assign(key, std::move(node));
    }
  }
}

}  // namespace

void ApplySetOverride(toml::table& root, std::string_view assignment) {
  const std::string origin = "--set " + std::string(assignment);
  const auto equals = assignment.find('=');
  if (equals == std::string_view::npos) {
    throw ConfigError(origin + ": expected KEY=VALUE (" + std::string(kSetExample) + ")");
  }
  const std::string key(TrimSetText(assignment.substr(0, equals)));
  const std::string value(TrimSetText(assignment.substr(equals + 1)));
  if (key.empty()) {
    throw ConfigError(origin + ": no key before '=' (" + std::string(kSetExample) + ")");
  }
  if (value.empty()) {
    throw ConfigError(origin + ": no value after '=' (" + std::string(kSetExample) +
                      "; an empty string is --set 'KEY=\"\"')");
  }
  // The key alone: a dotted TOML key, e.g. gyro.fixed_drift_deg_per_h.
  try {
    (void)toml::parse(key + " = 0", std::string(origin));
  } catch (const toml::parse_error&) {
    throw ConfigError(origin + ": '" + key +
                      "' is not a scenario key; keys are dotted TOML keys such as "
                      "gyro.fixed_drift_deg_per_h (letters, digits, '_' and '-')");
  }
  // Parsed as TOML with the origin as its source, so every node carries "--set KEY=VALUE" as
  // its location; a bare word that is not TOML is a string.
  toml::table parsed;
  try {
    parsed = toml::parse(key + " = " + value, std::string(origin));
  } catch (const toml::parse_error& e) {
    const bool structured = value.find_first_of("\"'[{") == 0;
    if (structured) {
      throw ConfigError(origin + ": the value is not valid TOML (" + std::string(e.description()) +
                        "); arrays are [1, 2], strings \"text\"");
    }
    try {
      parsed = toml::parse(key + " = " + QuoteSetText(value), std::string(origin));
    } catch (const toml::parse_error& e2) {
      throw ConfigError(origin + ": the value is not valid TOML (" + std::string(e2.description()) +
                        ")");
    }
  }
  MergeSetTable(root, parsed, "", origin);
}

}  // namespace gyrolab::scenario
