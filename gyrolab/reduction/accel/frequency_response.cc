// Frequency response of a captured accelerometer (frequency_response.h).
#include "gyrolab/reduction/accel/frequency_response.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/accel/sine_segment.h"
#include "gyrolab/reduction/common/second_order_fit.h"

namespace gyrolab::reduction::accel {
namespace {

namespace u = gyrolab::units;
constexpr double kDbPerNeper = 20.0 / std::numbers::ln10;  // d(20 log10 x) = this · dx/x
constexpr double kClipFraction = 1e-3;                     // |i| within 0.1 % of the limit: clipped

// 2π-unwrap `phase` to the branch nearest `previous`.
double Unwrap(double phase, double previous) {
  return phase - kTwoPi * std::round((phase - previous) / kTwoPi);
}

// The first −3 dB crossing above the lowest frequency, linear in (ln f, dB).
void Bandwidth(AccelFrequencyResponseResult& r) {
  const auto& p = r.points;
  for (std::size_t k = 1; k < p.size(); ++k) {
    const double d0 = p[k - 1].gain_db, d1 = p[k].gain_db;
    if (d0 >= -3.0 && d1 < -3.0) {
      const double l0 = std::log(p[k - 1].frequency_hz), l1 = std::log(p[k].frequency_hz);
      const double x = (-3.0 - d0) / (d1 - d0);
      const double f = std::exp(l0 + x * (l1 - l0));
      // ∂ln f/∂d0 = (l1 − l0)(x − 1)/(d1 − d0), ∂ln f/∂d1 = −(l1 − l0) x/(d1 − d0).
      const double g0 = (l1 - l0) * (x - 1.0) / (d1 - d0), g1 = -(l1 - l0) * x / (d1 - d0);
      r.has_bandwidth = true;
      r.bandwidth_hz = {f, f * std::hypot(g0 * p[k - 1].gain_db_sigma, g1 * p[k].gain_db_sigma)};
      return;
    }
  }
  r.quality_flags.push_back(
      "no −3 dB crossing among the test frequencies: extend the frequency range for the "
      "bandwidth");
}

}  // namespace

void AccelFrequencyResponseOptions::Validate() const {
  Require(!input_channel.empty(), "frequency response input_channel", "must not be empty");
  Require(!output_channel.empty(), "frequency response output_channel", "must not be empty");
  Require(std::isfinite(scale_factor) && scale_factor >= 0, "frequency response scale_factor",
          "must be finite and >= 0 (0: the lowest frequency's gain)");
  Require(std::isfinite(current_limit) && current_limit >= 0, "frequency response current_limit",
          "must be finite and >= 0 (0: not checked)");
  Require(distortion_limit > 0 && distortion_limit < 1, "frequency response distortion_limit",
          "must be in (0, 1)");
}

AccelFrequencyResponseResult ReduceAccelFrequencyResponse(
    const records::TestRecord& record, const AccelFrequencyResponseOptions& options) {
  options.Validate();
  record.Validate();
  const std::string where = record.source.empty() ? "record" : record.source;
  if (record.time_s.empty()) {
    throw InputError(where + ": the frequency response needs sample times (column time_s)");
  }
  record.Readout(options.input_channel);
  record.Readout(options.output_channel);
  if (record.segments.size() < 3) {
    throw ReductionError(fmt::format(
        "{}: the frequency response needs at least 3 test frequencies (segments), found {}", where,
        record.segments.size()));
  }
  AccelFrequencyResponseResult r;
  std::vector<SineSegment> segments;
  for (const records::Segment& seg : record.segments) {
    segments.push_back(
        AnalyseSineSegment(record, seg, options.input_channel, options.output_channel, "", where));
    const SineSegment& s = segments.back();
    if (segments.size() > 1) {
      const SineSegment& prev = segments[segments.size() - 2];
      if (!(s.omega > prev.omega * (1.0 + 1e-6))) {
        throw ReductionError(fmt::format(
            "{}: segment '{}' at {:.6g} Hz does not follow segment '{}' at {:.6g} Hz in "
            "increasing frequency; give each test frequency one segment, lowest first",
            where, s.label, s.omega / kTwoPi, prev.label, prev.omega / kTwoPi));
      }
    }
    if (options.current_limit > 0 &&
        s.peak_current >= (1.0 - kClipFraction) * options.current_limit) {
      throw ReductionError(fmt::format(
          "{}: segment '{}' is saturated: the feedback current reached {:.6g} mA of the {:.6g} mA "
          "amplifier limit (clipped, not a linear response); lower its amplitude or leave the "
          "segment out (gyrolab reduce accel-capture-limits reduces such staircases)",
          where, s.label, s.peak_current * 1e3, options.current_limit * 1e3));
    }
  }
  // The reference scale factor for the dB.
  const double s_ref =
      options.scale_factor > 0 ? options.scale_factor : std::abs(segments.front().response);
  r.reference_scale_factor = s_ref;
  std::vector<ResponsePoint> fit_points;
  double previous_phase = 0.0;
  for (const SineSegment& s : segments) {
    AccelFrequencyPoint p;
    p.label = s.label;
    p.frequency_hz = s.omega / kTwoPi;
    p.input_amplitude = std::abs(s.input);
    p.output_amplitude = std::abs(s.current);
    p.gain = std::abs(s.response);
    const double rel = s.response_sigma / p.gain;
    p.gain_db = 20.0 * std::log10(p.gain / s_ref);
    p.gain_db_sigma = kDbPerNeper * rel;
    p.phase_rad = Unwrap(std::arg(s.response), previous_phase);
    previous_phase = p.phase_rad;
    p.phase_sigma = rel;
    p.distortion = s.distortion;
    if (s.distortion > options.distortion_limit) {
      r.quality_flags.push_back(fmt::format(
          "segment '{}': current distortion {:.3g} % (rms residual of the sine fit / amplitude) "
          "above {:.3g} %: clipping, stops or noise",
          s.label, 100 * s.distortion, 100 * options.distortion_limit));
    }
    r.points.push_back(p);
    // Floor at 0.1 ppm of |R|: a noise-free record gets equal weights, not infinite ones.
    fit_points.push_back({s.omega, s.response, std::max(s.response_sigma, 1e-7 * p.gain)});
  }
  r.flat_band_gain_db = {r.points.front().gain_db, r.points.front().gain_db_sigma};
  std::size_t peak = 0;
  for (std::size_t k = 1; k < r.points.size(); ++k) {
    if (r.points[k].gain_db > r.points[peak].gain_db) peak = k;
  }
  r.resonant_rise_db = {r.points[peak].gain_db, r.points[peak].gain_db_sigma};
  r.resonant_frequency_hz = r.points[peak].frequency_hz;
  if (peak == 0) {
    r.quality_flags.push_back("no resonant rise: the largest gain is at the lowest test frequency");
  } else if (peak + 1 == r.points.size()) {
    r.quality_flags.push_back(
        "the largest gain is at the highest test frequency: extend the frequency range");
  }
  Bandwidth(r);
  // The closed loop of eq 89 with G = 1 is exactly second order.
  const SecondOrderFit fit = FitSecondOrderResponse(fit_points);
  r.chi_square = fit.chi_square;
  r.degrees_of_freedom = static_cast<int>(2 * fit_points.size()) - 3;
  const double scale = r.degrees_of_freedom > 0 ? fit.chi_square / r.degrees_of_freedom : 1.0;
  r.covariance = fit.normal.inverse() * scale;
  const Eigen::Vector3d sd = r.covariance.diagonal().cwiseSqrt();
  r.sensitivity = {fit.parameters[0], sd[0]};
  r.natural_frequency = {fit.parameters[1], sd[1]};
  r.damping_ratio = {fit.parameters[2], sd[2]};
  for (std::size_t k = 0; k < r.points.size(); ++k) {
    const std::complex<double> m = fit.Model(fit_points[k].omega);
    r.points[k].model_db = 20.0 * std::log10(std::abs(m) / s_ref);
    r.points[k].model_phase_rad = Unwrap(std::arg(m), r.points[k].phase_rad);
  }
  if (r.degrees_of_freedom > 0 && scale > 9.0) {
    r.quality_flags.push_back(fmt::format(
        "χ²/dof = {:.3g}: the second-order model does not describe the points (a lag-lead "
        "G(s), stops, clipping or non-linearity)",
        scale));
  }
  return r;
}

Figures AccelFrequencyResponseResult::ToFigures() const {
  const double s_unit = u::mA_per_g.si();
  Figures f = {
      {"flat_band_gain", flat_band_gain_db.value, "dB", flat_band_gain_db.uncertainty, std::nullopt,
       "gain of the lowest test frequency, 20 log10(|I/a|/S)"},
      {"resonant_rise", resonant_rise_db.value, "dB", resonant_rise_db.uncertainty, std::nullopt,
       "largest gain of the test frequencies (peak dB)"},
      {"resonant_frequency", resonant_frequency_hz, "Hz", std::nan(""), std::nullopt,
       "test frequency of the largest gain"},
  };
  if (has_bandwidth) {
    f.push_back({"bandwidth", bandwidth_hz.value, "Hz", bandwidth_hz.uncertainty, std::nullopt,
                 "−3 dB frequency, interpolated in (log f, dB)"});
  }
  f.push_back({"S", sensitivity.value / s_unit, "mA/g", sensitivity.uncertainty / s_unit,
               std::nullopt, "second-order fit: low-frequency gain"});
  f.push_back({"f_n", natural_frequency.value / kTwoPi, "Hz",
               natural_frequency.uncertainty / kTwoPi, std::nullopt,
               "second-order fit: loop natural frequency"});
  f.push_back({"zeta", damping_ratio.value, "1", damping_ratio.uncertainty, std::nullopt,
               "second-order fit: damping ratio, fraction of critical"});
  return f;
}

std::string AccelFrequencyResponseResult::Report() const {
  std::string out = fmt::format(
      "accelerometer frequency response (feedback current / shaker input), 0 dB = {:.6g} mA/g\n",
      reference_scale_factor / u::mA_per_g.si());
  out += FigureTable(ToFigures());
  out += fmt::format("  {:>10}  {:>10}  {:>10}  {:>9}  {:>9}  {:>10}  {:>9}  {:>9}\n", "f (Hz)",
                     "input (g)", "gain (dB)", "± (dB)", "model dB", "phase (°)", "± (°)",
                     "model (°)");
  for (const AccelFrequencyPoint& p : points) {
    out += fmt::format(
        "  {:>10.5g}  {:>10.4g}  {:>10.5f}  {:>9.2g}  {:>9.4f}  {:>10.4f}  {:>9.2g}  {:>9.4f}\n",
        p.frequency_hz, p.input_amplitude / u::g0.si(), p.gain_db, p.gain_db_sigma, p.model_db,
        units::DegreesFromRadians(p.phase_rad), units::DegreesFromRadians(p.phase_sigma),
        units::DegreesFromRadians(p.model_phase_rad));
  }
  out += fmt::format("χ² = {:.4g} with {} degrees of freedom\n", chi_square, degrees_of_freedom);
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction::accel
