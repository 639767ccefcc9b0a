// Four-point tilt test (declared in four_point_tilt.h; handbook pp. 56-58).
#include "gyrolab/reduction/accel/four_point_tilt.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;

double Wrap(double angle_rad) {
  double a = std::fmod(angle_rad, kTwoPi);
  if (a < 0) a += kTwoPi;
  return a;
}
// Angle between two dial angles, in [0, π].
double AngleGap(double a, double b) {
  const double d = Wrap(a - b);
  return std::min(d, kTwoPi - d);
}
double Deg(double rad) { return (rad * u::rad).in(u::deg); }

std::string RecordLabel(const records::TestRecord& record) {
  return record.source.empty() ? std::string("record") : record.source;
}

std::string NominalList(const std::vector<double>& nominal_rad) {
  std::string out;
  for (std::size_t i = 0; i < nominal_rad.size(); ++i) {
    out += (i == 0                        ? ""
            : i + 1 == nominal_rad.size() ? " or "
                                          : ", ") +
           fmt::format("{:g}°", Deg(nominal_rad[i]));
  }
  return out;
}

// (S, B1, B2, BD, γ, V) from (I0, I90, I180, I270) and g: the formulas of the header.
Eigen::Matrix<double, 6, 1> Figures6(const Eigen::Vector4d& I, double g) {
  const double d0 = I(0) - I(2), d90 = I(1) - I(3);
  const double S_per_g = 0.5 * std::hypot(d0, d90);  // A per local g
  Eigen::Matrix<double, 6, 1> f;
  f(0) = S_per_g / g;                                       // A/(m/s²)
  f(1) = g * (I(0) + I(2)) / (2.0 * S_per_g);               // B1, m/s²
  f(2) = g * (I(1) + I(3)) / (2.0 * S_per_g);               // B2
  f(3) = f(1) - f(2);                                       // BD
  f(4) = std::atan2(d0, d90);                               // γ
  f(5) = std::asin(std::clamp(I(0) / S_per_g, -1.0, 1.0));  // V = I0/S (asin: exact angle)
  return f;
}

}  // namespace

void DialRecordOptions::Validate() const {
  Require(!current_channel.empty(), "DialRecordOptions.current_channel = ''",
          "must name the readout channel of the force-coil current");
  Require(!angle_channel.empty(), "DialRecordOptions.angle_channel = ''",
          "must name the readout channel of the dial angle");
  Require(batches >= 2, "DialRecordOptions.batches = " + std::to_string(batches),
          "must be >= 2 (batch means need at least two batches)");
  Require(angle_tolerance_rad > 0 && angle_tolerance_rad < 0.1,
          fmt::format("DialRecordOptions.angle_tolerance_rad = {:g}", angle_tolerance_rad),
          "must be in (0, 0.1) rad");
  Require(current_limit_A >= 0 && std::isfinite(current_limit_A),
          fmt::format("DialRecordOptions.current_limit_A = {:g}", current_limit_A),
          "must be >= 0 A (0: no saturation check)");
}

std::vector<DialPosition> DialPositions(const records::TestRecord& record,
                                        const std::vector<double>& nominal_rad,
                                        const DialRecordOptions& options, const std::string& test,
                                        std::vector<std::string>& quality_flags) {
  options.Validate();
  record.Validate();
  const auto& current = record.Readout(options.current_channel).values;
  const auto& angle = record.Readout(options.angle_channel).values;
  const std::string where = RecordLabel(record);
  std::vector<int> found(nominal_rad.size(), -1);
  std::vector<DialPosition> positions(nominal_rad.size());
  for (std::size_t s = 0; s < record.segments.size(); ++s) {
    const records::Segment& seg = record.segments[s];
    const std::string name =
        fmt::format("segment {} ('{}', samples {}-{})", s + 1, seg.label, seg.begin, seg.end);
    if (seg.end <= seg.begin) {
      throw InputError(where + ": " + name + " has no samples; record the current there");
    }
    double sum = 0;
    for (std::size_t i = seg.begin; i < seg.end; ++i) sum += Wrap(angle[i] - angle[seg.begin]);
    const double mean =
        Wrap(angle[seg.begin] + Wrap(sum / static_cast<double>(seg.end - seg.begin)));
    for (std::size_t i = seg.begin; i < seg.end; ++i) {
      if (AngleGap(angle[i], mean) > options.angle_tolerance_rad) {
        throw InputError(fmt::format(
            "{}: {}: the dial angle varies within the segment ({:g}° at sample {}, mean {:g}°); "
            "give each dial position its own position number",
            where, name, Deg(angle[i]), i, Deg(mean)));
      }
    }
    std::size_t k = 0;
    while (k < nominal_rad.size() && AngleGap(mean, nominal_rad[k]) > options.angle_tolerance_rad) {
      ++k;
    }
    if (k == nominal_rad.size()) {
      throw InputError(fmt::format(
          "{}: {}: dial angle {:g}° is not within {:g}° of {} (the {} dial positions); "
          "readout_head_angle_deg must hold the dial angle in degrees (a value like 1.5708 is "
          "radians), or remove the segment",
          where, name, Deg(mean), Deg(options.angle_tolerance_rad), NominalList(nominal_rad),
          test));
    }
    if (found[k] >= 0) {
      throw InputError(fmt::format(
          "{}: dial angle {:g}° appears twice (segments {} and {}); a {} record holds each "
          "dial position once: split repeated series into separate files",
          where, Deg(nominal_rad[k]), found[k] + 1, s + 1, test));
    }
    if (options.current_limit_A > 0) {
      for (std::size_t i = seg.begin; i < seg.end; ++i) {
        if (std::fabs(current[i]) >= options.current_limit_A) {
          throw InputError(fmt::format(
              "{}: {}: force-coil current {:g} mA at sample {} is at the saturation limit "
              "{:g} mA (capture lost); repeat that position, or exclude the saturated samples",
              where, name, (current[i] * u::A).in(u::mA), i,
              (options.current_limit_A * u::A).in(u::mA)));
        }
      }
    }
    found[k] = static_cast<int>(s);
    positions[k].nominal_angle_rad = nominal_rad[k];
    positions[k].dial_angle_rad = mean;
    positions[k].current = MeanCurrentOfSegment(current, seg, options.batches, quality_flags);
  }
  std::string missing;
  for (std::size_t k = 0; k < nominal_rad.size(); ++k) {
    if (found[k] < 0)
      missing += (missing.empty() ? "" : ", ") + fmt::format("{:g}°", Deg(nominal_rad[k]));
  }
  if (!missing.empty()) {
    throw InputError(where + ": no segment at dial angle " + missing + "; the " + test +
                     " needs the dial positions " + NominalList(nominal_rad) +
                     " (readout_head_angle_deg)");
  }
  return positions;
}

FourPointTiltResult FourPointFromCurrents(const Eigen::Vector4d& I_A, const Eigen::Vector4d& u_A,
                                          double gravity_mps2) {
  const double S = 0.5 * std::hypot(I_A(0) - I_A(2), I_A(1) - I_A(3));
  if (!(S > 0) || !std::isfinite(S)) {
    throw ReductionError(
        "four-point tilt: the currents at 0°/180° and at 90°/270° are equal (scale factor "
        "undetermined); check that the dial positions turn the input axis through ±1 g");
  }
  FourPointTiltResult r;
  r.gravity_mps2 = gravity_mps2;
  const Eigen::Matrix<double, 6, 1> f = Figures6(I_A, gravity_mps2);
  // First-order propagation with a central-difference Jacobian (step ≪ S, ≫ rounding).
  Eigen::Matrix<double, 6, 4> J;
  const double h = 1e-6 * S;
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector4d up = I_A, dn = I_A;
    up(k) += h;
    dn(k) -= h;
    J.col(k) = (Figures6(up, gravity_mps2) - Figures6(dn, gravity_mps2)) / (2.0 * h);
  }
  const Eigen::Vector4d var = u_A.cwiseProduct(u_A);
  r.covariance = J * var.asDiagonal() * J.transpose();
  Estimate* out[6] = {&r.scale_factor,     &r.bias_zero_g, &r.bias_one_g,
                      &r.bias_discrepancy, &r.axis_error,  &r.zero_uncertainty};
  for (int i = 0; i < 6; ++i) {
    out[i]->value = f(i);
    out[i]->uncertainty = std::sqrt(r.covariance(i, i));
  }
  return r;
}

FourPointTiltResult ReduceFourPointTilt(const records::TestRecord& record,
                                        const DialRecordOptions& options) {
  std::vector<std::string> flags;
  const double pi = std::numbers::pi;
  std::vector<DialPosition> positions =
      DialPositions(record, {0.0, pi / 2, pi, 3 * pi / 2}, options, "four-point tilt", flags);
  Eigen::Vector4d I, uI;
  for (int k = 0; k < 4; ++k) {
    I(k) = positions[static_cast<std::size_t>(k)].current.mean_current_A;
    uI(k) = positions[static_cast<std::size_t>(k)].current.uncertainty_A;
  }
  FourPointTiltResult r = FourPointFromCurrents(I, uI, record.site.LocalGravity());
  r.positions = std::move(positions);
  r.quality_flags = std::move(flags);
  if (I(1) < I(3)) {
    r.quality_flags.push_back(
        "the current at 90° is below the one at 270°: the force-coil current is negative for "
        "+1 g, or the dial turns IA down at 90° (the scale factor is reported as a magnitude)");
  }
  return r;
}

Figures FourPointTiltResult::ToFigures() const {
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
  const auto mA_per_g = u::mA_per_g;
  const auto per_si = u::A / u::m_per_s2;
  add("S", (scale_factor.value * per_si).in(mA_per_g),
      (scale_factor.uncertainty * per_si).in(mA_per_g), "mA/g", "scale factor ½√(ΔI0² + ΔI90²)");
  auto bias = [&](const std::string& name, const Estimate& e, const std::string& what) {
    const double g = (e.value * u::m_per_s2).in(u::g0);
    const double sg = (e.uncertainty * u::m_per_s2).in(u::g0);
    add(name, g, sg, "g", what);
    add(name + "_ppt4", (e.value * u::m_per_s2 / u::g0).in(u::parts_per_10k),
        (e.uncertainty * u::m_per_s2 / u::g0).in(u::parts_per_10k), "parts in 10^4",
        what + ", parts in 10,000 of 1 g");
    add(name + "_ug", (e.value * u::m_per_s2).in(u::ug), (e.uncertainty * u::m_per_s2).in(u::ug),
        "ug", what);
  };
  bias("B1", bias_zero_g, "bias from the zero-g positions 0°, 180°");
  bias("B2", bias_one_g, "bias from the one-g positions 90°, 270°");
  bias("BD", bias_discrepancy, "bias discrepancy B1 − B2 (demagnetizing effect)");
  auto angle = [&](const std::string& name, const Estimate& e, const std::string& what) {
    add(name + "_mrad", (e.value * u::rad).in(u::mrad), (e.uncertainty * u::rad).in(u::mrad),
        "mrad", what);
    add(name + "_arcsec", (e.value * u::rad).in(u::arcsec), (e.uncertainty * u::rad).in(u::arcsec),
        "arcsec", what);
  };
  angle("gamma", axis_error, "axis error γ = atan2(I0 − I180, I90 − I270)");
  angle("V", zero_uncertainty, "zero uncertainty V = I0/S (pendulum inverted, α = 0)");
  return figures;
}

std::string FourPointTiltResult::Report() const {
  std::string out = "Four-point tilt test (Kearfott 1967, pp. 56-58)\n";
  out += FigureTable(ToFigures());
  out += "\ndial positions\n";
  out += fmt::format("  {:>9} {:>9} {:>7} {:>16} {:>12}\n", "nominal", "dial [°]", "samples",
                     "I [mA]", "1σ [mA]");
  for (const DialPosition& p : positions) {
    out += fmt::format("  {:>8g}° {:>9.4f} {:>7} {:>16.9f} {:>12.3g}\n", Deg(p.nominal_angle_rad),
                       Deg(p.dial_angle_rad), p.current.samples,
                       (p.current.mean_current_A * u::A).in(u::mA),
                       (p.current.uncertainty_A * u::A).in(u::mA));
  }
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction
