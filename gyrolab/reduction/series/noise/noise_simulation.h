#pragma once
// Generators of the inertial noise terms of noise_model.h with known coefficients, for a RATE
// output sampled every Δt: sample k is the mean rate over [k Δt, (k + 1) Δt) (an integrating
// instrument's Δθ/Δt), so that the Allan variance of the record at τ = m Δt equals the model
// of noise_model.h exactly (in expectation) for every m ≥ 1, not only for m ≫ 1. SI in the
// instrument's output unit u (rad/s or m/s²). Reproducible: every term draws from its own
// RandomStream(seed, "noise/<term>") (gyrolab/core/random.h), so adding or removing a term does
// not change the others' samples.
//
// Methods (w, w' independent N(0, 1) per sample):
//   white rate (N)      ω̄_k = N/√Δt · w_k.
//   rate random walk (K) ω(t) = K W(t), W a Wiener process from ω(0) = 0, sampled exactly:
//                       ω̄_k = ω(t_k) + K√Δt (w/2 + w'/(2√3)), ω(t_{k+1}) = ω(t_k) + K√Δt w
//                       (the joint Gaussian of the increment and of its interval mean).
//   Gauss-Markov (σ_m, T_c) dx = −x/T_c dt + q_c dW, q_c = σ_m√(2/T_c), started stationary and
//                       discretised exactly together with its interval mean (AddGaussMarkov).
//   bias instability (B) a sum of Gauss-Markov processes spaced two octaves apart in T_c
//                       (ApproximateFlicker): T_i = T_min·4^i up to T_max, each with
//                       σ_i² = B² ln 4/π, plus a white rate N_tail² = 2σ_i² T_min/3 that
//                       stands for the components T_min/4, T_min/16, … left out (each is white,
//                       2σ_i²T/τ, for τ ≫ T). The PSD Σ 2σ_i²T_i/(1 + (2πfT_i)²) approximates
//                       the flicker B²/(2πf) between ~1/(2πT_max) and ~1/(2πT_min), and the
//                       Allan variance is the flat floor (2 ln 2/π) B² within ±0.4 % for
//                       8 T_min ≤ τ ≤ T_max/64, with a ripple of ±0.07 % in the middle of the
//                       band (FlickerApproximationAvar gives it exactly; the test
//                       NoiseSimulation.FlickerApproximationFloorIsTheBiasInstability pins band
//                       and ripple). The tail term moves the short-τ error from −T_min/τ to
//                       +O((T_min/τ)²). Cost: two normal draws per component and sample (~14
//                       components, ~0.7 s per 1e6 samples). Not Kasdin's 1/f filter: that
//                       needs an FFT convolution of the whole record and has no closed-form
//                       Allan variance at small m to test against.
//   rate ramp (R)       ω̄_k = R (k + ½) Δt (the interval mean of R t).
//   sinusoid (Ω0, f0, φ) ω̄_k = Ω0 · sin(π f0 Δt)/(π f0 Δt) · sin(2π f0 (k + ½) Δt + φ).
//   quantization (Q)    the cumulative angle θ_k = Σ_{i<k} ω̄_i Δt of all other terms (θ_0 = 0)
//                       is rounded to multiples of the quantum q = √12·Q and differenced:
//                       ω̄_k ← (θ̂_{k+1} − θ̂_k)/Δt. With subtractive dither (default) a uniform
//                       d_k ∈ [−q/2, q/2) is added before rounding and removed after,
//                       θ̂_k = q·round((θ_k + d_k)/q) − d_k, which makes the rounding errors
//                       exactly independent and uniform (L. Schuchman, IEEE Trans. Commun.
//                       Technol. 12 (1964) 162; a ring-laser gyro's dither stripping), so
//                       that σ²(τ) gains exactly 3Q²/τ². Without dither the law holds only
//                       when the other terms move θ by ≳ q per sample.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "gyrolab/core/random.h"

