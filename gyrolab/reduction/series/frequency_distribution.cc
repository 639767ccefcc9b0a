#include "gyrolab/reduction/series/frequency_distribution.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"

namespace gyrolab::reduction {
namespace {

// Decimals needed to print multiples of `resolution` exactly (0.001 → 3).
int DecimalsOf(double resolution) {
  int decimals = 0;
  while (decimals < 9 && std::fabs(std::round(resolution * std::pow(10.0, decimals)) -
                                   resolution * std::pow(10.0, decimals)) > 1e-9) {
    ++decimals;
  }
  return decimals;
}

}  // namespace

FrequencyDistribution Distribute(std::span<const double> values, std::span<const double> edges,
                                 double resolution, const std::string& quantity,
                                 const std::string& unit) {
  Require(resolution > 0 && std::isfinite(resolution), "frequency distribution resolution",
          "must be > 0");
  Require(!edges.empty(), "frequency distribution edges", "give at least one class edge");
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const double steps = edges[k] / resolution;
    Require(std::isfinite(edges[k]) && edges[k] >= 0 &&
                std::fabs(steps - std::round(steps)) < 1e-6 && (k == 0 || edges[k] > edges[k - 1]),
            "frequency distribution edge " + std::to_string(k + 1),
            "edges must increase, be >= 0 and lie on the resolution grid");
  }
  const int decimals = DecimalsOf(resolution);
  FrequencyDistribution d{quantity, unit, {}, values.size()};
  double lower = 0.0;
  for (double edge : edges) {
    d.classes.push_back(
        {fmt::format("{:.{}f} to {:.{}f}", lower, decimals, edge, decimals), lower, edge, 0});
    lower = edge + resolution;
  }
  d.classes.push_back({fmt::format("{:.{}f} and up", lower, decimals), lower,
                       std::numeric_limits<double>::infinity(), 0});
  for (std::size_t i = 0; i < values.size(); ++i) {
    Require(values[i] >= 0 && std::isfinite(values[i]),
            quantity + " value " + std::to_string(i + 1), "must be finite and >= 0");
    // Class by the value's count of resolution steps, as printed.
    const double steps = std::round(values[i] / resolution);
    std::size_t k = 0;
    while (k + 1 < d.classes.size() && steps > std::round(d.classes[k].upper / resolution)) ++k;
    ++d.classes[k].count;
  }
  return d;
}

std::string FrequencyTable(std::span<const FrequencyDistribution> distributions) {
  std::string text;
  for (const FrequencyDistribution& d : distributions) {
    text += fmt::format("{} ({}), {} gyros\n", d.quantity, d.unit, d.total);
    for (const FrequencyClass& c : d.classes) {
      // One '#' per gyro up to 60, then scaled.
      const std::size_t width =
          d.total <= 60 ? c.count
                        : (c.count * 60 + d.total / 2) / std::max<std::size_t>(d.total, 1);
      text += fmt::format("  {:>16}  {:>5}  {}\n", c.label, c.count, std::string(width, '#'));
    }
  }
  return text;
}

}  // namespace gyrolab::reduction
