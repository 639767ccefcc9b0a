#include "gyrolab/reduction/gyro/rate_table.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_rate.h"
#include "gyrolab/reduction/common/least_squares.h"
#include "gyrolab/reduction/common/segment_means.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;

double DegPerH(double rad_per_s) { return rad_per_s / u::deg_per_h.si(); }

struct SegmentMean {
  int position = 0;
  int series = 0;
  double table_rate = 0.0, input_rate = 0.0, current = 0.0;
};

std::string RecordName(const records::TestRecord& record) {
  return "record '" + (record.source.empty() ? std::string("(unnamed)") : record.source) + "'";
}

std::vector<SegmentMean> SegmentMeans(const records::TestRecord& record,
                                      const RateTableOptions& options) {
  const auto& current = record.Readout(options.current_channel).values;
  const auto& rate = record.Readout(options.rate_channel).values;
  const Eigen::Vector3d w_ie_n = earth::EarthRateNed(record.site.latitude_rad);
  std::vector<SegmentMean> means;
  for (const records::Segment& s : record.segments) {
    const int series = s.position / kRateTableSeriesStride;
    if (series < 1 || series > 4 || s.position % kRateTableSeriesStride == 0) {
      throw InputError(RecordName(record) + ": segment '" + s.label + "' has position " +
                       std::to_string(s.position) +
                       ", not a rate-table step code 1000·series + step (series 1 ladder, 2 "
                       "threshold, 3 resolution, 4 input limit; step >= 1), e.g. 1001");
    }
    if (s.end <= s.begin) {
      throw InputError(RecordName(record) + ": segment position " + std::to_string(s.position) +
                       " has no samples; record every rate step");
    }
    SegmentMean m;
    m.position = s.position;
    m.series = series;
    m.current = MeanOfSegment(current, s);
    m.table_rate = MeanOfSegment(rate, s);
    m.input_rate = m.table_rate + w_ie_n.dot(s.orientation.ia_n);
    means.push_back(m);
  }
  return means;
}

// Unweighted least squares I = A x; returns x, its covariance from s² = RSS/(N − p), and s.
struct LineFit {
  Eigen::VectorXd x;
  Eigen::MatrixXd covariance;
  double s = 0.0;
};
LineFit Fit(const Eigen::MatrixXd& A, const Eigen::VectorXd& y) {
  const LinearLeastSquaresFit fit =
      SolveLinearLeastSquares(A, y, LeastSquaresMethod::kQrWithNormalInverse);
  LineFit f;
  f.x = fit.x;
  const bool has_dof = fit.degrees_of_freedom > 0;
  f.s = has_dof ? std::sqrt(fit.ResidualVariance()) : kNaN;
  f.covariance = fit.Covariance(has_dof ? f.s * f.s : kNaN);
  return f;
}

std::vector<SegmentMean> OfSeries(const std::vector<SegmentMean>& all, RateTableSeries series) {
  std::vector<SegmentMean> out;
  for (const auto& m : all)
    if (m.series == static_cast<int>(series)) out.push_back(m);
  return out;
}

