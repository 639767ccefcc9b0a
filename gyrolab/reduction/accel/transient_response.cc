#include "gyrolab/reduction/accel/transient_response.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/linear_systems.h"

namespace gyrolab::reduction::accel {
namespace {

// Half-cycle extrema smaller than this fraction of the applied input are not used for ζ, ω_n
// (nor are those within 3σ_y of the noise): a 0.1 % swing is below what a recorder resolves.
constexpr double kMinExtremum = 1e-3;

struct Run {
  std::size_t begin = 0, end = 0;  // [begin, end)
};

// Mean and sample standard deviation of v[r.begin, r.end).
std::pair<double, double> MeanStd(const std::vector<double>& v, std::size_t begin,
                                  std::size_t end) {
  const double n = static_cast<double>(end - begin);
  double mean = 0.0;
  for (std::size_t k = begin; k < end; ++k) mean += v[k];
  mean /= n;
  double ss = 0.0;
  for (std::size_t k = begin; k < end; ++k) ss += (v[k] - mean) * (v[k] - mean);
  return {mean, n > 1 ? std::sqrt(ss / (n - 1)) : 0.0};
}

// Standard uncertainty of the mean of v[begin, end) with standard deviation `sd`: sd/√n_eff,
// n_eff = n (1 − ρ)/(1 + ρ) for the lag-1 autocorrelation ρ (clamped to [0, 0.99]): a
// recorder sampling faster than the noise is correlated (held noise, the loop's band) and the
// samples are not independent.
double SigmaOfMean(const std::vector<double>& v, std::size_t begin, std::size_t end, double mean,
                   double sd) {
  const double n = static_cast<double>(end - begin);
  double c0 = 0.0, c1 = 0.0;
  for (std::size_t k = begin; k < end; ++k) {
    c0 += (v[k] - mean) * (v[k] - mean);
    if (k + 1 < end) c1 += (v[k] - mean) * (v[k + 1] - mean);
  }
  const double rho = c0 > 0 ? std::clamp(c1 / c0, 0.0, 0.99) : 0.0;
  return sd / std::sqrt(std::max(1.0, n * (1 - rho) / (1 + rho)));
}

// |ẏ| at time `at` from the samples bracketing it (0 when outside the record).
double SlopeAt(const std::vector<double>& t, const std::vector<double>& y, double at) {
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (t[k] >= at) return std::fabs((y[k] - y[k - 1]) / (t[k] - t[k - 1]));
  }
  return 0.0;
}

struct Extremum {
  double time, value;  // e = y − 1 at the half-cycle's peak
};

// Peaks of e = y − 1 over each half-cycle after the first crossing of y = 1, each refined by
// the parabola through the peak sample and its neighbours.
std::vector<Extremum> HalfCycleExtrema(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<Extremum> out;
  std::size_t k = 0;
  while (k < y.size() && y[k] < 1.0) ++k;
  while (k < y.size()) {
    const bool above = y[k] >= 1.0;
    std::size_t peak = k;
    std::size_t j = k;
    for (; j < y.size() && (y[j] >= 1.0) == above; ++j) {
      if (std::fabs(y[j] - 1.0) > std::fabs(y[peak] - 1.0)) peak = j;
    }
    // A half-cycle cut off by the end of the record has no peak of its own.
    if (j == y.size()) break;
    Extremum e{t[peak], y[peak] - 1.0};
    if (peak > 0 && peak + 1 < y.size()) {
      const double a = y[peak - 1], b = y[peak], c = y[peak + 1];
      const double den = a - 2 * b + c;
      if (den != 0.0) {
        const double off = std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
        e.time = t[peak] + off * (t[peak + 1] - t[peak - 1]) / 2.0;
        e.value = b - 0.25 * (a - c) * off - 1.0;
      }
    }
    out.push_back(e);
    k = j;
  }
  return out;
}

// ζ = δ/√(π² + δ²) for the half-cycle decrement δ, with σ_ζ from σ_δ.
Estimate DampingFromDecrement(double delta, double sigma_delta) {
  const double r = kPi * kPi + delta * delta;
  return {delta / std::sqrt(r), kPi * kPi / std::pow(r, 1.5) * sigma_delta};
}

TransientRepeat ReduceRepeat(const std::vector<double>& t, const std::vector<double>& out, Run base,
                             Run resp, const TransientResponseOptions& o,
                             const std::string& where) {
  TransientRepeat r;
  const std::size_t k0 = resp.begin;
  r.sample_period_s = t[k0] - t[k0 - 1];
  r.release_time_s = 0.5 * (t[k0 - 1] + t[k0]);
  const double q = r.sample_period_s / std::sqrt(12.0);
  if (base.end - base.begin < 2) {
    throw ReductionError(fmt::format(
        "{}: the release at t = {:.9g} s has {} baseline sample(s) before it; record at least 2 "
        "samples on the stop (or before the step)",
        where, r.release_time_s, base.end - base.begin));
  }
  const std::size_t m = resp.end - resp.begin;
  const std::size_t final_count =
      std::max<std::size_t>(2, static_cast<std::size_t>(o.final_fraction * static_cast<double>(m)));
  if (m < 2 * final_count) {
    throw ReductionError(fmt::format(
        "{}: the record is too short to settle after the release at t = {:.9g} s ({} samples); "
        "record longer after the release",
        where, r.release_time_s, m));
  }
  // Initial and final values: baseline mean; mean and noise of the final window.
  const auto [i0, s0] = MeanStd(out, base.begin, base.end);
  const auto [inf, sn] = MeanStd(out, resp.end - final_count, resp.end);
  r.noise = sn;
  r.initial_value = {i0, SigmaOfMean(out, base.begin, base.end, i0, s0)};
  r.final_value = {inf, SigmaOfMean(out, resp.end - final_count, resp.end, inf, sn)};
  const double step = inf - i0;
  // The final window itself must be steady: its two halves agree to within the band.
  const std::size_t mid = resp.end - final_count / 2;
  const double drift = std::fabs(MeanStd(out, resp.end - final_count, mid).first -
                                 MeanStd(out, mid, resp.end).first);
  if (drift > o.settling_band * std::fabs(step)) {
    throw ReductionError(fmt::format(
        "{}: the record is too short to settle: after the release at t = {:.9g} s the output "
        "still moves by {:.3g} across the last {:g} % of the record (the final value); record "
        "longer after the release",
        where, r.release_time_s, drift, 100 * o.final_fraction));
  }
  if (!(std::fabs(step) > 10.0 * std::max(sn, s0)) || step == 0.0) {
    throw ReductionError(fmt::format(
        "{}: the output '{}' does not step at the release at t = {:.9g} s (initial {:.6g}, "
        "final {:.6g}, noise {:.3g}); check the output channel",
        where, o.output_channel, r.release_time_s, i0, inf, sn));
  }
  // The response normalised to the applied input, times from t₀.
  TimeResponse y;
  for (std::size_t k = resp.begin; k < resp.end; ++k) {
    y.t_s.push_back(t[k] - r.release_time_s);
    y.y.push_back((out[k] - i0) / step);
  }
  const double sy = sn / std::fabs(step);
  const StepMetrics sm = AnalyseStep(y, 1.0, o.settling_band);
  if (!std::isfinite(sm.response_time_s)) {
    throw ReductionError(fmt::format(
        "{}: the output never reaches 63 % of the applied input after the release at t = {:.9g} "
        "s; check the output channel and record longer",
        where, r.release_time_s));
  }
  const double window_start = y.t_s[m - final_count];
  if (!std::isfinite(sm.settling_time_s) || sm.settling_time_s > window_start) {
    throw ReductionError(fmt::format(
        "{}: the record is too short to settle: after the release at t = {:.9g} s the output is "
        "outside ±{:g} % of the applied input later than {:.6g} s, where the last {:g} % of the "
        "record (the final value) begins; record longer after the release",
        where, r.release_time_s, 100 * o.settling_band, window_start, 100 * o.final_fraction));
  }
  auto time_sigma = [&](double at) {
    const double slope = SlopeAt(y.t_s, y.y, at);
    return std::hypot(q, slope > 0 ? sy / slope : 0.0);
  };
  r.response_time = {sm.response_time_s, time_sigma(sm.response_time_s)};
  r.settling_time = {sm.settling_time_s, time_sigma(sm.settling_time_s)};
  r.overshoot = {sm.overshoot_fraction, sy};
  r.overshoots = sm.overshoots;
  // Damping and natural frequency from the significant half-cycle extrema.
  std::vector<Extremum> ex = HalfCycleExtrema(y.t_s, y.y);
  std::size_t n_ex = 0;
  while (n_ex < ex.size() && std::fabs(ex[n_ex].value) > std::max(3.0 * sy, kMinExtremum)) ++n_ex;
  r.extrema = static_cast<int>(n_ex);
  if (n_ex >= 2) {
    const Extremum& a = ex.front();
    const Extremum& b = ex[n_ex - 1];
    const double half_cycles = static_cast<double>(n_ex - 1);
    const double delta = std::log(std::fabs(a.value / b.value)) / half_cycles;
    const double sd = sy * std::hypot(1.0 / a.value, 1.0 / b.value) / half_cycles;
    r.damping_ratio = DampingFromDecrement(delta, sd);
    const double half_period = (b.time - a.time) / half_cycles;
    const double zeta = r.damping_ratio.value;
    const double root = std::sqrt(1.0 - zeta * zeta);
    const double wn = kPi / (half_period * root);
    // ∂ω_n/∂(T_d/2) = −ω_n/(T_d/2), ∂ω_n/∂ζ = ω_n ζ/(1 − ζ²); each extremum time ± Δt/√12.
    const double s_half = std::sqrt(2.0) * q / half_cycles;
    r.natural_frequency = {wn, std::hypot(wn / half_period * s_half,
                                          wn * zeta / (root * root) * r.damping_ratio.uncertainty)};
  } else if (n_ex == 1 && sm.overshoot_fraction > 0) {
    const double mp = sm.overshoot_fraction;
    r.damping_ratio = DampingFromDecrement(-std::log(mp), sy / mp);
    const double zeta = r.damping_ratio.value;
    const double root = std::sqrt(1.0 - zeta * zeta);
    const double wn = kPi / (sm.peak_time_s * root);
    r.natural_frequency = {wn, std::hypot(wn / sm.peak_time_s * q,
                                          wn * zeta / (root * root) * r.damping_ratio.uncertainty)};
  }
  return r;
}

// Mean over repeats with σ² = q² + (σ̄² + s²)/n; `q` the sampling-interval part of one repeat's
// σ (0 for values), the rest of each repeat's σ is its noise part.
Estimate Combine(const std::vector<Estimate>& x, double q) {
  const double n = static_cast<double>(x.size());
  double mean = 0.0, noise2 = 0.0;
  for (const Estimate& e : x) {
    mean += e.value;
    const double u = std::isfinite(e.uncertainty) ? e.uncertainty : 0.0;
    noise2 += std::max(0.0, u * u - q * q);
  }
  mean /= n;
  double s2 = 0.0;
  for (const Estimate& e : x) s2 += (e.value - mean) * (e.value - mean);
  s2 = x.size() > 1 ? s2 / (n - 1) : 0.0;
  return {mean, std::sqrt(q * q + (noise2 / n + s2) / n)};
}

}  // namespace

