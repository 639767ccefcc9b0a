#include "gyrolab/reduction/series/allan/confidence.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include <boost/math/distributions/chi_squared.hpp>

#include "gyrolab/core/contracts.h"

namespace gyrolab::reduction::allan {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// J_max of [GR] §3.6: the longest exact sum before the large-N forms take over.
constexpr int kJmax = 100;

// Binomial coefficient C(n, k) for the small n (≤ 12) of the d ≤ 3 difference filters.
double Binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double c = 1.0;
  for (int i = 1; i <= k; ++i) c = c * static_cast<double>(n - k + i) / static_cast<double>(i);
  return c;
}

// Generalized autocovariance of the continuous-time power-law process w with S_w ∝ f^α
// ([GR] eq 7), up to a positive factor; 0·ln 0 = 0.
double Sw(double t, int alpha) {
  const double a = std::abs(t);
  const double log_a = a > 0.0 ? std::log(a) : 0.0;
  switch (alpha) {
    case 2:
      return -a;
    case 1:
      return a * a * log_a;
    case 0:
      return a * a * a;
    case -1:
      return -std::pow(a, 4) * log_a;
    case -2:
      return -std::pow(a, 5);
    case -3:
      return std::pow(a, 6) * log_a;
    case -4:
      return std::pow(a, 7);
    default:
      GYROLAB_ASSERT(false);
      return 0.0;
  }
}

// Autocovariance of the phase x as the first difference of w over 1/F, scaled by F ([GR] eq 8);
// F = ∞ is the limit sw(t; α + 2).
double Sx(double t, double F, int alpha) {
  if (std::isinf(F)) return Sw(t, alpha + 2);
  return F * F * (2.0 * Sw(t, alpha) - Sw(t - 1.0 / F, alpha) - Sw(t + 1.0 / F, alpha));
}

// Autocovariance of the d-th difference z of x at unit spacing ([GR] eq 9):
// sz(t) = Σ_{k=−d..d} (−1)^k C(2d, d − k) sx(t + k).
double Sz(double t, double F, int alpha, int d) {
  double sum = 0.0;
  for (int k = -d; k <= d; ++k) {
    const double sign = (k % 2 == 0) ? 1.0 : -1.0;
    sum += sign * Binomial(2 * d, d - k) * Sx(t + static_cast<double>(k), F, alpha);
  }
  return sum;
}

// [GR] eq 10: sz²(0) + 2 Σ_{j=1}^{J−1} (1 − j/M) sz²(j/S) + (1 − J/M) sz²(J/S).
double BasicSum(double J, double M, double S, double F, int alpha, int d) {
  const double s0 = Sz(0.0, F, alpha, d);
  double sum = s0 * s0;
  const auto last = static_cast<int>(J);
  for (int j = 1; j < last; ++j) {
    const double s = Sz(static_cast<double>(j) / S, F, alpha, d);
    sum += 2.0 * (1.0 - static_cast<double>(j) / M) * s * s;
  }
  const double sJ = Sz(J / S, F, alpha, d);
  sum += (1.0 - J / M) * sJ * sJ;
  return sum;
}

// 1/ν = BasicSum(J, M, S, F) / (M sz²(0; F)) ([GR] eq 13 and the exact branches of §3.6).
double InverseEdfFromSum(double J, double M, double S, double F, int alpha, int d) {
  const double s0 = Sz(0.0, F, alpha, d);
  return BasicSum(J, M, S, F, alpha, d) / (M * s0 * s0);
}

// (a0, a1) of [GR] Table 1 (modified variances, F = 1), rows α = 2 … −4, columns d = 1 … 3.
// NaN marks the combinations with α + 2d ≤ 1.
constexpr double kNa = std::numeric_limits<double>::quiet_NaN();
constexpr std::array<std::array<std::array<double, 2>, 3>, 7> kTable1 = {{
    {{{2.0 / 3.0, 1.0 / 3.0}, {7.0 / 9.0, 1.0 / 2.0}, {22.0 / 25.0, 2.0 / 3.0}}},  // α = 2
    {{{0.840, 0.345}, {0.997, 0.616}, {1.141, 0.843}}},                            // α = 1
    {{{1.079, 0.368}, {1.033, 0.607}, {1.184, 0.848}}},                            // α = 0
    {{{kNa, kNa}, {1.048, 0.534}, {1.180, 0.816}}},                                // α = −1
    {{{kNa, kNa}, {1.302, 0.535}, {1.175, 0.777}}},                                // α = −2
    {{{kNa, kNa}, {kNa, kNa}, {1.194, 0.703}}},                                    // α = −3
    {{{kNa, kNa}, {kNa, kNa}, {1.489, 0.702}}},                                    // α = −4
}};

