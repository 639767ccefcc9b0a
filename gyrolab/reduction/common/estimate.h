#pragma once
// Estimate: one reduced quantity inside the library, in SI, with its standard (1σ) uncertainty.
// Results keep Estimates; their ToFigures() converts them to engineering units at the edge, and
// the two report helpers below lay figures and quality flags out as text for Report().
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "gyrolab/core/figure.h"

namespace gyrolab::reduction {

struct Estimate {
  double value = std::numeric_limits<double>::quiet_NaN();        // SI (e.g. rad/s, rad/s/A)
  double uncertainty = std::numeric_limits<double>::quiet_NaN();  // standard uncertainty, SI;
                                                                  // NaN when not determined
};

// Aligned table "name  value  ± 1σ  unit  description", one line per figure (values to 7
// significant digits, uncertainties to 3).
std::string FigureTable(const Figures& figures);

// "quality flags: none" or one "  - flag" line per flag.
std::string QualityFlagText(const std::vector<std::string>& flags);

}  // namespace gyrolab::reduction
