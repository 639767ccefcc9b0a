#pragma once
// Sled-test reduction (handbook p. 54-55 and eq 101): the telemetered velocity of an integrating
// accelerometer riding the sled (IA along the track) against the velocity measuring system's
// station passage times separates the error coefficients K0, ΔK1, K2, K3 by least squares.
// Derivation: docs/accelerometer/accelerometer-sled-test.md.
//
// Model. Along IA the accelerometer integrates a_ind = f + δa(f), δa(f) = K0 + ΔK1·f + K2·f² +
// K3·f³ (eq 101's ΔV rate), f = a_track·cos θ + g·sin θ for IA pitched θ above the track. The
// sled is at rest at the first telemetry sample t₀. Between telemetry samples the specific
// force is taken constant: f_k solves f_k + δa(f_k) = (V_k − V_k−1)/(t_k − t_k−1) (Newton).
// With G_n(t) = ∫ f^n dt, Q_n(t) = ∫ G_n dt and P(t) = ∫ (V_tel − V₀) dt from t₀ (all exact
// for piecewise-constant f), the track position at station time t_i is
//   s_i = x₀ + [P(t_i) − Σ_n K_n Q_n(t_i) − g·sin θ·(t_i − t₀)²/2] / cos θ
// linear in β = (x₀, K0, ΔK1, K2, K3): weighted least squares with weights
// 1/(σ_s² + v_i²σ_t²) (survey and timing errors; unit weights when both are zero), covariance
// σ̂²(AᵀWA)⁻¹ with σ̂² = Σ w r²/(n − 5).
// Counted telemetry (velocity_quantum q > 0, V_tel = pulse count × q): each reading's error e_k
// is bounded by about one quantum and does not accumulate in velocity (the loop stores the
// remainder); taken white with σ_q² = q²/12. P(t_i) then carries Σ_j c_j e_j with
// c_j = (h_j + h_{j+1})/2 for the readings before t_i and c₀ = h₁/2 − (t_i − t₀) for V₀, so
// the station errors are correlated: C_ij = D_ij + σ_q²·[S(min(k_i, k_j)) + c₀ᵢ·c₀ⱼ],
// S(k) = Σ_{j<k} c_j², D the white survey/timing variances (cos²θ·(σ_s² + v²σ_t²)), k_i the
// telemetry interval holding t_i (end terms inside it, O(h²σ_q²), neglected). The fit is then
// generalised least squares whitened by the Cholesky factor of C, covariance
// max(1, σ̂²)(AᵀC⁻¹A)⁻¹ (the stated quantisation is a floor: it is largely absorbed by the
// fitted terms and does not show in σ̂²). Conservative: readings along a smooth velocity ramp
// are a sawtooth whose sum averages out, less than the white random walk (tests: the normalised
// errors' mean square ≈ 0.2, σ ≈ 2× the scatter).
// f_k depends on K: the fit is repeated with the f_k of
// the latest K until K changes by less than 1e-13 of its scale (a fixed point that is the
// injected K exactly when the data are noise free).
//
// Figure of merit (ballistic missile): the velocity error of a boost at constant specific
// force A to the burnout velocity v_bo of a minimum-energy trajectory of the given range,
//   ΔV = δa(A)·v_bo/A,   miss = (∂R/∂v)·ΔV,
// ∂R/∂v from the spherical-earth free-flight range equation (BallisticSensitivity).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/figure.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction {

struct SledRecord {
  std::vector<double> telemetry_time_s;    // strictly increasing
  std::vector<double> telemetry_velocity;  // V_tel, m/s (integrated accelerometer output)
  std::vector<double> station_position_m;  // strictly increasing
  std::vector<double> station_time_s;      // strictly increasing, within the telemetry
};

struct SledReductionOptions {
  double ia_pitch = 0.0;            // θ, rad
  double gravity = units::g0.si();  // local g, m/s² (standard g by default)
  double timing_error_s = 0.0;      // σ_t of a station time (weights)
  double survey_error_m = 0.0;      // σ_s of a station position (weights)
  double velocity_quantum = 0.0;    // q of counted telemetry, m/s (0: not quantised)
  double boost_acceleration = (3 * units::g0).si();  // A, m/s²
  double range_m = 5000 * 1852.0;                    // R of the figure of merit
  int max_iterations = 30;
  void Validate() const;  // ParameterError naming the option
};