// (a0, a1) of [GR] Table 2 (unmodified variances, F = m), same layout.
constexpr std::array<std::array<std::array<double, 2>, 3>, 7> kTable2 = {{
    {{{3.0 / 2.0, 1.0 / 2.0}, {35.0 / 18.0, 1.0}, {231.0 / 100.0, 3.0 / 2.0}}},  // α = 2
    {{{78.6, 25.2}, {790.0, 410.0}, {9950.0, 6520.0}}},                          // α = 1
    {{{2.0 / 3.0, 1.0 / 6.0}, {2.0 / 3.0, 1.0 / 3.0}, {7.0 / 9.0, 1.0 / 2.0}}},  // α = 0
    {{{kNa, kNa}, {0.852, 0.375}, {0.997, 0.617}}},                              // α = −1
    {{{kNa, kNa}, {1.079, 0.368}, {1.033, 0.607}}},                              // α = −2
    {{{kNa, kNa}, {kNa, kNa}, {1.053, 0.553}}},                                  // α = −3
    {{{kNa, kNa}, {kNa, kNa}, {1.302, 0.535}}},                                  // α = −4
}};

// (b0, b1) of [GR] Table 3 (unmodified, α = 1: sz(0; m) ≈ b0 + b1 ln m), columns d = 1 … 3.
constexpr std::array<std::array<double, 2>, 3> kTable3 = {
    {{6.0, 4.0}, {15.23, 12.0}, {47.8, 40.0}}};

const std::array<double, 2>& TableEntry(
    const std::array<std::array<std::array<double, 2>, 3>, 7>& table, int alpha, int d) {
  return table[static_cast<std::size_t>(2 - alpha)][static_cast<std::size_t>(d - 1)];
}

std::string AlphaText(int alpha) { return std::to_string(alpha); }

// SP 1065 TOTVAR (b, c) for α = 0, −1, −2.
bool TotvarCoefficients(int alpha, double& b, double& c) {
  switch (alpha) {
    case 0:
      b = 1.50, c = 0.0;
      return true;
    case -1:
      b = 1.17, c = 0.22;
      return true;
    case -2:
      b = 0.93, c = 0.36;
      return true;
    default:
      return false;
  }
}

// SP 1065 MTOTVAR (b, c) for α = 2 … −2 (used for TTOT too).
void MtotvarCoefficients(int alpha, double& b, double& c) {
  static constexpr std::array<std::array<double, 2>, 5> kTable = {
      {{1.90, 2.1}, {1.20, 1.40}, {1.10, 1.2}, {0.85, 0.50}, {0.75, 0.31}}};
  const auto& row = kTable[static_cast<std::size_t>(2 - alpha)];
  b = row[0];
  c = row[1];
}

// Stable32 1.60's line for MTOT/TTOT at m ≥ 10 (confidence.h, MtotEdf::kStable32): (b, c)
// inferred from its bounds on PHASE.DAT, white FM and flicker PM only.
bool Stable32MtotCoefficients(int alpha, double& b, double& c) {
  switch (alpha) {
    case 1:
      b = 1.733, c = 2.99;
      return true;
    case 0:
      b = 1.332, c = 1.89;
      return true;
    default:
      return false;
  }
}

// Below this m Stable32 1.60 gives MTOT/TTOT the MDEV EDF.
constexpr int kStable32MtotFirstLineM = 10;

// [HT] HTOTVAR (b0, b1) for α = 0 … −4.
bool HtotvarCoefficients(int alpha, double& b0, double& b1) {
  static constexpr std::array<std::array<double, 2>, 5> kTable = {
      {{0.559, 1.004}, {0.868, 1.140}, {0.938, 1.696}, {0.974, 2.554}, {1.276, 3.149}}};
  if (alpha > 0 || alpha < -4) return false;
  const auto& row = kTable[static_cast<std::size_t>(-alpha)];
  b0 = row[0];
  b1 = row[1];
  return true;
}

