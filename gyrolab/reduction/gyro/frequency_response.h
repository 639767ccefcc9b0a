#pragma once
// Frequency-response test of a rate gyro on an oscillating table (handbook p. 7: "phase
// angle and amplitude of the gyro pickoff outputs are compared to the phase angle and
// amplitude of the input oscillations"). Derivation: docs/gyro/dynamic-tests.md.
//
// Each segment of the record is one test frequency. Per segment:
//   1. four-parameter sine fit of the table encoder angle φ(t) → ω_k and the angle phasor Φ_k;
//   2. three-parameter fit of the pickoff voltage at ω_k → V_k (the offset absorbs the null
//      and the earth-rate component);
//   3. R_k = V_k / (j ω_k Φ_k): output per unit input rate, V per rad/s, with amplitude |R_k|
//      and phase arg R_k.
// The points are fitted (weighted Levenberg-Marquardt on Re and Im, started from a grid over
// ω_n and ζ with S solved linearly) by the rate gyro's transfer function (eq 27)
//   R(jω) = S ω_n² / (ω_n² − ω² + 2jζω_n ω),  S = K_p H / K,  ω_n = √(K/J),  ζ = B/(2√(JK))
// and report S, f_n = ω_n/2π, ζ and the characteristic time J/B = 1/(2ζω_n), each with its
// 1σ uncertainty from the covariance (JᵀWJ)⁻¹ scaled by χ²/dof.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction {

struct FrequencyResponseOptions {
  std::string angle_channel = "table_angle_rad";     // table encoder angle, rad
  std::string output_channel = "pickoff_voltage_V";  // gyro output, V
  void Validate() const;
};

struct FrequencyPoint {
  std::string label;
  double frequency_hz = 0.0;
  double input_rate_amplitude = 0.0;  // |jωΦ|, rad/s
  double gain = 0.0;                  // |R|, V per rad/s
  double gain_sigma = 0.0;
  double phase_rad = 0.0;  // arg R (negative: output lags)
  double phase_sigma = 0.0;
  double model_gain = 0.0;  // of the fitted transfer function
  double model_phase_rad = 0.0;
};

struct FrequencyResponseResult {
  std::vector<FrequencyPoint> points;                    // one per segment, in record order
  Estimate sensitivity;                                  // S, V per rad/s
  Estimate natural_frequency;                            // ω_n, rad/s
  Estimate damping_ratio;                                // ζ
  Estimate characteristic_time;                          // J/B = 1/(2ζω_n), s
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of (S, ω_n, ζ)
  double chi_square = 0.0;
  int degrees_of_freedom = 0;
  std::vector<std::string> quality_flags;

  // S in V/(deg/s), f_n in Hz, ζ in 1, J/B in ms.
  Figures ToFigures() const;
  std::string Report() const;
};

// Throws InputError for a missing channel; ReductionError for fewer than 3 segments, a
// segment without an oscillation, two segments at the same frequency or a fit that does not
// converge.
FrequencyResponseResult ReduceFrequencyResponse(const records::TestRecord& record,
                                                const FrequencyResponseOptions& options = {});

}  // namespace gyrolab::reduction