namespace gyrolab::reduction::noise {

struct GaussMarkovSpec {
  double sigma = 0.0;               // σ_m, stationary standard deviation, u
  double correlation_time_s = 0.0;  // T_c, s (> 0)
};

struct SinusoidSpec {
  double amplitude = 0.0;     // Ω0, u
  double frequency_hz = 0.0;  // f0, Hz (> 0)
  double phase_rad = 0.0;     // φ, rad
};

// The noise of one rate channel, coefficients in SI of the output unit u (see noise_model.h).
struct NoiseSpec {
  double quantization = 0.0;        // Q, u·s; angle (velocity) quantum q = √12·Q
  bool quantization_dither = true;  // subtractive uniform dither before rounding (see above)
  double angle_random_walk = 0.0;   // N, u·√s
  double bias_instability = 0.0;    // B, u
  double rate_random_walk = 0.0;    // K, u/√s
  double rate_ramp = 0.0;           // R, u/s
  std::vector<GaussMarkovSpec> gauss_markov;
  std::vector<SinusoidSpec> sinusoids;
  // Band of the bias-instability approximation (correlation times of the first and last
  // Gauss-Markov component). 0 selects the defaults T_min = Δt/16 and T_max = 4 n Δt, which
  // keep the Allan variance on the floor within ±0.4 % from τ = Δt to a sixteenth of the
  // record length (+0.05 % at τ = Δt).
  double flicker_min_correlation_time_s = 0.0;
  double flicker_max_correlation_time_s = 0.0;

  // Throws ParameterError naming the field when a coefficient is negative or not finite, a
  // Gauss-Markov correlation time or a sinusoid frequency is not > 0, or the flicker band is
  // negative or has max ≤ min.
  void Validate() const;
};

// The bias-instability approximation above: components T_i = T_min·4^i for
// i = 0 … ⌈log4(T_max/T_min)⌉, σ_i = B √(ln 4/π), and the tail white noise. The σ_i follow from
// matching the sum to the flicker PSD: Σ_i 2σ²T_i/(1 + (2πfT_i)²) ≈ (1/ln 4) ∫ 2σ²/(1 + (2πfT)²)
// dT = σ²/(2 f ln 4) = B²/(2πf). Throws ParameterError unless 0 < T_min < T_max and B ≥ 0.
struct FlickerApproximation {
  std::vector<GaussMarkovSpec> components;
  double tail_angle_random_walk = 0.0;  // N_tail, u·√s
};
FlickerApproximation ApproximateFlicker(double B, double min_correlation_time_s,
                                        double max_correlation_time_s);

// The exact Allan variance of the approximation:
//   Σ_i GaussMarkovAvar(σ_i, T_i, τ) + N_tail²/τ.
double FlickerApproximationAvar(const FlickerApproximation& flicker, double tau_s);

// Each Add* adds its term's samples ω̄_k (see the methods above) to rate[k], k = 0 … n − 1,
// sampled every dt_s, drawing from `random`. Coefficients as in NoiseSpec.
void AddWhiteRate(double N, double dt_s, RandomStream& random, std::span<double> rate);
void AddRateRandomWalk(double K, double dt_s, RandomStream& random, std::span<double> rate);
// Exact discretisation of the state x and its interval mean I: with a = Δt/T_c, φ = e^{−a},
//   x_{k+1} = φ x_k + u_k,  ω̄_k = x_k (1 − φ)/a + v_k,
//   var u = σ²(1 − φ²),  var v = 2σ² h(a)/a²,  cov(u, v) = σ²(1 − φ)²/a,
//   h(a) = a − 2(1 − e^{−a}) + (1 − e^{−2a})/2  (series Σ_{n≥3} (−1)^n (2 − 2^{n−1}) aⁿ/n! for
//   a ≤ 1), x_0 ~ N(0, σ²).
void AddGaussMarkov(const GaussMarkovSpec& spec, double dt_s, RandomStream& random,
                    std::span<double> rate);
void AddFlicker(const FlickerApproximation& flicker, double dt_s, RandomStream& random,
                std::span<double> rate);
void AddRateRamp(double R, double dt_s, std::span<double> rate);
void AddSinusoid(const SinusoidSpec& spec, double dt_s, std::span<double> rate);
// Replaces rate[k] by the differenced quantized cumulative angle (see the method above).
void QuantizeAngle(double Q, bool dither, double dt_s, RandomStream& random,
                   std::span<double> rate);

// n samples of the sum of every term of `spec` at period dt_s, seeded by `seed`: the terms
// are added in NoiseSpec order and quantization is applied last to the sum.
// Throws ParameterError for an invalid spec, n = 0 or dt_s not finite and > 0.
std::vector<double> SimulateRateNoise(const NoiseSpec& spec, std::size_t n, double dt_s,
                                      std::uint64_t seed);

}  // namespace gyrolab::reduction::noise
