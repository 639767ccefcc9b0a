#pragma once
// Drift change under vibration (handbook pp. 33-35) from a shaker record
// (procedures/catalog/vibration.h): the torquer current with the vibration off (the
// reference segment) and at each vibration level, the case held in one orientation.
//
//   drift of a segment      D = K ī                   K the scale factor (rad/s per A)
//   change at level k       ΔD_k = D_k − D_ref,       σ² = σ_k² + σ_ref²
//   vibration level         q_k = ⟨a_i a_s⟩_k        from the shaker's control accelerometer
//                                                    along IA and SA (m²/s⁴)
// The rectified anisoelastic drift is S ⟨f_i f_s⟩ (eq 73, 75); with f = f_gravity + a_vib the
// gravity part and the cross terms (zero mean) cancel in ΔD, leaving ΔD_k = S q_k. A sine
// A sin ωt along d̂ gives q = ½A² d_i d_s: ΔD = ½ eq 73(A)/H, the low-frequency limit of
// eq 74; a random PSD gives q = a_rms² d_i d_s. S is fitted by the weighted straight line
// D_k = D_0 + S q_k over all segments (the reference at q = 0; w = 1/σ², independent segment
// errors, whereas the ΔD_k share the reference), σ_S from the normal equations; χ² tests
// proportionality (bearing resonance, eq 74, or coning rectification, eq 77, would break it).
// Segment means carry σ from the scatter of `batches` batch means.
#include <string>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction {

struct VibrationDriftOptions {
  double scale_factor = 0.0;  // K, rad/s per A (> 0 required)
  std::string current_channel = "torquer_current";
  std::string accel_ia_channel = "table_acceleration_ia_mps2";
  std::string accel_sa_channel = "table_acceleration_sa_mps2";
  int reference_position = 1;  // the vibration-off segment
  int batches = 10;            // per segment, for σ (≥ 2)
};

struct VibrationDriftLevel {
  int position = 0;
  std::string label;
  double level = 0.0;     // q = ⟨a_i a_s⟩, m²/s⁴
  double rms_ia = 0.0;    // control accelerometer rms along IA, m/s²
  double rms_sa = 0.0;    // along SA, m/s²
  Estimate drift;         // D_k, rad/s
  Estimate drift_change;  // ΔD_k, rad/s
};

struct VibrationDriftResult {
  Estimate reference_drift;  // D_ref, rad/s
  std::vector<VibrationDriftLevel> levels;
  Estimate coefficient;  // S, rad/s per (m/s²)²
  double chi_square = 0.0;
  int degrees_of_freedom = 0;
  std::vector<std::string> quality_flags;
  // drift_off, drift_change_<position>, vibration_level_<position>,
  // anisoelastic_coefficient_fit (deg/h, g², deg/h/g²).
  Figures ToFigures() const;
  std::string Report() const;
};

// Throws ReductionError naming the record for a missing reference position, no vibration
// level, a segment with fewer samples than batches, or levels without any ⟨a_i a_s⟩ (the
// vibration must have components along both IA and SA); InputError for missing channels;
// ParameterError for K ≤ 0 or batches < 2.
VibrationDriftResult ReduceVibrationDrift(const records::TestRecord& record,
                                          const VibrationDriftOptions& options);

}  // namespace gyrolab::reduction
