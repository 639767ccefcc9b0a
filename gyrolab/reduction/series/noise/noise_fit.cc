// Joint noise-model fit and slope read-off (declared in noise_fit.h).
#include "gyrolab/reduction/series/noise/noise_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction::noise {
namespace {

namespace u = gyrolab::units;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A τ must be within this fraction of a whole multiple of τ0 (rounding of a printed grid).
constexpr double kMultipleTolerance = 1e-6;
// Relative step in ln(shape) of the central differences for ∂μ/∂ln s: truncation ~h² = 1e-8,
// rounding ~1e-16/h = 1e-12 of the value.
constexpr double kShapeStep = 1e-4;
// Golden-section search stops when the bracket in ln(shape) is narrower than this
// (relative 1e-10 in the shape; the profile deviance is quadratic there).
constexpr double kGoldenTolerance = 1e-10;
// Model variances are floored at this fraction of the data for the weights and the deviance,
// so that a τ where every kept basis vanishes (a sinusoid's zero) cannot divide by zero.
constexpr double kMinModelFraction = 1e-12;
// Local log-log slope tolerance of the read-off: half the spacing 1/2 of the IEEE slopes.
constexpr double kSlopeTolerance = 0.25;

bool HasShape(NoiseTerm term) {
  return term == NoiseTerm::kGaussMarkov || term == NoiseTerm::kSinusoid;
}

// Name of the (amplitude) coefficient of a term and of its shape parameter.
std::string CoefficientName(NoiseTerm term) {
  switch (term) {
    case NoiseTerm::kGaussMarkov:
      return "markov_sigma";
    case NoiseTerm::kSinusoid:
      return "sinusoid_amplitude";
    default:
      return std::string(NoiseTermKey(term));
  }
}
std::string ShapeName(NoiseTerm term) {
  return term == NoiseTerm::kGaussMarkov ? "markov_correlation_time" : "sinusoid_frequency";
}

// The validated curve, with m_i = τ_i/τ0 when the default ν is needed.
struct Data {
  std::vector<double> tau, y, edf, m;
  bool default_edf = false;
  bool geometry = false;  // n and τ0 known, every τ = m τ0 (m whole, 1 ≤ m < (n + 1)/2)
  std::size_t n = 0;
  double tau0 = 0.0;
};

Data ValidateCurve(const AllanVarianceCurve& curve, bool need_edf) {
  const std::size_t points = curve.tau_s.size();
  if (points < 2) throw InputError("Allan variance curve: needs at least 2 points");
  if (curve.avar.size() != points) {
    throw InputError(fmt::format("Allan variance curve: {} τ values but {} variances", points,
                                 curve.avar.size()));
  }
  for (std::size_t i = 0; i < points; ++i) {
    if (!(curve.tau_s[i] > 0) || !std::isfinite(curve.tau_s[i]) ||
        (i > 0 && !(curve.tau_s[i] > curve.tau_s[i - 1]))) {
      throw InputError(fmt::format(
          "Allan variance curve: τ[{}] = {} s; τ must be finite, > 0 and strictly increasing", i,
          curve.tau_s[i]));
    }
    if (!(curve.avar[i] > 0) || !std::isfinite(curve.avar[i])) {
      throw InputError(
          fmt::format("Allan variance curve: σ²[{}] = {}; must be finite and > 0 (drop empty τ)", i,
                      curve.avar[i]));
    }
  }
  Data d;
  d.tau = curve.tau_s;
  d.y = curve.avar;
  d.n = curve.sample_count;
  d.tau0 = curve.sample_period_s;
  // The record geometry: every τ a whole multiple m ≥ 1 of τ0 with 2m < n + 1.
  std::string geometry_problem;
  if (curve.sample_count < 2 || !(curve.sample_period_s > 0) ||
      !std::isfinite(curve.sample_period_s)) {
    geometry_problem = "sample_count (>= 2) and sample_period_s (> 0) are not both given";
  } else {
    for (std::size_t i = 0; i < points && geometry_problem.empty(); ++i) {
      const double m = curve.tau_s[i] / curve.sample_period_s;
      const double rounded = std::round(m);
      if (rounded < 1 || std::abs(m - rounded) > kMultipleTolerance * m ||
          2.0 * rounded >= static_cast<double>(curve.sample_count) + 1.0) {
        geometry_problem =
            fmt::format("τ[{}] = {} s is not a multiple m >= 1 of τ0 = {} s with 2m < n + 1 = {}",
                        i, curve.tau_s[i], curve.sample_period_s, curve.sample_count + 1);
      }
      d.m.push_back(rounded);
    }
  }
  d.geometry = geometry_problem.empty();
  if (!need_edf) return d;
  if (!curve.edf.empty()) {
    if (curve.edf.size() != points) {
      throw InputError(fmt::format("Allan variance curve: {} τ values but {} edf values", points,
                                   curve.edf.size()));
    }
    for (std::size_t i = 0; i < points; ++i) {
      if (!(curve.edf[i] > 0) || !std::isfinite(curve.edf[i])) {
        throw InputError(
            fmt::format("Allan variance curve: edf[{}] = {}; must be > 0", i, curve.edf[i]));
      }
    }
    d.edf = curve.edf;
    return d;
  }
  // Default ν: needs the geometry.
  if (!d.geometry) {
    throw InputError(
        "Allan variance curve: edf is empty, so the default edf needs the record "
        "geometry, but " +
        geometry_problem + "; pass edf or fix sample_period_s / sample_count");
  }
  d.default_edf = true;
  d.edf.assign(points, 0.0);
  return d;
}

// ---------------------------------------------------------------------------------------------
// Non-negative least squares, min ‖A x − b‖ subject to x ≥ 0 (Lawson & Hanson 1974, ch. 23).

Eigen::VectorXd SolvePassive(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                             const std::vector<bool>& passive) {
  std::vector<Eigen::Index> columns;
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    if (passive[static_cast<std::size_t>(j)]) columns.push_back(j);
  }
  Eigen::MatrixXd sub(A.rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t k = 0; k < columns.size(); ++k) {
    sub.col(static_cast<Eigen::Index>(k)) = A.col(columns[k]);
  }
  const Eigen::VectorXd s = sub.colPivHouseholderQr().solve(b);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(A.cols());
  for (std::size_t k = 0; k < columns.size(); ++k) z(columns[k]) = s(static_cast<Eigen::Index>(k));
  return z;
}

Eigen::VectorXd Nnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  const Eigen::Index n = A.cols();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<bool> passive(static_cast<std::size_t>(n), false);
  // Tolerance on the dual w = Aᵀ(b − Ax) (Lawson-Hanson's test for "no improving column").
  const double tolerance = 10.0 * std::numeric_limits<double>::epsilon() *
                           static_cast<double>(std::max(A.rows(), n)) *
                           A.cwiseAbs().colwise().sum().maxCoeff() * std::max(1.0, b.norm());
  const int max_iterations = 3 * static_cast<int>(n) + 10;
  for (int outer = 0; outer < max_iterations; ++outer) {
    // Step 2: the dual; stop when no zero variable would decrease the residual.
    const Eigen::VectorXd w = A.transpose() * (b - A * x);
    Eigen::Index enter = -1;
    double best = tolerance;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!passive[static_cast<std::size_t>(j)] && w(j) > best) {
        best = w(j);
        enter = j;
      }
    }
    if (enter < 0) break;
    passive[static_cast<std::size_t>(enter)] = true;
    // Steps 6-11: least squares on the passive set, stepping back while it leaves x ≥ 0.
    for (int inner = 0; inner < max_iterations; ++inner) {
      const Eigen::VectorXd z = SolvePassive(A, b, passive);
      Eigen::Index blocking = -1;
      double alpha = kInf;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (passive[static_cast<std::size_t>(j)] && z(j) <= 0) {
          const double step = x(j) / (x(j) - z(j));
          if (step < alpha) {
            alpha = step;
            blocking = j;
          }
        }
      }
      if (blocking < 0) {
        x = z;
        break;
      }
      // Step towards z until the first variable reaches 0; it (exactly) and any other at or
      // below 0 (by rounding) leave the passive set.
      x += alpha * (z - x);
      x(blocking) = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (passive[static_cast<std::size_t>(j)] && x(j) <= 0) {
          passive[static_cast<std::size_t>(j)] = false;
          x(j) = 0.0;
        }
      }
    }
  }
  return x;
}

// ---------------------------------------------------------------------------------------------
// The weighted linear solve with IRLS at fixed shapes.

struct Solve {
  std::vector<double> c;        // per term
  std::vector<double> mu, edf;  // model and ν at τ_i
  double deviance = kInf;
  int iterations = 0;
  bool converged = false;
};

std::vector<ModelTerm> MakeModel(const std::vector<NoiseTerm>& terms, const std::vector<double>& c,
                                 const std::vector<double>& shapes) {
  std::vector<ModelTerm> model;
  for (std::size_t j = 0; j < terms.size(); ++j) model.push_back({terms[j], c[j], shapes[j]});
  return model;
}

double Deviance(const Data& d, const std::vector<double>& mu, const std::vector<double>& edf) {
  double sum = 0.0;
  for (std::size_t i = 0; i < d.y.size(); ++i) {
    // ν (r − ln(1 + r)), r = y/μ − 1, without cancellation near r = 0.
    const double r = d.y[i] / mu[i] - 1.0;
    sum += edf[i] * (r - std::log1p(r));
  }
  return sum;
}