void RequireAlphaIn(int alpha, int lowest, const std::string& what) {
  Require(alpha >= lowest && alpha <= 2, what + ": alpha = " + AlphaText(alpha),
          "must be in [" + std::to_string(lowest) + ", 2]");
}

void RequireEdfPositive(double edf, const std::string& what, int m, std::size_t n_phase) {
  Require(std::isfinite(edf) && edf > 0.0,
          what + ": edf = " + std::to_string(edf) + " at m = " + std::to_string(m) +
              ", N = " + std::to_string(n_phase),
          "the record is too short for this averaging factor (edf must be > 0)");
}

// Thêo1 EDF of SP 1065 (Howe and Peppler 2003), τ = 0.75·m in units of τ0.
double Theo1Edf(int alpha, int m, std::size_t n_phase) {
  const double N = static_cast<double>(n_phase);
  const double t = 0.75 * static_cast<double>(m);
  switch (alpha) {
    case 2:
      return (0.86 * (N + 1.0) * (N - 4.0 * t / 3.0) / (N - t)) * (t / (t + 1.14));
    case 1:
      return ((4.798 * N * N - 6.374 * N * t + 12.387 * t) / (std::sqrt(t + 36.6) * (N - t))) *
             (t / (t + 0.3));
    case 0:
      return ((4.1 * N + 0.8) / t - (3.1 * N + 6.5) / N) *
             (std::pow(t, 1.5) / (std::pow(t, 1.5) + 5.2));
    case -1:
      return ((2.0 * N * N - 1.3 * N * t - 3.5 * t) / (N * t)) * (t * t * t / (t * t * t + 2.3));
    default: {  // α = −2
      const double u = 4.4 * N - 1.0;
      return ((4.4 * N - 2.0) / (2.9 * t)) *
             ((u * u - 8.6 * t * u + 11.4 * t * t) / ((4.4 * N - 3.0) * (4.4 * N - 3.0)));
    }
  }
}

}  // namespace

