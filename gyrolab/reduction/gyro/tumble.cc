#include "gyrolab/reduction/gyro/tumble.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/reduction/common/least_squares.h"
#include "gyrolab/reduction/common/segment_means.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;
constexpr double kChi2TwoDof3Sigma = 11.83;  // P(χ²₂ > 11.83) = 0.27 %, as 3σ

double Wrap(double angle) { return angle - kTwoPi * std::round(angle / kTwoPi); }
double Sinc(double x) { return std::fabs(x) < 1e-8 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

// Coefficients [a0, a1, b1, ..., aN, bN] of one revolution with their covariance.
struct RevolutionFit {
  Eigen::VectorXd c;
  Eigen::MatrixXd cov;
  int direction = 0;  // +1 increasing angle, −1 decreasing, 0 steps
};

int Parameters(int harmonics) { return 2 * harmonics + 1; }

// Row of the design matrix for angle θ; `width` > 0 averages over [θ − width/2, θ + width/2].
void Row(double theta, double width, int harmonics, Eigen::MatrixXd& X, Eigen::Index j) {
  X(j, 0) = 1.0;
  for (int k = 1; k <= harmonics; ++k) {
    const double f = Sinc(k * width / 2.0);
    X(j, 2 * k - 1) = f * std::cos(k * theta);
    X(j, 2 * k) = f * std::sin(k * theta);
  }
}

std::string PositionWhere(const records::TestRecord& record, const records::Segment& segment) {
  return (record.source.empty() ? std::string("record") : record.source) + ": segment '" +
         segment.label + "' (position " + std::to_string(segment.position) + ")";
}

// Unwrapped table angles of one segment, continuing from the segment's first sample.
std::vector<double> Unwrapped(const std::vector<double>& angle, const records::Segment& s) {
  std::vector<double> out;
  out.reserve(s.end - s.begin);
  for (std::size_t j = s.begin; j < s.end; ++j) {
    out.push_back(out.empty() ? angle[j] : out.back() + Wrap(angle[j] - angle[j - 1]));
  }
  return out;
}

RevolutionFit FitRevolution(const records::TestRecord& record, const records::Segment& segment,
                            const std::vector<double>& y, const std::vector<double>& theta,
                            int harmonics, const TumbleOptions& options,
                            std::vector<std::string>& flags) {
  const auto n = static_cast<Eigen::Index>(theta.size());
  const int p = Parameters(harmonics);
  if (n < 2 * p) {
    throw InputError(
        fmt::format("{} has {} samples; a harmonic fit to order {} needs at least {} "
                    "per revolution: sample faster or fit fewer harmonics",
                    PositionWhere(record, segment), n, harmonics, 2 * p));
  }
  Eigen::MatrixXd X(n, p);
  Eigen::VectorXd Y(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto js = static_cast<std::size_t>(j);
    const double step = j > 0 ? theta[js] - theta[js - 1] : theta[1] - theta[0];
    const double mid = options.integrating_readout ? theta[js] - step / 2.0 : theta[js];
    Row(mid, options.integrating_readout ? step : 0.0, harmonics, X, j);
    Y(j) = y[segment.begin + js];
  }
  const LinearLeastSquaresFit ls =
      SolveLinearLeastSquares(X, Y, LeastSquaresMethod::kNormalEquationsLdlt);
  RevolutionFit fit;
  fit.c = ls.x;
  // Long-run residual variance from batch means: with B batches of m_k samples, the m_k b_k²
  // have expectation σ²_eff each, less the p degrees of freedom the fit took (the regressors
  // are nearly constant over a batch): σ²_eff = Σ m_k b_k² / (B − p). For noise correlated
  // over less than a batch, σ²_eff is its long-run variance (2π × the PSD at low frequency).
  const Eigen::VectorXd& residual = ls.residuals;
  const Eigen::Index B = std::min<Eigen::Index>(options.batches, n / 2);
  if (B < p + 3) {
    throw InputError(
        fmt::format("{} has {} samples: too few for {} batches against a fit of {} "
                    "coefficients; sample faster, fit fewer harmonics or use more "
                    "batches (at least {})",
                    PositionWhere(record, segment), n, B, p, p + 3));
  }
  double sum = 0.0;
  Eigen::Index start = 0;
  for (Eigen::Index k = 0; k < B; ++k) {
    const Eigen::Index size = n / B + (k < n % B ? 1 : 0);
    const double mean = residual.segment(start, size).mean();
    sum += static_cast<double>(size) * mean * mean;
    start += size;
  }
  const double var = sum / static_cast<double>(B - p);
  (void)flags;
  fit.cov = ls.Covariance(var);
  fit.direction = theta.back() > theta.front() ? 1 : -1;
  return fit;
}

// Mean of independent fits with the propagated covariance.
RevolutionFit Average(const std::vector<const RevolutionFit*>& fits) {
  RevolutionFit out;
  out.c = Eigen::VectorXd::Zero(fits.front()->c.size());
  out.cov = Eigen::MatrixXd::Zero(out.c.size(), out.c.size());
  for (const RevolutionFit* f : fits) {
    out.c += f->c;
    out.cov += f->cov;
  }
  const double count = static_cast<double>(fits.size());
  out.c /= count;
  out.cov /= count * count;
  out.direction = fits.front()->direction;
  return out;
}

Estimate Est(double value, double variance) { return {value, std::sqrt(variance)}; }

}  // namespace

