#pragma once
// The JSON result document every --json command prints (schema in docs/reference/json-output.md):
//   {"gyrolab": VERSION, "command": "...", "figures": [{"name", "value", "unit",
//    "uncertainty", "truth"?, "description"}], ...command-specific members}
// "uncertainty" is null when a figure has none; "truth" appears only for simulated runs.
#include <string>

#include <nlohmann/json.hpp>

#include "gyrolab/core/figure.h"

namespace gyrolab::io {

nlohmann::json FigureToJson(const Figure& figure);
nlohmann::json ResultDocument(const std::string& command, const Figures& figures);

// An aligned table a person reads: name, value, ±1σ, truth (when any figure has one), unit.
std::string FiguresTable(const Figures& figures);

}  // namespace gyrolab::io
