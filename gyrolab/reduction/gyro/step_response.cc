#include "gyrolab/reduction/gyro/step_response.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;

// First time after index `from` where y crosses `level` upward, linearly interpolated; and
// the slope there. Returns false when it never does.
bool Crossing(const std::vector<double>& t, const std::vector<double>& y, std::size_t from,
              double level, double& time, double& slope) {
  for (std::size_t k = std::max<std::size_t>(from, 1); k < y.size(); ++k) {
    if (y[k] >= level && y[k - 1] < level) {
      const double f = (level - y[k - 1]) / (y[k] - y[k - 1]);
      time = t[k - 1] + f * (t[k] - t[k - 1]);
      slope = (y[k] - y[k - 1]) / (t[k] - t[k - 1]);
      return true;
    }
  }
  return false;
}

}  // namespace

void StepResponseOptions::Validate() const {
  Require(!rate_channel.empty() && !output_channel.empty(), "step response channels",
          "must not be empty");
  Require(settling_band > 0 && settling_band < 0.5, "step response settling_band",
          "must be in (0, 0.5)");
  Require(final_fraction > 0 && final_fraction <= 0.5, "step response final_fraction",
          "must be in (0, 0.5]");
}

StepResponseResult ReduceStepResponse(const records::TestRecord& record,
                                      const StepResponseOptions& options) {
  options.Validate();
  record.Validate();
  const std::string where = record.source.empty() ? "record" : record.source;
  const auto& rate = record.Readout(options.rate_channel).values;
  const auto& v = record.Readout(options.output_channel).values;
  const auto& t = record.time_s;
  if (t.empty()) throw InputError(where + ": the step-response test needs sample times (time_s)");
  const std::size_t n = t.size();
  const double r0 = rate.front(), r1 = rate.back();
  if (!(std::fabs(r1 - r0) > 0)) {
    throw ReductionError(where +
                         ": the table rate does not step (first and last samples "
                         "equal); record from before the step to after it settles");
  }
  std::size_t k0 = 0;
  while (k0 < n && std::fabs(rate[k0] - r0) <= 0.5 * std::fabs(r1 - r0)) ++k0;
  if (k0 < 5) {
    throw ReductionError(where + ": fewer than 5 samples before the rate step at line/sample " +
                         std::to_string(k0) + "; record a baseline before the step");
  }
  StepResponseResult res;
  // The step happened between the last sample at the old rate and the first at the new one:
  // the midpoint, ± (sample period)/√12, which every time measured from it inherits.
  res.step_time_s = 0.5 * (t[k0 - 1] + t[k0]);
  res.rate_step = r1 - r0;
  double v0 = 0, var0 = 0;
  for (std::size_t k = 0; k < k0; ++k) v0 += v[k];
  v0 /= static_cast<double>(k0);
  for (std::size_t k = 0; k < k0; ++k) var0 += (v[k] - v0) * (v[k] - v0);
  res.baseline_noise = std::sqrt(var0 / static_cast<double>(k0 - 1));
  const std::size_t after = n - k0;
  const std::size_t final_count = std::max<std::size_t>(
      1, static_cast<std::size_t>(options.final_fraction * static_cast<double>(after)));
  double vinf = 0;
  for (std::size_t k = n - final_count; k < n; ++k) vinf += v[k];
  vinf /= static_cast<double>(final_count);
  const double dv = vinf - v0;
  res.sensitivity = {dv / res.rate_step, res.baseline_noise *
                                             std::sqrt(1.0 / static_cast<double>(k0) +
                                                       1.0 / static_cast<double>(final_count)) /
                                             std::fabs(res.rate_step)};
  std::vector<double> tt(after), y(after);
  for (std::size_t k = 0; k < after; ++k) {
    tt[k] = t[k0 + k] - res.step_time_s;
    y[k] = (v[k0 + k] - v0) / dv;
  }
  const double sy = res.baseline_noise / std::fabs(dv);
  const double dt = after > 1 ? tt[1] - tt[0] : 0.0;
  const double quantum = dt / std::sqrt(12.0);
  auto time_sigma = [&](double slope) {
    return std::hypot(std::sqrt(2.0) * quantum, slope != 0 ? sy / std::fabs(slope) : 0.0);
  };
  double t10 = 0, s10 = 0, t90 = 0, s90 = 0;
  if (!Crossing(tt, y, 0, 0.1, t10, s10) || !Crossing(tt, y, 0, 0.9, t90, s90)) {
    throw ReductionError(where +
                         ": the output never reaches 90 % of its final value after the "
                         "step; check the output channel and the record length");
  }
  res.response_time = {t90, time_sigma(s90)};
  res.rise_time = {t90 - t10, std::hypot(time_sigma(s90), time_sigma(s10))};
  // Peak: the highest sample, refined by the parabola through it and its neighbours.
  const auto it = std::max_element(y.begin(), y.end());
  const std::size_t kp = static_cast<std::size_t>(it - y.begin());
  double tp = tt[kp], yp = y[kp];
  if (kp > 0 && kp + 1 < after) {
    const double a = y[kp - 1], b = y[kp], c = y[kp + 1];
    const double den = a - 2 * b + c;
    if (den < 0) {
      const double off = 0.5 * (a - c) / den;
      tp = tt[kp] + off * dt;
      yp = b - 0.25 * (a - c) * off;
    }
  }
  const double mp = yp - 1.0;
  if (mp > std::max(3.0 * sy, 1e-9)) {
    res.overshoot = {mp, sy};
    res.peak_time = {tp, std::hypot(quantum, dt)};  // step instant; curvature: a sample
    const double l = std::log(mp);
    const double zeta = -l / std::sqrt(kPi * kPi + l * l);
    const double dzeta_dl = -kPi * kPi / std::pow(kPi * kPi + l * l, 1.5);
    res.damping_ratio = {zeta, std::fabs(dzeta_dl) * sy / mp};
    const double r = std::sqrt(1.0 - zeta * zeta);
    const double wn = kPi / (tp * r);
    // ∂ω_n/∂t_p = −ω_n/t_p, ∂ω_n/∂ζ = ω_n ζ/(1 − ζ²).
    res.natural_frequency = {wn, std::hypot(wn / tp * res.peak_time.uncertainty,
                                            wn * zeta / (r * r) * res.damping_ratio.uncertainty)};
  } else {
    res.overshoot = {0.0, sy};
  }
  // Half-cycles about y = 1 after the first crossing, counted when they leave the band.
  double excursion = 0;
  int sign = 0;
  for (std::size_t k = 0; k < after; ++k) {
    const double e = y[k] - 1.0;
    const int s = e > 0 ? 1 : -1;
    if (sign == 0) {
      if (s > 0) sign = 1, excursion = e;
      continue;
    }
    if (s != sign) {
      if (excursion > options.settling_band) ++res.overshoots;
      sign = s, excursion = 0;
    }
    excursion = std::max(excursion, std::fabs(e));
  }
  if (sign != 0 && excursion > options.settling_band) ++res.overshoots;
  std::size_t last_out = 0;
  bool out = false;
  for (std::size_t k = 0; k < after; ++k) {
    if (std::fabs(y[k] - 1.0) > options.settling_band) last_out = k, out = true;
  }
  if (out && last_out + 1 < after) {
    const double e0 = std::fabs(y[last_out] - 1.0), e1 = std::fabs(y[last_out + 1] - 1.0);
    const double f = (e0 - options.settling_band) / (e0 - e1);
    const double ts = tt[last_out] + f * dt;
    res.settling_time = {ts, time_sigma((e1 - e0) / dt)};
  } else if (out) {
    res.quality_flags.push_back(
        "the output has not settled within the band by the end of "
        "the record: record longer after the step");
  } else {
    res.settling_time = {0.0, quantum};
  }
  if (sy > options.settling_band / 3) {
    res.quality_flags.push_back(fmt::format(
        "output noise {:.3g} % of the step is not small against the ±{:.3g} % band: settling "
        "time and overshoot count are unreliable; use a larger step",
        100 * sy, 100 * options.settling_band));
  }
  return res;
}

