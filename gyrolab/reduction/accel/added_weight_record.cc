// The added-weight high-g test from a record (added_weight_record.h).
#include "gyrolab/reduction/accel/added_weight_record.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/common/segment_means.h"

namespace gyrolab::reduction::accel {

void AddedWeightRecordOptions::Validate() const {
  Require(batches >= 2, fmt::format("added-weight batches = {}", batches), "must be >= 2");
  Require(std::isfinite(load_factor_sigma) && load_factor_sigma >= 0 && load_factor_sigma < 0.1,
          fmt::format("added-weight load_factor_sigma = {:g}", load_factor_sigma),
          "must be >= 0 and below 0.1 (a fraction of n)");
  Require(std::isfinite(current_limit_A) && current_limit_A >= 0,
          fmt::format("added-weight current_limit_A = {:g}", current_limit_A),
          "must be >= 0 A (0: no saturation check)");
}

HighGResult ReduceAddedWeightRecord(const records::TestRecord& record, double g,
                                    const AddedWeightRecordOptions& options) {
  options.Validate();
  record.Validate();
  const std::string src = record.source.empty() ? "added-weight record" : record.source;
  const auto channel = [&](const std::string& name, const char* column) -> const records::Channel& {
    for (const records::Channel& c : record.readouts)
      if (c.quantity == name) return c;
    throw InputError(
        fmt::format("{}: no readout channel '{}': add the column {}", src, name, column));
  };
  const records::Channel& current = channel(options.current_channel, "current_mA");
  const records::Channel& angle = channel(options.angle_channel, "readout_head_angle_deg");
  const records::Channel& load = channel(options.load_channel, "readout_load_factor_si");
  if (record.segments.empty()) {
    throw InputError(src + ": no segments: give each (dial angle, load) its own position number");
  }
  std::vector<HighGPoint> points;
  std::vector<std::string> flags;
  for (const records::Segment& s : record.segments) {
    const std::string where = fmt::format("{}: position {} ({})", src, s.position, s.label);
    if (s.end <= s.begin) throw InputError(where + ": segment has no samples");
    const auto [lo, hi] =
        std::minmax_element(load.values.begin() + static_cast<std::ptrdiff_t>(s.begin),
                            load.values.begin() + static_cast<std::ptrdiff_t>(s.end));
    if (!(*lo >= 1.0) || *hi - *lo > 1e-9 * *hi) {
      throw InputError(fmt::format(
          "{}: load factor {:g} to {:g}: must be >= 1 and constant within a position (the "
          "weights' multiple of the pendulosity)",
          where, *lo, *hi));
    }
    double a = 0.0;
    for (std::size_t i = s.begin; i < s.end; ++i) {
      a += angle.values[i];
      if (options.current_limit_A > 0 && std::fabs(current.values[i]) >= options.current_limit_A) {
        throw InputError(fmt::format(
            "{}: force-coil current {:g} mA at sample {} is at the saturation limit {:g} mA "
            "(capture lost); lighten the weights or repeat the position",
            where, (current.values[i] * units::A).in(units::mA), i,
            (options.current_limit_A * units::A).in(units::mA)));
      }
    }
    a /= static_cast<double>(s.end - s.begin);
    const PositionMean m = MeanCurrentOfSegment(current.values, s, options.batches, flags);
    HighGPoint p = AddedWeightPoint(*lo, a, g, options.load_factor_sigma, m.mean_current_A,
                                    std::isfinite(m.uncertainty_A) ? m.uncertainty_A : 0.0);
    p.label = fmt::format("position {} ({})", s.position, p.label);
    points.push_back(p);
  }
  HighGResult r = ReduceHighG(points);
  r.fit.quality_flags.insert(r.fit.quality_flags.end(), flags.begin(), flags.end());
  return r;
}

}  // namespace gyrolab::reduction::accel