void FitLadder(const records::TestRecord& record, const std::vector<SegmentMean>& ladder,
               const RateTableOptions& options, RateTableResult& r) {
  const auto n = static_cast<Eigen::Index>(ladder.size());
  for (const auto& m : ladder) r.full_scale = std::max(r.full_scale, std::fabs(m.input_rate));
  // Distinct rates (to 0.1 % of full scale).
  std::vector<double> distinct;
  for (const auto& m : ladder) {
    if (std::none_of(distinct.begin(), distinct.end(),
                     [&](double v) { return std::fabs(v - m.table_rate) <= 1e-3 * r.full_scale; }))
      distinct.push_back(m.table_rate);
  }
  if (distinct.size() < 3) {
    throw InputError(RecordName(record) + ": the rate ladder (positions 1001-1999) has " +
                     std::to_string(distinct.size()) +
                     " distinct table rates; record at least 3 rates (e.g. 0, +FS, −FS)");
  }
  // Capture-range check against the line through the inner half of the ladder.
  {
    std::vector<const SegmentMean*> inner;
    for (const auto& m : ladder)
      if (std::fabs(m.input_rate) <= 0.5 * r.full_scale) inner.push_back(&m);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto* m : inner) {
      lo = std::min(lo, m->input_rate);
      hi = std::max(hi, m->input_rate);
    }
    if (inner.size() >= 2 && hi - lo > 1e-3 * r.full_scale) {
      Eigen::MatrixXd A(static_cast<Eigen::Index>(inner.size()), 2);
      Eigen::VectorXd y(A.rows());
      for (Eigen::Index k = 0; k < A.rows(); ++k) {
        A(k, 0) = 1.0;
        A(k, 1) = inner[static_cast<std::size_t>(k)]->input_rate;
        y(k) = inner[static_cast<std::size_t>(k)]->current;
      }
      const LineFit f = Fit(A, y);
      for (const auto& m : ladder) {
        const double deviation = (m.current - f.x(0) - f.x(1) * m.input_rate) / f.x(1);
        if (std::fabs(deviation) > options.capture_tolerance * std::fabs(m.input_rate) &&
            std::fabs(m.input_rate) > 0.5 * r.full_scale) {
          throw InputError(fmt::format(
              "{}: ladder step position {} (table rate {:.6g} deg/h): the output deviates "
              "{:.3g} % from the straight line through the inner rates (more than {:.3g} %): "
              "the table rate is outside the gyro's capture range; lower the ladder's top "
              "rate, or record this step in the input-limit series (positions 4001-4999)",
              RecordName(record), m.position, DegPerH(m.table_rate), 100 * deviation / m.input_rate,
              100 * options.capture_tolerance));
        }
      }
    }
  }
  // Best straight line.
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd y(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto& m = ladder[static_cast<std::size_t>(k)];
    A(k, 0) = 1.0;
    A(k, 1) = m.input_rate;
    y(k) = m.current;
  }
  const LineFit line = Fit(A, y);
  const double a = line.x(0), b = line.x(1);
  const double K = 1.0 / b;
  r.K = {K, std::sqrt(line.covariance(1, 1)) / (b * b)};
  // D = a/b: ∂D/∂a = 1/b, ∂D/∂b = −a/b².
  const Eigen::Vector2d jd(1.0 / b, -a / (b * b));
  r.drift = {a / b, std::sqrt(jd.dot(line.covariance * jd))};
  double worst = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto& m = ladder[static_cast<std::size_t>(k)];
    RateTablePoint p;
    p.position = m.position;
    p.table_rate = m.table_rate;
    p.input_rate = m.input_rate;
    p.current = m.current;
    p.fitted_current = a + b * m.input_rate;
    p.residual = K * (m.current - p.fitted_current);
    if (std::fabs(p.residual) >= worst) {
      worst = std::fabs(p.residual);
      r.nonlinearity_position = m.position;
    }
    r.ladder.push_back(p);
  }
  r.nonlinearity = {worst / r.full_scale, K * line.s / r.full_scale};

  // Asymmetry: separate slopes for positive and negative input rates.
  int pos = 0, neg = 0;
  for (const auto& m : ladder) (m.input_rate > 0 ? pos : neg) += (m.input_rate != 0 ? 1 : 0);
  if (pos >= 1 && neg >= 1 && n >= 4) {
    Eigen::MatrixXd B(n, 3);
    for (Eigen::Index k = 0; k < n; ++k) {
      const double w = ladder[static_cast<std::size_t>(k)].input_rate;
      B(k, 0) = 1.0;
      B(k, 1) = std::max(w, 0.0);
      B(k, 2) = std::min(w, 0.0);
    }
    const LineFit two = Fit(B, y);
    const double bp = two.x(1), bn = two.x(2);
    r.K_positive = {1.0 / bp, std::sqrt(two.covariance(1, 1)) / (bp * bp)};
    r.K_negative = {1.0 / bn, std::sqrt(two.covariance(2, 2)) / (bn * bn)};
    // asym = (1/b₊ − 1/b₋)/K: gradient (−1/b₊², +1/b₋²)/K.
    const Eigen::Vector2d g(-1.0 / (bp * bp) / K, 1.0 / (bn * bn) / K);
    const Eigen::Matrix2d c = two.covariance.bottomRightCorner<2, 2>();
    r.asymmetry = {(1.0 / bp - 1.0 / bn) / K, std::sqrt(g.dot(c * g))};
  } else {
    r.quality_flags.push_back(
        "asymmetry not determined: the ladder needs rates of both signs (CCW and CW)");
  }

  // Hysteresis: rates visited approached from below and from above.
  double hmax = -1.0;
  for (std::size_t i = 0; i < ladder.size(); ++i) {
    const double prev_i = i == 0 ? 0.0 : ladder[i - 1].table_rate;
    if (!(ladder[i].table_rate > prev_i)) continue;  // i approached from below
    for (std::size_t j = 0; j < ladder.size(); ++j) {
      const double prev_j = j == 0 ? 0.0 : ladder[j - 1].table_rate;
      if (j == i || !(ladder[j].table_rate < prev_j)) continue;  // j from above
      if (std::fabs(ladder[j].table_rate - ladder[i].table_rate) > 1e-3 * r.full_scale) continue;
      // Compare as residuals, so a small rate difference between the visits cancels.
      const double h = std::fabs(r.ladder[i].residual - r.ladder[j].residual);
      hmax = std::max(hmax, h);
    }
  }
  if (hmax >= 0) {
    r.hysteresis = {hmax / r.full_scale, std::sqrt(2.0) * K * line.s / r.full_scale};
  } else {
    r.quality_flags.push_back(
        "hysteresis not determined: no rate visited both with increasing and with decreasing "
        "rates; run the ladder up and back down");
  }
}

// Threshold or resolution from a step series.
std::optional<double> StepSeries(const records::TestRecord& record,
                                 const std::vector<SegmentMean>& series, const char* what,
                                 const RateTableOptions& options, double K,
                                 std::vector<RateTableStep>& steps, double& baseline) {
  if (series.empty()) return std::nullopt;
  if (series.size() < 3 || series.size() % 2 == 0) {
    throw InputError(RecordName(record) + ": the " + what + " series has " +
                     std::to_string(series.size()) +
                     " segments; it must alternate baseline, step, baseline, ..., baseline (an "
                     "odd number, at least 3)");
  }
  baseline = series.front().table_rate;
  double smallest_step = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < series.size(); k += 2)
    smallest_step = std::min(smallest_step, std::fabs(series[k].table_rate - baseline));
  // Baseline scatter → σ of one segment mean, from successive differences.
  double ss = 0.0;
  int nd = 0;
  for (std::size_t k = 0; k < series.size(); k += 2) {
    // Half the smallest step, plus 0.1 % of the baseline for the table's rate ripple.
    if (std::fabs(series[k].table_rate - baseline) >
        0.5 * smallest_step + 1e-3 * std::fabs(baseline)) {
      throw InputError(fmt::format(
          "{}: {} series position {}: baseline table rate {:.6g} deg/h differs from the "
          "first baseline {:.6g} deg/h by more than half the smallest step (+ 0.1 % of the "
          "baseline); return to the same baseline rate between steps",
          RecordName(record), what, series[k].position, DegPerH(series[k].table_rate),
          DegPerH(baseline)));
    }
    if (k >= 2) {
      const double d = series[k].current - series[k - 2].current;
      ss += d * d;
      ++nd;
    }
  }
  const double sigma_mean = nd > 0 ? std::sqrt(ss / (2.0 * nd)) : kNaN;
  for (std::size_t k = 1; k < series.size(); k += 2) {
    RateTableStep s;
    s.position = series[k].position;
    s.baseline_rate = baseline;
    s.step = series[k].table_rate - 0.5 * (series[k - 1].table_rate + series[k + 1].table_rate);
    s.output_change = series[k].current - 0.5 * (series[k - 1].current + series[k + 1].current);
    s.expected_change = s.step / K;
    s.ratio = s.output_change / s.expected_change;
    s.ratio_sigma = sigma_mean * std::sqrt(1.5) / std::fabs(s.expected_change);
    s.passed = s.ratio >= options.threshold_fraction;
    steps.push_back(s);
  }
  // Per sign: smallest |step| passing with every larger step of that sign.
  std::optional<double> worst;
  for (int sign : {+1, -1}) {
    std::vector<const RateTableStep*> side;
    for (const auto& s : steps)
      if (s.step * sign > 0) side.push_back(&s);
    if (side.empty()) continue;
    std::sort(side.begin(), side.end(), [](const RateTableStep* x, const RateTableStep* y) {
      return std::fabs(x->step) > std::fabs(y->step);
    });
    std::optional<double> smallest;
    for (const auto* s : side) {
      if (!s->passed) break;
      smallest = std::fabs(s->step);
    }
    if (!smallest) {
      // Even the largest step failed: the value is above the series.
      smallest = std::numeric_limits<double>::infinity();
    }
    worst = worst ? std::max(*worst, *smallest) : *smallest;
  }
  return worst;
}

}  // namespace

