// Gauss-Markov discretisation (declared in gauss_markov.h).
#include "gyrolab/blocks/noise/gauss_markov.h"

#include <algorithm>
#include <cmath>

#include "gyrolab/core/contracts.h"

namespace gyrolab::blocks {
namespace {

// Below this Δt/T_c the closed form of h(a) cancels and its series is used.
constexpr double kMarkovSeriesLimit = 1.0;
// Series terms are summed until they fall below this fraction of the running sum.
constexpr double kMarkovSeriesTolerance = 1e-17;

// h(a) = a − 2(1 − e^{−a}) + (1 − e^{−2a})/2 = ∫₀^a (1 − e^{−v})² dv.
double IntegratedMarkovH(double a) {
  if (a > kMarkovSeriesLimit) return a + 2.0 * std::expm1(-a) - 0.5 * std::expm1(-2.0 * a);
  // Σ_{n≥3} (−1)^n (2 − 2^{n−1}) aⁿ/n!.
  double power = a * a / 2.0;  // aⁿ/n! at n = 2
  double two_n1 = 2.0;         // 2^{n−1} at n = 2
  double sum = 0.0;
  for (int n = 3; n < 60; ++n) {
    power *= a / n;
    two_n1 *= 2.0;
    const double term = ((n % 2 == 0) ? 1.0 : -1.0) * (2.0 - two_n1) * power;
    sum += term;
    if (std::abs(term) < kMarkovSeriesTolerance * std::abs(sum)) break;
  }
  return sum;
}

}  // namespace

GaussMarkovStep DiscretiseGaussMarkov(double sigma, double correlation_time_s, double dt_s) {
  Require(sigma >= 0 && std::isfinite(sigma), "Gauss-Markov sigma", "must be finite and >= 0");
  Require(correlation_time_s > 0 && std::isfinite(correlation_time_s),
          "Gauss-Markov correlation time", "must be finite and > 0 s");
  Require(dt_s > 0 && std::isfinite(dt_s), "Gauss-Markov sample period",
          "must be finite and > 0 s");
  GaussMarkovStep step;
  step.phi = std::exp(-dt_s / correlation_time_s);
  step.drive_sigma = sigma * std::sqrt(1.0 - step.phi * step.phi);
  return step;
}

GaussMarkovMeanStep DiscretiseGaussMarkovWithMean(double sigma, double correlation_time_s,
                                                  double dt_s) {
  Require(correlation_time_s > 0 && std::isfinite(correlation_time_s),
          "Gauss-Markov correlation time", "must be finite and > 0 s");
  const double sigma2 = sigma * sigma;
  const double a = dt_s / correlation_time_s;
  const double one_minus_phi = -std::expm1(-a);
  const double one_minus_phi2 = -std::expm1(-2.0 * a);
  GaussMarkovMeanStep step;
  step.phi = std::exp(-a);
  // Covariance of the state innovation u and of the interval-mean innovation v (header).
  const double var_u = sigma2 * one_minus_phi2;
  const double var_v = 2.0 * sigma2 * IntegratedMarkovH(a) / (a * a);
  const double cov_uv = sigma2 * one_minus_phi * one_minus_phi / a;
  // Cholesky factor of [[var_u, cov], [cov, var_v]].
  step.l11 = std::sqrt(var_u);
  step.l21 = step.l11 > 0 ? cov_uv / step.l11 : 0.0;
  step.l22 = std::sqrt(std::max(0.0, var_v - step.l21 * step.l21));
  step.mean_gain = one_minus_phi / a;  // E[ω̄_k | x_k] = x_k (1 − φ)/a
  return step;
}

}  // namespace gyrolab::blocks