void TransientResponseOptions::Validate() const {
  Require(!input_channel.empty() && !output_channel.empty(), "transient response channels",
          "must not be empty");
  Require(settling_band > 0 && settling_band < 0.5, "transient response settling_band",
          "must be in (0, 0.5), e.g. 0.05 for the handbook's 5 %");
  Require(final_fraction > 0 && final_fraction <= 0.5, "transient response final_fraction",
          "must be in (0, 0.5]");
}

TransientResponseResult ReduceTransientResponse(const records::TestRecord& record,
                                                const TransientResponseOptions& o) {
  o.Validate();
  record.Validate();
  const std::string where = record.source.empty() ? "record" : record.source;
  const auto& t = record.time_s;
  const auto& u = record.Readout(o.input_channel).values;
  const auto& out = record.Readout(o.output_channel).values;
  if (t.size() < 4) {
    throw InputError(where + ": the transient-response test needs sample times (time_s), at " +
                     "least 4 samples");
  }
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (!(t[k] > t[k - 1])) {
      throw InputError(fmt::format(
          "{}: time_s is not strictly increasing at sample {} (counting from 1: {:.9g} s after "
          "{:.9g} s); the samples must be in time order, one release after another",
          where, k + 1, t[k], t[k - 1]));
    }
  }
  // The two levels of the input and the stepped samples.
  const double a = u.front();
  double b = a;
  for (double v : u) {
    if (std::fabs(v - a) > std::fabs(b - a)) b = v;
  }
  const double half = 0.5 * std::fabs(b - a);
  if (!(half > 0.0)) {
    throw ReductionError(fmt::format(
        "{}: no release instant found: the input channel '{}' stays at {:.6g} throughout; "
        "record the restraint torque (or the applied input) across the release, or name that "
        "channel",
        where, o.input_channel, a));
  }
  auto stepped = [&](std::size_t k) { return std::fabs(u[k] - a) > half; };
  TransientResponseResult res;
  res.settling_band = o.settling_band;
  std::size_t k = 0;
  while (k < t.size()) {
    // A baseline run, then the stepped run that follows it.
    const std::size_t base_begin = k;
    while (k < t.size() && !stepped(k)) ++k;
    if (k == t.size()) break;
    const std::size_t resp_begin = k;
    while (k < t.size() && stepped(k)) ++k;
    res.repeats.push_back(
        ReduceRepeat(t, out, {base_begin, resp_begin}, {resp_begin, k}, o, where));
  }
  if (res.repeats.empty()) {
    throw ReductionError(fmt::format(
        "{}: no release instant found: the input channel '{}' starts stepped ({:.6g}) and never "
        "returns; record a baseline before each release",
        where, o.input_channel, a));
  }
  // Combine the repeats.
  const double dt = res.repeats.front().sample_period_s;
  const double q = dt / std::sqrt(12.0);
  auto collect = [&](Estimate TransientRepeat::*field) {
    std::vector<Estimate> v;
    for (const TransientRepeat& r : res.repeats) v.push_back(r.*field);
    return v;
  };
  res.initial_value = Combine(collect(&TransientRepeat::initial_value), 0.0);
  res.final_value = Combine(collect(&TransientRepeat::final_value), 0.0);
  res.applied_step = {res.final_value.value - res.initial_value.value,
                      std::hypot(res.final_value.uncertainty, res.initial_value.uncertainty)};
  res.response_time = Combine(collect(&TransientRepeat::response_time), q);
  res.settling_time = Combine(collect(&TransientRepeat::settling_time), q);
  res.overshoot = Combine(collect(&TransientRepeat::overshoot), 0.0);
  std::vector<int> counts;
  bool all_damping = true;
  int min_extrema = 1 << 30;
  for (const TransientRepeat& r : res.repeats) {
    counts.push_back(r.overshoots);
    all_damping = all_damping && std::isfinite(r.damping_ratio.value);
    min_extrema = std::min(min_extrema, r.extrema);
    if (std::fabs(r.sample_period_s - dt) > 1e-6 * dt) {
      res.quality_flags.push_back(
          "the sample period differs between releases: the sampling σ uses the first one's");
    }
  }
  std::sort(counts.begin(), counts.end());
  res.overshoots = counts[counts.size() / 2];
  if (counts.front() != counts.back()) {
    res.quality_flags.push_back(fmt::format(
        "the overshoot count differs between repeats ({} to {}): a swing is near the ±{:g} % "
        "band",
        counts.front(), counts.back(), 100 * o.settling_band));
  }
  if (all_damping) {
    res.damping_ratio = Combine(collect(&TransientRepeat::damping_ratio), 0.0);
    res.natural_frequency = Combine(collect(&TransientRepeat::natural_frequency), 0.0);
    res.damping_method = min_extrema >= 2 ? "log decrement" : "peak overshoot";
    if (min_extrema < 2) {
      res.quality_flags.push_back(
          "one extremum only: zeta from the peak overshoot and f_n from the peak time assume a "
          "linear second-order response from rest (not a release from the stops)");
    }
  } else {
    res.quality_flags.push_back(
        "no overshoot above the noise: zeta and f_n not determined (damping near or above "
        "critical)");
  }
  const double sy = res.repeats.front().noise / std::fabs(res.applied_step.value);
  if (sy > o.settling_band / 3) {
    res.quality_flags.push_back(fmt::format(
        "output noise {:.3g} % of the applied input is not small against the ±{:g} % band: "
        "settling time and overshoot count are unreliable",
        100 * sy, 100 * o.settling_band));
  }
  if (res.repeats.size() < 2) {
    res.quality_flags.push_back("one release only: no repeat scatter in the uncertainties");
  }
  return res;
}

