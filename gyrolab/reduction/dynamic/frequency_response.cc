#include "gyrolab/reduction/dynamic/frequency_response.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/second_order.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/dynamic/sine_fit.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;
using Complex = std::complex<double>;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Point {
  double w;
  Complex r;
  double sigma;  // of Re r and of Im r
};

// Model S ω_n²/D and its derivatives with respect to (S, ω_n, ζ).
Complex Model(const Eigen::Vector3d& p, double w) {
  return p[0] * second_order::FrequencyResponse(p[2], p[1], w);
}

void Jacobian(const Eigen::Vector3d& p, double w, Complex d[3]) {
  const double s = p[0], wn = p[1], z = p[2];
  const Complex den(wn * wn - w * w, 2.0 * z * wn * w);
  d[0] = wn * wn / den;
  d[1] = s * wn * Complex(-2.0 * w * w, 2.0 * z * wn * w) / (den * den);
  d[2] = -s * wn * wn * Complex(0.0, 2.0 * wn * w) / (den * den);
}

double ChiSquare(const std::vector<Point>& pts, const Eigen::Vector3d& p) {
  double chi = 0;
  for (const Point& q : pts) chi += std::norm((q.r - Model(p, q.w)) / q.sigma);
  return chi;
}

// Best S for fixed (ω_n, ζ): weighted linear least squares of r ≈ S g.
double BestSensitivity(const std::vector<Point>& pts, double wn, double z) {
  double num = 0, den = 0;
  for (const Point& q : pts) {
    const Complex g = second_order::FrequencyResponse(z, wn, q.w);
    num += std::real(std::conj(g) * q.r) / (q.sigma * q.sigma);
    den += std::norm(g) / (q.sigma * q.sigma);
  }
  return num / den;
}

Eigen::Vector3d Fit(const std::vector<Point>& pts, Eigen::Matrix3d& normal, double& chi) {
  double w_lo = pts.front().w, w_hi = pts.front().w;
  for (const Point& q : pts) w_lo = std::min(w_lo, q.w), w_hi = std::max(w_hi, q.w);
  // Grid start: ω_n log-spaced over [ω_lo/3, 3 ω_hi], ζ over [0.05, 3].
  Eigen::Vector3d best(0, 0, 0);
  double best_chi = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 60; ++i) {
    const double wn = w_lo / 3.0 * std::pow(9.0 * w_hi / w_lo, i / 60.0);
    for (int j = 0; j <= 40; ++j) {
      const double z = 0.05 * std::pow(60.0, j / 40.0);
      const Eigen::Vector3d p(BestSensitivity(pts, wn, z), wn, z);
      const double c = ChiSquare(pts, p);
      if (c < best_chi) best_chi = c, best = p;
    }
  }
  // Levenberg-Marquardt.
  Eigen::Vector3d p = best;
  double lambda = 1e-3;
  chi = best_chi;
  for (int iteration = 0; iteration < 200; ++iteration) {
    Eigen::Matrix3d n = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (const Point& q : pts) {
      Complex d[3];
      Jacobian(p, q.w, d);
      const Complex e = (q.r - Model(p, q.w)) / q.sigma;
      Eigen::Vector3d re, im;
      for (int k = 0; k < 3; ++k) re[k] = d[k].real() / q.sigma, im[k] = d[k].imag() / q.sigma;
      n += re * re.transpose() + im * im.transpose();
      g += re * e.real() + im * e.imag();
    }
    normal = n;
    Eigen::Matrix3d damped = n;
    damped.diagonal() *= (1.0 + lambda);
    const Eigen::Vector3d step = damped.ldlt().solve(g);
    const Eigen::Vector3d trial = p + step;
    const double c = trial[1] > 0 && trial[2] > 0 ? ChiSquare(pts, trial)
                                                  : std::numeric_limits<double>::infinity();
    if (c < chi) {
      const bool small = (step.array().abs() <= 1e-12 * p.array().abs()).all() ||
                         chi - c < 1e-14 * std::max(chi, 1e-300);
      p = trial, chi = c, lambda = std::max(lambda / 10.0, 1e-12);
      if (small) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e12) break;
    }
  }
  if (!p.allFinite() || !(p[1] > 0) || !(p[2] > 0)) {
    throw ReductionError("frequency response: the transfer-function fit did not converge");
  }
  return p;
}

}  // namespace

void FrequencyResponseOptions::Validate() const {
  Require(!angle_channel.empty(), "frequency response angle_channel", "must not be empty");
  Require(!output_channel.empty(), "frequency response output_channel", "must not be empty");
}

FrequencyResponseResult ReduceFrequencyResponse(const records::TestRecord& record,
                                                const FrequencyResponseOptions& options) {
  options.Validate();
  record.Validate();
  const auto& angle = record.Readout(options.angle_channel).values;
  const auto& output = record.Readout(options.output_channel).values;
  const std::string where = record.source.empty() ? "record" : record.source;
  if (record.time_s.empty()) {
    throw InputError(where + ": the frequency-response test needs sample times (column time_s)");
  }
  if (record.segments.size() < 3) {
    throw ReductionError(where +
                         ": the frequency response needs at least 3 test frequencies "
                         "(segments), found " +
                         std::to_string(record.segments.size()));
  }
  FrequencyResponseResult result;
  std::vector<Point> pts;
  for (const records::Segment& seg : record.segments) {
    const std::span<const double> t(record.time_s.data() + seg.begin, seg.end - seg.begin);
    const std::span<const double> a(angle.data() + seg.begin, seg.end - seg.begin);
    const std::span<const double> v(output.data() + seg.begin, seg.end - seg.begin);
    SineFit fa, fv;
    try {
      fa = FitSine(t, a);
      fv = FitSineKnownFrequency(t, v, fa.omega);
    } catch (const ReductionError& e) {
      throw ReductionError(where + ": segment '" + seg.label + "': " + e.what() +
                           "; each segment must hold several whole cycles of one frequency");
    }
    const Complex rate = Complex(0.0, fa.omega) * fa.phasor;
    const Complex r = fv.phasor / rate;
    // δR/R = δV/V − δΦ/Φ, components independent and isotropic (sine_fit.h).
    const double rel =
        std::hypot(fv.phasor_sigma / std::abs(fv.phasor), fa.phasor_sigma / std::abs(fa.phasor));
    // Floor at 0.1 ppm of |R|: a noise-free record gets equal weights, not infinite ones.
    const double sigma = std::abs(r) * std::max(rel, 1e-7);
    pts.push_back({fa.omega, r, sigma});
    FrequencyPoint fp;
    fp.label = seg.label;
    fp.frequency_hz = fa.omega / kTwoPi;
    fp.input_rate_amplitude = std::abs(rate);
    fp.gain = std::abs(r);
    fp.gain_sigma = sigma;
    fp.phase_rad = std::arg(r);
    fp.phase_sigma = sigma / std::abs(r);
    result.points.push_back(fp);
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (std::fabs(pts[i].w - pts[j].w) < 1e-6 * pts[i].w) {
        throw ReductionError(where + ": segments '" + record.segments[j].label + "' and '" +
                             record.segments[i].label +
                             "' are at the same frequency; give each test frequency one segment");
      }
    }
  }
  Eigen::Matrix3d normal;
  double chi = 0;
  const Eigen::Vector3d p = Fit(pts, normal, chi);
  result.chi_square = chi;
  result.degrees_of_freedom = static_cast<int>(2 * pts.size()) - 3;
  const double scale = result.degrees_of_freedom > 0 ? chi / result.degrees_of_freedom : 1.0;
  result.covariance = normal.inverse() * scale;
  const Eigen::Vector3d sd = result.covariance.diagonal().cwiseSqrt();
  result.sensitivity = {p[0], sd[0]};
  result.natural_frequency = {p[1], sd[1]};
  result.damping_ratio = {p[2], sd[2]};
  // τ = 1/(2ζω_n): gradient (−τ/ω_n, −τ/ζ) on (ω_n, ζ).
  const double tau = 1.0 / (2.0 * p[2] * p[1]);
  const Eigen::Vector2d grad(-tau / p[1], -tau / p[2]);
  result.characteristic_time = {
      tau, std::sqrt(grad.dot(result.covariance.bottomRightCorner<2, 2>() * grad))};
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Complex m = Model(p, pts[k].w);
    result.points[k].model_gain = std::abs(m);
    result.points[k].model_phase_rad = std::arg(m);
  }
  if (p[1] > 3.0 * pts.back().w && p[1] > 3.0 * pts.front().w) {
    result.quality_flags.push_back(
        "natural frequency above 3× the highest test frequency: extend the frequency range");
  }
  if (result.degrees_of_freedom > 0 && chi / result.degrees_of_freedom > 9.0) {
    result.quality_flags.push_back(fmt::format(
        "χ²/dof = {:.3g}: the second-order model does not describe the points (bearing friction, "
        "stops, non-linearity, or a rate-integrating gyro)",
        chi / result.degrees_of_freedom));
  }
  return result;
}

Figures FrequencyResponseResult::ToFigures() const {
  const double s_unit = (u::V / u::deg_per_s).si();
  return {
      {"S", sensitivity.value / s_unit, "V/(deg/s)", sensitivity.uncertainty / s_unit, std::nullopt,
       "output per unit input rate at low frequency, K_p·H/K"},
      {"f_n", natural_frequency.value / kTwoPi, "Hz", natural_frequency.uncertainty / kTwoPi,
       std::nullopt, "natural frequency √(K/J)/2π"},
      {"zeta", damping_ratio.value, "1", damping_ratio.uncertainty, std::nullopt,
       "damping ratio B/(2√(JK)), fraction of critical"},
      {"J_over_B", characteristic_time.value * 1e3, "ms", characteristic_time.uncertainty * 1e3,
       std::nullopt, "characteristic time J/B = 1/(2ζω_n)"},
  };
}

std::string FrequencyResponseResult::Report() const {
  std::string out = "frequency response (amplitude and phase of pickoff / table rate)\n";
  out += FigureTable(ToFigures());
  const double s_unit = (u::V / u::deg_per_s).si();
  out += fmt::format("  {:>10}  {:>12}  {:>10}  {:>10}  {:>10}  {:>10}\n", "f (Hz)", "rate (°/s)",
                     "gain", "model", "phase (°)", "model (°)");
  for (const FrequencyPoint& p : points) {
    out += fmt::format("  {:>10.4g}  {:>12.4g}  {:>10.5g}  {:>10.5g}  {:>10.4f}  {:>10.4f}\n",
                       p.frequency_hz, (p.input_rate_amplitude * u::rad_per_s).in(u::deg_per_s),
                       p.gain / s_unit, p.model_gain / s_unit, p.phase_rad * 180 / std::numbers::pi,
                       p.model_phase_rad * 180 / std::numbers::pi);
  }
  out += fmt::format("χ² = {:.4g} with {} degrees of freedom (gain in V/(deg/s))\n", chi_square,
                     degrees_of_freedom);
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction
