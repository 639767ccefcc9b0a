#include "gyrolab/procedures/catalog/rate_table.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"

namespace gyrolab::procedures {
namespace {

constexpr int kStride = 1000;  // reduction/gyro/rate_table.h kRateTableSeriesStride

void RequirePositive(const std::vector<double>& v, const std::string& what, bool increasing) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    Require(std::isfinite(v[k]) && v[k] > 0, what, "every rate must be finite and > 0");
    if (increasing && k > 0) Require(v[k] > v[k - 1], what, "rates must increase");
  }
}

}  // namespace

void RateTableTestOptions::Validate() const {
  Require(!ladder_rates.empty(), "rate-table test ladder", "needs at least one rate");
  RequirePositive(ladder_rates, "rate-table test ladder", true);
  RequirePositive(threshold_steps, "rate-table test threshold steps", false);
  RequirePositive(resolution_steps, "rate-table test resolution steps", false);
  RequirePositive(input_limit_rates, "rate-table test input-limit rates", true);
  Require(std::isfinite(resolution_baseline), "rate-table test resolution baseline",
          "must be finite");
  Require(limit_recovery_s > 0 && std::isfinite(limit_recovery_s),
          "rate-table test input-limit recovery time", "must be > 0 s");
  Require(settle_s > 0 && std::isfinite(settle_s), "rate-table test settle time", "must be > 0 s");
  Require(record_s > 0 && std::isfinite(record_s), "rate-table test record time", "must be > 0 s");
  Require(sample_rate_hz > 0 && std::isfinite(sample_rate_hz), "rate-table test sample rate",
          "must be > 0 Hz");
  Require(!rate_input.empty(), "rate-table test rate input", "must be named");
  const std::size_t steps = 4 * ladder_rates.size() + 1;
  Require(steps < kStride && 4 * threshold_steps.size() + 1 < kStride &&
              4 * resolution_steps.size() + 1 < kStride && 2 * input_limit_rates.size() < kStride,
          "rate-table test", "too many steps in one series (at most 999)");
}

double RateTableTestOptions::MaxInRangeRate() const {
  double m = ladder_rates.empty() ? 0.0 : ladder_rates.back();
  for (double d : threshold_steps) m = std::max(m, d);
  for (double d : resolution_steps) m = std::max(m, std::fabs(resolution_baseline) + d);
  return m;
}

Procedure RateTableTest(const RateTableTestOptions& options) {
  options.Validate();
  Procedure p{"rate-table", {}};
  const double sample_period = 1.0 / options.sample_rate_hz;
  auto step = [&](int series, int& index, double rate, const std::string& what) {
    const int position = kStride * series + ++index;
    const std::string label =
        fmt::format("{} {}: table rate {:+.6g} deg/h", what, index, rate / units::deg_per_h.si());
    p.steps.push_back({label, position, Command{options.rate_input, {rate}}});
    p.steps.push_back({label + " settle", position, Dwell{options.settle_s}});
    p.steps.push_back({label, position, Record{options.record_s, sample_period}});
  };
  // 1: ladder, up and down, CW then CCW.
  int index = 0;
  const auto& r = options.ladder_rates;
  const int n = static_cast<int>(r.size());
  step(1, index, 0.0, "ladder");
  for (int sign : {+1, -1}) {
    for (int k = 0; k < n; ++k) step(1, index, sign * r[static_cast<std::size_t>(k)], "ladder");
    for (int k = n - 2; k >= 0; --k)
      step(1, index, sign * r[static_cast<std::size_t>(k)], "ladder");
    step(1, index, 0.0, "ladder");
  }
  // 2 and 3: alternating baseline and step series.
  auto series = [&](int code, double baseline, const std::vector<double>& deltas,
                    const std::string& what) {
    if (deltas.empty()) return;
    int i = 0;
    step(code, i, baseline, what + " baseline");
    for (double d : deltas) {
      for (int sign : {+1, -1}) {
        step(code, i, baseline + sign * d, what);
        step(code, i, baseline, what + " baseline");
      }
    }
  };
  series(2, 0.0, options.threshold_steps, "threshold");
  series(3, options.resolution_baseline, options.resolution_steps, "resolution");
  // 4: input limit, last (the loop may lose capture).
  if (!options.input_limit_rates.empty()) {
    int i = 0;
    for (int sign : {+1, -1}) {
      p.steps.push_back({"input limit: table at rest", 0, Command{options.rate_input, {0.0}}});
      p.steps.push_back({"input limit: recovery", 0, Dwell{options.limit_recovery_s}});
      for (double l : options.input_limit_rates) step(4, i, sign * l, "input limit");
    }
  }
  p.Validate();
  return p;
}

void SetTableOrientation(const lab::TableGeometry& geometry, records::TestRecord& record) {
  for (records::Segment& s : record.segments) {
    s.orientation.ia_n = geometry.NominalIaNed();
    s.orientation.oa_n = geometry.NominalOaNed();
  }
}

}  // namespace gyrolab::procedures