Figures TransientResponseResult::ToFigures() const {
  auto scaled = [](const Estimate& e, double k) {
    return std::pair{e.value * k, e.uncertainty * k};
  };
  Figures f;
  auto add = [&](const char* name, const Estimate& e, double k, const char* unit,
                 const std::string& description) {
    const auto [v, s] = scaled(e, k);
    f.push_back({name, v, unit, s, std::nullopt, description});
  };
  add("I_initial", initial_value, 1e3, "mA", "feedback current before the release (on the stop)");
  add("I_final", final_value, 1e3, "mA", "feedback current after settling");
  add("I_step", applied_step, 1e3, "mA", "applied input: final minus initial current");
  add("t_63", response_time, 1e3, "ms", "response time to 63 % of the applied input");
  add("t_settle", settling_time, 1e3, "ms",
      fmt::format("settling time into ±{:g} % of the applied input", 100 * settling_band));
  add("M_p", overshoot, 100.0, "%", "peak overshoot");
  f.push_back(
      {"overshoots", static_cast<double>(overshoots), "1", std::nan(""), std::nullopt,
       fmt::format("overshoots beyond ±{:g} % (median of the repeats)", 100 * settling_band)});
  if (std::isfinite(damping_ratio.value)) {
    add("zeta", damping_ratio, 1.0, "1", "damping ratio from the " + damping_method);
    add("f_n", natural_frequency, 0.5 / kPi, "Hz", "natural frequency from the ringing period");
  }
  return f;
}

std::string TransientResponseResult::Report() const {
  std::string text = fmt::format(
      "transient response: {} release(s), applied input {:.6g} mA, first at t = {:.9g} s\n",
      repeats.size(), applied_step.value * 1e3,
      repeats.empty() ? 0.0 : repeats.front().release_time_s);
  text += FigureTable(ToFigures());
  text += QualityFlagText(quality_flags);
  return text;
}

}  // namespace gyrolab::reduction::accel
