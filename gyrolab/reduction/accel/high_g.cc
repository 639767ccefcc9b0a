#include "gyrolab/reduction/accel/high_g.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"

namespace gyrolab::reduction::accel {
namespace {

bool Unit(const Eigen::Vector3d& v) { return v.allFinite() && std::fabs(v.norm() - 1) < 1e-9; }

std::vector<ModelFitPoint> FitPoints(const std::vector<HighGPoint>& points, double k1) {
  std::vector<ModelFitPoint> out;
  for (const HighGPoint& p : points) {
    ModelFitPoint m;
    m.specific_force_c = p.specific_force_c;
    m.current_A = p.current_A;
    const double si = std::isfinite(p.uncertainty_A) ? p.uncertainty_A : 0.0;
    m.uncertainty_A = std::hypot(si, k1 * p.input_uncertainty);
    m.label = p.label;
    out.push_back(m);
  }
  return out;
}

}  // namespace

HighGPoint CentrifugePoint(double rate_rad_per_s, double radius_m, double gravity_mps2,
                           double rate_sigma, double radius_sigma, const CentrifugeMount& mount,
                           double current_A, double uncertainty_A) {
  Require(std::isfinite(radius_m) && radius_m > 0, "centrifuge radius_m",
          "must be > 0: the distance from the spin axis to the proof mass, m");
  Require(std::isfinite(rate_rad_per_s), "centrifuge rate", "must be finite");
  Require(std::isfinite(rate_sigma) && rate_sigma >= 0 && std::isfinite(radius_sigma) &&
              radius_sigma >= 0,
          "centrifuge rate/radius uncertainty", "must be >= 0");
  Require(Unit(mount.toward_axis_c) && Unit(mount.up_c) &&
              std::fabs(mount.toward_axis_c.dot(mount.up_c)) < 1e-9,
          "centrifuge mount", "toward-axis and up directions must be orthogonal unit vectors");
  const double a = rate_rad_per_s * rate_rad_per_s * radius_m;
  HighGPoint p;
  p.specific_force_c = a * mount.toward_axis_c + gravity_mps2 * mount.up_c;
  const double rel = rate_rad_per_s == 0
                         ? 0.0
                         : std::hypot(radius_sigma / radius_m, 2 * rate_sigma / rate_rad_per_s);
  p.input_uncertainty = std::fabs(a * rel * mount.toward_axis_c[0]);
  p.current_A = current_A;
  p.uncertainty_A = uncertainty_A;
  p.label = fmt::format("{:.6g} rad/s at {:.6g} m ({:.4g} g)", rate_rad_per_s, radius_m,
                        a / units::g0.si());
  return p;
}

HighGPoint AddedWeightPoint(double load_factor, double dial_angle_rad, double gravity_mps2,
                            double load_factor_sigma, double current_A, double uncertainty_A) {
  Require(std::isfinite(load_factor) && load_factor >= 1, "added-weight load factor",
          "must be >= 1");
  HighGPoint p;
  p.specific_force_c = load_factor * gravity_mps2 *
                       Eigen::Vector3d(std::sin(dial_angle_rad), std::cos(dial_angle_rad), 0);
  p.input_uncertainty = std::fabs(p.specific_force_c[0]) * load_factor_sigma;
  p.current_A = current_A;
  p.uncertainty_A = uncertainty_A;
  p.label = fmt::format("n = {:.6g} at {:.6g} deg", load_factor,
                        units::DegreesFromRadians(dial_angle_rad));
  return p;
}

HighGResult ReduceHighG(const std::vector<HighGPoint>& points, const HighGOptions& options) {
  ModelFitOptions o;
  o.terms = options.terms;
  // First pass without the input uncertainty gives K1 for the effective variance.
  const ModelFitResult first = FitModelEquation(FitPoints(points, 0.0), o);
  HighGResult r;
  r.fit = FitModelEquation(FitPoints(points, first.K1.value), o);
  for (const HighGPoint& p : points)
    r.max_input_mps2 = std::max(r.max_input_mps2, std::fabs(p.specific_force_c[0]));
  return r;
}

Figures HighGResult::ToFigures() const {
  Figures f = fit.ToFigures();
  f.push_back({"max_input", max_input_mps2 / units::g0.si(), "g", std::nan(""), std::nullopt,
               "largest acceleration along IA in the test"});
  return f;
}

std::string HighGResult::Report() const {
  return "high-g test (eq 101 fit beyond 1 g)\n" + FigureTable(ToFigures()) +
         fmt::format("  positions {}, degrees of freedom {}, chi-square {:.4g}\n",
                     fit.residuals_A.size(), fit.degrees_of_freedom, fit.chi_square) +
         QualityFlagText(fit.quality_flags);
}

}  // namespace gyrolab::reduction::accel