void RateTableOptions::Validate() const {
  Require(!current_channel.empty(), "rate-table reduction current_channel", "must be named");
  Require(!rate_channel.empty(), "rate-table reduction rate_channel", "must be named");
  Require(threshold_fraction > 0 && threshold_fraction < 1,
          "rate-table reduction threshold_fraction", "must be in (0, 1), IEEE: 0.5");
  Require(limit_tolerance > 0 && limit_tolerance < 1, "rate-table reduction limit_tolerance",
          "must be in (0, 1)");
  Require(capture_tolerance > 0 && capture_tolerance < 1, "rate-table reduction capture_tolerance",
          "must be in (0, 1)");
}

RateTableResult ReduceRateTableTest(const records::TestRecord& record,
                                    const RateTableOptions& options) {
  options.Validate();
  record.Validate();
  const std::vector<SegmentMean> means = SegmentMeans(record, options);
  RateTableResult r;
  const auto ladder = OfSeries(means, RateTableSeries::kLadder);
  if (ladder.empty()) {
    throw InputError(RecordName(record) +
                     ": no rate-ladder segments (positions 1001-1999); the scale factor, "
                     "non-linearity and every other rate-table figure need the ladder");
  }
  FitLadder(record, ladder, options, r);
  const double K = r.K.value;
  double threshold_baseline = 0.0;
  r.threshold = StepSeries(record, OfSeries(means, RateTableSeries::kThreshold), "threshold",
                           options, K, r.threshold_steps, threshold_baseline);
  double resolution_baseline = 0.0;
  r.resolution = StepSeries(record, OfSeries(means, RateTableSeries::kResolution), "resolution",
                            options, K, r.resolution_steps, resolution_baseline);
  r.resolution_baseline = resolution_baseline;
  if (r.threshold && std::isinf(*r.threshold))
    r.quality_flags.push_back("threshold above the largest threshold step: use larger steps");
  if (r.resolution && std::isinf(*r.resolution))
    r.quality_flags.push_back("resolution above the largest resolution step: use larger steps");

  // Input limits.
  const auto limit_series = OfSeries(means, RateTableSeries::kInputLimit);
  if (!limit_series.empty()) {
    const double a = r.ladder.front().fitted_current - r.ladder.front().input_rate / K;
    for (int sign : {+1, -1}) {
      std::vector<SegmentMean> side;
      for (const auto& m : limit_series)
        if (m.table_rate * sign > 0) side.push_back(m);
      if (side.empty()) continue;
      std::sort(side.begin(), side.end(), [](const SegmentMean& x, const SegmentMean& y) {
        return std::fabs(x.table_rate) < std::fabs(y.table_rate);
      });
      RateTableLimit limit;
      limit.sign = sign;
      for (const auto& m : side) {
        const double deviation = K * (m.current - a - m.input_rate / K);
        if (std::fabs(deviation) <= options.limit_tolerance * std::fabs(m.input_rate)) {
          limit.held = std::fabs(m.table_rate);
        } else {
          limit.first_failed = std::fabs(m.table_rate);
          break;
        }
      }
      if (!limit.first_failed) {
        r.quality_flags.push_back(
            fmt::format("input limit ({}) not reached: the loop held every step up to {:.6g} deg/h",
                        sign > 0 ? "CCW" : "CW", DegPerH(limit.held.value_or(0.0))));
      }
      r.limits.push_back(limit);
    }
  }
  if (std::fabs(r.nonlinearity.value) > 0.01)
    r.quality_flags.push_back(fmt::format("non-linearity {:.3g} % of full scale exceeds 1 %",
                                          100 * r.nonlinearity.value));
  return r;
}

