#pragma once
// Strict reading of TOML tables: every key a scenario may hold is asked for by name, in its
// unit; whatever is left unread at Finish() is an unknown key — an error naming the key and
// its line (a misspelt `drift_bias_deg_per_hr` must not be silently ignored).
//
// A reader may also record defaults (`gyrolab run --print-scenario`): the forms of Number,
// Integer, String, Boolean and NumberArray that take `current` — the value the parser keeps
// when the key is absent, in the key's own unit — write it into the defaults table the reader
// was given, so that the file and its defaults together are the complete scenario.
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/impl/forward_declarations.h>  // toml::table, toml::node; .cc files include toml.h

namespace gyrolab::scenario {

// "source:line:column: " of `node` in the file `source`, or "--set KEY=VALUE: " for a value
// given on the command line (scenario/overrides.h).
std::string Location(const toml::node* node, const std::string& source);

class TomlTableReader {
 public:
  // `path` is the dotted table name for messages ("gyro"); `source` the file name; `defaults`
  // (may be null) the table of the same path that records the defaults of absent keys.
  TomlTableReader(const toml::table* table, std::string path, std::string source,
                  toml::table* defaults = nullptr);

  bool present() const { return table_ != nullptr; }
  std::optional<double> Number(const std::string& key);
  std::optional<std::int64_t> Integer(const std::string& key);
  std::optional<std::string> String(const std::string& key);
  std::optional<bool> Boolean(const std::string& key);
  // An array of numbers (integers allowed), each finite; "[1.0, 2.5]".
  std::optional<std::vector<double>> NumberArray(const std::string& key);
  // The same, recording `current` as the key's default when the key is absent (a non-finite
  // number is not recorded: it cannot be written back).
  std::optional<double> Number(const std::string& key, double current);
  std::optional<std::int64_t> Integer(const std::string& key, std::int64_t current);
  std::optional<std::string> String(const std::string& key, const std::string& current);
  std::optional<bool> Boolean(const std::string& key, bool current);
  std::optional<std::vector<double>> NumberArray(const std::string& key,
                                                 const std::vector<double>& current);
  // Forgets the recorded default of `key`: the file gave another key it is derived from
  // (loop_natural_frequency_hz sets the amplifier gain), and the two together are refused.
  void ForgetDefault(const std::string& key);
  // A sub-table (absent: a reader with present() false, still recording defaults).
  TomlTableReader Table(const std::string& key);
  // Throws ConfigError at "source:line:column" for the first key that was never read.
  void Finish() const;
  // "source:line:column: " of `key` (or of the table when the key is absent).
  std::string Where(const std::string& key) const;
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;

 private:
  const toml::node* Node(const std::string& key);
  // Records `value` as the default of the absent `key` (the first recorded value stays).
  template <class T>
  void RecordDefault(const std::string& key, T&& value);
  const toml::table* table_;
  std::string path_;
  std::string source_;
  toml::table* defaults_;
  std::set<std::string> read_;
};

}  // namespace gyrolab::scenario
