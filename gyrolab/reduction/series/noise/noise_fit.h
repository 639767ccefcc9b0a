#pragma once
// Joint fit of the inertial noise terms of noise_model.h to an Allan-variance curve, and the
// classic slope read-off of IEEE Std 952-1997 Annex C for comparison.
//
// Model (variance domain, rate data, SI in the output unit u, see noise_model.h):
//   σ²(τ) = Σ_j c_j g_j(τ; s_j),   c_j = Q², N², B², K², R², σ_m², Ω0² ≥ 0,
// linear in the squared coefficients c_j; the shapes s_j (T_c of the Gauss-Markov term, f0 of
// the sinusoid) enter non-linearly.
//
// Estimator. Each Allan-variance estimate y_i = σ̂²(τ_i) is modelled as σ²(τ_i) χ²_ν/ν with ν_i
// its equivalent degrees of freedom (NIST SP 1065 §5.3.2), so var(y_i) = 2 σ⁴(τ_i)/ν_i. The c_j
// are found by weighted non-negative least squares, min Σ w_i (y_i − Σ c_j g_ij)², c ≥ 0
// (Lawson & Hanson 1974, "Solving Least Squares Problems", ch. 23, algorithm NNLS, implemented
// here on Eigen with column scaling), iterated (IRLS): the first pass weights w_i = ν_i/(2y_i²)
// from the data, the next ones w_i = ν_i/(2μ_i²) from the model μ_i of the previous pass.
// Weighting by the noisy estimate gives low points too much weight and biases every coefficient
// downwards (by ~4/ν of the points that dominate it; NoiseFit.ModelWeightsRemoveTheDownward…
// measures 2 % for 1024 samples); the model weights remove that. The fixed point of the
// iteration is the maximum-likelihood estimate of the scaled-χ² (gamma) model with identity link
// (Fisher scoring; McCullagh & Nelder 1989, "Generalized Linear Models", §2.5 and ch. 8),
// which contracts linearly by ~10 per pass: 4-6 passes to NoiseFitOptions::irls_tolerance.
// Shapes: the profile deviance D(s) = Σ ν_i [y_i/μ_i − 1 − ln(y_i/μ_i)] of the linear solve is
// minimised over ln T_c (ln f0) by a grid scan (NoiseFitOptions::search_points_per_decade) and a
// golden-section refinement around the best grid point; with both non-linear terms the scan
// is two-dimensional and the refinement alternates between them.
//
// Uncertainty: the τ points of one record are strongly correlated (the octave estimates share
// the data; the correlation of neighbouring octaves is ~0.5 for white and ~0.9 for random-walk
// rate noise), so the inverse Fisher information H⁻¹ = (Jᵀ W J)⁻¹ of independent points,
// J_ij = ∂μ_i/∂p_j (numerical for the shapes), W = diag(ν_i/(2μ_i²)), understates the
// uncertainty by a factor ~1.4 (N) to ~2 (K). When the record geometry (n, τ0) is known the
// covariance of (c_kept, ln s) is therefore the sandwich H⁻¹ Jᵀ W Σ W J H⁻¹ of the weighted
// estimator, with Σ the model-based covariance of the Allan-variance estimates
// (AvarEstimateCovariance, evaluated at the fitted model). Coefficient uncertainties are
// propagated to √c by u(√c) = u(c)/(2√c) (first order, GUM 5.1.2) and to the shapes by
// u(s) = s·u(ln s). The round-trip tests check the pulls (NoiseRoundTrip tests).
//
// Goodness of fit: χ² = Σ w_i (y_i − μ_i)² with the final weights, dof = points − parameters
// (diagonal: with correlated points its spread is wider than √(2 dof)), and the generalized
// χ²_G = rᵀ Σ⁻¹ r with the estimate covariance, which is the one the quality flag tests.
//
// Model selection (NoiseFitOptions::selection). The fit is IEEE Std 952-1997 Annex C's
// least-squares fit of the Allan variance (C.2); the selection is not from the standard:
//   kLikelihoodRatio (default): backward elimination by the likelihood-ratio cost of a
//     removal. Terms whose c_j is 0 at the bound are dropped; then every kept term j is
//     scored by Δχ²_j = min_{c≥0} χ²_G(without j) − min_{c≥0} χ²_G(all kept), both
//     generalized least squares (y − Gc)ᵀ Σ⁻¹ (y − Gc) with the Σ (AvarEstimateCovariance; the
//     diagonal 2μ²/ν without the record geometry) and the shapes of the current fit, so the
//     models are nested and Δχ² ≥ 0. The cheapest term is dropped and the rest refitted while
//     its Δχ² < NoiseFitOptions::likelihood_ratio_threshold (4: the 2σ rule of one parameter;
//     a term with a searched shape removes two parameters and needs the χ²₂ quantile of the
//     same tail, 6.18). Reason: the lowest Wald z = c/u(c) asks how well c is determined with
//     every other term present; where K, B and R overlap at long τ each has a large u(c) and
//     the elimination sometimes dropped the real term K first and kept a substitute (N + K
//     simulated, N/K crossover 1000 s, 2^18 samples at 10 Hz, 100 seeds: K kept 46, ramp or
//     bias instability kept instead 38). Δχ² asks how much worse the data is described
//     without the term, which the substitute's share does not hide as much (same seeds: K 63,
//     substitutes 26; at a 500 s crossover both rules keep K in 90/100; NoiseSelection test).
//     A term not in the data sits at the bound half the time, so it passes Δχ² > 4 in ~2.3 %
//     of records (½χ²₀ + ½χ²₁; Self & Liang 1987, JASA 82 605).
//   kSignificance: backward elimination by the Wald z. Terms whose c_j is 0 at the bound are
//     dropped; then, while the least significant kept term has z_j = c_j/u(c_j) < 2
//     (NoiseFitOptions::significance), it is dropped and the rest refitted. A term is kept only
//     when its squared coefficient is more than 2σ above zero (one-sided: a term that is not
//     in the data is kept in ~2.3 % of records).
//   kBic: backward elimination on BIC = χ²_G + p ln(points), p the number of fitted
//     parameters, while some removal lowers it. χ²_G = rᵀ Σ⁻¹ r is the generalized χ² of the
//     residuals with the estimate covariance Σ of the larger model (AvarEstimateCovariance);
//     without the record geometry it falls back to the deviance D of independent points,
//     which overstates the evidence of correlated points and keeps too many terms. BIC keeps a
//     term when z² ≳ ln(points), z ≳ 1.7 for 17 octaves: milder than the 2σ rule.
//   kNone: every requested term is kept (c_j may be 0).
// Dropped terms stay in the result with significant = false, their estimate and uncertainty
// from the last fit that included them, and upper_limit = √(c + 2u(c)).
//
// Default ν (when the caller has none): the overlapping-ADEV formulas of NIST SP 1065 Table 5
// (Howe, Allan & Barnes 1981) per power-law type, mixed by the model's own share of each term
// at τ_i (DefaultEdf). Pass ν from allan/ confidence code when the noise is better known.
//
// Not modelled: correlation between τ points in the weights (only in the uncertainty); flicker
// cut-off (the B term is the flat floor (2 ln 2/π)B², valid for τ ≫ 1/f0); more than one
// Gauss-Markov or sinusoid term; dead time.
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/figure.h"
#include "gyrolab/reduction/series/noise/noise_model.h"

