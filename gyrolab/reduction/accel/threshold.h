#pragma once
// Threshold and sensitivity by the loaded-beam method (handbook p. 62), with the IEEE 50 %
// rule used for gyros in reduction/gyro/rate_table.h.
//
// The beam is loaded in a sequence of positions k = 0..N with known inputs A_k along IA (from
// the beam's end slope: lab::LoadedBeamParameters::InputIncrement) and mean currents I_k.
// Step k (k ≥ 1): input increment ΔA_k = A_k − A_{k−1}, output change ΔI_k = I_k − I_{k−1},
// expected ΔI = K1 ΔA_k (K1 from a tilt test, A per m/s²); the step is detected when
//   ΔI_k / (K1 ΔA_k) ≥ fraction (IEEE: 0.5).
// The threshold is the smallest |ΔA| detected with every larger step detected too (the
// handbook's "previously applied loading effect" once a step shows no output change); from a
// zero-g baseline (|A_0| small) it is the threshold, from a large baseline the sensitivity.
// Not detected at the largest step: no threshold (flagged: use larger increments).
// Dead band (a test from the null, not a sensitivity): a dead band ±a_th of the indicated
// acceleration (instruments: a − a_th sign a outside, 0 inside) gives, for a detected step
// that starts or ends at the baseline (the nulled instrument: the loads 0, m1, 0, m2, ...),
//   ΔI = K1 (ΔA − a_th sign ΔA),   so   a_th = |ΔA| − ΔI/(K1 sign ΔA);
// the figure is the mean over those steps, σ = their scatter/√n (none for one step).
#include <optional>
#include <string>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction::accel {

struct ThresholdPoint {
  double input_mps2 = 0.0;  // A_k along IA
  double current_A = 0.0;
  std::string label;
};

struct ThresholdStep {
  double delta_input_mps2 = 0.0;
  double delta_current_A = 0.0;
  double expected_A = 0.0;
  double ratio = 0.0;
  bool detected = false;
  std::string label;
};

struct ThresholdOptions {
  double scale_factor = 0.0;  // K1, A per m/s² (> 0 or < 0, not 0)
  double fraction = 0.5;      // IEEE 50 % rule
  void Validate() const;      // ParameterError naming the option
};

struct ThresholdResult {
  std::vector<ThresholdStep> steps;
  std::optional<double> threshold_mps2;    // smallest detected |ΔA| (all larger detected)
  double baseline_mps2 = 0.0;              // A_0
  bool sensitivity = false;                // baseline above 0.01 g: the figure is a sensitivity
  std::optional<Estimate> dead_band_mps2;  // a_th from the steps at the null (not sensitivity)
  std::vector<std::string> quality_flags;
  // threshold (or sensitivity) in µg, dead_band in µg, baseline in g.
  Figures ToFigures() const;
  std::string Report() const;
};

// Throws ReductionError for fewer than two points or a zero input increment.
ThresholdResult ReduceThreshold(const std::vector<ThresholdPoint>& points,
                                const ThresholdOptions& options);

// A loaded-beam record: one segment per load with the beam's end slope θ (channel
// beam_slope_rad, from readout_beam_slope_rad) and the force-coil current; the input along IA
// is A = g sin(α0 + θ) (lab/loaded_beam.h, tilt about HA from the base tilt α0).
struct ThresholdRecordOptions {
  std::string current_channel = "torquer_current";  // A
  std::string slope_channel = "beam_slope_rad";
  double base_tilt_rad = 0.0;    // α0 of the beam root (0: IA horizontal)
  int batches = 10;              // batch means per load (>= 2)
  double current_limit_A = 0.0;  // |I| at or above: saturated (capture lost); 0 = none
};
// InputError (naming the record's source and the position) for a missing channel, an empty
// segment, a slope changing within a segment or a saturated sample.
std::vector<ThresholdPoint> ThresholdPointsFromRecord(const records::TestRecord& record,
                                                      double gravity_mps2,
                                                      const ThresholdRecordOptions& options);

}  // namespace gyrolab::reduction::accel