Solve SolveLinear(const Data& d, const std::vector<NoiseTerm>& terms,
                  const std::vector<double>& shapes, const NoiseFitOptions& options) {
  const auto points = static_cast<Eigen::Index>(d.y.size());
  const auto count = static_cast<Eigen::Index>(terms.size());
  Eigen::MatrixXd G(points, count);
  for (Eigen::Index i = 0; i < points; ++i) {
    for (Eigen::Index j = 0; j < count; ++j) {
      G(i, j) =
          NoiseTermBasis(terms[static_cast<std::size_t>(j)], d.tau[static_cast<std::size_t>(i)],
                         shapes[static_cast<std::size_t>(j)]);
    }
  }
  Solve s;
  s.c.assign(terms.size(), 0.0);
  s.mu = d.y;
  // First pass: ν from the caller, or white FM (no model yet); weights from the data.
  s.edf = d.edf;
  if (d.default_edf) {
    for (std::size_t i = 0; i < d.y.size(); ++i) {
      s.edf[i] = OverlappingAvarEdf(PowerLawNoise::kWhiteFm, d.n, d.m[i]);
    }
  }
  std::vector<double> previous_mu;
  for (int iteration = 1; iteration <= options.max_irls_iterations; ++iteration) {
    // Weighted, column-scaled NNLS: rows √w_i, columns to unit norm.
    Eigen::VectorXd sqrt_w(points);
    for (Eigen::Index i = 0; i < points; ++i) {
      const auto k = static_cast<std::size_t>(i);
      sqrt_w(i) = std::sqrt(s.edf[k] / 2.0) / s.mu[k];
    }
    Eigen::MatrixXd A = sqrt_w.asDiagonal() * G;
    Eigen::VectorXd scale(count);
    for (Eigen::Index j = 0; j < count; ++j) {
      const double norm = A.col(j).norm();
      scale(j) = norm > 0 ? norm : 1.0;
      A.col(j) /= scale(j);
    }
    const Eigen::VectorXd b =
        sqrt_w.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(d.y.data(), points));
    const Eigen::VectorXd x = Nnls(A, b);
    for (Eigen::Index j = 0; j < count; ++j) s.c[static_cast<std::size_t>(j)] = x(j) / scale(j);
    // The model and, for the default ν, the model's mixture of noise types.
    const Eigen::VectorXd mu = G * Eigen::Map<const Eigen::VectorXd>(s.c.data(), count);
    const std::vector<ModelTerm> model = MakeModel(terms, s.c, shapes);
    for (std::size_t i = 0; i < d.y.size(); ++i) {
      s.mu[i] = std::max(mu(static_cast<Eigen::Index>(i)), kMinModelFraction * d.y[i]);
      if (d.default_edf) s.edf[i] = DefaultEdf(model, d.n, d.tau0, d.tau[i]);
    }
    s.iterations = iteration;
    // Converged when the model moved by less than the tolerance at every τ.
    if (!previous_mu.empty()) {
      double change = 0.0;
      for (std::size_t i = 0; i < d.y.size(); ++i) {
        change = std::max(change, std::abs(s.mu[i] - previous_mu[i]) / s.mu[i]);
      }
      if (change < options.irls_tolerance) {
        s.converged = true;
        break;
      }
    }
    previous_mu = s.mu;
  }
  s.deviance = Deviance(d, s.mu, s.edf);
  return s;
}

// ---------------------------------------------------------------------------------------------
// Shape searches and the fit of one term set.

struct ShapeParameter {
  std::size_t term_index = 0;  // into the term list
  double lo = 0, hi = 0;       // ln range
  bool at_edge = false;
};

struct TermFit {
  std::vector<NoiseTerm> terms;
  std::vector<double> shapes;        // per term (0 for linear terms)
  std::vector<bool> shape_searched;  // per term
  Solve solve;
  std::vector<std::string> flags;
};

double GoldenSection(const std::function<double(double)>& f, double a, double b) {
  constexpr double kInvPhi = 0.6180339887498949;  // (√5 − 1)/2
  double x1 = b - kInvPhi * (b - a), x2 = a + kInvPhi * (b - a);
  double f1 = f(x1), f2 = f(x2);
  while (b - a > kGoldenTolerance) {
    if (f1 <= f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - kInvPhi * (b - a);
      f1 = f(x1);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + kInvPhi * (b - a);
      f2 = f(x2);
    }
  }
  return f1 <= f2 ? x1 : x2;
}

// Scan of one ln(shape) over its grid, then golden refinement around the best grid point.
double SearchShape(const std::function<double(double)>& deviance, ShapeParameter& p,
                   int points_per_decade) {
  const int steps = std::max(
      2, static_cast<int>(std::ceil((p.hi - p.lo) / std::numbers::ln10 * points_per_decade)));
  const double step = (p.hi - p.lo) / steps;
  int best = 0;
  double best_value = kInf;
  for (int k = 0; k <= steps; ++k) {
    const double value = deviance(p.lo + k * step);
    if (value < best_value) {
      best_value = value;
      best = k;
    }
  }
  p.at_edge = best == 0 || best == steps;
  const double a = p.lo + std::max(0, best - 1) * step;
  const double b = p.lo + std::min(steps, best + 1) * step;
  const double refined = GoldenSection(deviance, a, b);
  return deviance(refined) <= best_value ? refined : p.lo + best * step;
}

TermFit FitTerms(const Data& d, const std::vector<NoiseTerm>& terms,
                 const NoiseFitOptions& options) {
  TermFit fit;
  fit.terms = terms;
  fit.shapes.assign(terms.size(), 0.0);
  fit.shape_searched.assign(terms.size(), false);
  std::vector<ShapeParameter> searched;
  for (std::size_t j = 0; j < terms.size(); ++j) {
    if (terms[j] == NoiseTerm::kGaussMarkov) {
      if (options.markov_correlation_time_s > 0) {
        fit.shapes[j] = options.markov_correlation_time_s;
      } else {
        const double lo =
            options.markov_search_min_s > 0 ? options.markov_search_min_s : d.tau.front() / 2.0;
        const double hi =
            options.markov_search_max_s > 0 ? options.markov_search_max_s : 2.0 * d.tau.back();
        searched.push_back({j, std::log(lo), std::log(hi), false});
      }
    } else if (terms[j] == NoiseTerm::kSinusoid) {
      if (options.sinusoid_frequency_hz > 0) {
        fit.shapes[j] = options.sinusoid_frequency_hz;
      } else {
        const double lo = options.sinusoid_search_min_hz > 0 ? options.sinusoid_search_min_hz
                                                             : 0.25 / d.tau.back();
        const double hi = options.sinusoid_search_max_hz > 0 ? options.sinusoid_search_max_hz
                                                             : 0.5 / d.tau.front();
        searched.push_back({j, std::log(lo), std::log(hi), false});
      }
    }
  }
  for (const ShapeParameter& p : searched) {
    fit.shape_searched[p.term_index] = true;
    fit.shapes[p.term_index] = std::exp(0.5 * (p.lo + p.hi));
  }
  // The profile deviance as a function of one ln(shape), the others held.
  auto profile = [&](std::size_t k) {
    return [&, k](double ln_shape) {
      std::vector<double> shapes = fit.shapes;
      shapes[searched[k].term_index] = std::exp(ln_shape);
      return SolveLinear(d, terms, shapes, options).deviance;
    };
  };
  if (searched.size() == 1) {
    fit.shapes[searched[0].term_index] =
        std::exp(SearchShape(profile(0), searched[0], options.search_points_per_decade));
  } else if (searched.size() == 2) {
    // Coarse two-dimensional grid (a quarter of the density), then alternating 1-D searches.
    const int coarse = std::max(2, options.search_points_per_decade / 4);
    std::array<int, 2> steps{};
    for (std::size_t k = 0; k < 2; ++k) {
      steps[k] = std::max(2, static_cast<int>(std::ceil((searched[k].hi - searched[k].lo) /
                                                        std::numbers::ln10 * coarse)));
    }
    double best_value = kInf;
    std::array<double, 2> best{};
    for (int a = 0; a <= steps[0]; ++a) {
      for (int b = 0; b <= steps[1]; ++b) {
        std::vector<double> shapes = fit.shapes;
        const double la = searched[0].lo + (searched[0].hi - searched[0].lo) * a / steps[0];
        const double lb = searched[1].lo + (searched[1].hi - searched[1].lo) * b / steps[1];
        shapes[searched[0].term_index] = std::exp(la);
        shapes[searched[1].term_index] = std::exp(lb);
        const double value = SolveLinear(d, terms, shapes, options).deviance;
        if (value < best_value) {
          best_value = value;
          best = {la, lb};
        }
      }
    }
    fit.shapes[searched[0].term_index] = std::exp(best[0]);
    fit.shapes[searched[1].term_index] = std::exp(best[1]);
    constexpr int kAlternations = 3;
    for (int round = 0; round < kAlternations; ++round) {
      for (std::size_t k = 0; k < 2; ++k) {
        fit.shapes[searched[k].term_index] =
            std::exp(SearchShape(profile(k), searched[k], options.search_points_per_decade));
      }
    }
  }
  for (const ShapeParameter& p : searched) {
    if (p.at_edge) {
      fit.flags.push_back(fmt::format("{} at the edge of its search range [{:.4g}, {:.4g}]",
                                      ShapeName(terms[p.term_index]), std::exp(p.lo),
                                      std::exp(p.hi)));
    }
  }
  fit.solve = SolveLinear(d, terms, fit.shapes, options);
  if (!fit.solve.converged && options.max_irls_iterations > 1) {
    fit.flags.push_back(fmt::format("IRLS did not converge to {:g} in {} passes",
                                    options.irls_tolerance, options.max_irls_iterations));
  }
  return fit;
}

