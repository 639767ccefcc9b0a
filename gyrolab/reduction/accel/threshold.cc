#include "gyrolab/reduction/accel/threshold.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/estimate.h"

namespace gyrolab::reduction::accel {

void ThresholdOptions::Validate() const {
  Require(std::isfinite(scale_factor) && scale_factor != 0, "threshold scale_factor",
          "must be the accelerometer's K1 (A per m/s²), not 0");
  Require(fraction > 0 && fraction < 1, "threshold fraction", "must be in (0, 1), IEEE: 0.5");
}

ThresholdResult ReduceThreshold(const std::vector<ThresholdPoint>& points,
                                const ThresholdOptions& options) {
  options.Validate();
  if (points.size() < 2) {
    throw ReductionError("threshold test: needs a baseline and at least one load increment");
  }
  ThresholdResult r;
  r.baseline_mps2 = points.front().input_mps2;
  r.sensitivity = std::fabs(r.baseline_mps2) > 0.01 * units::g0.si();
  for (std::size_t k = 1; k < points.size(); ++k) {
    ThresholdStep s;
    s.delta_input_mps2 = points[k].input_mps2 - points[k - 1].input_mps2;
    if (!(std::fabs(s.delta_input_mps2) > 0)) {
      throw ReductionError(fmt::format(
          "threshold test: step {} ({}) has no input increment: each load must differ from "
          "the one before",
          k, points[k].label));
    }
    s.delta_current_A = points[k].current_A - points[k - 1].current_A;
    s.expected_A = options.scale_factor * s.delta_input_mps2;
    s.ratio = s.delta_current_A / s.expected_A;
    s.detected = s.ratio >= options.fraction;
    s.label = points[k].label;
    r.steps.push_back(s);
  }
  // Smallest |ΔA| detected with every larger step detected.
  std::vector<const ThresholdStep*> order;
  for (const ThresholdStep& s : r.steps) order.push_back(&s);
  std::sort(order.begin(), order.end(), [](const ThresholdStep* a, const ThresholdStep* b) {
    return std::fabs(a->delta_input_mps2) > std::fabs(b->delta_input_mps2);
  });
  for (const ThresholdStep* s : order) {
    if (!s->detected) break;
    r.threshold_mps2 = std::fabs(s->delta_input_mps2);
  }
  if (!r.threshold_mps2) {
    r.quality_flags.push_back("the largest load increment is not detected: use larger increments");
  } else if (std::all_of(r.steps.begin(), r.steps.end(),
                         [](const ThresholdStep& s) { return s.detected; })) {
    r.quality_flags.push_back(
        "every increment detected: the threshold is at most the smallest increment; use "
        "smaller increments");
  }
  return r;
}

Figures ThresholdResult::ToFigures() const {
  Figures f;
  if (threshold_mps2) {
    f.push_back({sensitivity ? "sensitivity" : "threshold", *threshold_mps2 / units::ug.si(), "ug",
                 std::nan(""), std::nullopt,
                 "smallest load increment giving >= 50 % of the expected output change"});
  }
  f.push_back({"baseline", baseline_mps2 / units::g0.si(), "g", std::nan(""), std::nullopt,
               "input along IA before the first increment"});
  return f;
}

std::string ThresholdResult::Report() const {
  std::string out = sensitivity ? "sensitivity (loaded beam)\n" : "threshold (loaded beam)\n";
  out += FigureTable(ToFigures());
  out += fmt::format("  {:>12}  {:>12}  {:>12}  {:>8}  {}\n", "dA_ug", "dI_nA", "expect_nA",
                     "ratio", "detected");
  for (const ThresholdStep& s : steps) {
    out += fmt::format("  {:>12.5g}  {:>12.5g}  {:>12.5g}  {:>8.3f}  {}\n",
                       s.delta_input_mps2 / units::ug.si(), s.delta_current_A * 1e9,
                       s.expected_A * 1e9, s.ratio, s.detected ? "yes" : "no");
  }
  return out + QualityFlagText(quality_flags);
}

}  // namespace gyrolab::reduction::accel
