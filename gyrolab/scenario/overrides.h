#pragma once
// `gyrolab run SCENARIO --set KEY=VALUE`: one scenario key given on the command line instead of
// in the file. KEY is a dotted TOML key ("gyro.fixed_drift_deg_per_h"); VALUE is a TOML value
// ("0.1", "[1, 2]", "\"text\"", "true"), and a bare word that is not one is taken as a string
// ("navigation-grade-floated"). The value replaces the file's (or adds the key), so the parser
// then checks it like any key of the file: an unknown key, a wrong type or a value out of range
// is a ConfigError located at "--set KEY=VALUE" instead of a file line.
#include <string_view>

#include <toml++/toml.h>

namespace gyrolab::scenario {

// Applies one "KEY=VALUE" to `root`. Throws ConfigError when the assignment has no '=', the key
// is not a dotted TOML key, a structured VALUE ("[", "{", quotes) is not valid TOML, a part of
// the key names a value rather than a table, or the key names a whole table.
void ApplySetOverride(toml::table& root, std::string_view assignment);

}  // namespace gyrolab::scenario