// ---------------------------------------------------------------------------------------------
// Covariance of the overlapping Allan-variance estimates (AvarEstimateCovariance).

constexpr std::array<double, 3> kSecondDifference = {1.0, -2.0, 1.0};
// Lag sums with at most this many lags are summed directly; longer ones by Gauss-Legendre
// quadrature between breakpoints (their discretisation error is ~1/(12 m²) of the sum).
constexpr double kDirectLags = 4096;
// Non-compact generalized covariances (flicker, Gauss-Markov) are summed this many (m_i + m_j)
// beyond the support of the compact ones: the flicker tail falls as lag⁻⁴, leaving ~(1/16)³.
constexpr double kTailWidths = 16.0;
// Fourth cumulant of a uniform rounding error per σ⁴: μ4/σ⁴ − 3 = 9/5 − 3.
constexpr double kUniformFourthCumulant = -1.2;
// Gauss-Markov tails are cut after this many correlation times (e^{−40} of the peak).
constexpr double kMarkovTailTimes = 40.0;
// In the quadrature branch the sinusoid's mean product oscillates with the lag; the intervals
// are split to at most a quarter period while that needs no more than this many intervals.
// Beyond, the lag window spans > 2·10³ periods and the oscillating sum averages out to
// O(period/window) of its non-oscillating size: it is left out.
constexpr double kMaxSinusoidIntervals = 8192;

// The deterministic terms' mean second differences: the ramp's μ_i = R τ_i² (constant), and a
// sinusoid Ω0 sin(ωt + φ) of rate, whose angle has d_i(a) = −D_i cos(ω(a + m_i)τ0 + φ) with
//   D_i = 4 Ω0 sin²(ω τ_i/2)/ω,  ω = 2π f0
// (so that ⟨d_i²⟩/(2τ_i²) = Ω0² (sin²(π f0 τ_i)/(π f0 τ_i))², SinusoidAvar). In
// Cov(S_i, S_j) = Σ_ab [2 r(b − a)² + 4 μ_i(a) μ_j(b) r(b − a)] the product averaged over the
// cluster position a at lag ℓ = b − a (phase averaged, the record long against 1/f0) is
//   ⟨μ_i μ_j⟩(ℓ) = R² τ_i² τ_j² + Σ_sin (D_i D_j/2) cos(ω(ℓ τ0 + τ_j − τ_i)).
// Leaving out the sinusoid term made its amplitude's uncertainty ~10× too small where it
// dominates (a noise-free sinusoid adds no estimator variance, but its cross-product with the
// noise does).
struct MeanProducts {
  double ramp = 0.0;               // R² τ_i² τ_j²
  std::vector<double> sin_weight;  // D_i D_j/2 per sinusoid
  std::vector<double> sin_omega;   // ω, rad/s
  double tau_offset = 0.0;         // τ_j − τ_i, s
  double dt = 0.0;

  double operator()(double lag) const {
    double p = ramp;
    for (std::size_t k = 0; k < sin_weight.size(); ++k) {
      p += sin_weight[k] * std::cos(sin_omega[k] * (lag * dt + tau_offset));
    }
    return p;
  }
};
// 8-point Gauss-Legendre rule on [−1, 1] (exact for degree 15: the compact lag sums are
// polynomials of degree ≤ 7 between breakpoints).
constexpr std::array<double, 4> kGaussNodes = {0.1834346424956498, 0.5255324099163290,
                                               0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> kGaussWeights = {0.3626837833783620, 0.3137066458778873,
                                                 0.2223810344533745, 0.1012285362903763};

// The generalized covariance G(h) of the cumulative angle θ (h in s), Σ_j c_j G_j(h):
//   Q: Q² δ(h) (white angle);  N: −N²|h|/2;  B: (B²/2π) h² ln|h| (ideal flicker);
//   K: K²|h|³/12;  Gauss-Markov: −σ²T²(|h|/T − 1 + e^{−|h|/T});  ramp, sinusoid: 0.
// A second difference annihilates linear polynomials, so E[d_i(a) d_j(b)] = Σ_pq α_p α_q G(…).
double GeneralizedCovariance(std::span<const ModelTerm> model, double h, bool with_white_angle) {
  const double a = std::abs(h);
  double g = 0.0;
  for (const ModelTerm& t : model) {
    if (!(t.c > 0)) continue;
    switch (t.term) {
      case NoiseTerm::kQuantization:
        if (with_white_angle && a == 0) g += t.c;
        break;
      case NoiseTerm::kAngleRandomWalk:
        g -= 0.5 * t.c * a;
        break;
      case NoiseTerm::kBiasInstability:
        if (a > 0) g += t.c / (2.0 * std::numbers::pi) * a * a * std::log(a);
        break;
      case NoiseTerm::kRateRandomWalk:
        g += t.c * a * a * a / 12.0;
        break;
      case NoiseTerm::kGaussMarkov: {
        const double x = a / t.shape;
        g -= t.c * t.shape * t.shape * (x + std::expm1(-x));
        break;
      }
      case NoiseTerm::kRateRamp:
      case NoiseTerm::kSinusoid:
        break;
    }
  }
  return g;
}

// r_ij(ℓ) = E[d_i(a) d_j(a + ℓ)], d_i(a) = θ_a − 2θ_{a+m_i} + θ_{a+2m_i} (lags in samples).
double CrossCovariance(std::span<const ModelTerm> model, double lag, double mi, double mj,
                       double dt, bool with_white_angle) {
  double r = 0.0;
  for (int p = 0; p < 3; ++p) {
    for (int q = 0; q < 3; ++q) {
      r += kSecondDifference[static_cast<std::size_t>(p)] *
           kSecondDifference[static_cast<std::size_t>(q)] *
           GeneralizedCovariance(model, (lag + q * mj - p * mi) * dt, with_white_angle);
    }
  }
  return r;
}

// Σ_k A_i(k) A_j(k), A_i(k) = Σ_p α_p² [0 ≤ k − p m_i < M_i]: the weight of phase point k in
// S_i's fourth-cumulant term. A_i is piecewise constant, so the sum runs over its breakpoints.
double FourthCumulantWeight(double mi, double Mi, double mj, double Mj, double phase_points) {
  auto weight = [](double k, double m, double M) {
    double a = 0.0;
    for (int p = 0; p < 3; ++p) {
      if (k >= p * m && k < p * m + M) {
        a += kSecondDifference[static_cast<std::size_t>(p)] *
             kSecondDifference[static_cast<std::size_t>(p)];
      }
    }
    return a;
  };
  std::vector<double> breaks = {0.0, phase_points};
  for (int p = 0; p < 3; ++p) {
    breaks.insert(breaks.end(), {p * mi, p * mi + Mi, p * mj, p * mj + Mj});
  }
  std::sort(breaks.begin(), breaks.end());
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    sum += weight(breaks[k], mi, Mi) * weight(breaks[k], mj, Mj) * (breaks[k + 1] - breaks[k]);
  }
  return sum;
}

// Number of index pairs (a, a + ℓ) with 0 ≤ a < M_i and 0 ≤ a + ℓ < M_j (continuous in ℓ).
double LagCount(double lag, double Mi, double Mj) {
  return std::max(0.0, std::min(Mi, Mj - lag) - std::max(0.0, -lag));
}

}  // namespace

Eigen::MatrixXd AvarEstimateCovariance(std::span<const ModelTerm> model,
                                       std::span<const double> tau_s, std::size_t n_rate_samples,
                                       double sample_period_s) {
  Require(sample_period_s > 0 && std::isfinite(sample_period_s), "AVAR covariance τ0",
          "must be finite and > 0 s");
  const double dt = sample_period_s;
  const double phase_points = static_cast<double>(n_rate_samples) + 1.0;
  double ramp_c = 0.0, white_angle_c = 0.0, tail_markov = 0.0;
  std::vector<ModelTerm> sinusoids;
  bool flicker = false;
  for (const ModelTerm& t : model) {
    if (!(t.c > 0)) continue;
    if (t.term == NoiseTerm::kRateRamp) ramp_c += t.c;
    if (t.term == NoiseTerm::kSinusoid && t.shape > 0) sinusoids.push_back(t);
    if (t.term == NoiseTerm::kQuantization) white_angle_c += t.c;
    if (t.term == NoiseTerm::kBiasInstability) flicker = true;
    if (t.term == NoiseTerm::kGaussMarkov) {
      tail_markov = std::max(tail_markov, kMarkovTailTimes * t.shape / dt);
    }
  }
  const auto points = static_cast<Eigen::Index>(tau_s.size());
  std::vector<double> m(tau_s.size());
  for (std::size_t i = 0; i < tau_s.size(); ++i) {
    m[i] = std::round(tau_s[i] / dt);
    Require(m[i] >= 1 && 2.0 * m[i] < phase_points,
            fmt::format("AVAR covariance at τ = {} s", tau_s[i]),
            "needs τ = m τ0 with 1 <= m and 2m < n + 1");
  }
  Eigen::MatrixXd cov(points, points);
  for (Eigen::Index i = 0; i < points; ++i) {
    for (Eigen::Index j = i; j < points; ++j) {
      const double mi = m[static_cast<std::size_t>(i)], mj = m[static_cast<std::size_t>(j)];
      const double Mi = phase_points - 2.0 * mi, Mj = phase_points - 2.0 * mj;
      const double tau_i = mi * dt, tau_j = mj * dt;
      // Mean second differences: Cov(d², d'²) = 2r² + 4 μ μ' r (MeanProducts).
      MeanProducts mean_product;
      mean_product.ramp = ramp_c * tau_i * tau_i * tau_j * tau_j;
      mean_product.tau_offset = tau_j - tau_i;
      mean_product.dt = dt;
      double shortest_period = kInf;  // in samples
      for (const ModelTerm& t : sinusoids) {
        const double omega = 2.0 * std::numbers::pi * t.shape;
        const double amplitude = std::sqrt(t.c);
        const double si = std::sin(0.5 * omega * tau_i), sj = std::sin(0.5 * omega * tau_j);
        const double di = 4.0 * amplitude * si * si / omega, dj = 4.0 * amplitude * sj * sj / omega;
        mean_product.sin_weight.push_back(0.5 * di * dj);
        mean_product.sin_omega.push_back(omega);
        shortest_period = std::min(shortest_period, 1.0 / (t.shape * dt));
      }
      double tail = 0.0;
      if (flicker) tail = kTailWidths * (mi + mj);
      if (tail_markov > 0) tail = std::max(tail, std::min(kTailWidths * (mi + mj), tail_markov));
      const double lo = std::max(-2.0 * mj - tail, 1.0 - Mi);
      const double hi = std::min(2.0 * mi + tail, Mj - 1.0);
      double sum = 0.0;
      if (hi - lo <= kDirectLags) {
        // Exact sum over integer lags.
        for (double lag = std::ceil(lo); lag <= hi; lag += 1.0) {
          const double r = CrossCovariance(model, lag, mi, mj, dt, true);
          sum += LagCount(lag, Mi, Mj) * (2.0 * r * r + 4.0 * mean_product(lag) * r);
        }
      } else {
        // Quadrature between the kinks (p m_i − q m_j, 0, M_j − M_i), with geometric steps in
        // the tails, of the lag sum without the white-angle delta; that is added exactly below.
        std::vector<double> breaks = {lo - 0.5, hi + 0.5, 0.0, Mj - Mi};
        for (int p = 0; p < 3; ++p) {
          for (int q = 0; q < 3; ++q) breaks.push_back(p * mi - q * mj);
        }
        for (double w = mi + mj; w < tail; w *= 2.0) {
          breaks.push_back(2.0 * mi + w);
          breaks.push_back(-2.0 * mj - w);
        }
        // A sinusoid's oscillating mean product: quarter-period intervals, or left out when
        // that needs more than kMaxSinusoidIntervals (see there).
        const double quarter = 0.25 * shortest_period;
        if (!sinusoids.empty()) {
          if ((hi - lo + 1.0) / quarter <= kMaxSinusoidIntervals) {
            for (double lag = lo - 0.5 + quarter; lag < hi + 0.5; lag += quarter) {
              breaks.push_back(lag);
            }
          } else {
            mean_product.sin_weight.clear();
            mean_product.sin_omega.clear();
          }
        }
        std::sort(breaks.begin(), breaks.end());
        for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
          const double a = std::max(breaks[k], lo - 0.5), b = std::min(breaks[k + 1], hi + 0.5);
          if (!(b > a)) continue;
          const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
          for (std::size_t g = 0; g < kGaussNodes.size(); ++g) {
            for (double sign : {-1.0, 1.0}) {
              const double lag = mid + sign * half * kGaussNodes[g];
              const double r = CrossCovariance(model, lag, mi, mj, dt, false);
              sum += half * kGaussWeights[g] * LagCount(lag, Mi, Mj) *
                     (2.0 * r * r + 4.0 * mean_product(lag) * r);
            }
          }
        }
        // The white-angle delta touches only the lags ℓ = p m_i − q m_j.
        if (white_angle_c > 0) {
          std::vector<double> lags;
          for (int p = 0; p < 3; ++p) {
            for (int q = 0; q < 3; ++q) lags.push_back(p * mi - q * mj);
          }
          std::sort(lags.begin(), lags.end());
          lags.erase(std::unique(lags.begin(), lags.end()), lags.end());
          for (double lag : lags) {
            double r_white = 0.0;
            for (int p = 0; p < 3; ++p) {
              for (int q = 0; q < 3; ++q) {
                if (lag + q * mj - p * mi == 0) {
                  r_white += white_angle_c * kSecondDifference[static_cast<std::size_t>(p)] *
                             kSecondDifference[static_cast<std::size_t>(q)];
                }
              }
            }
            const double r_rest = CrossCovariance(model, lag, mi, mj, dt, false);
            sum += LagCount(lag, Mi, Mj) * (2.0 * (r_white * r_white + 2.0 * r_white * r_rest) +
                                            4.0 * mean_product(lag) * r_white);
          }
        }
      }
      // Uniform rounding errors are not Gaussian: their fourth cumulant −(6/5) Q⁴ adds
      // κ4 Σ_k A_i(k) A_j(k) (it lowers var(σ̂²) of pure quantization to 0.69 of the Gaussian).
      if (white_angle_c > 0) {
        sum += kUniformFourthCumulant * white_angle_c * white_angle_c *
               FourthCumulantWeight(mi, Mi, mj, Mj, phase_points);
      }
      // σ̂²_i = S_i/(2 τ_i² M_i).
      cov(i, j) = cov(j, i) = sum / (4.0 * tau_i * tau_i * tau_j * tau_j * Mi * Mj);
    }
  }
  return cov;
}

namespace {

// ---------------------------------------------------------------------------------------------
// Covariance from the Fisher information.

struct Parameter {
  std::size_t term_index = 0;
  bool is_shape = false;  // ln(shape) instead of c
};

// Covariance of `parameters` at the fit: (Jᵀ W J)⁻¹ with W = diag(ν/(2μ²)), or, when the
// covariance Σ of the estimates is given, the sandwich H⁻¹ Jᵀ W Σ W J H⁻¹ (H = Jᵀ W J) of the
// weighted estimator. NaN matrix when H is singular.
Eigen::MatrixXd FisherCovariance(const Data& d, const TermFit& fit,
                                 const std::vector<Parameter>& parameters,
                                 const Eigen::MatrixXd* estimate_covariance) {
  const auto points = static_cast<Eigen::Index>(d.y.size());
  const auto count = static_cast<Eigen::Index>(parameters.size());
  Eigen::MatrixXd J(points, count);
  for (Eigen::Index k = 0; k < count; ++k) {
    const Parameter& p = parameters[static_cast<std::size_t>(k)];
    const NoiseTerm term = fit.terms[p.term_index];
    const double shape = fit.shapes[p.term_index];
    for (Eigen::Index i = 0; i < points; ++i) {
      const double tau = d.tau[static_cast<std::size_t>(i)];
      if (!p.is_shape) {
        J(i, k) = NoiseTermBasis(term, tau, shape);
      } else {
        // c · ∂g/∂ln s by central differences.
        const double up = NoiseTermBasis(term, tau, shape * std::exp(kShapeStep));
        const double down = NoiseTermBasis(term, tau, shape * std::exp(-kShapeStep));
        J(i, k) = fit.solve.c[p.term_index] * (up - down) / (2.0 * kShapeStep);
      }
    }
  }
  Eigen::VectorXd w(points);
  for (Eigen::Index i = 0; i < points; ++i) {
    const auto k = static_cast<std::size_t>(i);
    w(i) = fit.solve.edf[k] / (2.0 * fit.solve.mu[k] * fit.solve.mu[k]);
  }
  const Eigen::MatrixXd F = J.transpose() * w.asDiagonal() * J;
  // Scale to unit diagonal before inverting (the c_j differ by many decades).
  Eigen::VectorXd scale(count);
  for (Eigen::Index k = 0; k < count; ++k) scale(k) = F(k, k) > 0 ? 1.0 / std::sqrt(F(k, k)) : 0.0;
  const Eigen::MatrixXd Fs = scale.asDiagonal() * F * scale.asDiagonal();
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(Fs);
  Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(count, count, kNaN);
  if (ldlt.info() == Eigen::Success && ldlt.isPositive() && scale.minCoeff() > 0) {
    const Eigen::MatrixXd inv = ldlt.solve(Eigen::MatrixXd::Identity(count, count));
    if (inv.allFinite() && inv.diagonal().minCoeff() > 0) {
      cov = scale.asDiagonal() * inv * scale.asDiagonal();
    }
  }
  if (estimate_covariance != nullptr && cov.allFinite()) {
    const Eigen::MatrixXd WJ = w.asDiagonal() * J;
    cov = cov * (WJ.transpose() * (*estimate_covariance) * WJ) * cov;
  }
  return cov;
}

// Σ of the fit's model when the record geometry (n, τ0) is known and correlation is wanted.
std::optional<Eigen::MatrixXd> EstimateCovariance(const Data& d, const TermFit& fit,
                                                  const NoiseFitOptions& options) {
  if (!options.correlated_points || !d.geometry) return std::nullopt;
  return AvarEstimateCovariance(MakeModel(fit.terms, fit.solve.c, fit.shapes), d.tau, d.n, d.tau0);
}

// The parameters of a fit: c of every term with c > 0, then ln(shape) of those searched.
std::vector<Parameter> ActiveParameters(const TermFit& fit) {
  std::vector<Parameter> parameters;
  for (std::size_t j = 0; j < fit.terms.size(); ++j) {
    if (fit.solve.c[j] > 0) parameters.push_back({j, false});
  }
  for (std::size_t j = 0; j < fit.terms.size(); ++j) {
    if (fit.solve.c[j] > 0 && fit.shape_searched[j]) parameters.push_back({j, true});
  }
  return parameters;
}

int ParameterCount(const TermFit& fit) {
  int p = 0;
  for (std::size_t j = 0; j < fit.terms.size(); ++j) p += fit.shape_searched[j] ? 2 : 1;
  return p;
}

// What is known about one term from the last fit that included it.
struct TermRecord {
  double c = 0.0, u_c = kNaN;
  double shape = 0.0, u_ln_shape = kNaN;
  bool shape_searched = false;
  double z = 0.0;
};

// u(c) and u(ln s) of every term of `fit`: from the covariance of the active parameters, and
// for a term at c = 0 from the covariance with its c added (its shape is then undetermined).
std::vector<TermRecord> Records(const Data& d, const TermFit& fit, const NoiseFitOptions& options) {
  std::vector<TermRecord> records(fit.terms.size());
  const std::vector<Parameter> active = ActiveParameters(fit);
  const std::optional<Eigen::MatrixXd> sigma = EstimateCovariance(d, fit, options);
  const Eigen::MatrixXd* sigma_ptr = sigma ? &*sigma : nullptr;
  const Eigen::MatrixXd cov = FisherCovariance(d, fit, active, sigma_ptr);
  for (std::size_t k = 0; k < active.size(); ++k) {
    TermRecord& r = records[active[k].term_index];
    const double variance = cov(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k));
    if (active[k].is_shape) {
      r.u_ln_shape = std::sqrt(variance);
    } else {
      r.u_c = std::sqrt(variance);
    }
  }
  for (std::size_t j = 0; j < fit.terms.size(); ++j) {
    TermRecord& r = records[j];
    r.c = fit.solve.c[j];
    r.shape = fit.shapes[j];
    r.shape_searched = fit.shape_searched[j];
    if (r.c > 0) {
      r.z = r.c / r.u_c;  // NaN u (degenerate) gives NaN z, treated as not significant
      if (std::isnan(r.z)) r.z = 0.0;
      continue;
    }
    std::vector<Parameter> with = active;
    with.push_back({j, false});
    const Eigen::MatrixXd c2 = FisherCovariance(d, fit, with, sigma_ptr);
    const auto last = static_cast<Eigen::Index>(with.size() - 1);
    r.u_c = std::sqrt(c2(last, last));
    r.z = 0.0;
  }
  return records;
}

