#pragma once
// Rate-table tests of a captured gyro (IEEE Std 528/517 definitions, handbook p. 6): scale
// factor, non-linearity against the best straight line, asymmetry (CW vs CCW), increasing vs
// decreasing rates, threshold, resolution and input limits. Derivations:
// docs/gyro/rate-table-tests.md.
//
// The record: one segment per table-rate step; the segment's position number codes its series,
// position = 1000·series + step (series 1 rate ladder, 2 threshold, 3 resolution, 4 input
// limit); channels: torquer current (A) and the measured table rate (rad/s, the encoder's).
// The input rate of segment k is the table rate plus the earth rate along IA,
//   ω_k = Ω_k + ω_ie_n · ia_k,  ω_ie_n = ω_e (cos λ, 0, −sin λ),
// with ia_k the segment's IA direction (NED): the table axis, for IA along it.
//
// Ladder (series 1), segment means I_k, least squares:
//   I_k = a + b ω_k          K = 1/b (rad/s per A), drift D = a/b (rad/s)
//   residual r_k = K (I_k − a − b ω_k), non-linearity = max |r_k| / FS, FS = max |ω_k|
//   I_k = a + b₊ ω_k⁺ + b₋ ω_k⁻   (ω⁺ = max(ω, 0), ω⁻ = min(ω, 0)): K₊ = 1/b₊, K₋ = 1/b₋,
//   asymmetry = (K₊ − K₋)/K. Positive rates turn the table counterclockwise seen from the +IA
//   end (right-hand rule): figures K_CCW = K₊ and K_CW = K₋.
//   hysteresis: each rate visited twice, approached from below and from above:
//   h = max K |I_below − I_above| / FS
// σ of the fits from the residual scatter (unweighted least squares, s² = RSS/(N − p)).
// Ladder points deviating from the line through the inner half of the ladder (|ω| ≤ FS/2) by
// more than `capture_tolerance` of the reading are outside the capture range: InputError.
//
// Threshold (series 2, baseline Ω = 0) and resolution (series 3, baseline Ω ≠ 0): segments
// alternate baseline, step, baseline, ..., baseline. Step j: ΔI_j = I_step − (I_before +
// I_after)/2 (drift between baselines removed), expected ΔI = ΔΩ_j / K; passed when
// ΔI/expected ≥ `threshold_fraction` (IEEE: 50 %). The threshold (resolution) for each sign is
// the smallest |ΔΩ| that passes with every larger step of that sign; the figure is the larger
// of the two signs.
// Input limit (series 4): a step holds when K |I − a − b ω| ≤ `limit_tolerance` |ω|; the input
// limit of each sign is the largest |Ω| held below the first that is not.
#include <optional>
#include <string>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction {

enum class RateTableSeries { kLadder = 1, kThreshold = 2, kResolution = 3, kInputLimit = 4 };
inline constexpr int kRateTableSeriesStride = 1000;
inline int RateTablePosition(RateTableSeries series, int step) {
  return kRateTableSeriesStride * static_cast<int>(series) + step;
}

struct RateTableOptions {
  std::string current_channel = "torquer_current";
  std::string rate_channel = "table_rate_rad_per_s";
  double threshold_fraction = 0.5;  // ≥ 50 % of the expected output change (IEEE Std 528)
  double limit_tolerance = 0.02;    // input limit: deviation ≤ 2 % of the input rate
  double capture_tolerance = 0.05;  // ladder: a deviation > 5 % of the reading is an error
  // Throws ParameterError naming the option.
  void Validate() const;
};

struct RateTablePoint {
  int position = 0;
  double table_rate = 0.0;      // Ω, rad/s (measured)
  double input_rate = 0.0;      // ω = Ω + earth rate along IA, rad/s
  double current = 0.0;         // segment mean, A
  double fitted_current = 0.0;  // a + b ω, A
  double residual = 0.0;        // K (I − a − b ω), rad/s
};

struct RateTableStep {
  int position = 0;
  double baseline_rate = 0.0;    // Ω of the baselines, rad/s
  double step = 0.0;             // ΔΩ, rad/s
  double output_change = 0.0;    // ΔI, A
  double expected_change = 0.0;  // ΔΩ / K, A
  double ratio = 0.0;            // ΔI / expected
  double ratio_sigma = 0.0;      // from the scatter of the baselines
  bool passed = false;
};

struct RateTableLimit {
  int sign = +1;  // +1: positive rates (CCW seen from the +IA end), −1: negative (CW)
  std::optional<double> held;          // largest |Ω| held, rad/s
  std::optional<double> first_failed;  // smallest |Ω| not held, rad/s
};

struct RateTableResult {
  Estimate K;                       // scale factor, rad/s per A
  Estimate drift;                   // D = a/b, rad/s (bias after removing the earth rate)
  Estimate K_positive, K_negative;  // for positive (CCW) and negative (CW) input rates
  Estimate asymmetry;               // (K_positive − K_negative)/K; NaN when a side has no points
  double full_scale = 0.0;          // FS = max |ω| of the ladder, rad/s
  Estimate nonlinearity;            // max |r_k| / FS
  int nonlinearity_position = 0;
  Estimate hysteresis;  // max K |I_below − I_above| / FS; NaN without repeated rates
  std::vector<RateTablePoint> ladder;
  std::vector<RateTableStep> threshold_steps, resolution_steps;
  std::optional<double> threshold, resolution;  // rad/s
  double resolution_baseline = 0.0;             // rad/s
  std::vector<RateTableLimit> limits;
  std::vector<std::string> quality_flags;

  // K in deg/h/mA, drift and rate figures in deg/h, non-linearity/asymmetry/hysteresis in ppm.
  Figures ToFigures() const;
  // Figures, ladder residual table, steps, limits and flags as text.
  std::string Report() const;
};

// Throws InputError naming the record and the segment for missing channels, segments without
// a series code, a ladder with fewer than 3 rates, points outside the capture range, step
// series that do not alternate baseline and step or whose baselines differ.
RateTableResult ReduceRateTableTest(const records::TestRecord& record,
                                    const RateTableOptions& options = {});

}  // namespace gyrolab::reduction