Figures StepResponseResult::ToFigures() const {
  const double s_unit = (u::V / u::deg_per_s).si();
  auto ms = [](const Estimate& e) { return std::pair{e.value * 1e3, e.uncertainty * 1e3}; };
  Figures f;
  f.push_back({"S_step", sensitivity.value / s_unit, "V/(deg/s)", sensitivity.uncertainty / s_unit,
               std::nullopt, "output change per unit rate step"});
  auto [tr, trs] = ms(response_time);
  f.push_back({"t_90", tr, "ms", trs, std::nullopt, "response time to 90 % of the step"});
  auto [r, rs] = ms(rise_time);
  f.push_back({"t_rise", r, "ms", rs, std::nullopt, "rise time 10 % → 90 %"});
  f.push_back({"M_p", overshoot.value * 100, "%", overshoot.uncertainty * 100, std::nullopt,
               "peak overshoot"});
  f.push_back({"overshoots", static_cast<double>(overshoots), "1", std::nan(""), std::nullopt,
               "half-cycles beyond the settling band"});
  if (std::isfinite(settling_time.value)) {
    auto [s, ss] = ms(settling_time);
    f.push_back({"t_settle", s, "ms", ss, std::nullopt, "settling time into the band"});
  }
  if (std::isfinite(peak_time.value)) {
    auto [p, ps] = ms(peak_time);
    f.push_back({"t_peak", p, "ms", ps, std::nullopt, "time of the first peak"});
    f.push_back({"zeta", damping_ratio.value, "1", damping_ratio.uncertainty, std::nullopt,
                 "damping ratio from the overshoot"});
    f.push_back({"f_n", natural_frequency.value / (2 * kPi), "Hz",
                 natural_frequency.uncertainty / (2 * kPi), std::nullopt,
                 "natural frequency from the peak time"});
  }
  return f;
}

std::string StepResponseResult::Report() const {
  std::string out = fmt::format("step response to a rate step of {:.6g} deg/s at t = {:.6g} s\n",
                                (rate_step * u::rad_per_s).in(u::deg_per_s), step_time_s);
  out += FigureTable(ToFigures());
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction
