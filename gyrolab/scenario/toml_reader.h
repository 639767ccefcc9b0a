#pragma once
// Strict reading of TOML tables: every key a scenario may hold is asked for by name, in its
// unit; whatever is left unread at Finish() is an unknown key — an error naming the key and
// its line (a misspelt `drift_bias_deg_per_hr` must not be silently ignored).
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/impl/forward_declarations.h>  // toml::table, toml::node; .cc files include toml.h

namespace gyrolab::scenario {

class TomlTableReader {
 public:
  // `path` is the dotted table name for messages ("gyro"); `source` the file name.
  TomlTableReader(const toml::table* table, std::string path, std::string source);

  bool present() const { return table_ != nullptr; }
  std::optional<double> Number(const std::string& key);
  std::optional<std::int64_t> Integer(const std::string& key);
  std::optional<std::string> String(const std::string& key);
  std::optional<bool> Boolean(const std::string& key);
  // An array of numbers (integers allowed), each finite; "[1.0, 2.5]".
  std::optional<std::vector<double>> NumberArray(const std::string& key);
  // A sub-table (absent: a reader with present() false).
  TomlTableReader Table(const std::string& key);
  // Throws ConfigError at "source:line:column" for the first key that was never read.
  void Finish() const;
  // "source:line:column: " of `key` (or of the table when the key is absent).
  std::string Where(const std::string& key) const;
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;

 private:
  const toml::node* Node(const std::string& key);
  const toml::table* table_;
  std::string path_;
  std::string source_;
  std::set<std::string> read_;
};

}  // namespace gyrolab::scenario
