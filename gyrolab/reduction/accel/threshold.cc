#include "gyrolab/reduction/accel/threshold.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/common/estimate.h"
#include "gyrolab/reduction/common/segment_means.h"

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
  // The dead band from the detected steps that start or end at the baseline (the null).
  if (!r.sensitivity) {
    const double at_null = 1e-12 * units::g0.si();
    std::vector<double> bands;
    for (std::size_t k = 1; k < points.size(); ++k) {
      const ThresholdStep& s = r.steps[k - 1];
      const bool from_null = std::fabs(points[k - 1].input_mps2 - r.baseline_mps2) < at_null ||
                             std::fabs(points[k].input_mps2 - r.baseline_mps2) < at_null;
      if (!s.detected || !from_null) continue;
      bands.push_back(std::fabs(s.delta_input_mps2) -
                      s.delta_current_A /
                          (options.scale_factor * std::copysign(1.0, s.delta_input_mps2)));
    }
    if (!bands.empty()) {
      const double n = static_cast<double>(bands.size());
      double mean = 0.0, ss = 0.0;
      for (double b : bands) mean += b / n;
      for (double b : bands) ss += (b - mean) * (b - mean);
      r.dead_band_mps2 =
          Estimate{mean, bands.size() > 1 ? std::sqrt(ss / (n - 1.0) / n)
                                          : std::numeric_limits<double>::quiet_NaN()};
    }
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

std::vector<ThresholdPoint> ThresholdPointsFromRecord(const records::TestRecord& record, double g,
                                                      const ThresholdRecordOptions& options) {
  Require(options.batches >= 2, "threshold record batches", "must be >= 2");
  Require(std::isfinite(options.base_tilt_rad), "threshold record base tilt", "must be finite");
  Require(options.current_limit_A >= 0 && std::isfinite(options.current_limit_A),
          "threshold record current limit", "must be >= 0 A (0: no saturation check)");
  record.Validate();
  const std::string src = record.source.empty() ? "loaded-beam record" : record.source;
  const auto channel = [&](const std::string& name, const char* column) -> const records::Channel& {
    for (const records::Channel& c : record.readouts)
      if (c.quantity == name) return c;
    throw InputError(
        fmt::format("{}: no readout channel '{}': add the column {}", src, name, column));
  };
  const records::Channel& current = channel(options.current_channel, "current_mA");
  const records::Channel& slope = channel(options.slope_channel, "readout_beam_slope_rad");
  if (record.segments.empty()) throw InputError(src + ": no segments: one position per load");
  std::vector<ThresholdPoint> points;
  std::vector<std::string> flags;
  for (const records::Segment& s : record.segments) {
    const std::string where = fmt::format("{}: position {} ({})", src, s.position, s.label);
    if (s.end <= s.begin) throw InputError(where + ": segment has no samples");
    const double theta = slope.values[s.begin];
    for (std::size_t i = s.begin; i < s.end; ++i) {
      if (std::fabs(slope.values[i] - theta) > 1e-12) {
        throw InputError(where +
                         ": the beam slope changes within the segment: give each load "
                         "its own position number");
      }
      if (options.current_limit_A > 0 && std::fabs(current.values[i]) >= options.current_limit_A) {
        throw InputError(fmt::format(
            "{}: force-coil current {:g} mA at sample {} is at the saturation limit {:g} mA "
            "(capture lost); repeat that position",
            where, (current.values[i] * units::A).in(units::mA), i,
            (options.current_limit_A * units::A).in(units::mA)));
      }
    }
    const PositionMean m = MeanCurrentOfSegment(current.values, s, options.batches, flags);
    points.push_back({g * std::sin(options.base_tilt_rad + theta), m.mean_current_A,
                      fmt::format("position {}", s.position)});
  }
  return points;
}

Figures ThresholdResult::ToFigures() const {
  Figures f;
  if (threshold_mps2) {
    f.push_back({sensitivity ? "sensitivity" : "threshold", *threshold_mps2 / units::ug.si(), "ug",
                 std::nan(""), std::nullopt,
                 "smallest load increment giving >= 50 % of the expected output change"});
  }
  if (dead_band_mps2) {
    f.push_back({"dead_band", dead_band_mps2->value / units::ug.si(), "ug",
                 dead_band_mps2->uncertainty / units::ug.si(), std::nullopt,
                 "dead band |dA| - dI/K1 of the detected steps at the null"});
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
