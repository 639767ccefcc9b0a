#pragma once
// The sections every scenario file shares ([scenario], [site], [gyro], [simulation]) and the
// strict reading helpers each scenario parser builds on. Keys carry their unit in their name
// and are converted to SI through core/units; an unknown key or a value out of range is a
// ConfigError "file:line:column: key: what is wrong". Keys are listed in
// docs/reference/scenarios.md.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "gyrolab/core/error.h"
#include "gyrolab/earth/site.h"
#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/scenario/toml_reader.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::scenario {

enum class Rule { kAny, kPositive, kNonNegative };

// Reads an optional key in engineering unit `unit` into an SI double; a value breaking `rule`
// is an error at the key's line.
// The value v in a unit of `unit_si` SI units with v · unit_si == si exactly (the nearest such
// double to si / unit_si), or nullopt when there is none: a default that cannot be written in
// the key's unit so that it reads back bit for bit.
std::optional<double> ExactValueInUnit(double si, double unit_si);
// Whether `value` keeps `rule` (a default that breaks it, such as 0 for "the instrument's
// own", is not written out by --print-scenario).
bool KeepsRule(double value, Rule rule);

template <class Unit>
void ReadSi(TomlTableReader& t, const std::string& key, const Unit& unit, double& si,
            Rule rule = Rule::kAny) {
  const std::optional<double> current = ExactValueInUnit(si, unit.si());
  auto v = current && KeepsRule(*current, rule) ? t.Number(key, *current) : t.Number(key);
  if (!v) return;
  if (rule == Rule::kPositive && !(*v > 0)) t.Fail(key, "must be > 0");
  if (rule == Rule::kNonNegative && !(*v >= 0)) t.Fail(key, "must be >= 0");
  si = (*v * unit).si();
}

// Runs `options.Validate()`; a ParameterError it throws becomes a ConfigError at `table`'s
// location, "source:line:column: LABEL: what the rule is".
template <class Options>
void ValidateAt(TomlTableReader& table, const std::string& label, const Options& options) {
  try {
    options.Validate();
  } catch (const ParameterError& e) {
    throw ConfigError(table.Where("") + label + ": " + e.what());
  }
}

// The dwell timing keys of a [test] table: settle_s, record_s, sample_rate_hz and batches
// (2 to 1000, each batch at least two samples).
void ReadDwellTiming(TomlTableReader& test, double& settle_s, double& record_s, double& rate_hz,
                     int& batches);

// The whole file (ConfigError naming the path when it cannot be read).
std::string ReadScenarioText(const std::string& path);
// TOML syntax errors become ConfigError "source:line:column: TOML syntax: ...".
toml::table ParseToml(std::string_view text, const std::string& source);

// [scenario]: name, procedure, seed. `procedure` must equal `expected_procedure` when given.
struct ScenarioHeader {
  std::string name;
  std::string procedure;
  std::uint64_t seed = 1;
};
void ReadScenarioHeader(TomlTableReader t, const std::string& expected_procedure,
                        ScenarioHeader& header);
// The fields every job shares, read by this one function: [scenario] name and seed (its
// procedure must be `procedure`) and, where the job has one, the [site] of the test.
void ReadSharedSections(TomlTableReader& top, const std::string& procedure, std::string& name,
                        std::uint64_t& seed, earth::Site& site);
void ReadSharedSections(TomlTableReader& top, const std::string& procedure, std::string& name,
                        std::uint64_t& seed);
// The [scenario] procedure of a parsed file, "" when absent (for dispatch).
std::string ScenarioProcedure(const toml::table& root);

void ReadSite(TomlTableReader t, earth::Site& site);
// [gyro]: the floated rate-integrating gyro (preset "navigation-grade-floated" and every
// parameter of FloatedGyroParameters in engineering units).
void ReadGyro(TomlTableReader t, instruments::FloatedGyroParameters& g);
// [simulation]: step_us, integrator ("rk4" | "dormand-prince"), tolerances.
void ReadSimulator(TomlTableReader t, sim::SimulatorOptions& options);

}  // namespace gyrolab::scenario