// Minimum-energy ballistic trajectory of free-flight range R over a spherical earth (mean
// radius r, GM μ), burnout and impact at r: range angle Ψ = R/r, ν = v²r/μ =
// 2 sin(Ψ/2)/(1 + sin(Ψ/2)), flight-path angle γ = (π − Ψ)/4, and from
// tan(Ψ/2) = ν sin γ cos γ / (1 − ν cos²γ):
//   ∂Ψ/∂ν = 2 sin γ cos γ cos²(Ψ/2) / (1 − ν cos²γ)²,   ∂R/∂v = r·∂Ψ/∂ν·2ν/v.
struct BallisticSensitivity {
  double burnout_velocity = 0.0;    // v_bo, m/s
  double flight_path_angle = 0.0;   // γ, rad
  double range_per_velocity = 0.0;  // ∂R/∂v, m per m/s (= s)
};
BallisticSensitivity MinimumEnergySensitivity(double range_m);

struct SledReduction {
  Estimate bias;                                           // K0, m/s²
  Estimate scale_error;                                    // ΔK1
  Estimate k2;                                             // s²/m
  Estimate k3;                                             // s⁴/m²
  Estimate start_position;                                 // x₀, m
  Eigen::Matrix4d k_covariance = Eigen::Matrix4d::Zero();  // of (K0, ΔK1, K2, K3), SI
  double residual_rms_m = 0.0;
  int stations = 0;
  int iterations = 0;
  double peak_acceleration = 0.0;  // max f, m/s²
  double min_acceleration = 0.0;   // min f, m/s²
  BallisticSensitivity ballistic;
  Estimate boost_velocity_error;    // ΔV, m/s
  Estimate miss_distance;           // m
  std::vector<double> residuals_m;  // per station
  std::vector<std::string> quality_flags;

  // K0 µg, dK1 ppm, K2 µg/g², K3 µg/g³, x0 m, residual_rms mm, boost_velocity_error ft/s,
  // miss_distance nmi, miss_per_velocity nmi/(ft/s).
  Figures ToFigures() const;
  std::string Report() const;
};

// Cross-axis terms of eq 101 on the sled. With the case rolled φ about IA (PA' = cos φ·PA +
// sin φ·HA), f_PA' = sin φ·F and f_HA' = cos φ·F, F = f·tan θ − g/cos θ (f = f_IA), so
//   M0 f_PA' + M1 f_PA' f + N0 f_HA' + N1 f_HA' f = (c0 + c1 f)·F,
//   c0 = M0 sin φ + N0 cos φ,  c1 = M1 sin φ + N1 cos φ,
// a polynomial in f the K's absorb exactly:
//   K0' = K0 − c0·g/cos θ,  ΔK1' = ΔK1 + c0·tan θ − c1·g/cos θ,  K2' = K2 + c1·tan θ,  K3' = K3.
// (docs/accelerometer/accelerometer-sled-test.md, "Cross-axis terms").
struct SledCrossAxisTerms {
  double m0 = 0.0, m1 = 0.0;  // along PA: dimensionless, s²/m
  double n0 = 0.0, n1 = 0.0;  // along HA: dimensionless, s²/m
};
// (K0', ΔK1', K2', K3') a sled run recovers from an instrument with K = (K0, ΔK1, K2, K3), SI.
Eigen::Vector4d SledApparentCoefficients(const Eigen::Vector4d& k, const SledCrossAxisTerms& cross,
                                         double ia_pitch, double case_roll, double gravity);

// Throws InputError for too few samples or stations, times or positions out of order (index
// and value named), stations outside the telemetry, non-finite values; ReductionError when the
// run does not separate the coefficients (no acceleration of both signs, rank deficiency).
SledReduction ReduceSledTest(const SledRecord& record, const SledReductionOptions& options = {});

}  // namespace gyrolab::reduction