namespace gyrolab::reduction::noise {

// An Allan-variance curve of a rate record: the input of the fit.
struct AllanVarianceCurve {
  std::vector<double> tau_s;  // cluster times, s, strictly increasing, > 0
  std::vector<double> avar;   // σ̂²(τ), u², finite and > 0
  // Equivalent degrees of freedom per τ (> 0), or empty to use DefaultEdf, which needs
  // sample_count and sample_period_s.
  std::vector<double> edf;
  std::size_t sample_count = 0;  // n, rate samples in the record
  double sample_period_s = 0.0;  // τ0 = Δt, s; also used for the discrete-σ figures
};

// Power-law noise types of NIST SP 1065 (rate data = fractional frequency: white PM is white
// angle noise, i.e. quantization; white FM is angle random walk; flicker FM is bias
// instability; random-walk FM is rate random walk).
enum class PowerLawNoise { kWhitePm, kWhiteFm, kFlickerFm, kRandomWalkFm };

// Equivalent degrees of freedom of the overlapping Allan variance at τ = m τ0 of a record of
// n rate samples (N = n + 1 phase points), NIST SP 1065 Table 5 (Howe, Allan, Barnes 1981):
//   white PM      (N + 1)(N − 2m) / (2(N − m))
//   white FM      [3(N − 1)/(2m) − 2(N − 2)/N] · 4m²/(4m² + 5)
//   flicker FM    2(N − 2)²/(2.3N − 4.9) for m = 1;  5N²/(4m(N + 3m)) for m ≥ 2
//   random-walk FM (N − 2)/m · ((N − 1)² − 3m(N − 1) + 4m²)/(N − 3)²
// clamped to ≥ 1. Throws ParameterError unless 1 ≤ m and 2m < N.
double OverlappingAvarEdf(PowerLawNoise noise, std::size_t n_rate_samples, double m);

// The default ν of a model at τ (m = τ/τ0 rounded): 1/ν = Σ_j f_j/ν_j with f_j = c_j g_j/μ the
// share of term j in the model variance and ν_j its OverlappingAvarEdf: Q → white PM; N → white FM;
// B → flicker FM; K → random-walk FM; Gauss-Markov → 1/ν interpolated linearly in the local
// log-log slope μ' of its σ² between white FM (μ' = −1), flicker FM (0) and random-walk FM (+1);
// the deterministic ramp and sinusoid → white PM (they add little estimator variance).
// (Exact when all terms share one type; an approximation for mixtures.)
struct ModelTerm {
  NoiseTerm term = NoiseTerm::kAngleRandomWalk;
  double c = 0.0;      // squared coefficient, SI
  double shape = 0.0;  // T_c (s) or f0 (Hz) for the non-linear terms, else unused
};
double DefaultEdf(std::span<const ModelTerm> model, std::size_t n_rate_samples,
                  double sample_period_s, double tau_s);

// σ²(τ) = Σ c_j g_j(τ; shape_j) of a model.
double ModelAvar(std::span<const ModelTerm> model, double tau_s);

// Covariance of the overlapping Allan-variance estimates σ̂²(τ_i), τ_i = m_i τ0 (m_i = τ_i/τ0
// rounded), of a record of n rate samples whose noise is `model`, from Gaussian fourth moments
// (Isserlis: Cov(x², y²) = 2 E[xy]² + 4 E[x]E[y] E[xy] for jointly Gaussian x, y):
//   σ̂²_i = S_i/(2τ_i² M_i),  S_i = Σ_{a<M_i} d_i(a)²,  d_i(a) = θ_a − 2θ_{a+m_i} + θ_{a+2m_i},
//   M_i = n + 1 − 2m_i,  θ the cumulative angle at the n + 1 sample edges,
//   Cov(S_i, S_j) = Σ_ℓ N_ij(ℓ) [2 r_ij(ℓ)² + 4 μ_i μ_j r_ij(ℓ)],
//   r_ij(ℓ) = Σ_{p,q=0..2} α_p α_q G((ℓ + q m_j − p m_i) τ0),  α = (1, −2, 1),
// with N_ij(ℓ) the number of index pairs (a, a + ℓ), μ_i = R τ_i² the ramp's mean second
// difference, and G the generalized covariance of θ (θ is an intrinsic random function of
// order 1 — second differences annihilate linear trends; Matheron 1973; Greenhall 2004 eq 7):
//   Q: Q² δ(h);  N: −N²|h|/2;  B: (B²/2π) h² ln|h|;  K: K²|h|³/12;
//   Gauss-Markov: −σ²T_c²(|h|/T_c − 1 + e^{−|h|/T_c}).
// The quantization error is taken as uniform (independent rounding errors, see
// blocks/noise/rate_noise.h), so its fourth cumulant κ4 = −(6/5) Q⁴ adds κ4 Σ_k A_i(k) A_j(k) with
// A_i(k) = Σ_p α_p² [0 ≤ k − p m_i < M_i]. Its diagonal is var(σ̂²_i) = 2σ⁴/ν_i, the exact ν of the
// mixture. Exact for Q, N, K, the Gauss-Markov term and the ramp: lag sums of up to 4096 lags are
// summed directly, longer ones by 8-point Gauss-Legendre between their kinks (relative error ~1/(12
// m²)); B uses the ideal infinite-band flicker summed to 16(m_i + m_j) lags beyond the compact
// support (tail ~2e-4). A sinusoid Ω0 sin(2π f0 t + φ) enters like the ramp, as a mean second
// difference −D_i cos(ω(a + m_i)τ0 + φ), D_i = 4Ω0 sin²(ωτ_i/2)/ω, whose product with the noise
// adds Σ_ℓ N_ij(ℓ) 4 (D_i D_j/2) cos(ω(ℓτ0 + τ_j − τ_i)) r_ij(ℓ) (averaged over the phase; the
// record long against 1/f0; left out of lag windows wider than ~2·10³ periods, where it averages
// out). Throws ParameterError unless τ0 > 0 and every 1 ≤ m_i < (n + 1)/2.
Eigen::MatrixXd AvarEstimateCovariance(std::span<const ModelTerm> model,
                                       std::span<const double> tau_s, std::size_t n_rate_samples,
                                       double sample_period_s);

enum class SelectionRule { kNone, kSignificance, kBic, kLikelihoodRatio };

struct NoiseFitOptions {
  // Terms to fit (each at most once, any order). Default: the five IEEE 952 power-law terms.
  std::vector<NoiseTerm> terms = {NoiseTerm::kQuantization, NoiseTerm::kAngleRandomWalk,
                                  NoiseTerm::kBiasInstability, NoiseTerm::kRateRandomWalk,
                                  NoiseTerm::kRateRamp};
  SelectionRule selection = SelectionRule::kLikelihoodRatio;
  double significance = 2.0;  // z = c/u(c) a kept term must reach (kSignificance)
  // Δχ²_G the removal of a one-parameter term must cost for it to be kept (kLikelihoodRatio;
  // > 0): 4 is the 2σ rule; ln(points) (2.8 for 16 octaves) would be the BIC's milder one.
  double likelihood_ratio_threshold = 4.0;
  int max_irls_iterations = 10;  // IRLS passes (>= 1); stops earlier when converged
  // Converged when max_i |Δμ_i|/μ_i is below this: 1e-5 is ≤ 2 % of the smallest relative
  // standard error of a σ̂² point (5e-4 at m = 1 for n = 1e7); the iteration contracts by ~10
  // per pass, so 4-6 passes.
  double irls_tolerance = 1e-5;
  // Gauss-Markov correlation time: fixed when > 0, else searched in [min, max]
  // (0: τ_first/2 … 2 τ_last, where its hump σ² peak at τ ≈ 1.89 T_c lies in the data).
  double markov_correlation_time_s = 0.0;
  double markov_search_min_s = 0.0;
  double markov_search_max_s = 0.0;
  // Sinusoid frequency: fixed when > 0, else searched in [min, max]
  // (0: 0.25/τ_last … 0.5/τ_first; the σ² hump is at τ ≈ 0.371/f0).
  double sinusoid_frequency_hz = 0.0;
  double sinusoid_search_min_hz = 0.0;
  double sinusoid_search_max_hz = 0.0;
  int search_points_per_decade = 40;  // grid of the shape scan (>= 4)
  // Uncertainties from the sandwich covariance with the model-based correlation of the τ
  // points (AvarEstimateCovariance); needs sample_count and sample_period_s. When false or
  // unavailable the points are treated as independent.
  bool correlated_points = true;

  // Throws ParameterError for an empty or repeated term list, significance ≤ 0,
  // likelihood_ratio_threshold ≤ 0,
  // max_irls_iterations < 1, irls_tolerance ≤ 0, negative shapes or ranges, a range with
  // max ≤ min, or search_points_per_decade < 4.
  void Validate() const;
};

// One reported coefficient in SI (see noise_model.h for the units).
struct NoiseCoefficient {
  // "quantization", "angle_random_walk", "bias_instability", "rate_random_walk", "rate_ramp",
  // "markov_sigma", "markov_correlation_time", "sinusoid_amplitude", "sinusoid_frequency"
  // (the IEEE 952 gyro names; for accelerometer data read velocity for angle and acceleration
  // for rate — ToFigures(false) uses the accelerometer names).
  std::string name;
  double value = std::numeric_limits<double>::quiet_NaN();        // SI
  double uncertainty = std::numeric_limits<double>::quiet_NaN();  // standard, SI; NaN if none
  bool significant = false;  // kept by the model selection (fit) / slope found (read-off)
  double upper_limit = std::numeric_limits<double>::quiet_NaN();  // √(c + 2u(c)), SI
  NoiseTerm term = NoiseTerm::kAngleRandomWalk;
};

struct NoiseFitResult {
  // One entry per parameter of the requested terms, in NoiseTerm order (the Gauss-Markov term
  // gives markov_sigma and markov_correlation_time, the sinusoid its amplitude and frequency).
  std::vector<NoiseCoefficient> coefficients;
  std::vector<ModelTerm> model;    // the kept terms with their c and shape
  std::vector<NoiseTerm> dropped;  // terms removed by the model selection
  // Covariance of the fitted parameters, SI: c_j of `model` in order (u⁴ …), then T_c (s) and
  // f0 (Hz) when searched; `parameter_names` names its rows ("c_angle_random_walk", …).
  Eigen::MatrixXd covariance;
  std::vector<std::string> parameter_names;
  std::vector<double> tau_s, avar, model_avar, edf;  // the data, the model at τ_i and ν_i
  double chi2 = 0.0;  // Σ w_i (y_i − μ_i)², the weights of the fit (independent points)
  int dof = 0;        // points − fitted parameters
  double chi2_per_dof = std::numeric_limits<double>::quiet_NaN();
  // rᵀ Σ⁻¹ r with the model-based estimate covariance Σ (correlated points; ~dof for a model
  // that describes the data); NaN without the record geometry.
  double generalized_chi2 = std::numeric_limits<double>::quiet_NaN();
  double generalized_chi2_per_dof = std::numeric_limits<double>::quiet_NaN();
  double deviance = 0.0;                // Σ ν_i [y_i/μ_i − 1 − ln(y_i/μ_i)]
  double bic = 0.0;                     // χ²_G (or the deviance) + p ln(points), see kBic
  int irls_iterations = 0;              // passes of the last linear solve
  bool correlated_uncertainty = false;  // the covariance includes the τ-point correlation
  double sample_period_s = 0.0;
  std::vector<std::string> quality_flags;

