#pragma once
// A parsed scenario: the TOML tree of the file with every `--set KEY=VALUE` override applied
// (scenario/overrides.h), and the name it is reported under. Every job parser reads one of
// these, so that a key given on the command line goes through the same validation and names
// its origin ("--set gyro.drift") the same way a key of the file names its line.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "gyrolab/scenario/toml_reader.h"

namespace gyrolab::scenario {

struct ScenarioDocument {
  toml::table root;
  std::string source;  // the file name (or "built-in"), as messages name it
  // The defaults of the keys absent from `root`, recorded by the readers while a job parses
  // the document (`--print-scenario`); shared by copies of the document.
  std::shared_ptr<toml::table> defaults = std::make_shared<toml::table>();

  // A strict reader of the whole document (the root table), recording into `defaults`.
  TomlTableReader Reader() const { return TomlTableReader(&root, "", source, defaults.get()); }
};

// The document as TOML with every recorded default filled in where the file (and --set) gave
// none: what `gyrolab run --print-scenario` prints. Numbers are written so that they read
// back bit for bit; tables left empty are not written.
std::string ScenarioWithDefaults(const ScenarioDocument& doc);

// Parses `text` (TOML syntax errors: ConfigError "source:line:column: TOML syntax: ...") and
// applies `overrides` in order ("KEY=VALUE" each, scenario/overrides.h).
ScenarioDocument ParseScenarioDocument(std::string_view text, const std::string& source,
                                       const std::vector<std::string>& overrides = {});
// Reads and parses the file at `path` (ConfigError naming the path when it cannot be read).
ScenarioDocument ReadScenarioDocument(const std::string& path,
                                      const std::vector<std::string>& overrides = {});

}  // namespace gyrolab::scenario
