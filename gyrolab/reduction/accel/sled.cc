#include "gyrolab/reduction/accel/sled.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;

// Spherical earth for the figure of merit: IUGG mean radius, WGS84 GM.
constexpr double kMeanEarthRadius = 6371008.8;  // m
constexpr double kEarthGm = 3.986004418e14;     // m³/s²

void CheckIncreasing(const std::vector<double>& v, const std::string& what,
                     const std::string& unit) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw InputError(fmt::format("{} {}: value is not finite", what, i + 1));
    }
    if (i > 0 && !(v[i] > v[i - 1])) {
      throw InputError(fmt::format(
          "{} {}: {} {} is not after the previous {} {}; {}s must increase strictly (sort the "
          "record or remove the duplicate)",
          what, i + 1, v[i], unit, v[i - 1], unit, what));
    }
  }
}

void Validate(const SledRecord& r) {
  if (r.telemetry_time_s.size() != r.telemetry_velocity.size()) {
    throw InputError("sled record: telemetry times and velocities differ in number");
  }
  if (r.station_time_s.size() != r.station_position_m.size()) {
    throw InputError("sled record: station times and positions differ in number");
  }
  if (r.telemetry_time_s.size() < 3) {
    throw InputError("sled record: needs at least 3 telemetry samples");
  }
  if (r.station_time_s.size() < 8) {
    throw InputError(fmt::format("sled record: needs at least 8 station passes (has {})",
                                 r.station_time_s.size()));
  }
  CheckIncreasing(r.telemetry_time_s, "telemetry sample", "s");
  for (std::size_t i = 0; i < r.telemetry_velocity.size(); ++i) {
    if (!std::isfinite(r.telemetry_velocity[i])) {
      throw InputError(fmt::format("telemetry sample {}: velocity is not finite", i + 1));
    }
  }
  CheckIncreasing(r.station_time_s, "station pass", "s");
  CheckIncreasing(r.station_position_m, "station", "m");
  const double t0 = r.telemetry_time_s.front(), t1 = r.telemetry_time_s.back();
  for (std::size_t i = 0; i < r.station_time_s.size(); ++i) {
    if (r.station_time_s[i] < t0 || r.station_time_s[i] > t1) {
      throw InputError(fmt::format(
          "station pass {}: time {} s is outside the telemetry ({} to {} s); telemetry must "
          "cover every station pass",
          i + 1, r.station_time_s[i], t0, t1));
    }
  }
}

// δa(f) and its derivative.
double ErrorRate(const std::array<double, 4>& k, double f) {
  return k[0] + k[1] * f + k[2] * f * f + k[3] * f * f * f;
}

// f solving f + δa(f) = a (Newton from f = a − δa(a)).
double TrueForce(const std::array<double, 4>& k, double a) {
  double f = a - ErrorRate(k, a);
  for (int i = 0; i < 4; ++i) {
    const double g = f + ErrorRate(k, f) - a;
    const double dg = 1.0 + k[1] + 2.0 * k[2] * f + 3.0 * k[3] * f * f;
    f -= g / dg;
  }
  return f;
}

// Lower Cholesky factor of the station error covariance C = D + σ_q²·[S(min k) + c₀c₀ᵀ]
// (header) for counted telemetry.
Eigen::MatrixXd QuantisedCovarianceFactor(const SledRecord& r,
                                          const std::vector<std::size_t>& interval,
                                          const Eigen::VectorXd& white, double q) {
  const std::vector<double>& t = r.telemetry_time_s;
  const std::size_t m = t.size();
  const auto n = static_cast<Eigen::Index>(interval.size());
  // S(k) = Σ_{j=1}^{k−1} c_j², c_j = (h_j + h_{j+1})/2, h_j = t_j − t_{j−1}.
  std::vector<double> S(m + 1, 0.0);
  for (std::size_t k = 2; k <= m; ++k) {
    const double hj = t[k - 1] - t[k - 2];
    const double c = 0.5 * (hj + (k < m ? t[k] - t[k - 1] : hj));
    S[k] = S[k - 1] + c * c;
  }
  const double var_q = q * q / 12.0, h1 = t[1] - t[0];
  Eigen::VectorXd c0(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    c0[i] = 0.5 * h1 - (r.station_time_s[static_cast<std::size_t>(i)] - t[0]);
  }
  Eigen::MatrixXd C(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j <= i; ++j) {
      const std::size_t k =
          std::min(interval[static_cast<std::size_t>(i)], interval[static_cast<std::size_t>(j)]);
      C(i, j) = var_q * (S[k] + c0[i] * c0[j]);
    }
    // The white part, and a floor of 1e-12 of a reading's worth on the diagonal so two
    // stations within one telemetry interval keep C positive definite.
    C(i, i) += white[i] + 1e-12 * var_q * h1 * h1;
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(C);
  if (llt.info() != Eigen::Success) {
    throw ReductionError("sled reduction: the quantisation covariance is not positive definite");
  }
  return llt.matrixL();
}

}  // namespace

