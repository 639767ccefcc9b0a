#pragma once
// Allan variance of each inertial-sensor noise term as a function of the cluster time τ, for
// RATE data (a gyro's angular rate, an accelerometer's specific force), SI throughout.
//
// Sources: IEEE Std 952-1997 (interferometric fibre-optic gyros), Annex C, C.1 "Allan
// variance" and Table C.1; IEEE Std 647-2006 (laser gyros) Annex and IEEE Std 1293-1998
// (accelerometers), which use the same terms; N. El-Sheimy, H. Hou, X. Niu, "Analysis and
// modeling of inertial sensors using Allan variance", IEEE Trans. Instrum. Meas. 57 (2008)
// 140-149, Table 1.
//
// Symbols (u is the output unit of the instrument: rad/s for a gyro, m/s² for an
// accelerometer; the names below are the gyro names of IEEE 952):
//   τ   cluster (averaging) time, s
//   Q   quantization noise coefficient, u·s (rad; m/s). For an output quantized to an angle
//       (velocity) quantum q with uniform, independent rounding errors, Q = q/√12.
//   N   angle random walk (velocity random walk), u·√s (rad/√s; m/s/√s). The rate noise is
//       white with TWO-SIDED power spectral density N² (u²/Hz), i.e. E[ω(t)ω(t')] = N² δ(t−t')
//       — the continuous-time intensity a Kalman filter takes; its one-sided PSD is 2N².
//   B   bias instability, u (rad/s; m/s²): flicker (1/f) rate noise with two-sided PSD
//       B²/(2π f) for f ≤ f0 and 0 above the cut-off f0.
//   K   rate random walk (acceleration random walk), u/√s: two-sided PSD K²/(2π f)².
//   R   rate ramp, u/s: a deterministic ω = R·t.
//   σ_m, T_c  first-order Gauss-Markov (exponentially correlated) noise: stationary standard
//       deviation σ_m (u) and correlation time T_c (s); autocorrelation σ_m² e^{−|t|/T_c};
//       driven by white noise of intensity q_c² with q_c = σ_m √(2/T_c).
//   Ω0, f0  sinusoidal rate Ω0 sin(2π f0 t + φ), amplitude u, frequency Hz.
//
// Definition used for every closed form: σ²(τ) = ½ ⟨(ω̄_{k+1} − ω̄_k)²⟩ with ω̄ the mean
// rate over consecutive clusters of length τ, equivalently (IEEE 952 C.1, two-sided S)
//   σ²(τ) = 4 ∫₀^∞ S_ω(f) sin⁴(π f τ)/(π f τ)² df.
// Rate-ramp and sinusoid are deterministic; their σ² is the phase-averaged value of this
// definition.
#include <string_view>

#include "gyrolab/core/noise_spec.h"

