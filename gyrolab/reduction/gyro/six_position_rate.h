#pragma once
// Six-position rate test reduction: torquer scale factor, restraints and mass unbalances of a
// captured single-degree-of-freedom rate-integrating gyro from its capture currents in the
// handbook's six positions. Derivation and conventions: docs/gyro/six-position-rate.md.
//
// Source: Kearfott, "Gyros, Platforms, Accelerometers" (1967), "Six-position rate test",
// eq 47-55; drift model eq 46 (ω = R + U_s a_i + U_i a_s + S a_i a_s).
//
// Conventions (NED; IA, OA, SA right-handed with SA = IA × OA; positions in six_position.h):
//   K·J = ω_e·ia + drift, J the capture current (A, positive when it measures positive rate
//   about +IA), K the torquer scale factor (rad/s per A). At rest the specific force is g·Up.
//   MU_IA = U_i·g (drift at 1 local g, positive when +IA is heavy),
//   MU_SA = −U_s·g (positive when +SA is heavy). Then in positions 1-6:
//     K J1 = −MU_IA + R_SAV                   (47)   K J2 = +MU_IA + R_SAV                   (48)
//     K J3 = −MU_SA + R_IAV + ω_e sin λ       (49)   K J4 = +MU_SA + R_IAV − ω_e sin λ       (50)
//     K J5 = +R_OAV + ω_e cos λ               (51)   K J6 = +R_OAV − ω_e cos λ               (52)
//   solved as
//     K = 2 ω_e cos λ / (J5 − J6),  R_OAV = K (J5 + J6)/2                               (53)
//     MU_IA = K (J2 − J1)/2,        MU_SA = K (J4 − J3)/2 + ω_e sin λ                   (54)
//     R_SAV = K (J1 + J2)/2,        R_IAV = K (J3 + J4)/2                               (55)
//   with ω_e = 7.292115e-5 rad/s and λ the geodetic latitude of record.site.
//
// Uncertainty: each position's mean current has a standard uncertainty from the batch-means
// method (MeanCurrentOfSegment); the six are independent, and the coefficients' covariance is
// G·diag(u_J²)·Gᵀ with G the Jacobian of eq 53-55 (first-order propagation).
//
// Not modelled: the S (anisoelastic) term, which is zero in all six positions (each has IA or SA
// horizontal); misalignment of the stand and of the gyro axes; a stand azimuth offset
// (site.azimuth_rad is not applied: segment orientations are taken as true NED).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"
#include "gyrolab/reduction/common/segment_means.h"

namespace gyrolab::reduction {

struct SixPositionRateOptions {
  // Readout channel holding the capture current, amperes.
  std::string current_channel = "torquer_current";
  // Number of contiguous batches per position for the batch-means uncertainty (>= 2). With
  // fewer than 2·batches samples a position falls back to σ/√n and is flagged.
  int batches = 10;

  // Throws ParameterError when current_channel is empty or batches < 2.
  void Validate() const;
};

struct SixPositionRateResult {
  Estimate K;      // torquer scale factor, rad/s per A (eq 53)
  Estimate R_OAV;  // restraint with OA vertical (positions 5, 6), rad/s (eq 53)
  Estimate MU_IA;  // mass unbalance along IA, drift at 1 local g, rad/s (eq 54)
  Estimate MU_SA;  // mass unbalance along SA, drift at 1 local g, rad/s (eq 54)
  Estimate R_SAV;  // restraint with SA vertical (positions 1, 2), rad/s (eq 55)
  Estimate R_IAV;  // restraint with IA vertical (positions 3, 4), rad/s (eq 55)
  // Covariance of (K, R_OAV, MU_IA, MU_SA, R_SAV, R_IAV), SI, by first-order propagation.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  std::vector<PositionMean> positions;     // positions 1-6 in order
  std::vector<std::string> quality_flags;  // weak or unusual aspects of the data

  // K in deg/h/mA, the others in deg/h, named "K", "R_OAV", "MU_IA", "MU_SA", "R_SAV", "R_IAV".
  Figures ToFigures() const;
  // Aligned table of the figures (value, 1σ, unit), the position means (mA) and the flags.
  std::string Report() const;
};

// Reduces a six-position rate test (eq 53-55 from eq 47-52, above) from `record`: segments
// with positions 1-6 and the handbook orientations, currents in options.current_channel (A),
// latitude from record.site. Segments with other position numbers are ignored (flagged).
// Throws InputError when the record does not validate or lacks the channel; ReductionError
// (message says what and how to fix) when a position is missing or appears twice, a segment's
// orientation is not its position's, a segment has no samples, J5 and J6 are equal or differ by
// no more than 1e-12 of their size (K undetermined), or |cos λ| < 1e-6 (at a pole the horizontal
// earth rate vanishes and K is undetermined); ParameterError for bad options.
SixPositionRateResult ReduceSixPositionRateTest(const records::TestRecord& record,
                                                const SixPositionRateOptions& options = {});

}  // namespace gyrolab::reduction