void SledReductionOptions::Validate() const {
  if (!(std::fabs(ia_pitch) <= u::RadiansFromDegrees(10.0))) {
    throw ParameterError("sled reduction ia_pitch: must be within ±10 degrees");
  }
  if (!(gravity > 0)) throw ParameterError("sled reduction gravity: must be > 0");
  if (!(timing_error_s >= 0)) throw ParameterError("sled reduction timing_error_s: must be >= 0");
  if (!(survey_error_m >= 0)) throw ParameterError("sled reduction survey_error_m: must be >= 0");
  if (!(velocity_quantum >= 0 && std::isfinite(velocity_quantum))) {
    throw ParameterError("sled reduction velocity_quantum: must be >= 0 m/s");
  }
  if (!(boost_acceleration > 0)) {
    throw ParameterError("sled reduction boost_acceleration: must be > 0");
  }
  if (!(range_m > 0 && range_m < std::numbers::pi * kMeanEarthRadius)) {
    throw ParameterError("sled reduction range: must be > 0 and below half the earth's girth");
  }
  if (max_iterations < 1) throw ParameterError("sled reduction max_iterations: must be >= 1");
}

Eigen::Vector4d SledApparentCoefficients(const Eigen::Vector4d& k, const SledCrossAxisTerms& x,
                                         double ia_pitch, double case_roll, double gravity) {
  const double c0 = x.m0 * std::sin(case_roll) + x.n0 * std::cos(case_roll);
  const double c1 = x.m1 * std::sin(case_roll) + x.n1 * std::cos(case_roll);
  const double tan_t = std::tan(ia_pitch), g_sec = gravity / std::cos(ia_pitch);
  return {k[0] - c0 * g_sec, k[1] + c0 * tan_t - c1 * g_sec, k[2] + c1 * tan_t, k[3]};
}

BallisticSensitivity MinimumEnergySensitivity(double range_m) {
  const double psi = range_m / kMeanEarthRadius;
  const double sh = std::sin(psi / 2.0);
  const double nu = 2.0 * sh / (1.0 + sh);
  const double gamma = (std::numbers::pi - psi) / 4.0;
  const double s = std::sin(gamma), c = std::cos(gamma);
  const double d = 1.0 - nu * c * c;
  const double ch = std::cos(psi / 2.0);
  const double dpsi_dnu = 2.0 * s * c * ch * ch / (d * d);
  BallisticSensitivity b;
  b.burnout_velocity = std::sqrt(nu * kEarthGm / kMeanEarthRadius);
  b.flight_path_angle = gamma;
  b.range_per_velocity = kMeanEarthRadius * dpsi_dnu * 2.0 * nu / b.burnout_velocity;
  return b;
}