namespace gyrolab::reduction::noise {

// The noise terms of the model σ²(τ) = Σ_j c_j g_j(τ), with the coefficient c_j = Q², N², B²,
// K², R², σ_m², Ω0² (NoiseTermBasis gives g_j).
enum class NoiseTerm {
  kQuantization,     // Q,  3Q²/τ²
  kAngleRandomWalk,  // N,  N²/τ
  kBiasInstability,  // B,  (2 ln 2/π) B²  (flat floor)
  kRateRandomWalk,   // K,  K²τ/3
  kRateRamp,         // R,  R²τ²/2
  kGaussMarkov,      // σ_m, T_c (non-linear in T_c)
  kSinusoid,         // Ω0, f0 (non-linear in f0)
};

// Every term, in enum order.
inline constexpr NoiseTerm kAllNoiseTerms[] = {
    NoiseTerm::kQuantization,   NoiseTerm::kAngleRandomWalk, NoiseTerm::kBiasInstability,
    NoiseTerm::kRateRandomWalk, NoiseTerm::kRateRamp,        NoiseTerm::kGaussMarkov,
    NoiseTerm::kSinusoid};

// Lower-case key of a term: "quantization", "angle_random_walk", "bias_instability",
// "rate_random_walk", "rate_ramp", "gauss_markov", "sinusoid".
std::string_view NoiseTermKey(NoiseTerm term);

// 2 ln 2 / π = 0.441271...: the flat-floor Allan variance of bias instability per B².
inline constexpr double kBiasInstabilityAvarFactor = 0.4412712003053032;
// √(2 ln 2 / π) = 0.664282...: the Allan-deviation floor of bias instability per B, the
// "0.664" of IEEE 952 C.1.3 (B = σ_min / 0.664).
inline constexpr double kBiasInstabilityAdevFactor = 0.6642824702679601;

// Quantization noise: σ²(τ) = 3 Q²/τ² (IEEE 952 C.1.1). Q in u·s, τ in s.
double QuantizationAvar(double Q, double tau_s);

// Angle (velocity) random walk: σ²(τ) = N²/τ (IEEE 952 C.1.2). N in u·√s.
double AngleRandomWalkAvar(double N, double tau_s);

// Bias instability, flat-floor form valid for τ ≫ 1/f0: σ² = (2 ln 2/π) B² (IEEE 952 C.1.3,
// El-Sheimy Table 1), i.e. σ = 0.664 B. B in u. This is the form the fit uses.
double BiasInstabilityAvar(double B);

// Bias instability, the exact Allan variance of the band-limited flicker PSD B²/(2πf),
// f ≤ f0 (IEEE 952 C.1.3):
//   σ²(τ) = (2B²/π) [ln 2 − sin³x/(2x²) (sin x + 4x cos x) + Ci(2x) − Ci(4x)],  x = π f0 τ,
// which equals (2B²/π) ∫₀^x sin⁴u/u³ du; it rises as π B² f0² τ² for x ≪ 1 and tends to
// (2 ln 2/π) B² for x → ∞ (within 1 % of the floor for x ≳ 8). Ci is CosineIntegral.
// For x ≤ 1 the power series of the integral is summed (the closed form cancels).
double FlickerAvar(double B, double cutoff_hz, double tau_s);

// Rate (acceleration) random walk: σ²(τ) = K² τ/3 (IEEE 952 C.1.4). K in u/√s.
double RateRandomWalkAvar(double K, double tau_s);

// Rate ramp: σ²(τ) = R² τ²/2 (IEEE 952 C.1.5). R in u/s.
double RateRampAvar(double R, double tau_s);

// First-order Gauss-Markov noise, the exact Allan variance of the exponentially correlated
// process (IEEE 952 C.1.6 with q_c = σ_m √(2/T_c); El-Sheimy Table 1):
//   σ²(τ) = (q_c T_c)²/τ · [1 − T_c/(2τ) (3 − 4 e^{−τ/T_c} + e^{−2τ/T_c})]
//         = 2 σ_m² T_c/τ · [1 − T_c/(2τ) (3 − 4 e^{−τ/T_c} + e^{−2τ/T_c})].
// Limits: q_c² τ/3 (a rate random walk K = q_c) for τ ≪ T_c; (q_c T_c)²/τ (a white noise with
// N = q_c T_c = σ_m √(2 T_c)) for τ ≫ T_c. The bracket is summed as its Taylor series
// Σ_{n≥3} (−1)^{n+1} (2^n − 4) a^{n−1} / (2 n!), a = τ/T_c, for a ≤ 1 (the closed form
// cancels there). σ_m in u, T_c and τ in s.
double GaussMarkovAvar(double sigma, double correlation_time_s, double tau_s);

// The exact Allan variance of the Gauss-Markov approximation of bias instability that the
// noise generator draws (ApproximateFlicker, core/noise_spec.h):
//   σ²(τ) = Σ_i GaussMarkovAvar(σ_i, T_i, τ) + N_tail²/τ.
double FlickerApproximationAvar(const FlickerApproximation& flicker, double tau_s);

// Sinusoidal rate Ω0 sin(2π f0 t + φ), averaged over the phase φ (IEEE 952 C.1.7):
//   σ²(τ) = Ω0² [sin²(π f0 τ) / (π f0 τ)]².
// Zero at τ = k/f0; the largest value, 0.52506 Ω0², is at π f0 τ = 1.16556 (tan x = 2x),
// τ ≈ 0.371/f0.
double SinusoidAvar(double amplitude, double frequency_hz, double tau_s);

// Basis g(τ) of `term` so that the term's σ²(τ) = c · g(τ) with c its squared coefficient
// (Q², N², B², K², R², σ_m², Ω0²): 3/τ², 1/τ, 2 ln 2/π, τ/3, τ²/2,
// GaussMarkovAvar(1, shape, τ), SinusoidAvar(1, shape, τ). `shape` is T_c (s) for the
// Gauss-Markov term and f0 (Hz) for the sinusoid, ignored otherwise.
double NoiseTermBasis(NoiseTerm term, double tau_s, double shape = 0.0);

// Cosine integral Ci(x) = γ + ln x + ∫₀^x (cos t − 1)/t dt = −∫_x^∞ cos t / t dt, x > 0
// (Abramowitz & Stegun 5.2.2, 5.2.16). Power series for x ≤ 2, Lentz's continued fraction of
// E1(ix) (Ci(x) = −Re E1(ix)) above (Press et al., Numerical Recipes §6.9); ~1e-15 absolute.
double CosineIntegral(double x);

}  // namespace gyrolab::reduction::noise