std::string TumbleProcedureName(TumbleConfiguration configuration) {
  return configuration == TumbleConfiguration::kPolar ? "tumble-polar" : "tumble-equatorial";
}

std::optional<TumbleConfiguration> TumbleConfigurationOf(const std::string& procedure) {
  if (procedure == "tumble-polar") return TumbleConfiguration::kPolar;
  if (procedure == "tumble-equatorial") return TumbleConfiguration::kEquatorial;
  return std::nullopt;
}

void TumbleOptions::Validate() const {
  Require(std::isfinite(scale_factor) && scale_factor > 0, "tumble scale_factor",
          "must be > 0 (the nominal torquer scale factor, e.g. 0.6 deg/h/mA)");
  Require(harmonics >= 2 && harmonics <= 12, "tumble harmonics", "must be 2-12");
  Require(batches >= 2, "tumble batches", "must be >= 2");
  Require(!current_channel.empty() && !angle_channel.empty(), "tumble channels",
          "need a current and a table angle channel");
  if (known_mass_unbalance) {
    Require(known_mass_unbalance->allFinite() && known_mass_unbalance_sigma.allFinite() &&
                (known_mass_unbalance_sigma.array() >= 0).all(),
            "tumble known_mass_unbalance", "must be finite, with uncertainties >= 0");
  }
}

