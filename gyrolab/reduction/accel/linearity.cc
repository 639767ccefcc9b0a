#include "gyrolab/reduction/accel/linearity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Core>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/accel/model_fit.h"
#include "gyrolab/reduction/common/least_squares.h"
#include "gyrolab/reduction/common/segment_means.h"

namespace gyrolab::reduction::accel {
namespace {

// Two dial angles closer than this (modulo 2π) are the same angle.
constexpr double kSameAngle = 1e-6;

double Ug(double mps2) { return mps2 / units::ug.si(); }
double Arcsec(double rad) { return (rad * units::rad).in(units::arcsec); }

bool SameAngle(double a, double b) {
  const double d = std::fabs(WrapAngle(a) - WrapAngle(b));
  return std::min(d, 2 * kPi - d) < kSameAngle;
}

// δ = Σ w_j I_j / S as an Estimate (m/s² per g_local).
Estimate Combination(const std::vector<double>& w, const std::vector<TiltPoint>& p, double S,
                     double g) {
  double value = 0.0, variance = 0.0;
  for (std::size_t j = 0; j < p.size(); ++j) {
    value += w[j] * p[j].current_A;
    const double s = std::isfinite(p[j].uncertainty_A) ? p[j].uncertainty_A : 0.0;
    variance += w[j] * w[j] * s * s;
  }
  return {value / S * g, std::sqrt(variance) / std::fabs(S) * g};
}

}  // namespace

double WrapAngle(double angle_rad) {
  double a = std::fmod(angle_rad, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  if (a >= 2 * kPi - kSameAngle) a = 0.0;
  return a;
}

namespace {

// The reduction with the currents' own σ (independent positions).
LinearityResult ReduceIndependent(const std::vector<TiltPoint>& points, double gravity_mps2) {
  Require(std::isfinite(gravity_mps2) && gravity_mps2 > 9 && gravity_mps2 < 10,
          "linearity reduction gravity", "must be the local g in m/s² (9 to 10)");
  const std::size_t n = points.size();
  for (std::size_t a = 0; a < n; ++a) {
    Require(std::isfinite(points[a].angle_rad) && std::isfinite(points[a].current_A),
            fmt::format("tilt point {} ({})", a + 1, points[a].label),
            "angle and current must be finite");
    for (std::size_t b = a + 1; b < n; ++b) {
      if (SameAngle(points[a].angle_rad, points[b].angle_rad)) {
        throw InputError(fmt::format(
            "tilt points {} ({}) and {} ({}) are both at dial angle {:.6g} deg: each angle "
            "must be measured once (average repeated readings into one position)",
            a + 1, points[a].label, b + 1, points[b].label,
            units::DegreesFromRadians(points[a].angle_rad)));
      }
    }
  }
  // The four cardinal points.
  std::array<int, 4> cardinal{-1, -1, -1, -1};
  std::string missing;
  for (int c = 0; c < 4; ++c) {
    for (std::size_t k = 0; k < n; ++k)
      if (SameAngle(points[k].angle_rad, c * kPi / 2))
        cardinal[static_cast<std::size_t>(c)] = static_cast<int>(k);
    if (cardinal[static_cast<std::size_t>(c)] < 0) missing += fmt::format(" {}", 90 * c);
  }
  if (!missing.empty()) {
    throw InputError(fmt::format(
        "linearity tilt test: the cardinal dial angle(s){} deg are missing; the test needs "
        "0, 90, 180 and 270 deg plus intermediate angles in each quadrant",
        missing));
  }
  const auto idx = [&](int c) {
    return static_cast<std::size_t>(cardinal[static_cast<std::size_t>(c)]);
  };
  const double g = gravity_mps2;
  const double I90 = points[idx(1)].current_A, I270 = points[idx(3)].current_A;
  const double S = (I90 - I270) / 2;  // A per local g
  if (!(std::fabs(S) > 0)) {
    throw ReductionError("linearity tilt test: I_90 = I_270, the scale factor is zero");
  }
  LinearityResult r;
  r.gravity_mps2 = g;
  const auto weights = [&](std::initializer_list<std::pair<int, double>> terms) {
    std::vector<double> w(n, 0.0);
    for (auto [c, v] : terms) w[idx(c)] += v;
    return w;
  };
  const auto sig = [&](int c) {
    const double s = points[idx(c)].uncertainty_A;
    return std::isfinite(s) ? s : 0.0;
  };
  r.S = {S / g, std::hypot(sig(1), sig(3)) / 2 / g};
  r.B1 = Combination(weights({{0, 0.5}, {2, 0.5}}), points, S, g);
  r.B2 = Combination(weights({{1, 0.5}, {3, 0.5}}), points, S, g);
  r.bias_discrepancy =
      Combination(weights({{0, 0.5}, {2, 0.5}, {1, -0.5}, {3, -0.5}}), points, S, g);
  r.axis_error = Combination(weights({{0, 0.5}, {2, -0.5}}), points, S, 1.0);

  // Best straight line through all points: I = a' + b' sin α (unweighted).
  Eigen::MatrixXd X(static_cast<Eigen::Index>(n), 2);
  Eigen::VectorXd y(static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    X(static_cast<Eigen::Index>(k), 0) = 1.0;
    X(static_cast<Eigen::Index>(k), 1) = std::sin(points[k].angle_rad);
    y[static_cast<Eigen::Index>(k)] = points[k].current_A;
  }
  const Eigen::VectorXd line = SolveLeastSquaresByQr(X, y);

  double best_a = -1, best_b = -1;
  for (std::size_t k = 0; k < n; ++k) {
    const double al = points[k].angle_rad, s = std::sin(al), c = std::cos(al);
    LinearityPoint lp;
    lp.angle_rad = al;
    lp.current_A = points[k].current_A;
    lp.label = points[k].label;
    lp.percent_of_g = 100.0 * (std::fabs(lp.current_A) - std::fabs(S * s)) / S;
    // δ_A: I − B1 − S sin α − S γ cos α; B1 + Sγ cos α = I0 (1 + c)/2 + I180 (1 − c)/2.
    std::vector<double> wa =
        weights({{0, -(1 + c) / 2}, {2, -(1 - c) / 2}, {1, -s / 2}, {3, s / 2}});
    wa[k] += 1.0;
    lp.form_a = Combination(wa, points, S, g);
    // δ_B: I − (I0 + I90 + I180 + I270)/4 − S sin α.
    std::vector<double> wb =
        weights({{0, -0.25}, {2, -0.25}, {1, -0.25 - s / 2}, {3, -0.25 + s / 2}});
    wb[k] += 1.0;
    lp.form_b = Combination(wb, points, S, g);
    lp.best_line_residual = (lp.current_A - line[0] - line[1] * s) / S * g;
    if (best_a < 0 || std::fabs(lp.form_a.value) > std::fabs(r.max_form_a.value)) {
      r.max_form_a = lp.form_a;
      r.max_form_a_angle = al;
      best_a = 1;
    }
    if (best_b < 0 || std::fabs(lp.form_b.value) > std::fabs(r.max_form_b.value)) {
      r.max_form_b = lp.form_b;
      r.max_form_b_angle = al;
      best_b = 1;
    }
    r.max_best_line = std::max(r.max_best_line, std::fabs(lp.best_line_residual));
    r.points.push_back(lp);
  }

  // Quadrant coverage: at least one point strictly inside each quadrant.
  for (int q = 0; q < 4; ++q) {
    const bool covered = std::any_of(points.begin(), points.end(), [&](const TiltPoint& p) {
      const double a = WrapAngle(p.angle_rad);
      return a > q * kPi / 2 + kSameAngle && a < (q + 1) * kPi / 2 - kSameAngle;
    });
    if (!covered) {
      r.quality_flags.push_back(
          fmt::format("no tilt point inside quadrant {}-{} deg: the linearity there is not tested",
                      90 * q, 90 * (q + 1)));
    }
  }

  // Harmonic fit (two-cycle error, K2, K3): 5 harmonics from 6 points, 7 from 8.
  if (n >= 6) {
    const bool third = n >= 8;
    const Eigen::Index p = third ? 7 : 5;
    Eigen::MatrixXd H(static_cast<Eigen::Index>(n), p);
    Eigen::VectorXd sigma(static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) {
      const double al = points[k].angle_rad;
      const auto row = static_cast<Eigen::Index>(k);
      H(row, 0) = 1.0;
      H(row, 1) = std::sin(al);
      H(row, 2) = std::cos(al);
      H(row, 3) = std::sin(2 * al);
      H(row, 4) = std::cos(2 * al);
      if (third) {
        H(row, 5) = std::sin(3 * al);
        H(row, 6) = std::cos(3 * al);
      }
      sigma[row] = points[k].uncertainty_A;
    }
    const std::vector<std::string> names{"bias",         "sin(alpha)",   "cos(alpha)",
                                         "sin(2 alpha)", "cos(2 alpha)", "sin(3 alpha)",
                                         "cos(3 alpha)"};
    try {
      const LinearFit fit =
          FitLinear(H, y, sigma, names, "linearity harmonic fit",
                    "spread the tilt angles over all four quadrants (e.g. every 30 deg)");
      const Eigen::VectorXd& c = fit.parameters;
      const Eigen::MatrixXd& C = fit.covariance;
      // ratio c_j / c_1 (·scale) with first-order covariance.
      const auto ratio = [&](int j, double scale) {
        const double v = c[j] / c[1];
        const double dj = 1.0 / c[1], d1 = -c[j] / (c[1] * c[1]);
        const double var = dj * dj * C(j, j) + d1 * d1 * C(1, 1) + 2 * dj * d1 * C(j, 1);
        return Estimate{v * scale, std::sqrt(std::max(var, 0.0)) * std::fabs(scale)};
      };
      r.two_cycle = ratio(3, g);                   // E2 = c2/c1 g, m/s²
      r.hang_off_at_1g = ratio(3, 2.0);            // θ_h = 2 c2/c1, rad
      r.K2 = ratio(4, -2.0 / g);                   // K2 = −2 d2/(c1 g)
      if (third) r.K3 = ratio(5, -4.0 / (g * g));  // K3 = −4 c3/(c1 g²)
      if (fit.unweighted) {
        r.quality_flags.push_back(
            "points without current uncertainties: harmonic-fit uncertainties from the "
            "residual scatter");
      }
    } catch (const ReductionError& e) {
      r.quality_flags.push_back(std::string("two-cycle error not determined: ") + e.what());
    }
  } else {
    r.quality_flags.push_back(
        "fewer than 6 tilt points: two-cycle (hang-off) error not determined");
  }
  return r;
}

void Widen(Estimate& e, double shift) { e.uncertainty = std::hypot(e.uncertainty, shift); }

void Widen(std::optional<Estimate>& e, const std::optional<Estimate>& shifted) {
  if (e && shifted) Widen(*e, shifted->value - e->value);
}

}  // namespace

LinearityResult ReduceLinearity(const std::vector<TiltPoint>& points, double gravity_mps2,
                                const std::vector<std::vector<double>>& current_modes_A) {
  LinearityResult r = ReduceIndependent(points, gravity_mps2);
  // Correlated current errors: every figure re-evaluated on the shifted currents.
  for (const std::vector<double>& mode : current_modes_A) {
    Require(mode.size() == points.size(), "linearity current mode",
            fmt::format("must have one current change per point ({})", points.size()));
    std::vector<TiltPoint> shifted = points;
    for (std::size_t k = 0; k < points.size(); ++k) shifted[k].current_A += mode[k];
    const LinearityResult m = ReduceIndependent(shifted, gravity_mps2);
    Widen(r.S, m.S.value - r.S.value);
    Widen(r.B1, m.B1.value - r.B1.value);
    Widen(r.B2, m.B2.value - r.B2.value);
    Widen(r.bias_discrepancy, m.bias_discrepancy.value - r.bias_discrepancy.value);
    Widen(r.axis_error, m.axis_error.value - r.axis_error.value);
    for (std::size_t k = 0; k < points.size(); ++k) {
      Widen(r.points[k].form_a, m.points[k].form_a.value - r.points[k].form_a.value);
      Widen(r.points[k].form_b, m.points[k].form_b.value - r.points[k].form_b.value);
    }
    Widen(r.two_cycle, m.two_cycle);
    Widen(r.hang_off_at_1g, m.hang_off_at_1g);
    Widen(r.K2, m.K2);
    Widen(r.K3, m.K3);
  }
  // The largest δ keeps its point (the one of the unshifted currents), with that point's σ.
  for (const LinearityPoint& p : r.points) {
    if (p.angle_rad == r.max_form_a_angle) r.max_form_a = p.form_a;
    if (p.angle_rad == r.max_form_b_angle) r.max_form_b = p.form_b;
  }
  return r;
}

std::vector<TiltPoint> TiltPointsFromRecord(const records::TestRecord& record,
                                            const TiltRecordOptions& options) {
  Require(options.batches >= 2, "tilt record batches", "must be >= 2");
  Require(options.current_limit_A >= 0 && std::isfinite(options.current_limit_A),
          fmt::format("tilt record current limit {:g} A", options.current_limit_A),
          "must be >= 0 A (0: no saturation check)");
  record.Validate();
  const std::string src = record.source.empty() ? "tilt record" : record.source;
  const auto channel = [&](const std::string& name, const char* column) -> const records::Channel& {
    for (const records::Channel& c : record.readouts)
      if (c.quantity == name) return c;
    throw InputError(
        fmt::format("{}: no readout channel '{}': add the column {}", src, name, column));
  };
  const records::Channel& current = channel(options.current_channel, "current_mA");
  const records::Channel& angle = channel(options.angle_channel, "readout_head_angle_deg");
  if (record.segments.empty()) {
    throw InputError(src + ": no segments: give each dial angle its own position number");
  }
  std::vector<TiltPoint> points;
  std::vector<std::string> flags;
  double span_lo = 1e300, span_hi = -1e300;
  for (const records::Segment& s : record.segments) {
    const std::string where = fmt::format("{}: position {} ({})", src, s.position, s.label);
    if (s.end <= s.begin) throw InputError(where + ": segment has no samples");
    double lo = angle.values[s.begin], hi = lo, sum = 0.0;
    for (std::size_t i = s.begin; i < s.end; ++i) {
      lo = std::min(lo, angle.values[i]);
      hi = std::max(hi, angle.values[i]);
      sum += angle.values[i];
    }
    if (hi - lo > kSameAngle) {
      throw InputError(fmt::format(
          "{}: the dial angle changes within the segment ({:.6g} to {:.6g} deg): give each "
          "dial angle its own position number",
          where, units::DegreesFromRadians(lo), units::DegreesFromRadians(hi)));
    }
    const double a = sum / static_cast<double>(s.end - s.begin);
    span_lo = std::min(span_lo, a);
    span_hi = std::max(span_hi, a);
    for (const TiltPoint& prev : points) {
      if (SameAngle(prev.angle_rad, a)) {
        throw InputError(
            fmt::format("{}: dial angle {:.6g} deg duplicates {}: each angle must be measured once",
                        where, units::DegreesFromRadians(a), prev.label));
      }
    }
    for (std::size_t i = s.begin; i < s.end && options.current_limit_A > 0; ++i) {
      if (std::fabs(current.values[i]) >= options.current_limit_A) {
        throw InputError(fmt::format(
            "{}: force-coil current {:g} mA at sample {} is at the saturation limit {:g} mA "
            "(capture lost); repeat that position, or exclude the saturated samples",
            where, (current.values[i] * units::A).in(units::mA), i,
            (options.current_limit_A * units::A).in(units::mA)));
      }
    }
    const PositionMean m = MeanCurrentOfSegment(current.values, s, options.batches, flags);
    TiltPoint p;
    p.angle_rad = a;
    p.current_A = m.mean_current_A;
    p.uncertainty_A = std::isfinite(m.uncertainty_A) ? m.uncertainty_A : 0.0;
    p.label = fmt::format("position {} ({:.6g} deg)", s.position, units::DegreesFromRadians(a));
    points.push_back(p);
  }
  if (points.size() >= 4 && span_hi - span_lo < units::RadiansFromDegrees(10.0)) {
    throw InputError(fmt::format(
        "{}: the dial angles span only {:.4g} deg although the column declares degrees: are "
        "they radians? write them in degrees in readout_head_angle_deg",
        src, units::DegreesFromRadians(span_hi - span_lo)));
  }
  return points;
}

Figures LinearityResult::ToFigures() const {
  const double mA_per_g = units::g0.si() / units::mA.si();
  Figures f;
  f.push_back({"S", S.value * mA_per_g, "mA/g", S.uncertainty * mA_per_g, std::nullopt,
               "scale factor (I_90 - I_270)/2"});
  f.push_back({"B1", Ug(B1.value), "ug", Ug(B1.uncertainty), std::nullopt, "zero-g bias"});
  f.push_back({"B2", Ug(B2.value), "ug", Ug(B2.uncertainty), std::nullopt, "one-g bias"});
  f.push_back({"BD", Ug(bias_discrepancy.value), "ug", Ug(bias_discrepancy.uncertainty),
               std::nullopt, "bias discrepancy B1 - B2"});
  f.push_back({"gamma", Arcsec(axis_error.value), "arcsec", Arcsec(axis_error.uncertainty),
               std::nullopt, "axis error"});
  f.push_back({"linearity_form_a", Ug(max_form_a.value), "ug", Ug(max_form_a.uncertainty),
               std::nullopt,
               fmt::format("largest error corrected for B1 and axis error (at {:.6g} deg)",
                           units::DegreesFromRadians(max_form_a_angle))});
  f.push_back({"linearity_form_b", Ug(max_form_b.value), "ug", Ug(max_form_b.uncertainty),
               std::nullopt,
               fmt::format("largest error from the line through 0 and +-1 g (at {:.6g} deg)",
                           units::DegreesFromRadians(max_form_b_angle))});
  f.push_back({"linearity_best_line", Ug(max_best_line), "ug", kNaN, std::nullopt,
               "largest deviation from the best straight line through all points"});
  if (two_cycle) {
    f.push_back({"two_cycle_error", Ug(two_cycle->value), "ug", Ug(two_cycle->uncertainty),
                 std::nullopt, "two-cycle (hang-off) error, amplitude of sin 2 alpha"});
  }
  if (hang_off_at_1g) {
    f.push_back({"hang_off_angle", Arcsec(hang_off_at_1g->value), "arcsec/g",
                 Arcsec(hang_off_at_1g->uncertainty), std::nullopt,
                 "pendulum hang-off angle at one g"});
  }
  const double g = units::g0.si(), ug = units::ug.si();
  if (K2) {
    f.push_back({"K2", K2->value * g * g / ug, "ug/g^2", K2->uncertainty * g * g / ug, std::nullopt,
                 "second-order non-linearity from the cos 2 alpha harmonic"});
  }
  if (K3) {
    f.push_back({"K3", K3->value * g * g * g / ug, "ug/g^3", K3->uncertainty * g * g * g / ug,
                 std::nullopt, "third-order non-linearity from the sin 3 alpha harmonic"});
  }
  return f;
}

std::string LinearityResult::Report() const {
  std::string out = "accelerometer linearity (multi-point tilt test, handbook pp. 60-61)\n";
  out += FigureTable(ToFigures());
  out += fmt::format("  {:>10}  {:>12}  {:>9}  {:>12}  {:>12}  {:>12}\n", "angle_deg", "I_mA",
                     "sigma_%", "form_a_ug", "form_b_ug", "line_ug");
  for (const LinearityPoint& p : points) {
    out += fmt::format("  {:>10.6g}  {:>12.7g}  {:>9.4g}  {:>12.4g}  {:>12.4g}  {:>12.4g}\n",
                       units::DegreesFromRadians(p.angle_rad), p.current_A / units::mA.si(),
                       p.percent_of_g, Ug(p.form_a.value), Ug(p.form_b.value),
                       Ug(p.best_line_residual));
  }
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction::accel