std::vector<NoiseTerm> Without(const std::vector<NoiseTerm>& terms, NoiseTerm removed) {
  std::vector<NoiseTerm> out;
  for (NoiseTerm t : terms) {
    if (t != removed) out.push_back(t);
  }
  return out;
}

// BIC = misfit + p ln(points). The misfit is the generalized χ² rᵀ Σ⁻¹ r (r = y − μ) when the
// estimate covariance Σ is given (it weighs the correlated τ points as they are), else the
// deviance of independent scaled-χ² points.
double Misfit(const Data& d, const TermFit& fit, const Eigen::LDLT<Eigen::MatrixXd>* sigma) {
  if (sigma == nullptr) return fit.solve.deviance;
  const std::size_t points = d.y.size();
  Eigen::VectorXd r(static_cast<Eigen::Index>(points));
  const std::vector<ModelTerm> model = MakeModel(fit.terms, fit.solve.c, fit.shapes);
  for (std::size_t i = 0; i < points; ++i) {
    r(static_cast<Eigen::Index>(i)) = d.y[i] - ModelAvar(model, d.tau[i]);
  }
  return r.dot(sigma->solve(r));
}

double Bic(const Data& d, const TermFit& fit, const Eigen::LDLT<Eigen::MatrixXd>* sigma) {
  return Misfit(d, fit, sigma) + ParameterCount(fit) * std::log(static_cast<double>(d.y.size()));
}

// Σ for the likelihood-ratio selection: the model-based estimate covariance of `fit` when the
// record geometry is known, else the diagonal 2μ_i²/ν_i of independent points.
Eigen::MatrixXd SelectionCovariance(const Data& d, const TermFit& fit,
                                    const NoiseFitOptions& options) {
  if (std::optional<Eigen::MatrixXd> sigma = EstimateCovariance(d, fit, options)) {
    return *std::move(sigma);
  }
  Eigen::VectorXd diagonal(static_cast<Eigen::Index>(d.y.size()));
  for (std::size_t i = 0; i < d.y.size(); ++i) {
    diagonal(static_cast<Eigen::Index>(i)) =
        2.0 * fit.solve.mu[i] * fit.solve.mu[i] / fit.solve.edf[i];
  }
  return diagonal.asDiagonal();
}

// min over c ≥ 0 of (y − G c)ᵀ Σ⁻¹ (y − G c), G_ij = g_j(τ_i; s_j) at the given shapes: the
// generalized least-squares misfit of a term set with Σ = L Lᵀ fixed (NNLS on L⁻¹G, L⁻¹y).
double GlsMisfit(const Data& d, const std::vector<NoiseTerm>& terms,
                 const std::vector<double>& shapes, const Eigen::LLT<Eigen::MatrixXd>& sigma) {
  const auto points = static_cast<Eigen::Index>(d.y.size());
  const auto count = static_cast<Eigen::Index>(terms.size());
  Eigen::MatrixXd G(points, count);
  for (Eigen::Index i = 0; i < points; ++i) {
    for (Eigen::Index j = 0; j < count; ++j) {
      G(i, j) =
          NoiseTermBasis(terms[static_cast<std::size_t>(j)], d.tau[static_cast<std::size_t>(i)],
                         shapes[static_cast<std::size_t>(j)]);
    }
  }
  const Eigen::VectorXd b =
      sigma.matrixL().solve(Eigen::Map<const Eigen::VectorXd>(d.y.data(), points));
  if (count == 0) return b.squaredNorm();
  Eigen::MatrixXd A = sigma.matrixL().solve(G);
  for (Eigen::Index j = 0; j < count; ++j) {
    const double norm = A.col(j).norm();
    if (norm > 0) A.col(j) /= norm;
  }
  return (b - A * Nnls(A, b)).squaredNorm();
}

// The Δχ² threshold for removing `parameters` (1 or 2) parameters at once: `threshold` for one,
// and for two the χ²₂ quantile of the same tail probability α = P(χ²₁ > threshold) =
// erfc(√(threshold/2)), i.e. −2 ln α (χ²₂ has survival e^{−x/2}).
double RemovalThreshold(double threshold, int parameters) {
  if (parameters <= 1) return threshold;
  return -2.0 * std::log(std::erfc(std::sqrt(threshold / 2.0)));
}

// The factorised Σ of `fit` for the BIC, when available and positive definite.
std::optional<Eigen::LDLT<Eigen::MatrixXd>> BicCovariance(const Data& d, const TermFit& fit,
                                                          const NoiseFitOptions& options) {
  const std::optional<Eigen::MatrixXd> sigma = EstimateCovariance(d, fit, options);
  if (!sigma) return std::nullopt;
  Eigen::LDLT<Eigen::MatrixXd> ldlt(*sigma);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return std::nullopt;
  return ldlt;
}

// ---------------------------------------------------------------------------------------------
// Figures.

struct FigureUnit {
  std::string name;
  std::string unit;
  double si_per_unit = 1.0;  // SI value of one unit
  std::string description;
};

// The engineering unit of a coefficient (see CoefficientFigures).
FigureUnit UnitOf(const std::string& name, bool gyro) {
  if (gyro) {
    if (name == "quantization") {
      return {name, "arcsec", u::arcsec.si(), "quantization noise Q (σ = √3 Q/τ)"};
    }
    if (name == "angle_random_walk") {
      return {name, "deg/sqrt(h)", u::deg_per_sqrt_h.si(), "angle random walk N (σ = N/√τ)"};
    }
    if (name == "bias_instability") {
      return {name, "deg/h", u::deg_per_h.si(), "bias instability B (σ floor 0.664 B)"};
    }
    if (name == "rate_random_walk") {
      return {name, "deg/h/sqrt(h)", u::deg_per_h_per_sqrt_h.si(),
              "rate random walk K (σ = K √(τ/3))"};
    }
    if (name == "rate_ramp") {
      return {name, "deg/h/h", u::deg_per_h_per_h.si(), "rate ramp R (σ = R τ/√2)"};
    }
    if (name == "markov_sigma") {
      return {name, "deg/h", u::deg_per_h.si(), "Gauss-Markov rate noise σ (stationary)"};
    }
    if (name == "sinusoid_amplitude") {
      return {name, "deg/h", u::deg_per_h.si(), "sinusoidal rate amplitude Ω0"};
    }
  } else {
    if (name == "quantization") {
      return {name, "m/s", u::m_per_s.si(), "velocity quantization Q (σ = √3 Q/τ)"};
    }
    if (name == "angle_random_walk") {
      return {"velocity_random_walk", "m/s/sqrt(h)", u::m_per_s_per_sqrt_h.si(),
              "velocity random walk N (σ = N/√τ)"};
    }
    if (name == "bias_instability") {
      return {name, "ug", u::ug.si(), "bias instability B (σ floor 0.664 B)"};
    }
    if (name == "rate_random_walk") {
      return {"acceleration_random_walk", "m/s/sqrt(h)/h", u::m_per_s_per_h_per_sqrt_h.si(),
              "acceleration random walk K (σ = K √(τ/3))"};
    }
    if (name == "rate_ramp") {
      return {"acceleration_ramp", "ug/s", u::ug_per_s.si(), "acceleration ramp R (σ = R τ/√2)"};
    }
    if (name == "markov_sigma") {
      return {name, "ug", u::ug.si(), "Gauss-Markov acceleration noise σ (stationary)"};
    }
    if (name == "sinusoid_amplitude") {
      return {name, "ug", u::ug.si(), "sinusoidal acceleration amplitude Ω0"};
    }
  }
  if (name == "markov_correlation_time") {
    return {name, "s", u::s.si(), "Gauss-Markov correlation time T_c"};
  }
  if (name == "sinusoid_frequency") return {name, "Hz", u::Hz.si(), "sinusoid frequency f0"};
  return {name, "SI", 1.0, ""};
}

Figure MakeFigure(const FigureUnit& unit, double value_si, double uncertainty_si) {
  Figure f;
  f.name = unit.name;
  f.unit = unit.unit;
  f.value = value_si / unit.si_per_unit;
  f.uncertainty = uncertainty_si / unit.si_per_unit;
  f.description = unit.description;
  return f;
}

const NoiseCoefficient& Find(const std::vector<NoiseCoefficient>& coefficients,
                             std::string_view name) {
  for (const NoiseCoefficient& c : coefficients) {
    if (c.name == name) return c;
  }
  throw ParameterError(fmt::format("noise coefficient \"{}\": not in the result", name));
}

}  // namespace

// ---------------------------------------------------------------------------------------------

double OverlappingAvarEdf(PowerLawNoise noise, std::size_t n_rate_samples, double m) {
  const double N = static_cast<double>(n_rate_samples) + 1.0;  // phase points
  Require(m >= 1 && 2.0 * m < N, fmt::format("overlapping AVAR edf at m = {}, N = {}", m, N),
          "needs 1 <= m and 2m < N (N = rate samples + 1)");
  double edf = 1.0;
  switch (noise) {
    case PowerLawNoise::kWhitePm:
      edf = (N + 1.0) * (N - 2.0 * m) / (2.0 * (N - m));
      break;
    case PowerLawNoise::kWhiteFm:
      edf = (3.0 * (N - 1.0) / (2.0 * m) - 2.0 * (N - 2.0) / N) * 4.0 * m * m / (4.0 * m * m + 5.0);
      break;
    case PowerLawNoise::kFlickerFm:
      // m = 1: 2(N − 2)²/(2.3N − 4.9) (SP 1065 Table 5; the square is sometimes lost in copies).
      edf = m < 1.5 ? 2.0 * (N - 2.0) * (N - 2.0) / (2.3 * N - 4.9)
                    : 5.0 * N * N / (4.0 * m * (N + 3.0 * m));
      break;
    case PowerLawNoise::kRandomWalkFm:
      edf = (N - 2.0) / m * ((N - 1.0) * (N - 1.0) - 3.0 * m * (N - 1.0) + 4.0 * m * m) /
            ((N - 3.0) * (N - 3.0));
      break;
  }
  return std::max(1.0, edf);
}

double DefaultEdf(std::span<const ModelTerm> model, std::size_t n_rate_samples,
                  double sample_period_s, double tau_s) {
  const double m = std::round(tau_s / sample_period_s);
  // Share of each term in σ²(τ) and the ν of its power-law type.
  double total = 0.0;
  for (const ModelTerm& t : model) {
    if (t.c > 0) total += t.c * NoiseTermBasis(t.term, tau_s, t.shape);
  }
  if (!(total > 0)) return OverlappingAvarEdf(PowerLawNoise::kWhiteFm, n_rate_samples, m);
  const double white_pm = OverlappingAvarEdf(PowerLawNoise::kWhitePm, n_rate_samples, m);
  const double white_fm = OverlappingAvarEdf(PowerLawNoise::kWhiteFm, n_rate_samples, m);
  const double flicker_fm = OverlappingAvarEdf(PowerLawNoise::kFlickerFm, n_rate_samples, m);
  const double rw_fm = OverlappingAvarEdf(PowerLawNoise::kRandomWalkFm, n_rate_samples, m);
  double inverse = 0.0;
  for (const ModelTerm& t : model) {
    if (!(t.c > 0)) continue;
    const double share = t.c * NoiseTermBasis(t.term, tau_s, t.shape) / total;
    double inverse_edf = 1.0 / white_fm;
    switch (t.term) {
      case NoiseTerm::kQuantization:
      case NoiseTerm::kRateRamp:
      case NoiseTerm::kSinusoid:
        inverse_edf = 1.0 / white_pm;
        break;
      case NoiseTerm::kAngleRandomWalk:
        inverse_edf = 1.0 / white_fm;
        break;
      case NoiseTerm::kBiasInstability:
        inverse_edf = 1.0 / flicker_fm;
        break;
      case NoiseTerm::kRateRandomWalk:
        inverse_edf = 1.0 / rw_fm;
        break;
      case NoiseTerm::kGaussMarkov: {
        // Local slope of its σ², clamped to [−1, 1], interpolated between the three types.
        constexpr double kStep = 1e-3;
        const double slope =
            std::clamp(std::log(GaussMarkovAvar(1.0, t.shape, tau_s * std::exp(kStep)) /
                                GaussMarkovAvar(1.0, t.shape, tau_s * std::exp(-kStep))) /
                           (2.0 * kStep),
                       -1.0, 1.0);
        inverse_edf = slope < 0 ? (-slope) / white_fm + (1.0 + slope) / flicker_fm
                                : (1.0 - slope) / flicker_fm + slope / rw_fm;
        break;
      }
    }
    inverse += share * inverse_edf;
  }
  return 1.0 / inverse;
}

double ModelAvar(std::span<const ModelTerm> model, double tau_s) {
  double sum = 0.0;
  for (const ModelTerm& t : model) {
    if (t.c != 0) sum += t.c * NoiseTermBasis(t.term, tau_s, t.shape);
  }
  return sum;
}

void NoiseFitOptions::Validate() const {
  Require(!terms.empty(), "NoiseFitOptions.terms", "must name at least one term");
  for (std::size_t i = 0; i < terms.size(); ++i) {
    for (std::size_t j = i + 1; j < terms.size(); ++j) {
      Require(terms[i] != terms[j],
              fmt::format("NoiseFitOptions.terms ({} twice)", NoiseTermKey(terms[i])),
              "must not repeat a term");
    }
  }
  Require(std::isfinite(significance) && significance > 0,
          fmt::format("NoiseFitOptions.significance = {}", significance), "must be > 0");
  Require(
      std::isfinite(likelihood_ratio_threshold) && likelihood_ratio_threshold > 0,
      fmt::format("NoiseFitOptions.likelihood_ratio_threshold = {}", likelihood_ratio_threshold),
      "must be > 0");
  Require(max_irls_iterations >= 1,
          fmt::format("NoiseFitOptions.max_irls_iterations = {}", max_irls_iterations),
          "must be >= 1");
  Require(std::isfinite(irls_tolerance) && irls_tolerance > 0,
          fmt::format("NoiseFitOptions.irls_tolerance = {}", irls_tolerance), "must be > 0");
  const std::array<std::pair<const char*, double>, 6> shapes = {{
      {"markov_correlation_time_s", markov_correlation_time_s},
      {"markov_search_min_s", markov_search_min_s},
      {"markov_search_max_s", markov_search_max_s},
      {"sinusoid_frequency_hz", sinusoid_frequency_hz},
      {"sinusoid_search_min_hz", sinusoid_search_min_hz},
      {"sinusoid_search_max_hz", sinusoid_search_max_hz},
  }};
  for (const auto& [key, value] : shapes) {
    Require(std::isfinite(value) && value >= 0, fmt::format("NoiseFitOptions.{} = {}", key, value),
            "must be finite and >= 0");
  }
  if (markov_search_min_s > 0 && markov_search_max_s > 0) {
    Require(markov_search_max_s > markov_search_min_s, "NoiseFitOptions.markov_search_max_s",
            "must be > markov_search_min_s");
  }
  if (sinusoid_search_min_hz > 0 && sinusoid_search_max_hz > 0) {
    Require(sinusoid_search_max_hz > sinusoid_search_min_hz,
            "NoiseFitOptions.sinusoid_search_max_hz", "must be > sinusoid_search_min_hz");
  }
  Require(search_points_per_decade >= 4,
          fmt::format("NoiseFitOptions.search_points_per_decade = {}", search_points_per_decade),
          "must be >= 4");
}

NoiseFitResult FitNoiseModel(const AllanVarianceCurve& curve, const NoiseFitOptions& options) {
  options.Validate();
  const Data d = ValidateCurve(curve, true);
  const std::size_t points = d.y.size();
  // The requested terms in enum order, and their parameter count.
  std::vector<NoiseTerm> requested;
  for (NoiseTerm t : kAllNoiseTerms) {
    if (std::find(options.terms.begin(), options.terms.end(), t) != options.terms.end()) {
      requested.push_back(t);
    }
  }
  std::size_t parameters = 0;
  for (NoiseTerm t : requested) {
    const bool fixed = (t == NoiseTerm::kGaussMarkov && options.markov_correlation_time_s > 0) ||
                       (t == NoiseTerm::kSinusoid && options.sinusoid_frequency_hz > 0);
    parameters += HasShape(t) && !fixed ? 2 : 1;
  }
  if (points <= parameters) {
    throw InputError(fmt::format(
        "Allan variance curve: {} points for {} parameters; the fit needs more points than "
        "parameters (add τ values or request fewer terms)",
        points, parameters));
  }

  // Fit, then eliminate terms by the selection rule, refitting after every removal.
  std::array<std::optional<TermRecord>, std::size(kAllNoiseTerms)> records;
  std::vector<std::string> drop_notes;
  std::vector<NoiseTerm> current = requested;
  TermFit fit = FitTerms(d, current, options);
  auto remember = [&](const TermFit& f) {
    const std::vector<TermRecord> r = Records(d, f, options);
    for (std::size_t j = 0; j < f.terms.size(); ++j) {
      records[static_cast<std::size_t>(f.terms[j])] = r[j];
    }
    return r;
  };
  while (true) {
    const std::vector<TermRecord> r = remember(fit);
    if (options.selection == SelectionRule::kNone || current.size() == 1) break;
    if (options.selection == SelectionRule::kSignificance ||
        options.selection == SelectionRule::kLikelihoodRatio) {
      // Terms at the bound c = 0 first (removing them leaves the optimum unchanged).
      std::vector<NoiseTerm> zeros;
      for (std::size_t j = 0; j < current.size(); ++j) {
        if (!(fit.solve.c[j] > 0)) zeros.push_back(current[j]);
      }
      if (!zeros.empty() && zeros.size() < current.size()) {
        for (NoiseTerm t : zeros) {
          current = Without(current, t);
          drop_notes.push_back(fmt::format("{} (c = 0 at the bound)", NoiseTermKey(t)));
        }
        fit = FitTerms(d, current, options);
        continue;
      }
      if (options.selection == SelectionRule::kLikelihoodRatio) {
        // The removal that costs least Δχ²_G (GLS refits with the Σ of the current model and
        // its shapes), while that cost is below the threshold.
        const Eigen::MatrixXd sigma = SelectionCovariance(d, fit, options);
        const Eigen::LLT<Eigen::MatrixXd> llt(sigma);
        if (llt.info() != Eigen::Success) break;
        const double misfit_now = GlsMisfit(d, fit.terms, fit.shapes, llt);
        double best_excess = kInf, best_cost = kInf, best_threshold = 0.0;
        std::size_t best = 0;
        for (std::size_t j = 0; j < current.size(); ++j) {
          std::vector<NoiseTerm> terms;
          std::vector<double> shapes;
          for (std::size_t k = 0; k < current.size(); ++k) {
            if (k == j) continue;
            terms.push_back(fit.terms[k]);
            shapes.push_back(fit.shapes[k]);
          }
          const double cost = GlsMisfit(d, terms, shapes, llt) - misfit_now;
          const double threshold =
              RemovalThreshold(options.likelihood_ratio_threshold, fit.shape_searched[j] ? 2 : 1);
          if (cost - threshold < best_excess) {
            best_excess = cost - threshold;
            best_cost = cost;
            best_threshold = threshold;
            best = j;
          }
        }
        if (best_excess >= 0) break;
        drop_notes.push_back(fmt::format("{} (Δχ² = {:.2f} < {:.2f})",
                                         NoiseTermKey(fit.terms[best]), best_cost, best_threshold));
        current = Without(current, fit.terms[best]);
        fit = FitTerms(d, current, options);
        continue;
      }
      // Then the least significant term while it is below the threshold.
      std::size_t worst = 0;
      for (std::size_t j = 1; j < current.size(); ++j) {
        if (r[j].z < r[worst].z) worst = j;
      }
      if (r[worst].z >= options.significance) break;
      drop_notes.push_back(fmt::format("{} (z = {:.2f} < {:g})", NoiseTermKey(current[worst]),
                                       r[worst].z, options.significance));
      current = Without(current, current[worst]);
      fit = FitTerms(d, current, options);
      continue;
    }
    // kBic: the removal that lowers BIC most, while one does; every candidate is scored with
    // the Σ of the current (larger) model.
    const std::optional<Eigen::LDLT<Eigen::MatrixXd>> sigma = BicCovariance(d, fit, options);
    const Eigen::LDLT<Eigen::MatrixXd>* sigma_ptr = sigma ? &*sigma : nullptr;
    const double bic_now = Bic(d, fit, sigma_ptr);
    std::optional<TermFit> best;
    double best_bic = bic_now;
    NoiseTerm best_term = current.front();
    for (NoiseTerm t : current) {
      TermFit candidate = FitTerms(d, Without(current, t), options);
      const double bic = Bic(d, candidate, sigma_ptr);
      if (bic < best_bic) {
        best_bic = bic;
        best_term = t;
        best = std::move(candidate);
      }
    }
    if (!best) break;
    drop_notes.push_back(
        fmt::format("{} (BIC {:.2f} → {:.2f})", NoiseTermKey(best_term), bic_now, best_bic));
    current = Without(current, best_term);
    fit = std::move(*best);
  }

  NoiseFitResult result;
  result.sample_period_s = curve.sample_period_s;
  result.tau_s = d.tau;
  result.avar = d.y;
  result.edf = fit.solve.edf;
  result.model = MakeModel(fit.terms, fit.solve.c, fit.shapes);
  for (double tau : d.tau) result.model_avar.push_back(ModelAvar(result.model, tau));
  result.irls_iterations = fit.solve.iterations;
  result.quality_flags = fit.flags;

  // Covariance of the active parameters, ln(shape) rows converted to the shape.
  const std::vector<Parameter> active = ActiveParameters(fit);
  const std::optional<Eigen::MatrixXd> sigma = EstimateCovariance(d, fit, options);
  result.covariance = FisherCovariance(d, fit, active, sigma ? &*sigma : nullptr);
  result.correlated_uncertainty = sigma.has_value();
  for (std::size_t k = 0; k < active.size(); ++k) {
    const NoiseTerm term = fit.terms[active[k].term_index];
    if (active[k].is_shape) {
      const double shape = fit.shapes[active[k].term_index];
      result.covariance.row(static_cast<Eigen::Index>(k)) *= shape;
      result.covariance.col(static_cast<Eigen::Index>(k)) *= shape;
      result.parameter_names.push_back(ShapeName(term));
    } else {
      result.parameter_names.push_back("c_" + std::string(NoiseTermKey(term)));
    }
  }

  // Coefficients of every requested term, kept or dropped.
  for (NoiseTerm t : requested) {
    const bool kept = std::find(current.begin(), current.end(), t) != current.end();
    if (!kept) result.dropped.push_back(t);
    const TermRecord& r = *records[static_cast<std::size_t>(t)];
    const bool significant =
        options.selection == SelectionRule::kNone ? r.z >= options.significance : kept && r.c > 0;
    NoiseCoefficient amplitude;
    amplitude.name = CoefficientName(t);
    amplitude.term = t;
    amplitude.value = std::sqrt(std::max(0.0, r.c));
    amplitude.uncertainty = r.c > 0 ? r.u_c / (2.0 * std::sqrt(r.c)) : kNaN;
    amplitude.significant = significant;
    amplitude.upper_limit = std::sqrt(std::max(0.0, r.c) + 2.0 * r.u_c);
    result.coefficients.push_back(amplitude);
    if (HasShape(t)) {
      NoiseCoefficient shape;
      shape.name = ShapeName(t);
      shape.term = t;
      shape.value = r.c > 0 ? r.shape : kNaN;
      shape.uncertainty = r.c > 0 && r.shape_searched ? r.shape * r.u_ln_shape : kNaN;
      shape.significant = significant;
      result.coefficients.push_back(shape);
    }
  }

  // Goodness of fit with the final weights.
  for (std::size_t i = 0; i < points; ++i) {
    const double mu = fit.solve.mu[i];
    result.chi2 += fit.solve.edf[i] * (d.y[i] - mu) * (d.y[i] - mu) / (2.0 * mu * mu);
  }
  result.dof = static_cast<int>(points) - static_cast<int>(active.size());
  if (result.dof > 0) result.chi2_per_dof = result.chi2 / result.dof;
  if (sigma) {
    // rᵀ Σ⁻¹ r with the model-based covariance of the estimates.
    Eigen::VectorXd r(static_cast<Eigen::Index>(points));
    for (std::size_t i = 0; i < points; ++i) {
      r(static_cast<Eigen::Index>(i)) = d.y[i] - result.model_avar[i];
    }
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(*sigma);
    if (ldlt.info() == Eigen::Success && ldlt.isPositive()) {
      result.generalized_chi2 = r.dot(ldlt.solve(r));
      if (result.dof > 0) result.generalized_chi2_per_dof = result.generalized_chi2 / result.dof;
    }
  }
  result.deviance = fit.solve.deviance;
  {
    const std::optional<Eigen::LDLT<Eigen::MatrixXd>> bic_sigma = BicCovariance(d, fit, options);
    result.bic = Bic(d, fit, bic_sigma ? &*bic_sigma : nullptr);
  }

  // Quality flags.
  if (!result.correlated_uncertainty) {
    result.quality_flags.push_back(
        "uncertainties treat the τ points as independent (no sample_count/sample_period_s or "
        "correlated_points = false): they are too small by ~1.4 (white) to ~2 (random walk)");
  }
  if (d.default_edf) {
    result.quality_flags.push_back(
        "edf from the default overlapping-ADEV formulas (SP 1065 Table 5) mixed by the model");
  }
  for (const std::string& note : drop_notes) result.quality_flags.push_back("dropped " + note);
  // The generalized χ²/dof (else the diagonal one) beyond 3σ of its spread √(2/dof).
  const bool generalized = std::isfinite(result.generalized_chi2_per_dof);
  const double gof = generalized ? result.generalized_chi2_per_dof : result.chi2_per_dof;
  if (result.dof > 0 && std::abs(gof - 1.0) > 3.0 * std::sqrt(2.0 / result.dof)) {
    result.quality_flags.push_back(
        fmt::format("{}χ²/dof = {:.3g} with {} dof: the model or the edf do not describe the data",
                    generalized ? "generalized " : "", gof, result.dof));
  }
  if (!result.covariance.allFinite()) {
    result.quality_flags.push_back("covariance singular: kept terms are not separable");
  }
  return result;
}

const NoiseCoefficient& NoiseFitResult::at(std::string_view name) const {
  return Find(coefficients, name);
}

Figures NoiseFitResult::ToFigures(bool gyro) const {
  return CoefficientFigures(coefficients, gyro, sample_period_s);
}

std::string NoiseFitResult::Report(bool gyro) const {
  std::string out =
      fmt::format("{} noise model (IEEE Std 952 Annex C; weighted NNLS in σ², IRLS, {} points)\n",
                  gyro ? "Gyro" : "Accelerometer", tau_s.size());
  out += FigureTable(ToFigures(gyro));
  out += fmt::format(
      "χ²/dof = {:.3f}, generalized χ²/dof = {:.3f} ({} dof), deviance = {:.3f}, BIC = {:.3f}\n",
      chi2_per_dof, generalized_chi2_per_dof, dof, deviance, bic);
  std::string kept;
  for (const ModelTerm& t : model)
    kept += std::string(kept.empty() ? "" : ", ") + std::string(NoiseTermKey(t.term));
  out += "kept terms: " + kept + "\n";
  out += QualityFlagText(quality_flags);
  return out;
}

SlopeReadOff ReadOffSlopes(const AllanVarianceCurve& curve) {
  const Data d = ValidateCurve(curve, false);
  const std::size_t points = d.tau.size();
  std::vector<double> ln_tau(points), ln_sigma(points);
  for (std::size_t i = 0; i < points; ++i) {
    ln_tau[i] = std::log(d.tau[i]);
    ln_sigma[i] = 0.5 * std::log(d.y[i]);
  }
  // Local slopes of ln σ against ln τ between neighbouring points.
  std::vector<double> slope(points - 1);
  for (std::size_t i = 0; i + 1 < points; ++i) {
    slope[i] = (ln_sigma[i + 1] - ln_sigma[i]) / (ln_tau[i + 1] - ln_tau[i]);
  }
  struct Line {
    NoiseTerm term;
    double slope;
    double tau_ref_s;
  };
  const std::array<Line, 4> lines = {{{NoiseTerm::kQuantization, -1.0, std::sqrt(3.0)},
                                      {NoiseTerm::kAngleRandomWalk, -0.5, 1.0},
                                      {NoiseTerm::kRateRandomWalk, 0.5, 3.0},
                                      {NoiseTerm::kRateRamp, 1.0, std::sqrt(2.0)}}};
  SlopeReadOff out;
  out.sample_period_s = curve.sample_period_s;
  auto add = [&](NoiseTerm term, double value, double from, double to) {
    NoiseCoefficient c;
    c.name = std::string(NoiseTermKey(term));
    c.term = term;
    c.value = value;
    c.significant = std::isfinite(value);
    out.coefficients.push_back(c);
    out.tau_from_s.push_back(from);
    out.tau_to_s.push_back(to);
  };
  auto read_line = [&](const Line& line) {
    // The longest run of segments within the tolerance (ties: the closer mean slope).
    std::size_t best_begin = 0, best_length = 0;
    double best_mismatch = kInf;
    for (std::size_t i = 0; i < slope.size();) {
      if (std::abs(slope[i] - line.slope) > kSlopeTolerance) {
        ++i;
        continue;
      }
      std::size_t j = i;
      double mismatch = 0.0;
      while (j < slope.size() && std::abs(slope[j] - line.slope) <= kSlopeTolerance) {
        mismatch += std::abs(slope[j] - line.slope);
        ++j;
      }
      const std::size_t length = j - i;
      mismatch /= static_cast<double>(length);
      if (length > best_length || (length == best_length && mismatch < best_mismatch)) {
        best_begin = i;
        best_length = length;
        best_mismatch = mismatch;
      }
      i = j;
    }
    if (best_length == 0) {
      out.quality_flags.push_back(fmt::format("no region of slope {:+g}: {} not read off",
                                              line.slope, NoiseTermKey(line.term)));
      add(line.term, kNaN, kNaN, kNaN);
      return;
    }
    // Line of the given slope through the mean of the region's points, read at τ_ref.
    double intercept = 0.0;
    const std::size_t first = best_begin, last = best_begin + best_length;  // points first..last
    for (std::size_t p = first; p <= last; ++p) intercept += ln_sigma[p] - line.slope * ln_tau[p];
    intercept /= static_cast<double>(last - first + 1);
    add(line.term, std::exp(intercept + line.slope * std::log(line.tau_ref_s)), d.tau[first],
        d.tau[last]);
  };
  read_line(lines[0]);
  read_line(lines[1]);
  // B from an interior minimum of σ.
  const auto minimum = static_cast<std::size_t>(std::min_element(ln_sigma.begin(), ln_sigma.end()) -
                                                ln_sigma.begin());
  if (minimum > 0 && minimum + 1 < points) {
    add(NoiseTerm::kBiasInstability, std::exp(ln_sigma[minimum]) / kBiasInstabilityAdevFactor,
        d.tau[minimum], d.tau[minimum]);
  } else {
    out.quality_flags.push_back("σ has no interior minimum: bias_instability not read off");
    add(NoiseTerm::kBiasInstability, kNaN, kNaN, kNaN);
  }
  read_line(lines[2]);
  read_line(lines[3]);
  return out;
}

const NoiseCoefficient& SlopeReadOff::at(std::string_view name) const {
  return Find(coefficients, name);
}

Figures SlopeReadOff::ToFigures(bool gyro) const {
  return CoefficientFigures(coefficients, gyro, sample_period_s);
}

Figures CoefficientFigures(std::span<const NoiseCoefficient> coefficients, bool gyro,
                           double sample_period_s) {
  Figures figures;
  const NoiseCoefficient* white = nullptr;
  const NoiseCoefficient* walk = nullptr;
  for (const NoiseCoefficient& c : coefficients) {
    const FigureUnit unit = UnitOf(c.name, gyro);
    if (c.significant && std::isfinite(c.value)) {
      figures.push_back(MakeFigure(unit, c.value, c.uncertainty));
      if (c.name == "angle_random_walk") white = &c;
      if (c.name == "rate_random_walk") walk = &c;
    } else if (std::isfinite(c.upper_limit)) {
      FigureUnit limit = unit;
      limit.name += "_upper_limit";
      limit.description = "2σ upper limit: not significant, dropped from the model";
      figures.push_back(MakeFigure(limit, c.upper_limit, kNaN));
    }
  }
  // The continuous-time densities a filter takes, and the per-sample σ at Δt.
  const bool has_period = sample_period_s > 0 && std::isfinite(sample_period_s);
  if (white != nullptr) {
    figures.push_back(MakeFigure(
        gyro ? FigureUnit{"angle_random_walk_density", "rad/s/sqrt(Hz)",
                          u::rad_per_s_per_sqrt_hz.si(),
                          "white rate noise density √q = N (two-sided PSD N²; one-sided 2N²)"}
             : FigureUnit{"velocity_random_walk_density", "m/s^2/sqrt(Hz)",
                          (u::m_per_s2 / u::sqrt_hz).si(),
                          "white acceleration noise density √q = N (two-sided PSD N²)"},
        white->value, white->uncertainty));
    if (has_period) {
      const double root = std::sqrt(sample_period_s);
      figures.push_back(MakeFigure(
          FigureUnit{
              gyro ? "angle_random_walk_discrete_sigma" : "velocity_random_walk_discrete_sigma",
              gyro ? "rad/s" : "m/s^2", 1.0,
              fmt::format("σ of one sample at Δt = {:g} s: N/√Δt", sample_period_s)},
          white->value / root, white->uncertainty / root));
    }
  }
  if (walk != nullptr) {
    figures.push_back(MakeFigure(
        gyro ? FigureUnit{"rate_random_walk_density", "rad/s^2/sqrt(Hz)",
                          (u::rad_per_s2 / u::sqrt_hz).si(),
                          "bias-drift driving noise density √q = K (ḃ = w, two-sided PSD K²)"}
             : FigureUnit{"acceleration_random_walk_density", "m/s^3/sqrt(Hz)",
                          (u::m_per_s2 / u::s / u::sqrt_hz).si(),
                          "bias-drift driving noise density √q = K (ḃ = w, two-sided PSD K²)"},
        walk->value, walk->uncertainty));
    if (has_period) {
      const double root = std::sqrt(sample_period_s);
      figures.push_back(MakeFigure(
          FigureUnit{
              gyro ? "rate_random_walk_discrete_sigma" : "acceleration_random_walk_discrete_sigma",
              gyro ? "rad/s" : "m/s^2", 1.0,
              fmt::format("σ of one bias step at Δt = {:g} s: K√Δt", sample_period_s)},
          walk->value * root, walk->uncertainty * root));
    }
  }
  return figures;
}

}  // namespace gyrolab::reduction::noise