  // The coefficient called `name`; throws ParameterError when it is not in the result.
  const NoiseCoefficient& at(std::string_view name) const;
  // σ²(τ) of the fitted model, τ in s.
  double Avar(double tau) const { return ModelAvar(model, tau); }
  // Engineering units (see CoefficientFigures).
  Figures ToFigures(bool gyro) const;
  // Figures, χ²/dof, dropped terms and quality flags as text.
  std::string Report(bool gyro) const;
};

// Fits the model σ²(τ) = Σ c_j g_j(τ) to `curve` (method above).
// Throws InputError when the curve is malformed (sizes differ, τ not increasing and > 0,
// σ̂² not finite and > 0, ν ≤ 0, τ not a multiple ≥ 1 of τ0 for the default ν) or has no more
// points than the requested terms have parameters; ParameterError for bad options.
NoiseFitResult FitNoiseModel(const AllanVarianceCurve& curve, const NoiseFitOptions& options = {});

// The classic read-off (IEEE 952 C.1, El-Sheimy 2008 §III): on the Allan deviation σ(τ), the
// region where the local log-log slope (between neighbouring points) is within ±0.25 of
// −1, −1/2, +1/2, +1 (the longest run of such segments) gets a line of that slope through the
// mean of its points' ln σ − slope·ln τ, read at
//   Q = σ_line(√3 s)  (slope −1:   σ = √3 Q/τ)
//   N = σ_line(1 s)   (slope −1/2: σ = N/√τ)
//   K = σ_line(3 s)   (slope +1/2: σ = K √(τ/3))
//   R = σ_line(√2 s)  (slope +1:   σ = R τ/√2)
// and B = min σ / 0.664 at an interior minimum. Cruder than the fit: it ignores the other
// terms where they overlap (each read-off is biased upwards by their share), and B from the
// minimum is biased up by the N and K contributions there. Coefficients not seen have value
// NaN and significant = false; uncertainty is NaN for all.
struct SlopeReadOff {
  std::vector<NoiseCoefficient> coefficients;  // Q, N, B, K, R in that order
  std::vector<double> tau_from_s, tau_to_s;    // τ range used for each (NaN when not seen)
  double sample_period_s = 0.0;
  std::vector<std::string> quality_flags;
  const NoiseCoefficient& at(std::string_view name) const;
  Figures ToFigures(bool gyro) const;
};
// Throws InputError for a malformed curve (as FitNoiseModel; ν is not used).
SlopeReadOff ReadOffSlopes(const AllanVarianceCurve& curve);

// Figures in engineering units (gyrolab/core/units.h) of the significant coefficients, plus,
// for each requested but insignificant one, "<name>_upper_limit" (2σ upper limit, no
// uncertainty). Gyro (gyro = true):
//   quantization arcsec, angle_random_walk deg/sqrt(h), bias_instability deg/h,
//   rate_random_walk deg/h/sqrt(h), rate_ramp deg/h/h, markov_sigma deg/h,
//   markov_correlation_time s, sinusoid_amplitude deg/h, sinusoid_frequency Hz, and for
//   filters: angle_random_walk_density rad/s/sqrt(Hz) (= N, the √ of the two-sided white-rate
//   PSD), rate_random_walk_density rad/s^2/sqrt(Hz) (= K), angle_random_walk_discrete_sigma
//   rad/s (N/√Δt, σ of one rate sample), rate_random_walk_discrete_sigma rad/s (K√Δt, σ of
//   one bias step) — the discrete ones only when sample_period_s > 0.
// Accelerometer: quantization m/s, velocity_random_walk m/s/sqrt(h), bias_instability ug,
//   acceleration_random_walk m/s/sqrt(h)/h, acceleration_ramp ug/s, markov_sigma ug,
//   sinusoid_amplitude ug, velocity_random_walk_density m/s^2/sqrt(Hz),
//   acceleration_random_walk_density m/s^3/sqrt(Hz), velocity_random_walk_discrete_sigma
//   m/s^2, acceleration_random_walk_discrete_sigma m/s^2.
Figures CoefficientFigures(std::span<const NoiseCoefficient> coefficients, bool gyro,
                           double sample_period_s);

}  // namespace gyrolab::reduction::noise