SledReduction ReduceSledTest(const SledRecord& r, const SledReductionOptions& o) {
  o.Validate();
  Validate(r);
  const std::size_t m = r.telemetry_time_s.size();
  const std::size_t n = r.station_time_s.size();
  const double t0 = r.telemetry_time_s.front(), v0 = r.telemetry_velocity.front();
  const double cos_t = std::cos(o.ia_pitch), g_ia = o.gravity * std::sin(o.ia_pitch);

  // Indicated mean specific force per interval.
  std::vector<double> a_ind(m, 0.0);
  for (std::size_t k = 1; k < m; ++k) {
    a_ind[k] = (r.telemetry_velocity[k] - r.telemetry_velocity[k - 1]) /
               (r.telemetry_time_s[k] - r.telemetry_time_s[k - 1]);
  }
  // Interval index of each station (t_{k−1} ≤ t_i ≤ t_k, k ≥ 1).
  std::vector<std::size_t> interval(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto it =
        std::lower_bound(r.telemetry_time_s.begin(), r.telemetry_time_s.end(), r.station_time_s[i]);
    interval[i] =
        std::max<std::size_t>(1, static_cast<std::size_t>(it - r.telemetry_time_s.begin()));
  }
  // Observation y_i = cos θ·s_i − P(t_i) + g sin θ τ²/2 (independent of K).
  Eigen::VectorXd y(static_cast<Eigen::Index>(n)), w(static_cast<Eigen::Index>(n));
  Eigen::VectorXd white(static_cast<Eigen::Index>(n));
  {
    double p = 0.0;
    std::size_t i = 0;
    for (std::size_t k = 1; k < m && i < n; ++k) {
      const double ta = r.telemetry_time_s[k - 1];
      const double dv = r.telemetry_velocity[k - 1] - v0;
      while (i < n && interval[i] == k) {
        const double uu = r.station_time_s[i] - ta;
        const double pi = p + dv * uu + 0.5 * a_ind[k] * uu * uu;
        const double tau = r.station_time_s[i] - t0;
        const auto ii = static_cast<Eigen::Index>(i);
        y[ii] = cos_t * r.station_position_m[i] - pi + 0.5 * g_ia * tau * tau;
        const double v = (dv + a_ind[k] * uu) / cos_t;  // track velocity (weights only)
        const double var =
            o.survey_error_m * o.survey_error_m + v * v * o.timing_error_s * o.timing_error_s;
        w[ii] = var > 0 ? 1.0 / (cos_t * cos_t * var) : 1.0;
        white[ii] = cos_t * cos_t * var;
        ++i;
      }
      const double h = r.telemetry_time_s[k] - ta;
      p += dv * h + 0.5 * a_ind[k] * h * h;
    }
  }

  // Whitening: W^½ (white errors) or L⁻¹ (counted telemetry, C = LLᵀ).
  const bool quantised = o.velocity_quantum > 0;
  const Eigen::VectorXd sw = w.cwiseSqrt();
  Eigen::MatrixXd L;
  if (quantised) L = QuantisedCovarianceFactor(r, interval, white, o.velocity_quantum);
  auto whiten = [&](const auto& M) -> Eigen::MatrixXd {
    if (quantised) return L.triangularView<Eigen::Lower>().solve(M);
    return sw.asDiagonal() * M;
  };
  const Eigen::VectorXd yw = whiten(y);

  SledReduction out;
  out.stations = static_cast<int>(n);
  std::array<double, 4> k{0.0, 0.0, 0.0, 0.0};
  Eigen::MatrixXd A(static_cast<Eigen::Index>(n), 5);
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(5);
  Eigen::Matrix<double, 5, 5> cov_scaled;
  Eigen::Matrix<double, 5, 1> scale;
  for (int iter = 1; iter <= o.max_iterations; ++iter) {
    // Design rows (cos θ, −Q0, −Q1, −Q2, −Q3) with the f_k of the current K.
    std::array<double, 4> G{0, 0, 0, 0}, Q{0, 0, 0, 0};
    double fmax = 0.0, fmin = 0.0;
    std::size_t i = 0;
    for (std::size_t kk = 1; kk < m && i < n; ++kk) {
      const double f = TrueForce(k, a_ind[kk]);
      fmax = std::max(fmax, f);
      fmin = std::min(fmin, f);
      const std::array<double, 4> fp{1.0, f, f * f, f * f * f};
      const double ta = r.telemetry_time_s[kk - 1];
      while (i < n && interval[i] == kk) {
        const double uu = r.station_time_s[i] - ta;
        const auto ii = static_cast<Eigen::Index>(i);
        A(ii, 0) = cos_t;
        for (int j = 0; j < 4; ++j) {
          A(ii, j + 1) = -(Q[static_cast<std::size_t>(j)] + G[static_cast<std::size_t>(j)] * uu +
                           0.5 * fp[static_cast<std::size_t>(j)] * uu * uu);
        }
        ++i;
      }
      const double h = r.telemetry_time_s[kk] - ta;
      for (std::size_t j = 0; j < 4; ++j) {
        Q[j] += G[j] * h + 0.5 * fp[j] * h * h;
        G[j] += fp[j] * h;
      }
    }
    out.peak_acceleration = fmax;
    out.min_acceleration = fmin;
    // Weighted, column-scaled normal equations.
    Eigen::MatrixXd Aw = whiten(A);
    for (int j = 0; j < 5; ++j) {
      scale[j] = Aw.col(j).norm();
      if (!(scale[j] > 0)) {
        throw ReductionError("sled reduction: the run does not determine coefficient " +
                             std::to_string(j) + " (no specific force in that term)");
      }
      Aw.col(j) /= scale[j];
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Aw);
    if (qr.rank() < 5) {
      throw ReductionError(
          "sled reduction: K0, dK1, K2, K3 are not separable by this run (rank " +
          std::to_string(qr.rank()) +
          " of 5); use a profile with thrust and brake phases of several accelerations");
    }
    const Eigen::VectorXd bs = qr.solve(yw);
    const Eigen::Matrix<double, 5, 5> N = Aw.transpose() * Aw;
    cov_scaled = N.inverse();
    Eigen::VectorXd next = bs.cwiseQuotient(Eigen::VectorXd(scale));
    double change = 0.0;
    for (int j = 1; j < 5; ++j) {
      change = std::max(change, std::fabs(next[j] - beta[j]) * scale[j] /
                                    std::max(1e-300, std::fabs(bs[j]) + 1e-3 * bs.norm()));
    }
    beta = next;
    for (std::size_t j = 0; j < 4; ++j) k[j] = beta[static_cast<Eigen::Index>(j) + 1];
    out.iterations = iter;
    if (change < 1e-13) break;
  }
  if (!(out.min_acceleration < 0)) {
    out.quality_flags.push_back(
        "no negative specific force in the run: K2 is poorly separated from K0 and dK1");
  }
  const Eigen::VectorXd res = y - A * beta;
  const double wrss = (yw - whiten(A) * beta).squaredNorm();
  double rss = 0.0;
  out.residuals_m.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.residuals_m[i] = res[static_cast<Eigen::Index>(i)] / cos_t;
    rss += out.residuals_m[i] * out.residuals_m[i];
  }
  out.residual_rms_m = std::sqrt(rss / static_cast<double>(n));
  double sigma2 = wrss / static_cast<double>(n - 5);
  if (quantised) sigma2 = std::max(1.0, sigma2);
  Eigen::Matrix<double, 5, 5> cov;
  for (int a = 0; a < 5; ++a) {
    for (int b = 0; b < 5; ++b) cov(a, b) = sigma2 * cov_scaled(a, b) / (scale[a] * scale[b]);
  }
  auto est = [&](int j) {
    Estimate e;
    e.value = beta[j];
    e.uncertainty = std::sqrt(cov(j, j));
    return e;
  };
  out.start_position = est(0);
  out.bias = est(1);
  out.scale_error = est(2);
  out.k2 = est(3);
  out.k3 = est(4);
  out.k_covariance = cov.block<4, 4>(1, 1);

  out.ballistic = MinimumEnergySensitivity(o.range_m);
  const double A_b = o.boost_acceleration;
  const double t_b = out.ballistic.burnout_velocity / A_b;
  const Eigen::Vector4d grad(t_b, t_b * A_b, t_b * A_b * A_b, t_b * A_b * A_b * A_b);
  out.boost_velocity_error.value = t_b * ErrorRate(k, A_b);
  out.boost_velocity_error.uncertainty = std::sqrt(grad.dot(out.k_covariance * grad));
  out.miss_distance.value = out.ballistic.range_per_velocity * out.boost_velocity_error.value;
  out.miss_distance.uncertainty =
      out.ballistic.range_per_velocity * out.boost_velocity_error.uncertainty;
  if (out.iterations >= o.max_iterations) {
    out.quality_flags.push_back("the K iteration did not settle within max_iterations");
  }
  return out;
}

