#pragma once
// Frequency response of a captured accelerometer on a shaker (handbook p. 63, "Frequency
// Response"): the shaker drives a sine along IA at each test frequency (one segment each, in
// increasing frequency); the shaker's reference accelerometer gives the input a(t), the
// voltage across the readout resistor (the feedback current i(t)) the output. Derivation and
// example: docs/accelerometer/accelerometer-dynamic-tests.md ("Frequency response").
//
// Per segment k (sine_segment.h): R_k = I_k/A_k (A per m/s²) and
//   gain_dB_k = 20 log10(|R_k| / S)           (handbook: db = 20 log10 output/input, with the
//                                              output per unit input referred to the static
//                                              scale factor S, so the flat band reads 0 dB)
//   phase_k   = arg R_k, unwrapped from point to point (degrees, negative: output lags)
//   σ(dB)     = (20/ln 10) σ_R/|R|,  σ(phase) = σ_R/|R| rad
// S is the static scale factor the lab measured (option; 0: |R| of the lowest frequency, so
// that point is 0 dB by definition). Derived figures:
//   flat-band gain      gain_dB of the lowest test frequency
//   resonant rise       the largest gain_dB of the points, at its frequency (no rise flagged
//                       when the largest is the lowest frequency)
//   bandwidth           the first −3 dB crossing above the lowest frequency, linear in
//                       (log f, dB) between the bracketing points; σ from the two points' σ
//   second-order fit    R(jω) = S' ω_n²/(ω_n² − ω² + 2jζω_n ω) (second_order_fit.h): the
//                       closed loop of eq 89 with G(s) = 1, D and K_h (captured_pendulous_
//                       accel.h); S', f_n, ζ with σ from (JᵀWJ)⁻¹ χ²/dof; χ²/dof > 9 flagged
//                       (a lag-lead G(s), stops, clipping)
// Refused (ReductionError naming the segment): fewer than 3 segments, a segment of fewer
// than 16 samples, frequencies not increasing (or repeated), and with current_limit > 0 a
// segment whose |i| reaches (1 − 10⁻³) of the limit (the amplifier clipped: not a linear
// response). Flagged: a segment whose current distortion (rms residual / amplitude) exceeds
// 1 %. Not modelled: harmonics (the fits take the fundamental, as the handbook's wave
// analyser does), shaker cross-axis motion.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction::accel {

struct AccelFrequencyResponseOptions {
  std::string input_channel = "table_acceleration_ia_mps2";  // reference accelerometer, m/s²
  std::string output_channel = "torquer_current";            // feedback current, A
  double scale_factor = 0.0;   // S, A per m/s² (0: the lowest frequency's |R|)
  double current_limit = 0.0;  // A (0: not checked)
  double distortion_limit = 0.01;
  void Validate() const;  // ParameterError naming the field
};

struct AccelFrequencyPoint {
  std::string label;
  double frequency_hz = 0.0;
  double input_amplitude = 0.0;   // |A|, m/s²
  double output_amplitude = 0.0;  // |I|, A
  double gain = 0.0;              // |R|, A per m/s²
  double gain_db = 0.0;           // 20 log10(|R|/S)
  double gain_db_sigma = 0.0;
  double phase_rad = 0.0;
  double phase_sigma = 0.0;
  double distortion = 0.0;
  double model_db = 0.0;  // of the second-order fit
  double model_phase_rad = 0.0;
};

struct AccelFrequencyResponseResult {
  std::vector<AccelFrequencyPoint> points;
  double reference_scale_factor = 0.0;  // S used for the dB, A per m/s²
  Estimate flat_band_gain_db;
  Estimate resonant_rise_db;
  double resonant_frequency_hz = 0.0;  // of the largest point
  bool has_bandwidth = false;
  Estimate bandwidth_hz;
  Estimate sensitivity;        // S' of the fit, A per m/s²
  Estimate natural_frequency;  // ω_n, rad/s
  Estimate damping_ratio;      // ζ
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double chi_square = 0.0;
  int degrees_of_freedom = 0;
  std::vector<std::string> quality_flags;

  // flat_band_gain, resonant_rise (dB), resonant_frequency, bandwidth, f_n (Hz), S (mA/g),
  // zeta (1).
  Figures ToFigures() const;
  std::string Report() const;
};

// Throws InputError for a missing channel or no sample times, ReductionError as above.
AccelFrequencyResponseResult ReduceAccelFrequencyResponse(
    const records::TestRecord& record, const AccelFrequencyResponseOptions& options = {});

}  // namespace gyrolab::reduction::accel
