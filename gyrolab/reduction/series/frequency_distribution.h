#pragma once
// The frequency-distribution table of a gyro lot (handbook fig 17, "King series gyro drift
// rate frequency distribution for a sample of 130 gyros"): how many gyros fall in each class
// of a non-negative figure (short-term σ, day-to-day spread), the classes given by their
// inclusive upper edges at the table's resolution, e.g. edges {0.001, 0.003, 0.005} at
// 0.001 °/h give "0.000 to 0.001", "0.002 to 0.003", "0.004 to 0.005", "0.006 and up".
// Values are rounded to the resolution before they are classed, as the printed table is.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace gyrolab::reduction {

struct FrequencyClass {
  std::string label;  // "0.011 to 0.015", "0.021 and up"
  double lower = 0.0;
  double upper = 0.0;  // inclusive; +inf for the last class
  std::size_t count = 0;
};

struct FrequencyDistribution {
  std::string quantity;  // "short-term σ, IA vertical"
  std::string unit;      // "deg/h"
  std::vector<FrequencyClass> classes;
  std::size_t total = 0;
};

// Throws ParameterError for resolution ≤ 0, edges not increasing or not on the resolution
// grid, or a negative or non-finite value (naming its index).
FrequencyDistribution Distribute(std::span<const double> values, std::span<const double> edges,
                                 double resolution, const std::string& quantity,
                                 const std::string& unit);

// The table for people: one block per quantity, a row per class with its count and a bar.
std::string FrequencyTable(std::span<const FrequencyDistribution> distributions);

}  // namespace gyrolab::reduction
