// Hinge axis error (declared in hinge_axis.h; handbook p. 59).
#include "gyrolab/reduction/accel/hinge_axis.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;

// asin of the half difference of two currents over S (per local g), with its uncertainty.
Estimate HalfDifferenceAngle(const PositionMean& plus, const PositionMean& minus,
                             const Estimate& s_per_g) {
  const double x = (plus.mean_current_A - minus.mean_current_A) / (2.0 * s_per_g.value);
  Estimate e;
  e.value = std::asin(std::clamp(x, -1.0, 1.0));
  const double dx = 1.0 / std::sqrt(std::max(1e-300, 1.0 - x * x));  // d asin/dx
  const double u_diff = std::hypot(plus.uncertainty_A, minus.uncertainty_A) / (2.0 * s_per_g.value);
  const double u_s = std::fabs(x) * s_per_g.uncertainty / s_per_g.value;
  e.uncertainty = dx * std::hypot(u_diff, u_s);
  return e;
}

}  // namespace

void HingeAxisOptions::Validate() const {
  record.Validate();
  Require(scale_factor.value > 0 && std::isfinite(scale_factor.value),
          fmt::format("HingeAxisOptions.scale_factor = {:g} A/(m/s²)", scale_factor.value),
          "must be > 0 (the four-point test's scale factor S)");
  Require(!(scale_factor.uncertainty < 0),
          fmt::format("HingeAxisOptions.scale_factor uncertainty = {:g}", scale_factor.uncertainty),
          "must be >= 0");
}

HingeAxisResult ReduceHingeAxis(const records::TestRecord& record,
                                const HingeAxisOptions& options) {
  options.Validate();
  const double pi = std::numbers::pi;
  HingeAxisResult r;
  const bool four = record.segments.size() == 4;
  const std::vector<double> nominal =
      four ? std::vector<double>{0.0, pi / 2, pi, 3 * pi / 2} : std::vector<double>{0.0, pi};
  r.positions = DialPositions(record, nominal, options.record, "hinge-axis", r.quality_flags);
  r.gravity_mps2 = record.site.LocalGravity();
  r.scale_factor = options.scale_factor;
  Estimate s_per_g;  // current per local g, A
  s_per_g.value = options.scale_factor.value * r.gravity_mps2;
  s_per_g.uncertainty = std::isnan(options.scale_factor.uncertainty)
                            ? 0.0
                            : options.scale_factor.uncertainty * r.gravity_mps2;
  const PositionMean& up = r.positions[0].current;
  const PositionMean& down = r.positions[four ? 2 : 1].current;
  r.hinge_axis_error = HalfDifferenceAngle(up, down, s_per_g);
  // B = (I'0 + I'180)/(2S) · g, in m/s².
  const double b_ratio = (up.mean_current_A + down.mean_current_A) / (2.0 * s_per_g.value);
  r.bias.value = b_ratio * r.gravity_mps2;
  r.bias.uncertainty =
      r.gravity_mps2 *
      std::hypot(std::hypot(up.uncertainty_A, down.uncertainty_A) / (2.0 * s_per_g.value),
                 b_ratio * s_per_g.uncertainty / s_per_g.value);
  if (four)
    r.axis_error = HalfDifferenceAngle(r.positions[1].current, r.positions[3].current, s_per_g);
  return r;
}

Figures HingeAxisResult::ToFigures() const {
  Figures figures;
  auto add = [&](std::string name, double value, double sigma, std::string unit,
                 std::string description) {
    Figure f;
    f.name = std::move(name);
    f.value = value;
    f.uncertainty = sigma;
    f.unit = std::move(unit);
    f.description = std::move(description);
    figures.push_back(std::move(f));
  };
  auto angle = [&](const std::string& name, const Estimate& e, const std::string& what) {
    add(name + "_mrad", (e.value * u::rad).in(u::mrad), (e.uncertainty * u::rad).in(u::mrad),
        "mrad", what);
    add(name + "_arcsec", (e.value * u::rad).in(u::arcsec), (e.uncertainty * u::rad).in(u::arcsec),
        "arcsec", what);
  };
  angle("beta", hinge_axis_error, "hinge axis error β = (I'0 − I'180)/(2S), p. 59");
  add("B_hinge", (bias.value * u::m_per_s2).in(u::g0), (bias.uncertainty * u::m_per_s2).in(u::g0),
      "g", "bias from the two hinge positions (IA horizontal)");
  add("B_hinge_ug", (bias.value * u::m_per_s2).in(u::ug),
      (bias.uncertainty * u::m_per_s2).in(u::ug), "ug",
      "bias from the two hinge positions (IA horizontal)");
  if (axis_error) {
    angle("gamma_hinge", *axis_error, "axis error from PA up/down (90°, 270°), check of γ");
  }
  return figures;
}

std::string HingeAxisResult::Report() const {
  std::string out = "Hinge axis error (Kearfott 1967, p. 59)\n";
  out += FigureTable(ToFigures());
  out += fmt::format("\nscale factor used: {:.7g} mA/g\n",
                     (scale_factor.value * u::A / u::m_per_s2).in(u::mA_per_g));
  out += "dial positions (rotation about IA; 0° HA up)\n";
  for (const DialPosition& p : positions) {
    out += fmt::format("  {:>8g}° {:>7} samples  I = {:.9f} mA  ± {:.3g}\n",
                       (p.nominal_angle_rad * u::rad).in(u::deg), p.current.samples,
                       (p.current.mean_current_A * u::A).in(u::mA),
                       (p.current.uncertainty_A * u::A).in(u::mA));
  }
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction
