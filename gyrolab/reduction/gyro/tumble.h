#pragma once
// Tumble test reduction (IEEE Std 517 practice): the captured gyro turns about its output axis
// OA on a table whose axis is polar or equatorial (east-west); its rate output y = K·J
// (capture current J through the nominal torquer scale factor K) versus the table angle θ is
// fitted by harmonic least squares
//
//   y(θ) = a0 + Σ_{k=1..N} (a_k cos kθ + b_k sin kθ)
//
// and mapped to the drift coefficients (derivation: docs/gyro/tumble-test.md). With G = g cos λ
// (polar) or g (equatorial) the gravity in the plane IA-SA, and the earth-rate terms
// (E_c, E_s) = (0, 0) polar, (ω_e sin λ, −ω_e cos λ) equatorial:
//   a0 = R                                   fixed drift
//   a1 = E_c − MU_SA·G/g,  b1 = E_s + MU_IA·G/g    mass unbalance along SA and IA
//   b2 = S_IS·G²/2,        a2 = (S_II − S_SS)·G²/2  anisoelastic combinations
//   a_k, b_k (k ≥ 3) = 0                     flagged as unmodelled effects when significant
// In the equatorial configuration the first harmonic holds the whole earth rate: its component
// along the earth-rate phase (sin λ, −cos λ) is ρ·ω_e with ρ = K/K_true, the check of the
// torquer scale factor, K_check = K·ω_e/P. (Polar: OA is parallel to the earth's axis, IA never
// sees earth rate, so the constant term holds R alone and there is no scale-factor check.)
//
// Records: one segment per revolution (continuous rotation, CW or CCW) or one segment per step
// (equal steps over whole revolutions), positions numbered 1, 2, ... in order; readouts
// `current_channel` (A) and `angle_channel` (table encoder angle, rad, wrapped or not).
// Continuous rotation: each revolution is fitted on its own; with an integrating readout (each
// current sample the mean over the interval since the previous sample) the regressors are the
// interval means cos kθ̄·sinc(kΔθ/2); the mean over each direction of rotation is formed, and
// CW and CCW are averaged so that the capture loop's lag (a phase shift of opposite sign) and
// table-rate leakage through mounting misalignment cancel.
// Steps: the mean current of each step, fitted per revolution of n equal steps (N ≤ (n−1)/2).
//
// Uncertainty: per revolution, the covariance σ²_eff (XᵀX)⁻¹ with the long-run residual
// variance σ²_eff = Σ m_k b_k² / (B − p) from the means b_k of B batches of the residuals
// (p = 2N + 1 coefficients): honest for noise correlated over less than a batch. Steps: each step's
// batch-means uncertainty, propagated through the fit. Revolutions are independent; the combination
// propagates the covariances.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction {

enum class TumbleConfiguration { kPolar, kEquatorial };

// "tumble-polar" / "tumble-equatorial": the record's procedure name.
std::string TumbleProcedureName(TumbleConfiguration configuration);
// The configuration a procedure name states, nullopt when it is neither.
std::optional<TumbleConfiguration> TumbleConfigurationOf(const std::string& procedure);

struct TumbleOptions {
  std::optional<TumbleConfiguration> configuration;  // default: from record.procedure
  double scale_factor = 0.0;  // nominal torquer scale factor K, rad/s per A (> 0)
  std::string current_channel = "torquer_current";
  std::string angle_channel = "table_angle_rad";
  int harmonics = 4;                // highest harmonic N fitted, 2-12
  bool integrating_readout = true;  // current samples are means over the sample interval
  int batches = 20;                 // batch-means batches per revolution or step
  // Mass-unbalance drift coefficients U_i = MU_IA/g, U_s = −MU_SA/g (rad/s per m/s²) as
  // reduced through the same nominal K (a polar run): removed from the equatorial earth-rate
  // harmonic before the scale-factor check.
  std::optional<Eigen::Vector2d> known_mass_unbalance;
  Eigen::Vector2d known_mass_unbalance_sigma = Eigen::Vector2d::Zero();  // their 1σ, same units
  void Validate() const;                                                 // throws ParameterError
};

struct TumbleHarmonic {
  int order = 0;
  Estimate cos_term, sin_term;  // a_k, b_k, rad/s
  bool significant = false;     // k ≥ 3 only: χ²₂ of (a_k, b_k) above 11.8 (3σ)
};

struct TumbleResult {
  TumbleConfiguration configuration = TumbleConfiguration::kPolar;
  bool stepped = false;
  int revolutions_positive = 0;  // CCW about +OA (increasing angle)
  int revolutions_negative = 0;  // CW
  int steps_per_revolution = 0;  // 0 for continuous rotation
  double local_gravity = 0.0;    // g at the site, m/s²

  Estimate mean;                          // a0, rad/s
  std::vector<TumbleHarmonic> harmonics;  // k = 1..N
  Estimate fixed_drift;                   // R, rad/s
  Estimate mass_unbalance_ia;             // MU_IA, rad/s at 1 g
  Estimate mass_unbalance_sa;             // MU_SA, rad/s at 1 g
  Estimate anisoelastic_is;               // S_IS (eq 46 S), rad/s per (m/s²)²
  Estimate anisoelastic_ii_minus_ss;      // S_II − S_SS, rad/s per (m/s²)²
  Estimate scale_factor_check;            // K_check, rad/s per A (equatorial; NaN polar)
  Estimate lag_time;                      // loop lag (CW/CCW phase), s; NaN: one way/σφ > 0.1
  std::vector<std::string> quality_flags;

  // R, MU_IA, MU_SA, S_IS, S_II_SS (°/h, °/h/g, °/h/g²), K_check (°/h/mA, equatorial),
  // lag_time (ms, both directions), then a0, a_k, b_k (°/h).
  Figures ToFigures() const;
  std::string Report() const;
};

// Throws InputError for records a tumble reduction cannot use (message names the source,
// the segment and the fix): missing channels, no segments, a missing position (revolution or
// step), a segment not covering a whole revolution, a reversal inside a revolution, steps
// mixed with revolutions, unequal steps or steps not making whole revolutions.
TumbleResult ReduceTumbleTest(const records::TestRecord& record, const TumbleOptions& options);

}  // namespace gyrolab::reduction