Figures RateTableResult::ToFigures() const {
  const double k_unit = (u::deg_per_h / u::mA).si();
  const double dph = u::deg_per_h.si();
  Figures f;
  auto add = [&](std::string name, const Estimate& e, double unit, std::string unit_name,
                 std::string description) {
    if (std::isnan(e.value)) return;
    f.push_back({std::move(name), e.value / unit, std::move(unit_name), e.uncertainty / unit,
                 std::nullopt, std::move(description)});
  };
  add("K", K, k_unit, "deg/h/mA", "scale factor, best straight line through the ladder");
  add("D", drift, dph, "deg/h", "bias drift (intercept; earth rate along IA removed)");
  add("K_CCW", K_positive, k_unit, "deg/h/mA", "scale factor for positive (CCW) input rates");
  add("K_CW", K_negative, k_unit, "deg/h/mA", "scale factor for negative (CW) input rates");
  add("asymmetry", asymmetry, 1e-6, "ppm", "(K_CCW − K_CW)/K");
  add("nonlinearity", nonlinearity, 1e-6, "ppm FS",
      "max deviation from the best straight line / full scale");
  add("hysteresis", hysteresis, 1e-6, "ppm FS", "max |increasing − decreasing| / full scale");
  f.push_back({"full_scale", full_scale / dph, "deg/h", kNaN, std::nullopt,
               "largest ladder input rate |ω|"});
  if (threshold && std::isfinite(*threshold))
    f.push_back({"threshold", *threshold / dph, "deg/h", kNaN, std::nullopt,
                 "smallest step about zero rate giving >= 50 % of the expected output"});
  if (resolution && std::isfinite(*resolution))
    f.push_back({"resolution", *resolution / dph, "deg/h", kNaN, std::nullopt,
                 fmt::format("smallest step at {:.6g} deg/h giving >= 50 % of the expected output",
                             resolution_baseline / dph)});
  for (const auto& l : limits) {
    const std::string side = l.sign > 0 ? "CCW" : "CW";
    if (l.held)
      f.push_back({"input_limit_" + side, *l.held / dph, "deg/h", kNaN, std::nullopt,
                   "largest table rate the capture loop held (" + side + ")"});
  }
  return f;
}

std::string RateTableResult::Report() const {
  const double dph = u::deg_per_h.si();
  std::string out = "rate-table test\n" + FigureTable(ToFigures());
  out += "\nladder (best straight line):\n";
  out += fmt::format("  {:>8}  {:>14}  {:>14}  {:>12}  {:>12}  {:>10}\n", "position", "table deg/h",
                     "input deg/h", "current mA", "resid deg/h", "resid ppm");
  for (const auto& p : ladder) {
    out += fmt::format("  {:>8}  {:>14.6f}  {:>14.6f}  {:>12.6f}  {:>12.6f}  {:>10.2f}\n",
                       p.position, p.table_rate / dph, p.input_rate / dph, p.current * 1e3,
                       p.residual / dph, 1e6 * p.residual / full_scale);
  }
  auto steps = [&](const char* title, const std::vector<RateTableStep>& v) {
    if (v.empty()) return;
    out += fmt::format("\n{} steps:\n  {:>8}  {:>12}  {:>10}  {:>10}  {}\n", title, "position",
                       "step deg/h", "ratio", "± 1σ", "passed");
    for (const auto& s : v)
      out += fmt::format("  {:>8}  {:>12.6g}  {:>10.4f}  {:>10.3g}  {}\n", s.position, s.step / dph,
                         s.ratio, s.ratio_sigma, s.passed ? "yes" : "no");
  };
  steps("threshold", threshold_steps);
  steps("resolution", resolution_steps);
  for (const auto& l : limits) {
    out +=
        fmt::format("\ninput limit {}: held up to {} deg/h, first not held {} deg/h\n",
                    l.sign > 0 ? "CCW" : "CW", l.held ? fmt::format("{:.6g}", *l.held / dph) : "-",
                    l.first_failed ? fmt::format("{:.6g}", *l.first_failed / dph) : "-");
  }
  out += "\n" + QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction
