// The report helpers declared in estimate.h (here so that fmt stays out of that header).
#include "gyrolab/reduction/common/estimate.h"

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace gyrolab::reduction {

// Aligned table "name  value  ± 1σ  unit  description", one line per figure (values to 7
// significant digits, uncertainties to 3).
std::string FigureTable(const Figures& figures) {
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
std::string QualityFlagText(const std::vector<std::string>& flags) {
  if (flags.empty()) return "quality flags: none\n";
  std::string out = "quality flags:\n";
  for (const std::string& flag : flags) out += "  - " + flag + "\n";
  return out;
}

}  // namespace gyrolab::reduction
