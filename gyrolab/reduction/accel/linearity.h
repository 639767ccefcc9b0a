#pragma once
// Linearity of an accelerometer from a multi-point tilt test on a dividing head (handbook
// pp. 60-61). Derivation: docs/accelerometer/accelerometer-linearity.md.
//
// Points k: dial angle α_k (α = 0: mounting pads vertical, IA horizontal, zero g; α = 90°: IA
// up, +1 g) and the force-coil current I_k. The tilt model (p. 56, with eq 101's terms)
//   I(α) = B + S sin(α + γ) + S e(α)
// with e(α) the linearity error. From the four cardinal points (required):
//   B1 = (I_0 + I_180)/2            zero-g bias          B2 = (I_90 + I_270)/2   one-g bias
//   S  = (I_90 − I_270)/2           scale factor (A per local g; the handbook's "+" is a
//                                   transcription error: I_90 − I_270 = 2 S cos γ)
//   γ  = (I_0 − I_180)/(2S)         axis error, rad       BD = B1 − B2  bias discrepancy
// Form A (corrections for bias B1 and the axis-error component; the handbook's "γ sin α" is
// γ cos α, the cross-axis component of gravity):
//   δ_A(α) = (I_α − B1 − S sin α − S γ cos α)/S,   zero at 0°/180°, −BD at 90°/270°.
// Form B (best straight line through the zero and ±1 g points, I = a + b A, A = sin α,
// least squares over the four cardinal points: a = (B1 + B2)/2, b = S):
//   δ_B(α) = (I_α − a − S sin α)/S.
// Best straight line through all points (the general definition): I = a' + b' sin α.
// Handbook percent form: σ_% = 100 (|I_α| − |S sin α|)/S.
// Two-cycle (hang-off) error: the pendulum hangs off by θ = θ_h sin α (θ_h: hang-off at 1 g),
// so I ∝ sin(α + θ_h sin α) ≈ sin α + (θ_h/2) sin 2α. The harmonic least-squares fit
//   I = c0 + c1 sin α + d1 cos α + c2 sin 2α + d2 cos 2α [+ c3 sin 3α + d3 cos 3α]
// gives the two-cycle error E2 = c2/c1 (in g) and θ_h = 2 E2; with eq 101 for a tilt about
// HA (A_j = g cos α) E2 = M1 g/2, about PA N1 g/2. d2 = −S K2 g²/2, c3 = −S K3 g³/4.
// The "Linearity Theorem" of the handbook's appendix (p. 63) is the Laplace transform's
// L[a f + b g] = a F + b G, unrelated to the tilt test; nothing of it is used here.
//
// Uncertainties: every δ is a linear combination Σ w_j I_j / S of the currents, so
// σ_δ² = Σ w_j² σ_j² / S² (S's own uncertainty multiplies δ, second order; neglected).
// Correlated current errors (the dial's systematic angle modes, tilt_model_fit.h
// DialCurrentModes) are given as modes δI_m: every figure x is re-evaluated on I + δI_m and
// σ_x² += Σ_m (x(I + δI_m) − x(I))² (exact for the linear forms, first order for the ratios).
// Position-to-position scatter beyond the batch σ (slow bias wander) belongs in the points' σ
// (e.g. tilt_model_fit.h WithFitScatter).
// Internally accelerations are m/s² (δ·g_local); figures are in µg of standard g0.
#include <optional>
#include <string>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction::accel {

struct TiltPoint {
  double angle_rad = 0.0;      // dial angle α
  double current_A = 0.0;      // mean force-coil current
  double uncertainty_A = 0.0;  // 1σ of the mean; 0 for all points: noise-free data
  std::string label;
};

struct LinearityPoint {
  double angle_rad = 0.0;
  double current_A = 0.0;
  double percent_of_g = 0.0;        // handbook σ_% = 100 (|I| − |S sin α|)/S
  Estimate form_a;                  // δ_A, m/s²
  Estimate form_b;                  // δ_B, m/s²
  double best_line_residual = 0.0;  // I − a' − b' sin α, as acceleration, m/s²
  std::string label;
};

struct LinearityResult {
  double gravity_mps2 = 0.0;      // local g of the tilt test
  Estimate S;                     // scale factor, A per m/s² (= (I_90 − I_270)/(2 g_local))
  Estimate B1, B2;                // zero-g and one-g bias, m/s²
  Estimate bias_discrepancy;      // BD = B1 − B2, m/s²
  Estimate axis_error;            // γ, rad
  Estimate max_form_a;            // largest |δ_A| (signed value at that point), m/s²
  Estimate max_form_b;            // largest |δ_B|, m/s²
  double max_best_line = 0.0;     // largest |residual| from the best line through all points
  double max_form_a_angle = 0.0;  // rad, where max_form_a occurs
  double max_form_b_angle = 0.0;
  std::optional<Estimate> two_cycle;       // E2 (amplitude of sin 2α), m/s²; when fitted
  std::optional<Estimate> hang_off_at_1g;  // θ_h, rad (hang-off at one local g)
  std::optional<Estimate> K2;              // from the cos 2α harmonic, 1/(m/s²)
  std::optional<Estimate> K3;              // from the sin 3α harmonic, 1/(m/s²)²
  std::vector<LinearityPoint> points;      // in input order
  std::vector<std::string> quality_flags;

  // S in mA/g; B1, B2, BD, δ and E2 in µg; γ in arcsec; θ_h in arcsec; K2 µg/g², K3 µg/g³.
  Figures ToFigures() const;
  std::string Report() const;  // figures, per-point table, flags
};

// Throws InputError when a cardinal angle (0, 90, 180, 270 deg) is missing or an angle occurs
// twice (angles compared modulo 360°, to 1e-6 rad), ReductionError when S = 0,
// ParameterError when gravity_mps2 is not in (9, 10) or a mode has not one entry per point.
// current_modes_A: correlated current errors, A per point (above); empty: independent points.
LinearityResult ReduceLinearity(const std::vector<TiltPoint>& points, double gravity_mps2,
                                const std::vector<std::vector<double>>& current_modes_A = {});

struct TiltRecordOptions {
  std::string current_channel = "torquer_current";  // A
  std::string angle_channel = "head_angle_rad";     // from readout_head_angle_deg
  int batches = 10;  // batch means for each segment's current uncertainty (>= 2)
  // |I| at or above this is a saturated (capture lost) sample; 0 = no limit known.
  double current_limit_A = 0.0;
};

// One TiltPoint per segment: mean current (batch-means uncertainty) and the dial angle (the
// mean of the angle channel, which must be constant in the segment). InputError (naming the
// record's source and segment) for a missing channel, an angle changing within a segment, a
// duplicated angle, angles that all lie within 10° although the column declares degrees
// (radians written in a _deg column), or a sample at the current limit (capture lost).
std::vector<TiltPoint> TiltPointsFromRecord(const records::TestRecord& record,
                                            const TiltRecordOptions& options = {});

// Wraps an angle to [0, 2π).
double WrapAngle(double angle_rad);

}  // namespace gyrolab::reduction::accel
