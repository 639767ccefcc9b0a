#pragma once
// Four-point (cardinal-point) tilt test of a force-balance pendulous accelerometer on a
// dividing head (Kearfott 1967, pp. 56-58): bias from the zero-g positions (B1) and from the
// one-g positions (B2), axis error γ, scale factor S, bias discrepancy BD = B1 − B2 and the
// zero uncertainty V. Derivation from eq 101: docs/accelerometer/accelerometer-tilt-test.md.
//
// Convention (the handbook's fig 64): the dividing-head axis is horizontal and along the
// hinge axis HA (or the pendulous axis PA); the dial angle α is the tilt of IA from the
// horizontal, positive turning IA up:
//     α = 0°   IA horizontal (zero g),  α = 90°  IA Up (+1 g),
//     α = 180° IA horizontal (zero g),  α = 270° IA Down (−1 g).
// The force-coil current in each position is, to a high degree of approximation,
//     I(α) = B + S sin(α + γ)                                    (handbook p. 56)
// so that
//     I0 = B + S sin γ,  I180 = B − S sin γ,  I90 = B + S cos γ,  I270 = B − S cos γ
// and, exactly for this model,
//     S  = ½ √((I0 − I180)² + (I90 − I270)²)       scale factor (current per local g)
//     γ  = atan2(I0 − I180, I90 − I270)            axis error
//     B1 = (I0 + I180)/(2S),  B2 = (I90 + I270)/(2S)   biases, in local g
//     BD = B1 − B2,           V = I0/S (rad)         zero uncertainty (p. 57: V = I_r/S)
// With the eq-101 model I = S0 (K0 + (1+ΔK1) A_i + K2 A_i² + K3 A_i³ + M0 A_j + M1 A_i A_j)
// (A in local g, A_j along the rotation plane's second axis) this gives B1 = S0 K0 / S,
// γ ≈ M0, S ≈ S0 (1 + ΔK1 + K3), B2 = S0 (K0 + K2)/S and BD = −S0 K2 / S: the bias discrepancy
// is the even (demagnetizing) term of the force coil.
//
// Uncertainty: each position's mean current by batch means (MeanCurrentOfSegment); the four
// positions are independent, the figures' covariance is J·diag(u²)·Jᵀ with J the Jacobian of
// the formulas above (figures from shared currents are correlated: B1 and BD share I0, I180).
// A drift slower than one position's recording is not seen by the batch means (flagged
// through the lag-1 check of MeanCurrentOfSegment only when within a position).
//
// SI inside: biases in m/s² (local g × the ratio), the scale factor in A/(m/s²), angles in rad.
// Engineering units at the edge: g and µg are standard g (units::g0).
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/figure.h"
#include "gyrolab/core/units.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"
#include "gyrolab/reduction/common/segment_means.h"

namespace gyrolab::reduction {

// How a dividing-head record is read; shared by the tilt and the hinge-axis reductions.
struct DialRecordOptions {
  std::string current_channel = "torquer_current";  // force-coil current, A
  std::string angle_channel = "head_angle_rad";     // dial reading (readout_head_angle_deg), rad
  int batches = 10;                                 // batch means per position (>= 2)
  // A segment's dial angle must be within this of its nominal angle, and constant within it.
  double angle_tolerance_rad = 8.726646259971648e-4;  // 0.05°
  // |I| at or above this is a saturated (capture lost) sample; 0 = no limit known.
  double current_limit_A = 0.0;

  // Throws ParameterError naming the field.
  void Validate() const;
};

// One dial position: its nominal angle and the mean current there.
struct DialPosition {
  double nominal_angle_rad = 0.0;  // 0, π/2, π or 3π/2
  double dial_angle_rad = 0.0;     // mean dial reading of the segment, in [0, 2π)
  PositionMean current;            // mean force-coil current and its uncertainty
};

// The segments of `record` at the dial angles `nominal_rad` (each in [0, 2π)), in that
// order. Throws InputError (naming record.source, the segment and how to fix it) when the
// record lacks a channel, a segment's angle is not within tolerance of one of the nominal
// angles (e.g. radians in a degree column) or varies within the segment, an angle appears
// twice or is missing, or a segment is saturated; `test` names the test in the messages.
std::vector<DialPosition> DialPositions(const records::TestRecord& record,
                                        const std::vector<double>& nominal_rad,
                                        const DialRecordOptions& options, const std::string& test,
                                        std::vector<std::string>& quality_flags);

struct FourPointTiltResult {
  double gravity_mps2 = 0.0;  // local g of the record's site (the test's 1 g)
  Estimate scale_factor;      // S, A/(m/s²)
  Estimate bias_zero_g;       // B1, m/s²
  Estimate bias_one_g;        // B2, m/s²
  Estimate bias_discrepancy;  // BD = B1 − B2, m/s²
  Estimate axis_error;        // γ, rad
  Estimate zero_uncertainty;  // V = I0/S, rad
  // Covariance of (S, B1, B2, BD, γ, V), SI.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  std::vector<DialPosition> positions;  // 0°, 90°, 180°, 270°
  std::vector<std::string> quality_flags;

  // S in mA/g; B1, B2, BD in g, parts in 10^4 (of 1 g) and µg; γ in mrad and arcsec; V in
  // mrad and arcsec. Names: S, B1, B1_ppt4, B1_ug, B2..., BD..., gamma_mrad, gamma_arcsec,
  // V_mrad, V_arcsec.
  Figures ToFigures() const;
  std::string Report() const;
};

// Reduces the four-point tilt test from `record` (segments at dial angles 0, 90, 180, 270°;
// other angles are an error). Throws InputError for bad records (DialPositions),
// ReductionError when S = 0, ParameterError for bad options.
FourPointTiltResult ReduceFourPointTilt(const records::TestRecord& record,
                                        const DialRecordOptions& options = {});

// The formulas above applied to four mean currents (A) in the order I0, I90, I180, I270 and
// local g; uncertainties from `u_A` (same order). For tests and for other reductions.
FourPointTiltResult FourPointFromCurrents(const Eigen::Vector4d& I_A, const Eigen::Vector4d& u_A,
                                          double gravity_mps2);

}  // namespace gyrolab::reduction