Figures SledReduction::ToFigures() const {
  const double ug = u::ug.si(), g = u::g0.si();
  auto fig = [](std::string name, const Estimate& e, double unit, std::string unit_name,
                std::string description) {
    Figure f;
    f.name = std::move(name);
    f.value = e.value / unit;
    f.uncertainty = e.uncertainty / unit;
    f.unit = std::move(unit_name);
    f.description = std::move(description);
    return f;
  };
  Figures out;
  out.push_back(fig("K0", bias, ug, "ug", "bias (eq 101)"));
  out.push_back(fig("dK1", scale_error, u::ppm.value(), "ppm", "scale-factor error"));
  out.push_back(fig("K2", k2, ug / (g * g), "ug/g^2", "second-order non-linearity"));
  out.push_back(fig("K3", k3, ug / (g * g * g), "ug/g^3", "third-order non-linearity"));
  out.push_back(fig("x0", start_position, 1.0, "m", "sled start position on the track"));
  Estimate rms;
  rms.value = residual_rms_m;
  out.push_back(fig("residual_rms", rms, 1e-3, "mm", "station position residual, rms"));
  out.push_back(fig("boost_velocity_error", boost_velocity_error, u::ft_per_s.si(), "ft/s",
                    "ΔV of a constant-force boost to burnout (uncompensated K's)"));
  out.push_back(
      fig("miss_distance", miss_distance, u::nmi.si(), "nmi", "ΔV × ∂R/∂v at the given range"));
  Estimate sens;
  sens.value = ballistic.range_per_velocity;
  out.push_back(fig("miss_per_velocity", sens, u::nmi.si() / u::ft_per_s.si(), "nmi/(ft/s)",
                    "∂R/∂v of the minimum-energy trajectory"));
  Estimate vbo;
  vbo.value = ballistic.burnout_velocity;
  out.push_back(fig("burnout_velocity", vbo, u::ft_per_s.si(), "ft/s",
                    "minimum-energy burnout velocity at the given range"));
  return out;
}

std::string SledReduction::Report() const {
  std::string text = fmt::format(
      "sled test: {} stations, specific force {:.2f} to {:.2f} g, {} iteration(s)\n", stations,
      min_acceleration / u::g0.si(), peak_acceleration / u::g0.si(), iterations);
  text += FigureTable(ToFigures());
  text += QualityFlagText(quality_flags);
  return text;
}

}  // namespace gyrolab::reduction
