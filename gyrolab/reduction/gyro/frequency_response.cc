#include "gyrolab/reduction/gyro/frequency_response.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/second_order.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/common/second_order_fit.h"
#include "gyrolab/reduction/common/sine_fit.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;
using Complex = std::complex<double>;

// Model S ω_n²/D of the fit.
Complex RateGyroModel(const Eigen::Vector3d& p, double w) {
  return p[0] * second_order::FrequencyResponse(p[2], p[1], w);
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
  std::vector<ResponsePoint> pts;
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
      if (std::fabs(pts[i].omega - pts[j].omega) < 1e-6 * pts[i].omega) {
        throw ReductionError(where + ": segments '" + record.segments[j].label + "' and '" +
                             record.segments[i].label +
                             "' are at the same frequency; give each test frequency one segment");
      }
    }
  }
  const SecondOrderFit fit = FitSecondOrderResponse(pts);
  const Eigen::Vector3d& p = fit.parameters;
  const Eigen::Matrix3d& normal = fit.normal;
  const double chi = fit.chi_square;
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
    const Complex m = RateGyroModel(p, pts[k].omega);
    result.points[k].model_gain = std::abs(m);
    result.points[k].model_phase_rad = std::arg(m);
  }
  if (p[1] > 3.0 * pts.back().omega && p[1] > 3.0 * pts.front().omega) {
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
                       p.gain / s_unit, p.model_gain / s_unit, u::DegreesFromRadians(p.phase_rad),
                       u::DegreesFromRadians(p.model_phase_rad));
  }
  out += fmt::format("χ² = {:.4g} with {} degrees of freedom (gain in V/(deg/s))\n", chi_square,
                     degrees_of_freedom);
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction
