#include "gyrolab/reduction/common/sine_fit.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "gyrolab/core/error.h"

namespace gyrolab::reduction {
namespace {

struct Linear {
  Eigen::Vector3d p;  // a, b, d
  double rss = 0.0;
  Eigen::Matrix3d inverse_normal;
};

Linear Solve3(std::span<const double> t, std::span<const double> x, double w) {
  Eigen::Matrix3d n = Eigen::Matrix3d::Zero();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < t.size(); ++k) {
    const Eigen::Vector3d row(std::cos(w * t[k]), std::sin(w * t[k]), 1.0);
    n += row * row.transpose();
    r += row * x[k];
  }
  Eigen::LDLT<Eigen::Matrix3d> ldlt(n);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12)) {
    throw ReductionError("sine fit at " + std::to_string(w / (2 * std::numbers::pi)) +
                         " Hz: the samples do not determine the sinusoid (record too short)");
  }
  Linear out;
  out.p = ldlt.solve(r);
  out.inverse_normal = ldlt.solve(Eigen::Matrix3d::Identity());
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double e =
        x[k] - out.p[0] * std::cos(w * t[k]) - out.p[1] * std::sin(w * t[k]) - out.p[2];
    out.rss += e * e;
  }
  return out;
}

SineFit Result(const Linear& l, double w, std::size_t n, int params) {
  SineFit f;
  f.omega = w;
  f.phasor = {l.p[0], -l.p[1]};
  f.offset = l.p[2];
  const double dof = static_cast<double>(n) - params;
  f.residual_rms = std::sqrt(l.rss / std::max(dof, 1.0));
  const double var = f.residual_rms * f.residual_rms;
  f.phasor_sigma = std::sqrt(0.5 * var * (l.inverse_normal(0, 0) + l.inverse_normal(1, 1)));
  return f;
}

}  // namespace

SineFit FitSineKnownFrequency(std::span<const double> t, std::span<const double> x, double omega) {
  if (t.size() < 4 || t.size() != x.size()) {
    throw ReductionError("sine fit: needs at least 4 samples with times");
  }
  return Result(Solve3(t, x, omega), omega, t.size(), 3);
}

SineFit FitSine(std::span<const double> t, std::span<const double> x) {
  const std::size_t n = t.size();
  if (n < 8 || n != x.size()) throw ReductionError("sine fit: needs at least 8 samples");
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  // Zero crossings of the mean-removed record: ω₀ = π (crossings − 1)/(t_last − t_first).
  int crossings = 0;
  double first = 0, last = 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((x[k - 1] - mean) * (x[k] - mean) < 0 || (x[k] - mean == 0 && x[k - 1] - mean != 0)) {
      const double tc = t[k];
      if (crossings == 0) first = tc;
      last = tc;
      ++crossings;
    }
  }
  if (crossings < 3 || !(last > first)) {
    throw ReductionError("sine fit: no oscillation found (fewer than 3 zero crossings)");
  }
  const double w0 = std::numbers::pi * (crossings - 1) / (last - first);
  // Grid of the three-parameter residual over ±15 % in steps of a tenth of 2π/T.
  const double span = t[n - 1] - t[0];
  const double dw = 0.2 * std::numbers::pi / span;
  double best_w = w0, best_rss = Solve3(t, x, w0).rss;
  for (double w = 0.85 * w0; w <= 1.15 * w0; w += dw) {
    const double rss = Solve3(t, x, w).rss;
    if (rss < best_rss) best_rss = rss, best_w = w;
  }
  // Gauss-Newton on (a, b, d, ω).
  double w = best_w;
  Linear lin = Solve3(t, x, w);
  Eigen::Matrix4d inverse_normal = Eigen::Matrix4d::Zero();
  for (int iteration = 0; iteration < 30; ++iteration) {
    Eigen::Matrix4d nm = Eigen::Matrix4d::Zero();
    Eigen::Vector4d g = Eigen::Vector4d::Zero();
    const double a = lin.p[0], b = lin.p[1], d = lin.p[2];
    for (std::size_t k = 0; k < n; ++k) {
      const double c = std::cos(w * t[k]), s = std::sin(w * t[k]);
      const Eigen::Vector4d row(c, s, 1.0, t[k] * (-a * s + b * c));
      nm += row * row.transpose();
      g += row * (x[k] - a * c - b * s - d);
    }
    Eigen::LDLT<Eigen::Matrix4d> ldlt(nm);
    const Eigen::Vector4d step = ldlt.solve(g);
    inverse_normal = ldlt.solve(Eigen::Matrix4d::Identity());
    w += step[3];
    lin = Solve3(t, x, w);
    if (std::fabs(step[3]) < 1e-12 * std::fabs(w)) break;
  }
  if (!std::isfinite(w) || !(w > 0)) throw ReductionError("sine fit: did not converge");
  SineFit f = Result(lin, w, n, 4);
  f.omega_sigma = f.residual_rms * std::sqrt(std::max(inverse_normal(3, 3), 0.0));
  return f;
}

}  // namespace gyrolab::reduction
