#pragma once
// Hinge axis error β of a pendulous accelerometer (Kearfott 1967, p. 59, fig 66): IA held
// horizontal along the dividing-head axis (the zero-g field) and the case rotated about IA.
//
// Convention: at dial angle 0° the hinge axis HA points up, at 180° down; the optional
// positions 90° and 270° put the pendulous axis PA up and down (up in case axes
// (IA, PA, HA) = (0, sin α, cos α)). The force-coil current is
//     I'(α) = B + S (sin β cos α + sin γ sin α)
// so that (handbook p. 59, I'1 − I'2 = 2 S sin β)
//     β = asin((I'0 − I'180)/(2S)),   B = (I'0 + I'180)/2 / S
// and, with 90°/270°, γ = asin((I'90 − I'270)/(2S)), a check of the tilt test's axis error.
// S is the scale factor from the four-point test (an input here, with its uncertainty).
// In eq-101 terms β ≈ N0 (cross coupling to A_k) and γ ≈ M0.
//
// Uncertainty: u²(β) = (u²(I'0) + u²(I'180))/(2S)² + β² u²(S)/S² (first order; positions
// independent, batch means within each).
#include <optional>
#include <string>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/accel/four_point_tilt.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction {

struct HingeAxisOptions {
  DialRecordOptions record;
  Estimate scale_factor;  // S, A/(m/s²) (uncertainty may be 0)

  // Throws ParameterError when S is not > 0 or record options are bad.
  void Validate() const;
};

struct HingeAxisResult {
  double gravity_mps2 = 0.0;
  Estimate scale_factor;                // as given, A/(m/s²)
  Estimate hinge_axis_error;            // β, rad
  Estimate bias;                        // B from the two hinge positions, m/s²
  std::optional<Estimate> axis_error;   // γ from 90°/270° when recorded, rad
  std::vector<DialPosition> positions;  // 0°, 180° (, 90°, 270°)
  std::vector<std::string> quality_flags;

  // beta_mrad, beta_arcsec, B_hinge (g), B_hinge_ug, and gamma_mrad/gamma_arcsec when present.
  Figures ToFigures() const;
  std::string Report() const;
};

// Reduces the hinge-axis rotation from `record`: segments at dial angles 0° and 180°, or at
// 0°, 90°, 180°, 270°. Throws InputError for bad records (see DialPositions), ParameterError
// for bad options.
HingeAxisResult ReduceHingeAxis(const records::TestRecord& record, const HingeAxisOptions& options);

}  // namespace gyrolab::reduction
