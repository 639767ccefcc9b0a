#pragma once
// The eq 101 fit (model_fit.h) over the positions of a multi-point tilt on a dividing head,
// with an honest covariance (docs/accelerometer/accelerometer-linearity.md, "Uncertainty of the
// fit").
//
// Positions: dial angle α_k, tilt about HA f_c = g (sin α, cos α, 0) (terms K0..K3, M0, M1) or
// about PA f_c = g (sin α, 0, cos α) (K0..K3, N0, N1).
//
// Covariance C = C_I · max(1, χ²/ν) + Σ_m δp_m δp_mᵀ:
//   C_I     the weighted fit's covariance from the position currents' σ (batch means);
//   χ²/ν    the Birge ratio squared: scatter beyond the current σ (chiefly a bias wander
//           slower than a batch, which shifts whole positions) widens every σ;
//   δp_m    the dial's stated angle errors, systematic over a run (lab/dividing_head.h:
//           α_true = α + e0 + e1 sin(α + ψ), ψ unknown): three modes δα_k = σ_e0,
//           (σ_e1/√2) sin α_k, (σ_e1/√2) cos α_k (e1 sin(α + ψ) = e1 cos ψ sin α + e1 sin ψ cos α,
//           each part of variance e1²/2 over ψ); δp_m = the refit's change for currents
//           I_k + (dI/dα)_k δα_k, dI/dα from the fitted model. An offset e0 moves M0 (N0) by
//           e0 itself; a dial error that repeats in every test cannot average down.
// Not included: angle errors that vary from position to position (add them to σ_e1 or the
// currents' σ), uncertainty of g.
#include <string>
#include <vector>

#include "gyrolab/reduction/accel/linearity.h"
#include "gyrolab/reduction/accel/model_fit.h"

namespace gyrolab::reduction::accel {

struct TiltFitOptions {
  bool tilt_about_pa = false;                // dividing-head axis along PA (else HA)
  double dial_offset_sigma_rad = 0.0;        // σ_e0, stated dial accuracy (constant part), rad
  double dial_eccentricity_sigma_rad = 0.0;  // σ_e1 (once-per-revolution part), rad
  // Throws ParameterError for a negative or non-finite σ, or one above 1° (not a dial error).
  void Validate() const;
};

// Throws what FitModelEquation throws. Adds a quality flag when χ²/ν > 1 scaled the covariance.
ModelFitResult FitTiltModelEquation(const std::vector<TiltPoint>& points, double gravity_mps2,
                                    const TiltFitOptions& options);

// The dial's three systematic modes above as current changes at the positions,
// δI_k = (dI/dα)_k δα_k, dI/dα from `fit` (the eq 101 fit of the same points); a mode whose
// σ is 0 is omitted. Any reduction of the currents propagates them by re-evaluation:
// σ_x² += Σ_m (x(I + δI_m) − x(I))².
std::vector<std::vector<double>> DialCurrentModes(const std::vector<TiltPoint>& points,
                                                  double gravity_mps2,
                                                  const TiltFitOptions& options,
                                                  const ModelFitResult& fit);

// The points with the position-to-position scatter the fit sees as an extra per-position
// variance: σ_k² → σ_k² + σ_k² (χ²/ν − 1) when χ²/ν > 1 (the Birge ratio of the covariance
// above, applied to each position); unchanged otherwise or without residual freedom.
// A bias wander of a stated first-order Gauss-Markov model (σ_b, τ) as correlated current
// modes at the positions' mid-times t_k: C_jk = σ_I² exp(−|t_j − t_k|/τ), σ_I = σ_b S (A).
// The position mean is taken as the process at its mid-time (the mean over a dwell T has
// variance σ_I² (1 − T/(3τ) + …): exact to T/τ). Modes √λ_i v_i of C = Σ λ_i v_i v_iᵀ
// (λ_i above 1e-12 of the largest). It sees what the batch σ and the fit's scatter cannot:
// the wander's common part over the run (B1, B2, K0) and its slow trend.
std::vector<std::vector<double>> MarkovCurrentModes(const std::vector<double>& mid_times_s,
                                                    double sigma_A, double tau_s);

std::vector<TiltPoint> WithFitScatter(const std::vector<TiltPoint>& points,
                                      const ModelFitResult& fit);

}  // namespace gyrolab::reduction::accel
