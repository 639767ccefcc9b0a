#pragma once
// Threshold and sensitivity by the loaded-beam method (handbook p. 62), with the IEEE 50 %
// rule used for gyros in reduction/rate_table.h.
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
#include <optional>
#include <string>
#include <vector>

#include "gyrolab/core/figure.h"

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
  std::optional<double> threshold_mps2;  // smallest detected |ΔA| (all larger detected)
  double baseline_mps2 = 0.0;            // A_0
  bool sensitivity = false;              // baseline above 0.01 g: the figure is a sensitivity
  std::vector<std::string> quality_flags;
  // threshold (or sensitivity) in µg, baseline in g.
  Figures ToFigures() const;
  std::string Report() const;
};

// Throws ReductionError for fewer than two points or a zero input increment.
ThresholdResult ReduceThreshold(const std::vector<ThresholdPoint>& points,
                                const ThresholdOptions& options);

}  // namespace gyrolab::reduction::accel