TumbleResult ReduceTumbleTest(const records::TestRecord& record, const TumbleOptions& options) {
  options.Validate();
  record.Validate();
  const std::string source = record.source.empty() ? std::string("record") : record.source;
  TumbleResult result;
  const auto configuration =
      options.configuration ? options.configuration : TumbleConfigurationOf(record.procedure);
  if (!configuration) {
    throw InputError(source + ": the record's procedure '" + record.procedure +
                     "' does not say the table axis; write '# procedure = tumble-polar' or "
                     "'# procedure = tumble-equatorial' in the file, or pass --axis");
  }
  result.configuration = *configuration;
  const std::vector<double>& current = record.Readout(options.current_channel).values;
  const std::vector<double>& angle = record.Readout(options.angle_channel).values;
  if (record.segments.empty()) {
    throw InputError(source +
                     ": no segments; number the revolutions (or steps) 1, 2, ... in the "
                     "position column");
  }
  std::vector<double> y(current.size());
  for (std::size_t j = 0; j < y.size(); ++j) {
    if (!std::isfinite(current[j]) || !std::isfinite(angle[j])) {
      throw InputError(
          fmt::format("{}: sample {} has a non-finite current or table angle; remove "
                      "or replace it",
                      source, j));
    }
    y[j] = options.scale_factor * current[j];
  }

  // Segments: positions 1, 2, ... in order; all revolutions or all steps.
  std::vector<std::vector<double>> thetas;
  int stationary = 0;
  for (std::size_t i = 0; i < record.segments.size(); ++i) {
    const records::Segment& s = record.segments[i];
    if (s.position != static_cast<int>(i) + 1) {
      throw InputError(fmt::format(
          "{}: segment {} ('{}') has position {} where {} is expected: revolution (or step) {} "
          "is missing or out of order; number the revolutions or steps 1, 2, ... as recorded",
          source, i + 1, s.label, s.position, i + 1, i + 1));
    }
    if (s.end <= s.begin) throw InputError(PositionWhere(record, s) + " has no samples");
    thetas.push_back(Unwrapped(angle, s));
    const auto [lo, hi] = std::minmax_element(thetas.back().begin(), thetas.back().end());
    if (*hi - *lo < u::RadiansFromDegrees(0.5)) ++stationary;
  }
  const int segments = static_cast<int>(record.segments.size());
  if (stationary != 0 && stationary != segments) {
    throw InputError(source + ": " + std::to_string(stationary) + " of " +
                     std::to_string(segments) +
                     " segments hold the table still and the others turn it; a tumble record "
                     "is either all steps or all whole revolutions");
  }
  result.stepped = stationary == segments;
  int harmonics = options.harmonics;
  std::vector<RevolutionFit> fits;

  if (!result.stepped) {
    for (std::size_t i = 0; i < record.segments.size(); ++i) {
      const records::Segment& s = record.segments[i];
      const std::vector<double>& t = thetas[i];
      const double span = t.back() - t.front();
      const double spacing = t.size() > 1 ? span / static_cast<double>(t.size() - 1) : 0.0;
      for (std::size_t j = 1; j < t.size(); ++j) {
        if ((t[j] - t[j - 1]) * span <= 0) {
          throw InputError(
              fmt::format("{}: the table angle reverses or stops at sample {}; a "
                          "revolution turns one way: split the record there",
                          PositionWhere(record, s), s.begin + j));
        }
      }
      const double coverage = std::fabs(span + spacing);
      const double tolerance = 0.5 * std::fabs(spacing) + u::RadiansFromDegrees(0.1);
      if (std::fabs(coverage - kTwoPi) > tolerance) {
        throw InputError(fmt::format(
            "{} covers {:.2f}° of table angle; a revolution segment must cover 360° (± {:.2f}°): "
            "record whole revolutions, one segment per revolution",
            PositionWhere(record, s), units::DegreesFromRadians(coverage),
            units::DegreesFromRadians(tolerance)));
      }
      fits.push_back(FitRevolution(record, s, y, t, harmonics, options, result.quality_flags));
      (fits.back().direction > 0 ? result.revolutions_positive : result.revolutions_negative)++;
    }
  } else {
    // One point per step: mean rate, its batch-means uncertainty, the mean angle.
    std::vector<double> step_angle, step_y, step_u;
    for (std::size_t i = 0; i < record.segments.size(); ++i) {
      const PositionMean m =
          MeanCurrentOfSegment(current, record.segments[i], options.batches, result.quality_flags);
      double sum = 0.0;
      for (double t : thetas[i]) sum += t;
      step_angle.push_back(sum / static_cast<double>(thetas[i].size()));
      step_y.push_back(options.scale_factor * m.mean_current_A);
      step_u.push_back(options.scale_factor * m.uncertainty_A);
    }
    // Step size from the median step between consecutive segments.
    std::vector<double> d;
    for (std::size_t i = 1; i < step_angle.size(); ++i) {
      const double step = std::fabs(Wrap(step_angle[i] - step_angle[i - 1]));
      if (step > 1e-6) d.push_back(step);
    }
    if (d.empty()) {
      throw InputError(source +
                       ": every step is at the same table angle; step the table by "
                       "equal angles over whole revolutions");
    }
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    const double delta = d[d.size() / 2];
    const int n = static_cast<int>(std::lround(kTwoPi / delta));
    if (n < 3 || std::fabs(n * delta - kTwoPi) > 0.02 * delta) {
      throw InputError(
          fmt::format("{}: the typical step of {:.4f}° does not divide 360°; use "
                      "equal steps of 360°/n",
                      source, units::DegreesFromRadians(delta)));
    }
    if (segments % n != 0) {
      throw InputError(
          fmt::format("{}: {} steps of {:.4f}° are not whole revolutions of {} "
                      "steps; record whole revolutions",
                      source, segments, units::DegreesFromRadians(delta), n));
    }
    result.steps_per_revolution = n;
    if (Parameters(harmonics) > n) {
      harmonics = (n - 1) / 2;
      result.quality_flags.push_back(
          fmt::format("{} steps per revolution resolve harmonics up to {} only (asked for {})", n,
                      harmonics, options.harmonics));
      if (harmonics < 2) {
        throw InputError(
            fmt::format("{}: {} steps per revolution cannot resolve the second "
                        "harmonic; use at least 5 equal steps",
                        source, n));
      }
    }
    const int p = Parameters(harmonics);
    for (int r = 0; r < segments / n; ++r) {
      std::vector<double> phase;
      for (int k = 0; k < n; ++k) {
        phase.push_back(std::fmod(
            std::fmod(step_angle[static_cast<std::size_t>(r * n + k)], kTwoPi) + kTwoPi, kTwoPi));
      }
      std::vector<double> sorted = phase;
      std::sort(sorted.begin(), sorted.end());
      for (int k = 0; k < n; ++k) {
        const double next =
            k + 1 < n ? sorted[static_cast<std::size_t>(k + 1)] : sorted.front() + kTwoPi;
        const double gap = next - sorted[static_cast<std::size_t>(k)];
        if (std::fabs(gap - delta) > 0.02 * delta) {
          throw InputError(fmt::format(
              "{}: unequal step spacing in revolution {} (steps {}-{}): a gap of {:.4f}° at "
              "{:.4f}° where the steps are {:.4f}°; the step method needs equal steps over "
              "whole revolutions",
              source, r + 1, r * n + 1, r * n + n, units::DegreesFromRadians(gap),
              units::DegreesFromRadians(sorted[static_cast<std::size_t>(k)]),
              units::DegreesFromRadians(delta)));
        }
      }
      Eigen::MatrixXd X(n, p);
      Eigen::VectorXd Y(n), U2(n);
      for (int k = 0; k < n; ++k) {
        const auto idx = static_cast<std::size_t>(r * n + k);
        Row(phase[static_cast<std::size_t>(k)], 0.0, harmonics, X, k);
        Y(k) = step_y[idx];
        U2(k) = step_u[idx] * step_u[idx];
      }
      const Eigen::MatrixXd A = (X.transpose() * X).ldlt().solve(X.transpose());  // p × n
      RevolutionFit fit;
      fit.c = A * Y;
      fit.cov = A * U2.asDiagonal() * A.transpose();
      // The direction of stepping: the sign of the steps within the revolution (CCW: the
      // angle increases). Stepping both ways averages out a dial error that depends on the
      // direction of approach (backlash).
      double turned = 0.0;
      for (int k = 1; k < n; ++k) {
        const auto idx = static_cast<std::size_t>(r * n + k);
        turned += Wrap(step_angle[idx] - step_angle[idx - 1]);
      }
      fit.direction = turned < 0.0 ? -1 : +1;
      (fit.direction > 0 ? result.revolutions_positive : result.revolutions_negative)++;
      fits.push_back(std::move(fit));
    }
  }

  // Combine: mean per direction, then the mean of the directions.
  std::vector<const RevolutionFit*> positive, negative, all;
  for (const RevolutionFit& f : fits) {
    (f.direction < 0 ? negative : positive).push_back(&f);
    all.push_back(&f);
  }
  const bool both_ways = !positive.empty() && !negative.empty();
  RevolutionFit combined, fp, fn;
  if (both_ways) {
    fp = Average(positive);
    fn = Average(negative);
    combined = Average({&fp, &fn});
  } else {
    combined = Average(all);
  }
  if (both_ways && !result.stepped) {
    // Lag: phase of the first harmonic turns by +ωτ for increasing angle, −ωτ for decreasing.
    const double phase_p = std::atan2(fp.c(2), fp.c(1)), phase_n = std::atan2(fn.c(2), fn.c(1));
    double rate = 0.0;
    for (std::size_t i = 0; i < record.segments.size(); ++i) {
      const records::Segment& s = record.segments[i];
      const double duration =
          record.time_s.empty() ? kNaN : record.time_s[s.end - 1] - record.time_s[s.begin];
      rate += std::fabs(thetas[i].back() - thetas[i].front()) / duration;
    }
    rate /= static_cast<double>(record.segments.size());
    const double amplitude = std::hypot(combined.c(1), combined.c(2));
    const double phase_sigma =
        std::sqrt((fp.cov(1, 1) + fp.cov(2, 2) + fn.cov(1, 1) + fn.cov(2, 2)) / 2.0) / amplitude;
    // Reported only when the first harmonic's phase is known to better than 0.1 rad (the
    // equatorial earth rate; not a polar run's small mass-unbalance harmonic).
    if (phase_sigma < 0.1) {
      result.lag_time = {Wrap(phase_p - phase_n) / (2.0 * rate), phase_sigma / (2.0 * rate)};
    }
  } else if (!both_ways && !result.stepped) {
    result.quality_flags.push_back(
        "the table turned one way only: the capture loop's lag and table-rate leakage do not "
        "cancel (record CW and CCW revolutions)");
  }

  const double g = record.site.LocalGravity();
  result.local_gravity = g;
  const double lat = record.site.latitude_rad;
  const double G = result.configuration == TumbleConfiguration::kPolar ? g * std::cos(lat) : g;
  const bool equatorial = result.configuration == TumbleConfiguration::kEquatorial;
  const double we = earth::kEarthRate;
  const double Ec = equatorial ? we * std::sin(lat) : 0.0;
  const double Es = equatorial ? -we * std::cos(lat) : 0.0;
  const Eigen::VectorXd& c = combined.c;
  const Eigen::MatrixXd& V = combined.cov;
  result.mean = Est(c(0), V(0, 0));
  for (int k = 1; k <= harmonics; ++k) {
    TumbleHarmonic h;
    h.order = k;
    h.cos_term = Est(c(2 * k - 1), V(2 * k - 1, 2 * k - 1));
    h.sin_term = Est(c(2 * k), V(2 * k, 2 * k));
    if (k >= 3) {
      const Eigen::Vector2d ab(c(2 * k - 1), c(2 * k));
      const Eigen::Matrix2d cov = V.block<2, 2>(2 * k - 1, 2 * k - 1);
      const double chi2 = ab.dot(cov.ldlt().solve(ab));
      h.significant = std::isfinite(chi2) && chi2 > kChi2TwoDof3Sigma;
      if (h.significant) {
        result.quality_flags.push_back(fmt::format(
            "harmonic {} of the table angle has amplitude {:.3g} °/h (χ² = {:.1f} > 11.8): an "
            "effect the drift model does not have (table errors, cross-coupling, a fault)",
            k, (std::hypot(ab(0), ab(1)) * u::rad_per_s).in(u::deg_per_h), chi2));
      }
    }
    result.harmonics.push_back(h);
  }
  result.fixed_drift = result.mean;
  result.mass_unbalance_sa = Est(-(c(1) - Ec) * g / G, V(1, 1) * g * g / (G * G));
  result.mass_unbalance_ia = Est((c(2) - Es) * g / G, V(2, 2) * g * g / (G * G));
  result.anisoelastic_is = Est(2.0 * c(4) / (G * G), 4.0 * V(4, 4) / (G * G * G * G));
  result.anisoelastic_ii_minus_ss = Est(2.0 * c(3) / (G * G), 4.0 * V(3, 3) / (G * G * G * G));
  if (equatorial) {
    // Earth-rate component of the first harmonic: P = a1 sin λ − b1 cos λ = ρ ω_e + G·(U_s
    // sin λ − U_i cos λ); the mass-unbalance share is removed when it is known.
    const double s = std::sin(lat), co = std::cos(lat);
    double P = c(1) * s - c(2) * co;
    double varP = s * s * V(1, 1) + co * co * V(2, 2) - 2 * s * co * V(1, 2);
    if (options.known_mass_unbalance) {
      const Eigen::Vector2d& U = *options.known_mass_unbalance;  // (U_i, U_s)
      P -= G * (U(1) * s - U(0) * co);
      const Eigen::Vector2d& uU = options.known_mass_unbalance_sigma;
      varP += G * G * (s * s * uU(1) * uU(1) + co * co * uU(0) * uU(0));
    } else {
      result.quality_flags.push_back(
          "scale-factor check without known mass unbalance: the mass-unbalance drift along the "
          "earth-rate phase (≈ MU/ω_e of K) is taken as scale-factor error; reduce a polar run "
          "first to remove it");
    }
    const double K = options.scale_factor * we / P;
    result.scale_factor_check = {K, K * std::sqrt(varP) / std::fabs(P)};
  }
  return result;
}

Figures TumbleResult::ToFigures() const {
  const double h = (1.0 * u::deg_per_h).si();
  const double g = local_gravity;
  Figures figures;
  auto add = [&](std::string name, const Estimate& e, double unit_si, std::string unit,
                 std::string description) {
    if (!std::isfinite(e.value)) return;
    Figure f;
    f.name = std::move(name);
    f.value = e.value / unit_si;
    f.uncertainty = e.uncertainty / unit_si;
    f.unit = std::move(unit);
    f.description = std::move(description);
    figures.push_back(std::move(f));
  };
  add("R", fixed_drift, h, "deg/h", "fixed drift (constant term a0)");
  add("MU_IA", mass_unbalance_ia, h, "deg/h", "mass unbalance along IA, drift at 1 g (from b1)");
  add("MU_SA", mass_unbalance_sa, h, "deg/h", "mass unbalance along SA, drift at 1 g (from a1)");
  add("S_IS", anisoelastic_is, h / (g * g), "deg/h/g^2",
      "anisoelastic coefficient S (a_i·a_s), from b2");
  add("S_II_SS", anisoelastic_ii_minus_ss, h / (g * g), "deg/h/g^2",
      "anisoelastic difference S_II − S_SS, from a2");
  add("K_check", scale_factor_check, (u::deg_per_h / u::mA).si(), "deg/h/mA",
      "torquer scale factor from the earth-rate first harmonic");
  add("lag_time", lag_time, 1e-3, "ms", "capture-loop lag from the CW/CCW phase difference");
  add("a0", mean, h, "deg/h", "harmonic fit: constant term");
  for (const TumbleHarmonic& k : harmonics) {
    add(fmt::format("a{}", k.order), k.cos_term, h, "deg/h",
        fmt::format("harmonic fit: cos {}θ{}", k.order, k.significant ? " (significant)" : ""));
    add(fmt::format("b{}", k.order), k.sin_term, h, "deg/h",
        fmt::format("harmonic fit: sin {}θ{}", k.order, k.significant ? " (significant)" : ""));
  }
  return figures;
}

std::string TumbleResult::Report() const {
  std::string out = fmt::format(
      "Tumble test, table axis {}, {} (IEEE Std 517 practice; docs/gyro/tumble-test.md)\n",
      configuration == TumbleConfiguration::kPolar ? "polar" : "equatorial (east-west)",
      stepped ? fmt::format("{} CCW and {} CW revolutions of {} steps", revolutions_positive,
                            revolutions_negative, steps_per_revolution)
              : fmt::format("{} CCW and {} CW revolutions", revolutions_positive,
                            revolutions_negative));
  out += FigureTable(ToFigures());
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction
