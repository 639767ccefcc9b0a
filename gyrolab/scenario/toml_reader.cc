#include "gyrolab/scenario/toml_reader.h"

#include <cmath>
#include <utility>

#include <toml++/toml.h>

#include "gyrolab/core/error.h"

namespace gyrolab::scenario {

TomlTableReader::TomlTableReader(const toml::table* table, std::string path, std::string source,
                                 toml::table* defaults)
    : table_(table), path_(std::move(path)), source_(std::move(source)), defaults_(defaults) {}

template <class T>
void TomlTableReader::RecordDefault(const std::string& key, T&& value) {
  if (!defaults_ || (table_ && table_->contains(key)) || defaults_->contains(key)) return;
  defaults_->insert(key, std::forward<T>(value));
}

void TomlTableReader::ForgetDefault(const std::string& key) {
  if (defaults_) defaults_->erase(key);
}

std::optional<double> TomlTableReader::Number(const std::string& key, double current) {
  if (std::isfinite(current)) RecordDefault(key, current);
  return Number(key);
}

std::optional<std::int64_t> TomlTableReader::Integer(const std::string& key, std::int64_t current) {
  RecordDefault(key, current);
  return Integer(key);
}

std::optional<std::string> TomlTableReader::String(const std::string& key,
                                                   const std::string& current) {
  RecordDefault(key, current);
  return String(key);
}

std::optional<bool> TomlTableReader::Boolean(const std::string& key, bool current) {
  RecordDefault(key, current);
  return Boolean(key);
}

std::optional<std::vector<double>> TomlTableReader::NumberArray(
    const std::string& key, const std::vector<double>& current) {
  bool finite = true;
  toml::array array;
  for (double v : current) {
    finite = finite && std::isfinite(v);
    array.push_back(v);
  }
  if (finite) RecordDefault(key, std::move(array));
  return NumberArray(key);
}

std::string Location(const toml::node* node, const std::string& source) {
  const toml::source_region region = node ? node->source() : toml::source_region{};
  // A value given on the command line (scenario/overrides.h) is located by its origin,
  // "--set KEY=VALUE", not by a line of the file.
  if (region.path && !region.path->empty() && *region.path != source) return *region.path + ": ";
  return source + ":" + std::to_string(region.begin.line) + ":" +
         std::to_string(region.begin.column) + ": ";
}

std::string TomlTableReader::Where(const std::string& key) const {
  const toml::node* node = table_ ? table_->get(key) : nullptr;
  return Location(node ? node : table_, source_);
}

void TomlTableReader::Fail(const std::string& key, const std::string& message) const {
  throw ConfigError(Where(key) + (path_.empty() ? "" : path_ + ".") + key + ": " + message);
}

const toml::node* TomlTableReader::Node(const std::string& key) {
  if (!table_) return nullptr;
  read_.insert(key);
  return table_->get(key);
}

std::optional<double> TomlTableReader::Number(const std::string& key) {
  const toml::node* node = Node(key);
  if (!node) return std::nullopt;
  double value;
  if (auto f = node->value_exact<double>()) {
    value = *f;
  } else if (auto i = node->value_exact<std::int64_t>()) {
    value = static_cast<double>(*i);
  } else {
    Fail(key, "must be a number");
  }
  if (!std::isfinite(value)) Fail(key, "must be finite (nan and inf are not allowed)");
  return value;
}

std::optional<std::int64_t> TomlTableReader::Integer(const std::string& key) {
  const toml::node* node = Node(key);
  if (!node) return std::nullopt;
  if (auto i = node->value_exact<std::int64_t>()) return *i;
  Fail(key, "must be an integer");
}

std::optional<std::string> TomlTableReader::String(const std::string& key) {
  const toml::node* node = Node(key);
  if (!node) return std::nullopt;
  if (auto s = node->value_exact<std::string>()) return *s;
  Fail(key, "must be a string");
}

std::optional<bool> TomlTableReader::Boolean(const std::string& key) {
  const toml::node* node = Node(key);
  if (!node) return std::nullopt;
  if (auto b = node->value_exact<bool>()) return *b;
  Fail(key, "must be true or false");
}

std::optional<std::vector<double>> TomlTableReader::NumberArray(const std::string& key) {
  const toml::node* node = Node(key);
  if (!node) return std::nullopt;
  const toml::array* array = node->as_array();
  if (!array) Fail(key, "must be an array of numbers, e.g. [0.01, 0.02]");
  std::vector<double> values;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    double value;
    if (auto f = element.value_exact<double>()) {
      value = *f;
    } else if (auto n = element.value_exact<std::int64_t>()) {
      value = static_cast<double>(*n);
    } else {
      Fail(key, "element " + std::to_string(i + 1) + " must be a number");
    }
    if (!std::isfinite(value)) Fail(key, "element " + std::to_string(i + 1) + " must be finite");
    values.push_back(value);
  }
  return values;
}

TomlTableReader TomlTableReader::Table(const std::string& key) {
  const toml::node* node = Node(key);
  if (node && !node->is_table()) Fail(key, "must be a table ([" + key + "])");
  toml::table* defaults = nullptr;
  if (defaults_) {
    if (!defaults_->contains(key)) defaults_->insert(key, toml::table{});
    defaults = defaults_->get_as<toml::table>(key);
  }
  return TomlTableReader(node ? node->as_table() : nullptr, path_.empty() ? key : path_ + "." + key,
                         source_, defaults);
}

void TomlTableReader::Finish() const {
  if (!table_) return;
  for (const auto& [key, node] : *table_) {
    const std::string name(key.str());
    if (!read_.count(name)) {
      Fail(name, std::string("unknown key; check its spelling and unit suffix") +
                     (node.is_table() ? " (unknown table)" : "") +
                     " — docs/reference/scenarios.md lists every key");
    }
  }
}

}  // namespace gyrolab::scenario
