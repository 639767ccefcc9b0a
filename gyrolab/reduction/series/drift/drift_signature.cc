#include "gyrolab/reduction/series/drift/drift_signature.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/reduction/common/least_squares.h"

namespace gyrolab::reduction::drift {
namespace {

constexpr double kMadToSigma = 1.4826;

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// σ from the median absolute deviation about the median.
double RobustSigma(const std::vector<double>& v) {
  const double m = Median(v);
  std::vector<double> d(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) d[i] = std::fabs(v[i] - m);
  return kMadToSigma * Median(std::move(d));
}

// Least squares y ≈ X β; returns β and writes the residual.
Eigen::VectorXd Fit(const Eigen::MatrixXd& X, std::span<const double> y,
                    std::vector<double>& residual) {
  const Eigen::Map<const Eigen::VectorXd> Y(y.data(), static_cast<Eigen::Index>(y.size()));
  const Eigen::VectorXd beta = SolveLeastSquaresByQr(X, Y);
  const Eigen::VectorXd r = Y - X * beta;
  residual.assign(r.data(), r.data() + r.size());
  return beta;
}

// Columns 1, cos θ, sin θ, cos 2θ, sin 2θ, then a unit step at each of `steps`.
Eigen::MatrixXd Design(std::size_t n, double dt, double cycle_s,
                       const std::vector<std::size_t>& steps) {
  Eigen::MatrixXd X(static_cast<Eigen::Index>(n), 5 + static_cast<Eigen::Index>(steps.size()));
  for (std::size_t i = 0; i < n; ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    const double theta = 2.0 * std::numbers::pi * static_cast<double>(i) * dt / cycle_s;
    X(row, 0) = 1.0;
    X(row, 1) = std::cos(theta);
    X(row, 2) = std::sin(theta);
    X(row, 3) = std::cos(2.0 * theta);
    X(row, 4) = std::sin(2.0 * theta);
    for (std::size_t j = 0; j < steps.size(); ++j) {
      X(row, 5 + static_cast<Eigen::Index>(j)) = i >= steps[j] ? 1.0 : 0.0;
    }
  }
  return X;
}

// Mean of v[a, b) from prefix sums P (P[k] = Σ_{i<k} v_i).
double MeanOf(const std::vector<double>& P, std::size_t a, std::size_t b) {
  return (P[b] - P[a]) / static_cast<double>(b - a);
}

std::vector<double> PrefixSums(const std::vector<double>& v) {
  std::vector<double> P(v.size() + 1, 0.0);
  for (std::size_t i = 0; i < v.size(); ++i) P[i + 1] = P[i] + v[i];
  return P;
}

}  // namespace

void SignatureOptions::Validate() const {
  Require(cycle_s > 0 && std::isfinite(cycle_s), "signature cycle_s", "must be > 0 s");
  Require(window_s > 0 && window_s * 8 <= cycle_s, "signature window_s",
          "must be > 0 and at most an eighth of the cycle");
  Require(significance >= 3 && std::isfinite(significance), "signature significance",
          "must be >= 3 (σ)");
  Require(erratic_ratio > 1.5 && std::isfinite(erratic_ratio), "signature erratic_ratio",
          "must be > 1.5");
  Require(anisoelastic_limit >= 0 && std::isfinite(anisoelastic_limit),
          "signature anisoelastic_limit", "must be >= 0");
  Require(slew_period_s >= 0 && std::isfinite(slew_period_s), "signature slew_period_s",
          "must be >= 0 s (0: no flotation check)");
}

bool SignatureResult::Has(const std::string& fault) const {
  return std::any_of(findings.begin(), findings.end(),
                     [&](const SignatureFinding& f) { return f.fault == fault; });
}

SignatureResult DiagnoseDriftSignature(std::span<const double> rate, double dt,
                                       const SignatureOptions& o) {
  o.Validate();
  Require(dt > 0 && std::isfinite(dt), "signature sample period", "must be > 0 s");
  const std::size_t n = rate.size();
  if (static_cast<double>(n) * dt < 2.0 * o.cycle_s) {
    throw InputError(fmt::format(
        "drift signature: the record is {:g} s long; it needs at least two whole cycles of "
        "{:g} s (give the table's revolution period as the cycle)",
        static_cast<double>(n) * dt, o.cycle_s));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(rate[i])) {
      throw InputError(
          fmt::format("drift signature: sample {} is not finite; remove or repair it", i + 1));
    }
  }
  const auto w = static_cast<std::size_t>(std::max(3.0, std::round(o.window_s / dt)));
  const std::size_t per_cycle = static_cast<std::size_t>(std::round(o.cycle_s / dt));
  const double cycles = static_cast<double>(n) / static_cast<double>(per_cycle);
  SignatureResult result;

  // 1. The normal curve and the second harmonic; the noise from first differences.
  std::vector<double> r;
  Fit(Design(n, dt, o.cycle_s, {}), rate, r);
  std::vector<double> diff(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) diff[i] = r[i + 1] - r[i];
  const double sigma_n = RobustSigma(diff) / std::numbers::sqrt2;
  result.noise_sigma = sigma_n;

  // 2. Friction and binding: windows whose local σ of Δr/√2 is erratic_ratio × σ_n.
  std::vector<bool> masked(n, false);
  std::size_t stretches = 0;
  for (std::size_t a = 0; a + w <= n - 1;) {
    double s2 = 0.0;
    for (std::size_t i = a; i < a + w; ++i) s2 += diff[i] * diff[i];
    const double local = std::sqrt(s2 / (2.0 * static_cast<double>(w)));
    if (local <= o.erratic_ratio * sigma_n) {
      a += w / 2;
      continue;
    }
    // A stretch: extend while the next window is erratic too.
    std::size_t b = a + w;
    double peak = local;
    while (b + w <= n - 1) {
      double t2 = 0.0;
      for (std::size_t i = b; i < b + w; ++i) t2 += diff[i] * diff[i];
      const double next = std::sqrt(t2 / (2.0 * static_cast<double>(w)));
      if (next <= o.erratic_ratio * sigma_n) break;
      peak = std::max(peak, next);
      b += w;
    }
    ++stretches;
    for (std::size_t i = a >= w ? a - w : 0; i < std::min(n, b + w); ++i) masked[i] = true;
    result.findings.push_back(
        {"friction-binding",
         fmt::format("erratic drift for {:.0f} s (local σ {:.1f} × the record's): friction and "
                     "binding",
                     static_cast<double>(b - a) * dt, peak / sigma_n),
         static_cast<double>(a) * dt, peak, peak / sigma_n});
    a = b;
  }
  if (static_cast<double>(stretches) > 3.0 * cycles) {
    result.findings.push_back(
        {"friction-binding",
         fmt::format("{} erratic stretches in {:.1f} cycles, many per cycle: dirt (renew the "
                     "flotation fluid, clean the jewel pivots)",
                     stretches, cycles),
         0.0, 0.0, static_cast<double>(stretches) / cycles});
  }

  // 3. Mass shift: persistent steps in r.
  const std::vector<double> P = PrefixSums(r);
  std::vector<double> D(n, 0.0);
  std::vector<double> d_values;
  for (std::size_t k = w; k + w <= n; ++k) {
    D[k] = MeanOf(P, k, k + w) - MeanOf(P, k - w, k);
    d_values.push_back(D[k]);
  }
  const double sigma_d = RobustSigma(d_values);
  // Candidates: local maxima of |D| above the threshold; a step is a candidate whose
  // coefficient in a joint fit (harmonics + a unit step at every candidate) confirms it: a
  // transient (bubble, slew excursion) cannot hold a level to the end of the record.
  std::vector<std::size_t> candidates;
  for (std::size_t k = w; k + w <= n; ++k) {
    const double a = std::fabs(D[k]);
    if (a <= o.significance * sigma_d || masked[k]) continue;
    bool peak = true;
    for (std::size_t j = k - w + 1; j < k + w && peak; ++j) peak = std::fabs(D[j]) <= a;
    if (peak) candidates.push_back(k);
  }
  std::vector<std::size_t> steps;
  std::vector<double> step_sizes;
  if (!candidates.empty()) {
    std::vector<double> scratch;
    const Eigen::VectorXd joint = Fit(Design(n, dt, o.cycle_s, candidates), rate, scratch);
    for (std::size_t j = 0; j < candidates.size(); ++j) {
      const double coefficient = joint(5 + static_cast<Eigen::Index>(j));
      const double d = D[candidates[j]];
      if (coefficient * d > 0 && std::fabs(coefficient) > 0.5 * std::fabs(d)) {
        steps.push_back(candidates[j]);
        step_sizes.push_back(coefficient);
      }
    }
  }
  // Two opposite steps closer than an eighth of a cycle are one transient (a box), not a shift.
  {
    std::vector<bool> drop(steps.size(), false);
    for (std::size_t j = 0; j + 1 < steps.size(); ++j) {
      if (steps[j + 1] - steps[j] < per_cycle / 8 && step_sizes[j] * step_sizes[j + 1] < 0) {
        drop[j] = drop[j + 1] = true;
      }
    }
    std::vector<std::size_t> kept;
    std::vector<double> kept_sizes;
    for (std::size_t j = 0; j < steps.size(); ++j) {
      if (drop[j]) continue;
      kept.push_back(steps[j]);
      kept_sizes.push_back(step_sizes[j]);
    }
    steps = std::move(kept);
    step_sizes = std::move(kept_sizes);
  }
  if (!steps.empty()) {
    // Recurrence: steps of each sign at one phase of the cycle.
    std::vector<double> magnitudes;
    for (double s : step_sizes) magnitudes.push_back(std::fabs(s));
    const double size = Median(magnitudes);
    const double per = static_cast<double>(steps.size()) / cycles;
    result.findings.push_back(
        {"mass-shift",
         fmt::format(
             "{} abrupt drift changes of {:.3g} in {:.1f} cycles ({:.1f} per cycle){}",
             steps.size(), size, cycles, per,
             per >= 0.8 ? ": once per cycle, a loose part or bearings not tight enough" : ""),
         static_cast<double>(steps.front()) * dt, size, size / sigma_d});
  }

  // 4. Refit with the steps; the second harmonic and the gas bubble from that residual.
  std::vector<double> r2;
  const Eigen::MatrixXd X = Design(n, dt, o.cycle_s, steps);
  const Eigen::VectorXd beta = Fit(X, rate, r2);
  result.first_harmonic = std::hypot(beta(1), beta(2));
  result.second_harmonic = std::hypot(beta(3), beta(4));
  // Standard error with the residual's correlation: σ_eff² = B · var(means of blocks of B).
  const std::size_t block = std::max(w, per_cycle / 16);
  std::vector<double> block_means;
  const std::vector<double> P2 = PrefixSums(r2);
  for (std::size_t a = 0; a + block <= n; a += block)
    block_means.push_back(MeanOf(P2, a, a + block));
  double var_means = 0.0;
  for (double m : block_means) var_means += m * m;
  var_means /= static_cast<double>(block_means.size());
  const double sigma_eff = std::sqrt(std::max(var_means * static_cast<double>(block), 0.0));
  result.second_harmonic_se = sigma_eff * std::sqrt(2.0 / static_cast<double>(n));
  if (result.second_harmonic > o.significance * result.second_harmonic_se &&
      result.second_harmonic > o.anisoelastic_limit) {
    result.findings.push_back(
        {"anisoelasticity",
         fmt::format("second harmonic of amplitude {:.3g} ({:.0f} σ): anisoelasticity of the "
                     "bearings and float",
                     result.second_harmonic, result.second_harmonic / result.second_harmonic_se),
         0.0, result.second_harmonic, result.second_harmonic / result.second_harmonic_se});
  }

  // Gas bubble: two opposite lobes of the smoothed residual within a quarter cycle.
  std::vector<double> smooth(n, 0.0), unmasked;
  for (std::size_t k = w / 2; k + w / 2 < n && k >= w / 2; ++k) {
    smooth[k] = MeanOf(P2, k - w / 2, k + w / 2 + 1);
    if (!masked[k]) unmasked.push_back(smooth[k]);
  }
  const double sigma_s = RobustSigma(unmasked);
  const double band = o.significance * sigma_s;
  const std::size_t quarter = per_cycle / 4;
  for (std::size_t k = 0; k < n; ++k) {
    if (masked[k] || std::fabs(smooth[k]) <= band) continue;
    if (o.slew_period_s > 0) {
      // Excursions that start at a slew belong to the flotation check below.
      const double phase = std::fmod(static_cast<double>(k) * dt, o.slew_period_s);
      if (phase < 2.0 * o.window_s || o.slew_period_s - phase < o.window_s) continue;
    }
    // The lobe's extreme, then an opposite lobe within a quarter cycle.
    std::size_t end = k;
    double extreme = smooth[k];
    while (end < n && std::fabs(smooth[end]) > band && smooth[end] * smooth[k] > 0) {
      if (std::fabs(smooth[end]) > std::fabs(extreme)) extreme = smooth[end];
      ++end;
    }
    std::size_t j = end;
    double opposite = 0.0;
    while (j < std::min(n, k + quarter)) {
      if (!masked[j] && std::fabs(smooth[j]) > band && smooth[j] * extreme < 0) {
        opposite = smooth[j];
        while (j < n && smooth[j] * extreme < 0 && std::fabs(smooth[j]) > 0.2 * band) {
          if (std::fabs(smooth[j]) > std::fabs(opposite)) opposite = smooth[j];
          ++j;
        }
        break;
      }
      ++j;
    }
    if (opposite != 0.0) {
      const double amplitude = 0.5 * (std::fabs(extreme) + std::fabs(opposite));
      result.findings.push_back(
          {"gas-bubble",
           fmt::format("a single cyclic excursion of {:.3g} lasting {:.0f} s, much shorter than "
                       "the cycle: a gas bubble passing the stops (drain and refill the fluid)",
                       amplitude, static_cast<double>(j - k) * dt),
           static_cast<double>(k) * dt, amplitude, amplitude / sigma_s});
    }
    k = std::max(j, end);
  }

  // 5. Flotation temperature: the slew-locked excursion.
  if (o.slew_period_s > 0) {
    const auto period = static_cast<std::size_t>(std::round(o.slew_period_s / dt));
    const std::size_t head = std::max<std::size_t>(1, period / 4);
    std::vector<double> excursions;
    for (std::size_t j = 0; (j + 1) * period <= n; ++j) {
      const double sign = j % 2 == 0 ? 1.0 : -1.0;
      excursions.push_back(sign * (MeanOf(P2, j * period, j * period + head) -
                                   MeanOf(P2, j * period + head, (j + 1) * period)));
    }
    if (excursions.size() >= 4) {
      double mean = 0.0;
      for (double e : excursions) mean += e;
      mean /= static_cast<double>(excursions.size());
      double var = 0.0;
      for (double e : excursions) var += (e - mean) * (e - mean);
      const double se = std::sqrt(var / static_cast<double>(excursions.size() - 1) /
                                  static_cast<double>(excursions.size()));
      if (se > 0 && std::fabs(mean) > o.significance * se) {
        result.findings.push_back(
            {"flotation-temperature",
             fmt::format("the drift leaves the normal curve after each slew by {:.3g} ({:.0f} "
                         "σ): flotation fluid off its optimum temperature (adjust the "
                         "thermostat)",
                         std::fabs(mean), std::fabs(mean) / se),
             0.0, std::fabs(mean), std::fabs(mean) / se});
      }
    }
  }
  return result;
}

}  // namespace gyrolab::reduction::drift
