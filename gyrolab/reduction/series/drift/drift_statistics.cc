#include "gyrolab/reduction/series/drift/drift_statistics.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"

namespace gyrolab::reduction::drift {
namespace {

std::string FormatSeconds(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

}  // namespace

DriftStatistics DescribeDrift(std::span<const double> rate, double sample_period_s) {
  Require(sample_period_s > 0 && std::isfinite(sample_period_s), "drift sample period",
          "must be > 0 s");
  if (rate.empty()) throw InputError("drift record is empty: nothing to describe");
  DriftStatistics s;
  s.samples = rate.size();
  s.duration_s = static_cast<double>(rate.size()) * sample_period_s;
  // Two passes (mean, then squared deviations) with Neumaier-compensated sums: exact enough
  // for 1e9 samples of a drift riding on a large offset.
  double sum = 0.0, c = 0.0;
  s.minimum = rate[0];
  s.maximum = rate[0];
  for (std::size_t i = 0; i < rate.size(); ++i) {
    const double x = rate[i];
    if (!std::isfinite(x)) {
      throw InputError("drift sample " + std::to_string(i) + " is not finite (" +
                       std::to_string(x) + "); remove or repair it before describing the record");
    }
    const double t = sum + x;
    c += std::fabs(sum) >= std::fabs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
    s.minimum = std::min(s.minimum, x);
    s.maximum = std::max(s.maximum, x);
  }
  sum += c;
  const double n = static_cast<double>(rate.size());
  s.mean = sum / n;
  double ss = 0.0;
  for (double x : rate) ss += (x - s.mean) * (x - s.mean);
  s.sigma = rate.size() > 1 ? std::sqrt(ss / (n - 1.0)) : std::nan("");
  s.spread = s.maximum - s.minimum;
  s.integrated_drift = sum * sample_period_s;
  s.integrated_drift_rate = s.integrated_drift / s.duration_s;
  for (std::size_t k = 0; k < kSigmaMultiples.size(); ++k) {
    const double limit = kSigmaMultiples[k] * s.sigma;
    std::size_t inside = 0;
    for (double x : rate) inside += std::fabs(x - s.mean) <= limit ? 1 : 0;
    s.fraction_within[k] = rate.size() > 1 ? static_cast<double>(inside) / n : std::nan("");
  }
  return s;
}

std::size_t WindowSamples(double window_s, double sample_period_s) {
  Require(window_s > 0 && std::isfinite(window_s), "drift window", "must be > 0 s");
  const auto per_window = static_cast<std::size_t>(std::llround(window_s / sample_period_s));
  Require(per_window >= 2, "drift window", "must hold at least two samples");
  return per_window;
}

SampleRange IntervalSamples(double start_s, double end_s, double sample_period_s,
                            std::size_t samples) {
  Require(sample_period_s > 0 && std::isfinite(sample_period_s), "drift sample period",
          "must be > 0 s");
  const double duration_s = static_cast<double>(samples) * sample_period_s;
  const std::string what = "interval " + FormatSeconds(start_s) + ":" + FormatSeconds(end_s);
  if (!std::isfinite(start_s) || !std::isfinite(end_s) || !(end_s > start_s)) {
    throw InputError(what + ": END must be after START (seconds from the record start)");
  }
  if (start_s < 0 || end_s > duration_s + 0.5 * sample_period_s) {
    throw InputError(what + " s lies outside the record (0:" + FormatSeconds(duration_s) +
                     " s); give START:END within it");
  }
  const auto first = static_cast<std::size_t>(std::llround(start_s / sample_period_s));
  const auto end = std::min<std::size_t>(
      samples, static_cast<std::size_t>(std::llround(end_s / sample_period_s)));
  if (end <= first) {
    throw InputError(what + " s holds no sample at Δt = " + FormatSeconds(sample_period_s) +
                     " s; widen it");
  }
  return {first, end - first};
}

std::vector<DriftStatistics> DescribeWindows(std::span<const double> rate, double sample_period_s,
                                             double window_s) {
  const std::size_t per_window = WindowSamples(window_s, sample_period_s);
  std::vector<DriftStatistics> windows;
  for (std::size_t start = 0; start + per_window <= rate.size(); start += per_window) {
    windows.push_back(DescribeDrift(rate.subspan(start, per_window), sample_period_s));
  }
  return windows;
}

DriftStatisticsStream::DriftStatisticsStream(std::size_t samples, double sample_period_s,
                                             std::vector<std::size_t> window_samples,
                                             const std::vector<SampleRange>& intervals)
    : samples_(samples), sample_period_s_(sample_period_s) {
  Require(sample_period_s > 0 && std::isfinite(sample_period_s), "drift sample period",
          "must be > 0 s");
  if (samples == 0) throw InputError("drift record is empty: nothing to describe");
  window_samples.insert(window_samples.begin(), samples);
  for (const std::size_t length : window_samples) {
    Require(length >= 1, "drift window", "must hold at least one sample");
    sets_.push_back({0, length, std::vector<Moments>(samples / length)});
  }
  window_sets_ = sets_.size() - 1;
  for (const SampleRange& r : intervals) {
    Require(r.count >= 1 && r.first + r.count <= samples, "drift interval",
            "must hold samples of the record");
    sets_.push_back({r.first, r.count, std::vector<Moments>(1)});
  }
}

void DriftStatisticsStream::AddRange(Moments& m, std::span<const double> x, std::size_t first,
                                     bool check) const {
  switch (passes_done_) {
    case 0: {
      // DescribeDrift's first loop: Neumaier sum, minimum, maximum.
      if (m.n == 0) m.minimum = m.maximum = x[0];
      double sum = m.sum, c = m.compensation;
      for (std::size_t i = 0; i < x.size(); ++i) {
        const double v = x[i];
        if (check && !std::isfinite(v)) {
          throw InputError("drift sample " + std::to_string(first + i) + " is not finite (" +
                           std::to_string(v) +
                           "); remove or repair it before describing the record");
        }
        const double t = sum + v;
        c += std::fabs(sum) >= std::fabs(v) ? (sum - t) + v : (v - t) + sum;
        sum = t;
        m.minimum = std::min(m.minimum, v);
        m.maximum = std::max(m.maximum, v);
      }
      m.sum = sum;
      m.compensation = c;
      m.n += x.size();
      break;
    }
    case 1:
      for (double v : x) m.squares += (v - m.mean) * (v - m.mean);
      break;
    default:
      for (std::size_t k = 0; k < kSigmaMultiples.size(); ++k) {
        const double limit = kSigmaMultiples[k] * m.sigma;
        std::size_t inside = 0;
        for (double v : x) inside += std::fabs(v - m.mean) <= limit ? 1 : 0;
        m.inside[k] += inside;
      }
      break;
  }
}

void DriftStatisticsStream::Add(std::span<const double> chunk) {
  Require(passes_done_ < kPasses, "drift stream", "has had its three passes");
  Require(position_ + chunk.size() <= samples_, "drift stream chunk",
          "runs past the declared number of samples");
  for (std::size_t s = 0; s < sets_.size(); ++s) {
    WindowSet& set = sets_[s];
    // The chunk split at window boundaries; samples of a trailing partial window are dropped.
    std::size_t at = set.first > position_ ? std::min(chunk.size(), set.first - position_) : 0;
    while (at < chunk.size()) {
      const std::size_t index = position_ + at;
      const std::size_t w = (index - set.first) / set.length;
      if (w >= set.windows.size()) break;
      const std::size_t count =
          std::min(chunk.size() - at, set.first + (w + 1) * set.length - index);
      AddRange(set.windows[w], chunk.subspan(at, count), index, s == 0);
      at += count;
    }
  }
  position_ += chunk.size();
}

void DriftStatisticsStream::EndPass() {
  Require(position_ == samples_, "drift stream pass", "must see every sample of the record");
  for (WindowSet& set : sets_) {
    for (Moments& m : set.windows) {
      const double n = static_cast<double>(m.n);
      if (passes_done_ == 0) {
        m.sum += m.compensation;
        m.mean = m.sum / n;
      } else if (passes_done_ == 1) {
        m.sigma = m.n > 1 ? std::sqrt(m.squares / (n - 1.0)) : std::nan("");
      }
    }
  }
  position_ = 0;
  ++passes_done_;
}

DriftStatistics DriftStatisticsStream::Statistics(const Moments& m) const {
  DriftStatistics s;
  const double n = static_cast<double>(m.n);
  s.samples = m.n;
  s.duration_s = n * sample_period_s_;
  s.mean = m.mean;
  s.sigma = m.sigma;
  s.minimum = m.minimum;
  s.maximum = m.maximum;
  s.spread = m.maximum - m.minimum;
  s.integrated_drift = m.sum * sample_period_s_;
  s.integrated_drift_rate = s.integrated_drift / s.duration_s;
  for (std::size_t k = 0; k < kSigmaMultiples.size(); ++k) {
    s.fraction_within[k] = m.n > 1 ? static_cast<double>(m.inside[k]) / n : std::nan("");
  }
  return s;
}

DriftStatistics DriftStatisticsStream::Whole() const { return Statistics(sets_[0].windows[0]); }

std::vector<DriftStatistics> DriftStatisticsStream::Windows(std::size_t which) const {
  std::vector<DriftStatistics> out;
  Require(which < window_sets_, "drift stream window set", "does not exist");
  for (const Moments& m : sets_[which + 1].windows) out.push_back(Statistics(m));
  return out;
}

DriftStatistics DriftStatisticsStream::Interval(std::size_t which) const {
  Require(which + 1 + window_sets_ < sets_.size(), "drift stream interval", "does not exist");
  return Statistics(sets_[which + 1 + window_sets_].windows[0]);
}

DayToDay DescribeDayToDay(std::span<const double> run_means) {
  if (run_means.size() < 2) {
    throw InputError("day-to-day drift needs the means of at least two runs");
  }
  DayToDay d;
  d.runs = run_means.size();
  const DriftStatistics s = DescribeDrift(run_means, 1.0);
  d.sigma_of_means = s.sigma;
  d.total_spread = s.spread;
  for (std::size_t i = 1; i < run_means.size(); ++i) {
    d.max_successive_change =
        std::max(d.max_successive_change, std::fabs(run_means[i] - run_means[i - 1]));
  }
  return d;
}

double RootSumSquare(std::span<const double> sigmas) {
  double sum = 0.0;
  for (double s : sigmas) {
    Require(std::isfinite(s), "RSS error source", "must be finite");
    sum += s * s;
  }
  return std::sqrt(sum);
}

}  // namespace gyrolab::reduction::drift
