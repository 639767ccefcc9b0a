// Bias, scale-factor and zero stability, temperature coefficients (bias_stability.h).
#include "gyrolab/reduction/accel/bias_stability.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;

void Add(Figures& figures, std::string name, double value, double sigma, std::string unit,
         std::string description) {
  Figure f;
  f.name = std::move(name);
  f.value = value;
  f.uncertainty = sigma;
  f.unit = std::move(unit);
  f.description = std::move(description);
  figures.push_back(std::move(f));
}
double ToUg(double mps2) { return (mps2 * u::m_per_s2).in(u::ug); }
double ToArcsec(double rad) { return (rad * u::rad).in(u::arcsec); }
double ToPpm(double ratio) { return u::Dimensionless::FromSi(ratio).in(u::ppm); }

}  // namespace

Spread SpreadOf(const std::vector<double>& values, const std::string& what) {
  if (values.size() < 2) {
    throw ReductionError(what + ": " + std::to_string(values.size()) +
                         " value(s); a stability needs at least 2 tests");
  }
  Spread s;
  s.n = values.size();
  const double n = static_cast<double>(s.n);
  double mean = 0;
  for (double v : values) mean += v;
  mean /= n;
  double ss = 0;
  for (double v : values) ss += (v - mean) * (v - mean);
  const double sd = std::sqrt(ss / (n - 1.0));
  s.mean = {mean, sd / std::sqrt(n)};
  s.std = {sd, sd / std::sqrt(2.0 * (n - 1.0))};
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

DayToDayStability ReduceDayToDay(const std::vector<TiltSession>& sessions) {
  std::vector<double> b, sf, v;
  for (const TiltSession& s : sessions) {
    b.push_back(s.tilt.bias_zero_g.value);
    sf.push_back(s.tilt.scale_factor.value);
    v.push_back(s.tilt.zero_uncertainty.value);
  }
  DayToDayStability r;
  r.bias = SpreadOf(b, "day-to-day bias stability");
  const Spread raw_sf = SpreadOf(sf, "day-to-day scale-factor stability");
  r.scale_factor_mean = raw_sf.mean.value;
  for (double& x : sf) x = x / r.scale_factor_mean - 1.0;
  r.scale_factor = SpreadOf(sf, "day-to-day scale-factor stability");
  r.zero = SpreadOf(v, "day-to-day zero stability");
  for (double x : v) r.zero_uncertainty_rad = std::max(r.zero_uncertainty_rad, std::fabs(x));
  if (sessions.size() < 5) {
    r.quality_flags.push_back(
        fmt::format("{} sessions: the stabilities' own uncertainty is ±{:.0f} %", sessions.size(),
                    100.0 / std::sqrt(2.0 * static_cast<double>(sessions.size() - 1))));
  }
  return r;
}

Figures DayToDayStability::ToFigures() const {
  Figures f;
  Add(f, "B1_mean", (bias.mean.value * u::m_per_s2).in(u::g0),
      (bias.mean.uncertainty * u::m_per_s2).in(u::g0), "g", "mean zero-g bias over the sessions");
  Add(f, "B1_stability", ToUg(bias.std.value), ToUg(bias.std.uncertainty), "ug",
      "day-to-day bias stability (1σ of B1 over cold starts)");
  Add(f, "B1_spread", ToUg(bias.max - bias.min), std::nan(""), "ug", "max − min of B1");
  Add(f, "S_mean", (scale_factor_mean * u::A / u::m_per_s2).in(u::mA_per_g),
      (scale_factor.mean.uncertainty * scale_factor_mean * u::A / u::m_per_s2).in(u::mA_per_g),
      "mA/g", "mean scale factor over the sessions");
  Add(f, "S_stability", ToPpm(scale_factor.std.value), ToPpm(scale_factor.std.uncertainty), "ppm",
      "day-to-day scale-factor stability (1σ)");
  Add(f, "S_spread", ToPpm(scale_factor.max - scale_factor.min), std::nan(""), "ppm",
      "max − min of S");
  Add(f, "V_stability", ToArcsec(zero.std.value), ToArcsec(zero.std.uncertainty), "arcsec",
      "day-to-day zero stability (1σ of V = I0/S)");
  Add(f, "V_spread", ToArcsec(zero.max - zero.min), std::nan(""), "arcsec", "max − min of V");
  Add(f, "zero_uncertainty_mrad", (zero_uncertainty_rad * u::rad).in(u::mrad), std::nan(""), "mrad",
      "zero uncertainty: max |V| over the sessions (p. 58)");
  Add(f, "zero_uncertainty_arcsec", ToArcsec(zero_uncertainty_rad), std::nan(""), "arcsec",
      "zero uncertainty: max |V| over the sessions (p. 58)");
  return f;
}

ContinuousZeroStability ReduceContinuousZero(const records::TestRecord& record, double scale_factor,
                                             const DialRecordOptions& options) {
  options.Validate();
  Require(scale_factor > 0 && std::isfinite(scale_factor),
          fmt::format("continuous zero stability: scale factor {:g} A/(m/s²)", scale_factor),
          "must be > 0 (the four-point test's S)");
  record.Validate();
  const auto& current = record.Readout(options.current_channel).values;
  if (record.segments.size() < 2) {
    throw InputError((record.source.empty() ? std::string("record") : record.source) + ": " +
                     std::to_string(record.segments.size()) +
                     " segment(s); a continuous zero-stability run needs a segment before and "
                     "after each step disturbance (at least 2)");
  }
  ContinuousZeroStability r;
  std::vector<std::string> flags;
  std::vector<double> v;
  const double s_per_g = scale_factor * record.site.LocalGravity();
  for (const records::Segment& seg : record.segments) {
    r.segments.push_back(MeanCurrentOfSegment(current, seg, options.batches, flags));
    v.push_back(std::asin(std::clamp(r.segments.back().mean_current_A / s_per_g, -1.0, 1.0)));
  }
  r.zero = SpreadOf(v, "continuous zero stability");
  return r;
}

Figures ContinuousZeroStability::ToFigures() const {
  Figures f;
  Add(f, "V_cont_mean", ToArcsec(zero.mean.value), ToArcsec(zero.mean.uncertainty), "arcsec",
      "mean zero over the continuous run");
  Add(f, "V_cont_stability", ToArcsec(zero.std.value), ToArcsec(zero.std.uncertainty), "arcsec",
      "continuous zero stability (1σ over the stretches between step disturbances)");
  Add(f, "V_cont_spread", ToArcsec(zero.max - zero.min), std::nan(""), "arcsec",
      "max − min of the zero over the continuous run");
  return f;
}

LineFit FitLine(const std::vector<double>& x, const std::vector<double>& y,
                const std::vector<double>& uy, const std::string& what) {
  GYROLAB_ASSERT(x.size() == y.size() && x.size() == uy.size());
  const std::size_t n = x.size();
  if (n < 2) throw ReductionError(what + ": a straight line needs at least 2 points");
  bool weighted = true;
  for (double s : uy) weighted = weighted && s > 0 && std::isfinite(s);
  Eigen::VectorXd w(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    w(static_cast<Eigen::Index>(k)) = weighted ? 1.0 / (uy[k] * uy[k]) : 1.0;
  }
  double x0 = 0;
  for (std::size_t k = 0; k < n; ++k) x0 += w(static_cast<Eigen::Index>(k)) * x[k];
  x0 /= w.sum();
  double sxx = 0, sy = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double wk = w(static_cast<Eigen::Index>(k)), dx = x[k] - x0;
    sxx += wk * dx * dx;
    sy += wk * y[k];
    sxy += wk * dx * y[k];
  }
  if (!(sxx > 0))
    throw ReductionError(what + ": all points at the same temperature (slope undetermined)");
  LineFit fit;
  fit.n = n;
  fit.x0 = x0;
  fit.intercept.value = sy / w.sum();
  fit.slope.value = sxy / sxx;
  double chi2 = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = y[k] - fit.intercept.value - fit.slope.value * (x[k] - x0);
    chi2 += w(static_cast<Eigen::Index>(k)) * r * r;
  }
  const double dof = static_cast<double>(n) - 2.0;
  // Unweighted: σ² from the residuals (NaN for 2 points); weighted: Birge-scaled.
  double scale2 = 1.0;
  if (!weighted) {
    scale2 = dof > 0 ? chi2 / dof : std::nan("");
  } else if (dof > 0) {
    scale2 = std::max(1.0, chi2 / dof);
    fit.birge_ratio = std::sqrt(chi2 / dof);
  }
  fit.intercept.uncertainty = std::sqrt(scale2 / w.sum());
  fit.slope.uncertainty = std::sqrt(scale2 / sxx);
  return fit;
}

