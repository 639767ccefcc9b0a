#include "gyrolab/reduction/gyro/drift_run.h"

#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/series/allan/deviations.h"
#include "gyrolab/reduction/series/allan/tau_grid.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;

std::string DriftRecordName(const records::TestRecord& r) {
  return r.source.empty() ? std::string("drift-run record") : r.source;
}

// Δt from the record's times; every step must match the first to 1e-6 relative.
double SamplePeriod(const records::TestRecord& r) {
  if (r.time_s.size() < 2) {
    throw InputError(DriftRecordName(r) + ": a drift run needs at least two samples with times");
  }
  const double dt = r.time_s[1] - r.time_s[0];
  if (!(dt > 0)) throw InputError(DriftRecordName(r) + ": sample times must increase");
  for (std::size_t k = 1; k + 1 < r.time_s.size(); ++k) {
    const double step = r.time_s[k + 1] - r.time_s[k];
    // Steps between runs (segments) may differ: the check is applied inside segments below.
    if (std::fabs(step - dt) > 1e-6 * dt) {
      bool boundary = false;
      for (const auto& s : r.segments) boundary = boundary || s.begin == k + 1;
      if (!boundary) {
        throw InputError(fmt::format(
            "{}: unequal sample spacing at sample {} (t = {} s): step {} s, expected {} s; "
            "a drift run needs uniformly spaced samples (resample or split the run)",
            DriftRecordName(r), k + 1, r.time_s[k], step, dt));
      }
    }
  }
  return dt;
}

// Means of consecutive blocks of `m` samples (a trailing partial block is dropped).
std::vector<double> BlockMeans(std::span<const double> x, std::size_t m) {
  std::vector<double> out;
  out.reserve(x.size() / m);
  for (std::size_t k = 0; k + m <= x.size(); k += m) {
    out.push_back(std::accumulate(x.begin() + static_cast<std::ptrdiff_t>(k),
                                  x.begin() + static_cast<std::ptrdiff_t>(k + m), 0.0) /
                  static_cast<double>(m));
  }
  return out;
}

Figure Rate(std::string name, double si, double u_si, std::string description) {
  return {std::move(name),          si / u::deg_per_h.si(), "deg/h",
          u_si / u::deg_per_h.si(), std::nullopt,           std::move(description)};
}

}  // namespace

void DriftRunOptions::Validate() const {
  Require(std::isfinite(rate_scale_factor) && rate_scale_factor > 0, "drift run rate_scale_factor",
          "must be > 0");
  Require(std::isfinite(reference_rate), "drift run reference_rate", "must be finite");
  Require(std::isfinite(averaging_s) && averaging_s > 0, "drift run averaging", "must be > 0 s");
  Require(short_term_window_s > 0 && long_term_window_s > 0, "drift run windows", "must be > 0 s");
}

DriftRunReduction ReduceDriftRun(const records::TestRecord& record, const DriftRunOptions& o) {
  o.Validate();
  record.Validate();
  const records::Channel& current = record.Readout("torquer_current");
  if (record.segments.empty()) {
    throw InputError(DriftRecordName(record) + ": no runs (segments) in the drift-run record");
  }
  DriftRunReduction out;
  const double dt = SamplePeriod(record);
  out.sample_period_s = dt;
  const auto m = static_cast<std::size_t>(std::llround(o.averaging_s / dt));
  if (m < 1)
    throw InputError(DriftRecordName(record) + ": averaging interval shorter than a sample");
  std::vector<double> means;
  for (const records::Segment& seg : record.segments) {
    std::vector<double> rate(seg.end - seg.begin);
    for (std::size_t k = seg.begin; k < seg.end; ++k) {
      rate[k - seg.begin] = o.rate_scale_factor * current.values[k] - o.reference_rate;
    }
    const std::vector<double> readings = BlockMeans(rate, m);
    if (readings.size() < 2) {
      throw InputError(fmt::format(
          "{}: run '{}' has {} samples, fewer than two readings of {} s; record longer runs or "
          "shorten the averaging interval",
          DriftRecordName(record), seg.label, rate.size(), o.averaging_s));
    }
    const double reading_period = static_cast<double>(m) * dt;
    DriftRun run;
    run.label = seg.label;
    run.readings = drift::DescribeDrift(readings, reading_period);
    if (run.readings.duration_s >= o.short_term_window_s)
      run.short_term = drift::DescribeWindows(readings, reading_period, o.short_term_window_s);
    if (run.readings.duration_s >= o.long_term_window_s)
      run.long_term = drift::DescribeWindows(readings, reading_period, o.long_term_window_s);
    means.push_back(run.readings.mean);
    if (o.fit_noise && out.runs.empty()) {
      const std::vector<double> phase = allan::PhaseFromFrequency(rate, dt);
      const auto factors =
          allan::AveragingFactors(allan::TauGrid::kOctave, allan::Statistic::kOadev, phase.size());
      noise::AllanVarianceCurve curve;
      for (const auto& p : allan::Oadev(phase, dt, factors)) {
        if (!(p.deviation > 0)) continue;
        curve.tau_s.push_back(p.tau_s);
        curve.avar.push_back(p.deviation * p.deviation);
      }
      curve.sample_count = rate.size();
      curve.sample_period_s = dt;
      noise::NoiseFitOptions fit;
      fit.terms = {noise::NoiseTerm::kAngleRandomWalk, noise::NoiseTerm::kGaussMarkov,
                   noise::NoiseTerm::kRateRandomWalk};
      out.noise = noise::FitNoiseModel(curve, fit);
      out.has_noise_fit = true;
      for (const auto& flag : out.noise.quality_flags) out.notes.push_back("noise fit: " + flag);
    }
    out.runs.push_back(std::move(run));
  }
  const drift::DriftStatistics& first = out.runs.front().readings;
  const double n = static_cast<double>(first.samples);
  Figures& f = out.figures;
  f.push_back(Rate("drift_mean", first.mean, first.sigma / std::sqrt(n),
                   "run 1: mean drift rate of the readings (u: σ/√n, independent readings)"));
  Figure sigma = Rate("drift_sigma", first.sigma, first.sigma / std::sqrt(2 * (n - 1)),
                      "run 1: σ of the readings, eq 63");
  f.push_back(sigma);
  f.push_back(Rate("drift_spread", first.spread, std::nan(""), "run 1: max − min of the readings"));
  f.push_back(Rate("integrated_drift_rate", first.integrated_drift_rate, first.sigma / std::sqrt(n),
                   "run 1: integrated drift / interval"));
  f.push_back({"within_1sigma", 100 * first.fraction_within[1], "%", std::nan(""), std::nullopt,
               "run 1: readings within ±1σ (Gaussian 68.3 %)"});
  auto mean_sigma = [](const std::vector<drift::DriftStatistics>& w) {
    double s = 0;
    for (const auto& x : w) s += x.sigma;
    return s / static_cast<double>(w.size());
  };
  const DriftRun& r1 = out.runs.front();
  if (!r1.short_term.empty()) {
    const double ns = static_cast<double>(r1.short_term.front().samples);
    const double s = mean_sigma(r1.short_term);
    f.push_back(Rate("short_term_sigma", s,
                     s / std::sqrt(2 * (ns - 1) * static_cast<double>(r1.short_term.size())),
                     "run 1: mean σ of the readings in 1-h windows"));
  }
  if (!r1.long_term.empty()) {
    const double nl = static_cast<double>(r1.long_term.front().samples);
    const double s = mean_sigma(r1.long_term);
    f.push_back(Rate("long_term_sigma", s,
                     s / std::sqrt(2 * (nl - 1) * static_cast<double>(r1.long_term.size())),
                     "run 1: σ of the readings in 8-h windows"));
  }
  if (out.runs.size() >= 2) {
    out.day_to_day = drift::DescribeDayToDay(means);
    const double k = static_cast<double>(out.runs.size());
    f.push_back(Rate("day_to_day_sigma", out.day_to_day.sigma_of_means,
                     out.day_to_day.sigma_of_means / std::sqrt(2 * (k - 1)),
                     "σ of the run means over cold restarts"));
    f.push_back(Rate("day_to_day_max_change", out.day_to_day.max_successive_change, std::nan(""),
                     "largest change of the mean between successive runs"));
  }
  if (out.has_noise_fit) {
    for (const Figure& nf : out.noise.ToFigures(true)) f.push_back(nf);
  }
  return out;
}

}  // namespace gyrolab::reduction
