#pragma once
// Vibration-induced error and cross-axis vibration of an accelerometer (handbook pp. 62-63)
// from a shaker record (procedures/catalog/accel_vibration.h): the coil current with the
// vibration off (the reference, the zero-frequency value) and during sine dwells, the case
// held with 1 g steady input along IA; the shaker's control accelerometer along IA, PA, HA.
//
//   segment mean        Ī_k over the whole segment (a whole number of cycles: exact for the
//                       sine and its harmonics), σ_k from batch means of whole cycles
//   induced error       ΔE_k = (Ī_k − Ī_ref)/Ī_ref · g     (g the site's local gravity: the
//                       steady input), in µg and parts in 10,000 of 1 g
//   vibration           P_ij = 2⟨a_i a_j⟩ from the control accelerometer (A² d_i d_j for a sine
//                       A sin ωt along d̂), A = √(P_ii + P_pp + P_hh), Θ = atan2(P_ip, P_ii)
//   frequency           from the zero crossings of the strongest control channel, snapped to
//                       the whole number of cycles the segment holds (ReductionError if the
//                       segment holds a partial cycle)
// Separation (in-plane dwells, instruments/accel/rectification_closed_form.h):
//   ΔE = ½ [P_ii (c_nl + c_dm |h|²) + P_ip (c_tr Re h + c_ae)],
//   h(f) = 1/(1 − r² + 2jζr), r = f/f_n, the second-order capture loop with G(s) = 1 (f_n, ζ
//   from the frequency-response test, options). Θ = 0 (P_ip = 0) isolates the even part (eq
//   101 rectification c_nl, flat; demagnetizing c_dm, following |h|²), ±45° the odd part (torque
//   rectification c_tr following Re h; anisoelastic c_ae, flat); frequencies spanning the
//   resonance separate the flat from the loop-shaped parts. Fitted with the reference as a row
//   (Ī_k = Ī_0 + (Ī_ref/g)·ΔE_k: the shared reference error is not double-counted), weights
//   1/σ², σ of the coefficients from the normal equations (reduction/accel/model_fit.h
//   FitLinear). Without f_n, or when the dwells do not determine the separation (flagged),
//   only the even (c_nl + c_dm) and odd (c_tr + c_ae) sums are fitted; with one mounting angle
//   (even and odd collinear) none: the per-dwell errors only, flagged.
// Cross axis (dwells along PA or along HA): κ = 100 · ΔE g0/A² in % per g (the error as a
// percentage of the applied acceleration per g of it; acceptable 0.005 %/g, handbook p. 63).
// Not modelled: a lag-lead network G(s) ≠ 1 in the separation shape, random vibration, drift
// of the bias between segments beyond the batch σ (each segment's σ is its own scatter).
#include <string>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/core/units.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction::accel {

struct VibrationRectificationOptions {
  std::string current_channel = "torquer_current";
  std::string accel_ia_channel = "table_acceleration_ia_mps2";
  std::string accel_pa_channel = "table_acceleration_pa_mps2";
  std::string accel_ha_channel = "table_acceleration_ha_mps2";
  double off_rms = (0.01 * units::g0).si();  // control rms below this, m/s²: vibration off
  double loop_natural_frequency_hz = 0;      // f_n; 0: no separation by frequency
  double loop_damping_ratio = 0;             // ζ (with f_n)
  int batches = 10;                          // at most, per segment, of whole cycles (for σ)
  double cycle_tolerance = 0.05;             // |f T − round(f T)| allowed, cycles
  void Validate() const;                     // ParameterError naming the field
};

enum class VibrationAxis { kOff, kInPlane, kPendulous, kHinge };

struct RectificationSegment {
  int position = 0;
  std::string label;
  VibrationAxis axis = VibrationAxis::kOff;
  double frequency_hz = 0;
  double amplitude = 0;                           // A, m/s² peak
  double angle_rad = 0;                           // Θ from IA toward PA (in-plane)
  double p_ii = 0, p_ip = 0, p_pp = 0, p_hh = 0;  // m²/s⁴
  Estimate current;                               // Ī_k, A
  Estimate error;                                 // ΔE_k, m/s²
  double cross_axis = 0;                          // κ, %/g (PA and HA dwells)
};

struct VibrationRectificationResult {
  double gravity = 0;  // m/s², the steady input
  Estimate reference_current;
  std::vector<RectificationSegment> segments;  // vibration dwells, in record order
  int max_segment = -1;                        // index of the largest |ΔE| (in-plane)
  bool separated = false;                      // c_nl, c_dm, c_tr, c_ae apart (f_n given)
  // 1/(m/s²); unseparated: nonlinearity holds the even sum, torque_rectification the odd sum.
  Estimate nonlinearity, demagnetizing, torque_rectification, anisoelastic;
  double chi_square = 0;
  int degrees_of_freedom = 0;
  int max_cross_pa = -1, max_cross_ha = -1;  // indices of the largest |κ|
  std::vector<std::string> quality_flags;
  // reference_current (mA); error_<position> (µg); max_error (µg, parts in 10,000) and
  // max_error_frequency (Hz); c_nl, c_dm, c_tr, c_ae (µg/g²); cross_axis_pa, cross_axis_ha
  // (%/g, the largest over frequency).
  Figures ToFigures() const;
  std::string Report() const;
};

// Throws InputError for a missing channel or a record without sample times; ReductionError
// naming the segment for no vibration-off reference, a partial cycle, a frequency that cannot
// be found (fewer than 3 zero crossings) or a segment too short; ParameterError for bad
// options.
VibrationRectificationResult ReduceVibrationRectification(
    const records::TestRecord& record, const VibrationRectificationOptions& options);

}  // namespace gyrolab::reduction::accel
