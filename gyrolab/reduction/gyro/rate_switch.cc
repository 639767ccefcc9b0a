#include "gyrolab/reduction/gyro/rate_switch.h"

#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;

const records::Segment& Position(const records::TestRecord& r, int position,
                                 const std::string& where, const char* what) {
  for (const auto& s : r.segments)
    if (s.position == position) return s;
  throw ReductionError(
      fmt::format("{}: missing position {} ({}); number the rate-switch "
                  "segments 1 close, 2 open, 3 oscillation, 4 ramp",
                  where, position, what));
}

// Midpoint time of the first sample in [b, e) (after `from`) where pred holds, and its index.
template <class Pred>
bool FirstChange(const std::vector<double>& t, std::size_t b, std::size_t e, Pred pred,
                 double& time, std::size_t& index) {
  for (std::size_t k = b + 1; k < e; ++k) {
    if (pred(k)) {
      time = 0.5 * (t[k - 1] + t[k]);
      index = k;
      return true;
    }
  }
  return false;
}

}  // namespace

RateSwitchTestResult ReduceRateSwitchTest(const records::TestRecord& record,
                                          const RateSwitchTestOptions& options) {
  record.Validate();
  const std::string where = record.source.empty() ? "record" : record.source;
  const auto& t = record.time_s;
  if (t.size() < 2) throw InputError(where + ": the rate-switch test needs sample times (time_s)");
  const auto& rate = record.Readout(options.rate_channel).values;
  const auto& contact = record.Readout(options.contact_channel).values;
  auto closed = [&](std::size_t k) { return contact[k] > 0.5; };
  RateSwitchTestResult res;
  const double dt = t[1] - t[0];
  const double sigma = std::sqrt(2.0) * dt / std::sqrt(12.0);

  // Time from the rate step to the contact change in a step segment.
  auto step_to_change = [&](const records::Segment& s, bool to_closed, const char* what) {
    const double r0 = rate[s.begin], r1 = rate[s.end - 1];
    double ts = 0, tc = 0;
    std::size_t ks = 0, kc = 0;
    if (!FirstChange(
            t, s.begin, s.end,
            [&](std::size_t k) { return std::fabs(rate[k] - r0) > 0.5 * std::fabs(r1 - r0); }, ts,
            ks) ||
        !(std::fabs(r1 - r0) > 0)) {
      throw ReductionError(where + ": segment '" + s.label + "' has no rate step; record " + what +
                           " from before the step");
    }
    if (!FirstChange(
            t, ks - 1, s.end, [&](std::size_t k) { return closed(k) == to_closed; }, tc, kc)) {
      throw ReductionError(where + ": segment '" + s.label + "': the contact never " +
                           (to_closed ? "closes" : "opens") + "; record longer");
    }
    return std::pair{r1, Estimate{tc - ts, sigma}};
  };
  const auto& s1 = Position(record, 1, where, "step to the prescribed rate");
  auto [rp, close] = step_to_change(s1, true, "the time to close");
  res.prescribed_rate = rp;
  res.time_to_close = close;
  const auto& s2 = Position(record, 2, where, "step back to rest");
  res.time_to_open = step_to_change(s2, false, "the time to open").second;
  const auto& s3 = Position(record, 3, where, "low-frequency oscillation");
  for (std::size_t k = s3.begin; k < s3.end; ++k) {
    res.oscillation_peak_rate = std::max(res.oscillation_peak_rate, std::fabs(rate[k]));
    if (k > s3.begin && closed(k) && !closed(k - 1)) ++res.oscillation_closures;
  }
  if (closed(s3.begin)) ++res.oscillation_closures;
  if (res.oscillation_closures > 0) {
    res.quality_flags.push_back(
        fmt::format("FAIL: the contact closed {} times under the low-frequency oscillation",
                    res.oscillation_closures));
  }
  const auto& s4 = Position(record, 4, where, "rate ramp");
  double tc = 0;
  std::size_t kc = 0;
  if (closed(s4.begin) || !FirstChange(t, s4.begin, s4.end, closed, tc, kc)) {
    throw ReductionError(where + ": segment '" + s4.label +
                         "': the contact must be open at the start of the ramp and close "
                         "during it; ramp higher or longer");
  }
  res.rate_to_close = {0.5 * (rate[kc - 1] + rate[kc]), 0.5 * std::fabs(rate[kc] - rate[kc - 1])};
  return res;
}

Figures RateSwitchTestResult::ToFigures() const {
  const double dpm = u::deg_per_min.si();
  return {
      {"prescribed_rate", prescribed_rate / dpm, "deg/min", std::nan(""), std::nullopt,
       "rate of the close/open steps"},
      {"t_close", time_to_close.value * 1e3, "ms", time_to_close.uncertainty * 1e3, std::nullopt,
       "time to close at the prescribed rate"},
      {"t_open", time_to_open.value * 1e3, "ms", time_to_open.uncertainty * 1e3, std::nullopt,
       "time to open after the rate returns to zero"},
      {"oscillation_closures", static_cast<double>(oscillation_closures), "1", std::nan(""),
       std::nullopt, "closings under low-frequency oscillation (0 passes)"},
      {"rate_to_close", rate_to_close.value / dpm, "deg/min", rate_to_close.uncertainty / dpm,
       std::nullopt, "table rate at closing on the ramp (includes the ramp lag)"},
  };
}

std::string RateSwitchTestResult::Report() const {
  std::string out = "rate-switch test\n" + FigureTable(ToFigures());
  return out + QualityFlagText(quality_flags);
}

}  // namespace gyrolab::reduction