TemperatureCoefficients ReduceTemperatureCoefficients(const std::vector<TiltSession>& sessions) {
  std::vector<double> t, b, ub, s, us;
  double s_mean = 0;
  for (const TiltSession& x : sessions) {
    if (!std::isfinite(x.temperature_K)) {
      throw ReductionError("temperature coefficients: session '" + x.label +
                           "' has no soak temperature; give each session its temperature");
    }
    s_mean += x.tilt.scale_factor.value;
  }
  if (sessions.empty()) throw ReductionError("temperature coefficients: no sessions");
  s_mean /= static_cast<double>(sessions.size());
  for (const TiltSession& x : sessions) {
    t.push_back(x.temperature_K);
    b.push_back(x.tilt.bias_zero_g.value);
    ub.push_back(x.tilt.bias_zero_g.uncertainty);
    s.push_back(x.tilt.scale_factor.value / s_mean - 1.0);
    us.push_back(x.tilt.scale_factor.uncertainty / s_mean);
  }
  TemperatureCoefficients r;
  r.scale_factor_mean = s_mean;
  r.bias = FitLine(t, b, ub, "bias temperature coefficient");
  r.scale_factor = FitLine(t, s, us, "scale-factor temperature coefficient");
  return r;
}

Figures TemperatureCoefficients::ToFigures() const {
  Figures f;
  const auto ug_per_K = u::ug / u::K;
  Add(f, "B1_tc", (bias.slope.value * u::m_per_s2 / u::K).in(ug_per_K),
      (bias.slope.uncertainty * u::m_per_s2 / u::K).in(ug_per_K), "ug/K",
      "bias temperature coefficient (handbook limit 1e-5 g/°F = 18 µg/K)");
  Add(f, "S_tc", (u::Dimensionless::FromSi(scale_factor.slope.value) / u::K).in(u::ppm / u::K),
      (u::Dimensionless::FromSi(scale_factor.slope.uncertainty) / u::K).in(u::ppm / u::K), "ppm/K",
      "scale-factor temperature coefficient");
  Add(f, "B1_at_T0", (bias.intercept.value * u::m_per_s2).in(u::g0),
      (bias.intercept.uncertainty * u::m_per_s2).in(u::g0), "g",
      "zero-g bias at the mean soak temperature T0");
  Add(f, "T0", bias.x0, std::nan(""), "K", "weighted mean soak temperature");
  return f;
}

}  // namespace gyrolab::reduction