double GreenhallEdf(int alpha, int d, int m, bool modified, bool overlapping, std::size_t n_phase,
                    GreenhallVersion version) {
  const std::string what = "GreenhallEdf";
  Require(d >= 1 && d <= 3, what + ": d = " + std::to_string(d), "must be 1, 2 or 3");
  RequireAlphaIn(alpha, -4, what);
  Require(alpha + 2 * d > 1, what + ": alpha = " + AlphaText(alpha) + ", d = " + std::to_string(d),
          "a d-th difference variance needs alpha + 2d > 1");
  Require(m >= 1, what + ": m = " + std::to_string(m), "must be >= 1");

  // Filter factor F (1 modified, m unmodified) and stride factor S (m overlapped, 1 not).
  const double md = static_cast<double>(m);
  const double F = modified ? 1.0 : md;
  const double S = overlapping ? md : 1.0;

  // Initial steps ([GR] §3.4): L phase points per term, M terms, J summands, r = M/S.
  const double N = static_cast<double>(n_phase);
  const double L = md / F + md * d;
  Require(N >= L,
          what + ": N = " + std::to_string(n_phase) + " phase points at m = " + std::to_string(m),
          "needs N >= m/F + m·d = " + std::to_string(static_cast<long long>(L)));
  const double M = 1.0 + std::floor(S * (N - L) / md);
  const double J = std::min(M, (d + 1) * S);
  const double r = M / S;
  const auto Jmax = static_cast<double>(kJmax);

  // Simplified version ([GR] §3.5): the truncated sum for every N.
  if (version == GreenhallVersion::kSimple) return 1.0 / InverseEdfFromSum(J, M, S, F, alpha, d);

  // Case 1: modified variances, all α ([GR] §3.6.1).
  if (modified) {
    if (J <= Jmax) return 1.0 / InverseEdfFromSum(J, M, S, 1.0, alpha, d);
    if (r >= d + 1) {
      const auto& [a0, a1] = TableEntry(kTable1, alpha, d);
      return r / (a0 - a1 / r);
    }
    return 1.0 / InverseEdfFromSum(Jmax, Jmax, Jmax / r, 1.0, alpha, d);
  }

  // Case 2: unmodified variances, α ≤ 0 ([GR] §3.6.2); F → ∞ once m(d + 1) > J_max.
  if (alpha <= 0) {
    if (J <= Jmax) {
      const double F_used = md * (d + 1) <= Jmax ? md : kInfinity;
      return 1.0 / InverseEdfFromSum(J, M, S, F_used, alpha, d);
    }
    if (r >= d + 1) {
      const auto& [a0, a1] = TableEntry(kTable2, alpha, d);
      return r / (a0 - a1 / r);
    }
    return 1.0 / InverseEdfFromSum(Jmax, Jmax, Jmax / r, kInfinity, alpha, d);
  }

  // Case 3: unmodified variances, flicker PM ([GR] §3.6.3); sz(0; m) ≈ b0 + b1 ln m (Table 3).
  if (alpha == 1) {
    if (J <= Jmax) return 1.0 / InverseEdfFromSum(J, M, S, md, alpha, d);
    const auto& [b0, b1] = kTable3[static_cast<std::size_t>(d - 1)];
    const double sz0 = b0 + b1 * std::log(md);
    if (r >= d + 1) {
      const auto& [a0, a1] = TableEntry(kTable2, alpha, d);
      return sz0 * sz0 * r / (a0 - a1 / r);
    }
    const double m_prime = Jmax / r;
    return sz0 * sz0 * Jmax / BasicSum(Jmax, Jmax, m_prime, m_prime, alpha, d);
  }

  // Case 4: unmodified variances, white PM ([GR] §3.6.4): independent phase samples, closed form.
  const double c_dd = Binomial(2 * d, d);
  const auto K = static_cast<int>(std::ceil(r));
  if (K <= d) {
    double sum = 1.0;
    for (int k = 1; k < K; ++k) {
      const double rho = Binomial(2 * d, d - k) / c_dd;
      sum += 2.0 * (1.0 - k / r) * rho * rho;
    }
    return M / sum;
  }
  const double a0 = Binomial(4 * d, 2 * d) / (c_dd * c_dd);
  const double a1 = d / 2.0;
  return M / (a0 - a1 / r);
}

double SimpleAllanEdf(int alpha, int m, std::size_t n_phase) {
  const std::string what = "SimpleAllanEdf";
  RequireAlphaIn(alpha, -2, what);
  Require(m >= 1, what + ": m = " + std::to_string(m), "must be >= 1");
  Require(n_phase >= 2 * static_cast<std::size_t>(m) + 2,
          what + ": N = " + std::to_string(n_phase) + " at m = " + std::to_string(m),
          "needs N >= 2m + 2 phase points");
  const double N = static_cast<double>(n_phase);
  const double md = static_cast<double>(m);
  switch (alpha) {
    case 2:
      return (N + 1.0) * (N - 2.0 * md) / (2.0 * (N - md));
    case 1:
      return std::exp(std::sqrt(std::log((N - 1.0) / (2.0 * md)) *
                                std::log((2.0 * md + 1.0) * (N - 1.0) / 4.0)));
    case 0:
      return (3.0 * (N - 1.0) / (2.0 * md) - 2.0 * (N - 2.0) / N) * (4.0 * md * md) /
             (4.0 * md * md + 5.0);
    case -1:
      if (m == 1) return 2.0 * (N - 2.0) / (2.3 * N - 4.9);
      return 5.0 * N * N / (4.0 * md * (N + 3.0 * md));
    default:  // α = −2
      return (N - 2.0) / (md * (N - 3.0) * (N - 3.0)) *
             ((N - 1.0) * (N - 1.0) - 3.0 * md * (N - 1.0) + 4.0 * md * md);
  }
}

double EquivalentDegreesOfFreedom(Statistic statistic, int alpha, int m, std::size_t n_phase,
                                  MtotEdf mtot) {
  const std::string what = "EquivalentDegreesOfFreedom";
  Require(m >= 1, what + ": m = " + std::to_string(m), "must be >= 1");
  const double N = static_cast<double>(n_phase);
  const double md = static_cast<double>(m);
  double edf = 0.0;
  switch (statistic) {
    case Statistic::kAdev:
      RequireAlphaIn(alpha, -2, what);
      return GreenhallEdf(alpha, 2, m, false, false, n_phase);
    case Statistic::kOadev:
      RequireAlphaIn(alpha, -2, what);
      return GreenhallEdf(alpha, 2, m, false, true, n_phase);
    case Statistic::kMdev:
    case Statistic::kTdev:
      RequireAlphaIn(alpha, -2, what);
      return GreenhallEdf(alpha, 2, m, true, true, n_phase);
    case Statistic::kHdev:
      RequireAlphaIn(alpha, -4, what);
      return GreenhallEdf(alpha, 3, m, false, false, n_phase);
    case Statistic::kOhdev:
      RequireAlphaIn(alpha, -4, what);
      return GreenhallEdf(alpha, 3, m, false, true, n_phase);
    case Statistic::kTotdev: {
      RequireAlphaIn(alpha, -2, what);
      double b = 0.0;
      double c = 0.0;
      if (!TotvarCoefficients(alpha, b, c)) return SimpleAllanEdf(alpha, m, n_phase);
      edf = b * N / md - c;
      break;
    }
    case Statistic::kMtotdev:
    case Statistic::kTtotdev: {
      RequireAlphaIn(alpha, -2, what);
      if (mtot == MtotEdf::kStable32 && m < kStable32MtotFirstLineM)
        return GreenhallEdf(alpha, 2, m, true, true, n_phase);
      double b = 0.0;
      double c = 0.0;
      if (mtot != MtotEdf::kStable32 || !Stable32MtotCoefficients(alpha, b, c))
        MtotvarCoefficients(alpha, b, c);
      edf = b * N / md - c;
      break;
    }
    case Statistic::kHtotdev: {
      RequireAlphaIn(alpha, -4, what);
      double b0 = 0.0;
      double b1 = 0.0;
      // Outside the validity of the HTOT table (m < 16, PM noise) Stable32's observed choice:
      // the simple Allan formulas, and the OHDEV EDF where those have no entry (α < −2).
      if (m < 16 || !HtotvarCoefficients(alpha, b0, b1)) {
        if (alpha >= -2) return SimpleAllanEdf(alpha, m, n_phase);
        return GreenhallEdf(alpha, 3, m, false, true, n_phase);
      }
      edf = (N / md) / (b0 + b1 * md / N);
      break;
    }
    case Statistic::kTheo1:
      RequireAlphaIn(alpha, -2, what);
      Require(m >= 2 && m % 2 == 0, what + ": Theo1 m = " + std::to_string(m),
              "must be even and >= 2");
      Require(0.75 * md < N, what + ": Theo1 m = " + std::to_string(m),
              "needs 0.75·m < N = " + std::to_string(n_phase));
      edf = Theo1Edf(alpha, m, n_phase);
      break;
  }
  RequireEdfPositive(edf, what, m, n_phase);
  return edf;
}

Interval ChiSquareInterval(double deviation, double edf, double confidence) {
  const std::string what = "ChiSquareInterval";
  Require(std::isfinite(deviation) && deviation >= 0.0,
          what + ": deviation = " + std::to_string(deviation), "must be finite and >= 0");
  Require(std::isfinite(edf) && edf > 0.0, what + ": edf = " + std::to_string(edf),
          "must be finite and > 0");
  Require(confidence > 0.0 && confidence < 1.0,
          what + ": confidence = " + std::to_string(confidence), "must be in (0, 1)");
  // Equal tails: χ² quantiles at (1 − p)/2 and (1 + p)/2 (SP 1065, "Confidence intervals").
  const boost::math::chi_squared_distribution<double> chi2(edf);
  const double chi2_low = boost::math::quantile(chi2, 0.5 * (1.0 - confidence));
  const double chi2_high = boost::math::quantile(chi2, 0.5 * (1.0 + confidence));
  return Interval{deviation * std::sqrt(edf / chi2_high), deviation * std::sqrt(edf / chi2_low)};
}

}  // namespace gyrolab::reduction::allan
