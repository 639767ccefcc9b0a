#include "gyrolab/reduction/gyro/torquer_linearity.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/common/least_squares.h"

namespace gyrolab::reduction {
namespace {

double ScaleFactorInDegPerHourPerMilliampere(double rad_per_s_per_A) {
  return rad_per_s_per_A * (units::mA.si() / units::deg_per_h.si());
}

// Mean current and LS table rate of one segment.
TorquerLevel MeasureLevel(const records::TestRecord& record, std::size_t index,
                          const std::vector<double>& angle, const std::vector<double>& current) {
  const records::Segment& s = record.segments[index];
  const std::string where =
      fmt::format("{}: segment '{}'", record.source.empty() ? "record" : record.source, s.label);
  const std::size_t n = s.end - s.begin;
  if (n < 3) throw ReductionError(where + " has fewer than 3 samples; record each level longer");
  double t_mean = 0, a_mean = 0, i_mean = 0;
  for (std::size_t k = s.begin; k < s.end; ++k) {
    if (!std::isfinite(angle[k]) || !std::isfinite(current[k]) || !std::isfinite(record.time_s[k]))
      throw ReductionError(fmt::format("{} has a non-finite value at sample {}", where, k));
    t_mean += record.time_s[k];
    a_mean += angle[k];
    i_mean += current[k];
  }
  const auto dn = static_cast<double>(n);
  t_mean /= dn;
  a_mean /= dn;
  i_mean /= dn;
  double stt = 0, sta = 0;
  for (std::size_t k = s.begin; k < s.end; ++k) {
    stt += (record.time_s[k] - t_mean) * (record.time_s[k] - t_mean);
    sta += (record.time_s[k] - t_mean) * (angle[k] - a_mean);
  }
  if (!(stt > 0)) throw ReductionError(where + ": the sample times do not increase");
  const double slope = sta / stt;
  double ss = 0;
  for (std::size_t k = s.begin; k < s.end; ++k) {
    const double r = angle[k] - a_mean - slope * (record.time_s[k] - t_mean);
    ss += r * r;
  }
  TorquerLevel level;
  level.segment = static_cast<int>(index);
  level.label = s.label;
  level.current_A = i_mean;
  level.table_rate = -slope;
  level.rate_uncertainty = std::sqrt(ss / (dn - 2) / stt);
  return level;
}

}  // namespace

void TorquerLinearityOptions::Validate() const {
  Require(!angle_channel.empty() && !current_channel.empty(), "torquer linearity channels",
          "must name readout channels");
  Require(pairing_tolerance > 0 && pairing_tolerance < 0.5, "torquer linearity pairing tolerance",
          "must be in (0, 0.5)");
}

TorquerLinearityResult ReduceTorquerLinearity(const records::TestRecord& record,
                                              const TorquerLinearityOptions& options) {
  options.Validate();
  record.Validate();
  const std::string source = record.source.empty() ? "record" : record.source;
  const auto& angle = record.Readout(options.angle_channel).values;
  const auto& current = record.Readout(options.current_channel).values;
  if (record.time_s.empty()) {
    throw InputError(source + ": torquer linearity needs sample times (a time_s column)");
  }
  TorquerLinearityResult result;
  for (std::size_t i = 0; i < record.segments.size(); ++i) {
    result.levels.push_back(MeasureLevel(record, i, angle, current));
  }
  if (result.levels.size() < 3) {
    throw ReductionError(fmt::format(
        "{}: {} current level(s); the test needs the null current and at least one step up and "
        "down (three levels)",
        source, result.levels.size()));
  }
  const double i0 = result.levels.front().current_A;
  const double s0 = result.levels.front().table_rate;
  result.null_current_A = i0;
  double max_step = 0;
  for (const auto& l : result.levels) max_step = std::max(max_step, std::fabs(l.current_A - i0));
  const double tol = options.pairing_tolerance * max_step;
  // Pair every i₀ + Δ with its i₀ − Δ.
  std::vector<bool> used(result.levels.size(), false);
  used[0] = true;
  for (std::size_t a = 1; a < result.levels.size(); ++a) {
    if (used[a] || result.levels[a].current_A < i0) continue;
    const double step = result.levels[a].current_A - i0;
    std::size_t match = 0;
    for (std::size_t b = 1; b < result.levels.size(); ++b) {
      if (!used[b] && b != a && std::fabs(i0 - result.levels[b].current_A - step) <= tol) match = b;
    }
    if (match == 0 || step <= tol) {
      throw ReductionError(fmt::format(
          "{}: level '{}' ({:.6g} mA) has no partner at i0 − Δ = {:.6g} mA (i0 = {:.6g} mA, the "
          "first segment); step the current up and down by the same amount",
          source, result.levels[a].label, result.levels[a].current_A * 1e3, (i0 - step) * 1e3,
          i0 * 1e3));
    }
    used[a] = used[match] = true;
    TorquerPair pair;
    pair.step_A = 0.5 * (step + i0 - result.levels[match].current_A);
    pair.up_rate_change = s0 - result.levels[a].table_rate;
    pair.down_rate_change = result.levels[match].table_rate - s0;
    pair.scale_factor = (result.levels[match].table_rate - result.levels[a].table_rate) /
                        (result.levels[a].current_A - result.levels[match].current_A);
    result.pairs.push_back(pair);
  }
  for (std::size_t a = 1; a < used.size(); ++a) {
    if (!used[a]) {
      throw ReductionError(fmt::format(
          "{}: level '{}' ({:.6g} mA) has no partner at i0 + Δ; step the current up and down "
          "by the same amount",
          source, result.levels[a].label, result.levels[a].current_A * 1e3));
    }
  }
  std::sort(result.pairs.begin(), result.pairs.end(),
            [](const TorquerPair& x, const TorquerPair& y) { return x.step_A < y.step_A; });

  const auto n = static_cast<Eigen::Index>(result.levels.size());
  Eigen::VectorXd y(n), i(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    y(k) = result.levels[static_cast<std::size_t>(k)].table_rate;
    i(k) = result.levels[static_cast<std::size_t>(k)].current_A;
  }
  // Cubic: S = S₀ − K i − c i³ (unknowns S₀, K, c).
  Eigen::MatrixXd A(n, 3);
  A.col(0).setOnes();
  A.col(1) = -i;
  A.col(2) = -i.array().cube().matrix();
  const Eigen::Matrix3d normal = A.transpose() * A;
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal);
  if (!lu.isInvertible() || n < 4) {
    throw ReductionError(source +
                         ": the current levels do not determine a cubic torquer fit; "
                         "use at least two different steps (five levels)");
  }
  const Eigen::Vector3d x = lu.solve(A.transpose() * y);
  const double dof = static_cast<double>(n - 3);
  const double s2 = (y - A * x).squaredNorm() / dof;
  const Eigen::Matrix3d cov = s2 * lu.inverse();
  result.null_rate = {x(0), std::sqrt(cov(0, 0))};
  result.K = {x(1), std::sqrt(cov(1, 1))};
  // k3 = c/K, first-order propagation.
  const double k3 = x(2) / x(1);
  const Eigen::Vector2d g(-x(2) / (x(1) * x(1)), 1.0 / x(1));
  const double var_k3 = g.transpose() * cov.block<2, 2>(1, 1) * g;
  result.k3 = {k3, std::sqrt(std::max(var_k3, 0.0))};
  // Best straight line.
  Eigen::MatrixXd L(n, 2);
  L.col(0).setOnes();
  L.col(1) = -i;
  const Eigen::Vector2d line = SolveLeastSquaresByQr(L, y);
  result.K_bsl = line(1);
  const double full_scale = std::fabs(result.K_bsl) * max_step;
  result.nonlinearity = (y - L * line).cwiseAbs().maxCoeff() / full_scale;
  double k_up = 0, k_down = 0;
  for (const auto& p : result.pairs) {
    k_up += p.up_rate_change / p.step_A;
    k_down += p.down_rate_change / p.step_A;
  }
  k_up /= static_cast<double>(result.pairs.size());
  k_down /= static_cast<double>(result.pairs.size());
  result.asymmetry = (k_up - k_down) / (0.5 * (k_up + k_down));
  // K₊ − K₋ = (1/n)Σ(2S(i₀) − S(i₀+Δ_k) − S(i₀−Δ_k))/Δ_k with independent level rates of
  // variance σ̂² (the cubic fit's residual variance).
  {
    const auto np = static_cast<double>(result.pairs.size());
    double sum_inv = 0, sum_inv2 = 0;
    for (const auto& p : result.pairs) {
      sum_inv += 1.0 / p.step_A;
      sum_inv2 += 1.0 / (p.step_A * p.step_A);
    }
    const double var = s2 * (std::pow(2.0 * sum_inv / np, 2) + 2.0 * sum_inv2 / (np * np));
    result.asymmetry_uncertainty = std::sqrt(var) / std::fabs(0.5 * (k_up + k_down));
  }
  if (dof < 2) {
    result.quality_flags.push_back("few levels: the cubic fit's uncertainty rests on " +
                                   std::to_string(static_cast<int>(dof)) + " residual(s)");
  }
  return result;
}

Figures TorquerLinearityResult::ToFigures() const {
  auto figure = [](std::string name, double value, double u, std::string unit,
                   std::string description) {
    Figure f;
    f.name = std::move(name);
    f.value = value;
    f.uncertainty = u;
    f.unit = std::move(unit);
    f.description = std::move(description);
    return f;
  };
  const double nan = std::nan("");
  return {
      figure("K", ScaleFactorInDegPerHourPerMilliampere(K.value),
             ScaleFactorInDegPerHourPerMilliampere(K.uncertainty), "deg/h/mA",
             "torquer scale factor (cubic fit)"),
      figure("k3", k3.value, k3.uncertainty, "1/A^2", "torquer cubic non-linearity"),
      figure("null_rate", units::DegreesPerHourFromSi(null_rate.value),
             units::DegreesPerHourFromSi(null_rate.uncertainty), "deg/h",
             "servo table rate at zero current (earth rate along IA + drift)"),
      figure("K_bsl", ScaleFactorInDegPerHourPerMilliampere(K_bsl), nan, "deg/h/mA",
             "best-straight-line scale factor"),
      figure("nonlinearity", nonlinearity * 1e6, nan, "ppm",
             "max deviation from the best straight line / full scale"),
      figure("asymmetry", asymmetry * 1e6, asymmetry_uncertainty * 1e6, "ppm",
             "(K up − K down)/K: increase vs decrease of current"),
  };
}

std::string TorquerLinearityResult::Report() const {
  std::string out = "torquer linearity (servo-table method)\n";
  out += FigureTable(ToFigures());
  out += fmt::format("null current i0 = {:.6g} mA; levels:\n", null_current_A * 1e3);
  for (const auto& l : levels) {
    out += fmt::format("  {:>12.6g} mA  {:>14.6f} deg/h  ± {:.3g}\n", l.current_A * 1e3,
                       units::DegreesPerHourFromSi(l.table_rate),
                       units::DegreesPerHourFromSi(l.rate_uncertainty));
  }
  out += "pair scale factors (deg/h/mA):\n";
  for (const auto& p : pairs) {
    out += fmt::format("  Δ = {:>10.6g} mA  K = {:.8f}\n", p.step_A * 1e3,
                       ScaleFactorInDegPerHourPerMilliampere(p.scale_factor));
  }
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction
