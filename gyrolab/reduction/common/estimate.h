#pragma once
// Estimate: one reduced quantity inside the library, in SI, with its standard (1σ) uncertainty.
// Results keep Estimates; their ToFigures() converts them to engineering units at the edge, and
// the two report helpers below lay figures and quality flags out as text for Report().
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gyrolab/core/figure.h"

namespace gyrolab::reduction {

struct Estimate {
  double value = std::numeric_limits<double>::quiet_NaN();        // SI (e.g. rad/s, rad/s/A)
  double uncertainty = std::numeric_limits<double>::quiet_NaN();  // standard uncertainty, SI;
                                                                  // NaN when not determined
};

// Aligned table "name  value  ± 1σ  unit  description", one line per figure (values to 7
// significant digits, uncertainties to 3).
inline std::string FigureTable(const Figures& figures) {
  std::size_t name_width = 4, unit_width = 4;
  for (const Figure& f : figures) {
    name_width = std::max(name_width, f.name.size());
    unit_width = std::max(unit_width, f.unit.size());
  }
  std::string out = fmt::format("  {:<{}}  {:>14}  {:>12}  {:<{}}  {}\n", "name", name_width,
                                "value", "± 1σ", "unit", unit_width, "description");
  for (const Figure& f : figures) {
    out += fmt::format("  {:<{}}  {:>14.7g}  {:>12.3g}  {:<{}}  {}\n", f.name, name_width, f.value,
                       f.uncertainty, f.unit, unit_width, f.description);
  }
  return out;
}

// "quality flags: none" or one "  - flag" line per flag.
inline std::string QualityFlagText(const std::vector<std::string>& flags) {
  if (flags.empty()) return "quality flags: none\n";
  std::string out = "quality flags:\n";
  for (const std::string& flag : flags) out += "  - " + flag + "\n";
  return out;
}

}  // namespace gyrolab::reduction
