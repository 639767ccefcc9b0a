#pragma once
// Generators of the inertial noise terms with known coefficients (core/noise_spec.h), for a
// RATE output sampled every Δt: sample k is the mean rate over [k Δt, (k + 1) Δt) (an
// integrating instrument's Δθ/Δt), so that the Allan variance of the record at τ = m Δt equals
// the model of reduction/series/noise/noise_model.h exactly (in expectation) for every m ≥ 1,
// not only for m ≫ 1. Used by `gyrolab simulate-noise` and the noise-fit tests. SI in the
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
//                       discretised exactly together with its interval mean (gauss_markov.h).
//   bias instability (B) a sum of Gauss-Markov processes spaced two octaves apart in T_c
//                       (ApproximateFlicker): T_i = T_min·4^i up to T_max, each with
//                       σ_i² = B² ln 4/π, plus a white rate N_tail² = 2σ_i² T_min/3 that
//                       stands for the components T_min/4, T_min/16, … left out (each is white,
//                       2σ_i²T/τ, for τ ≫ T). The PSD Σ 2σ_i²T_i/(1 + (2πfT_i)²) approximates
//                       the flicker B²/(2πf) between ~1/(2πT_max) and ~1/(2πT_min), and the
//                       Allan variance is the flat floor (2 ln 2/π) B² within ±0.4 % for
//                       8 T_min ≤ τ ≤ T_max/64, with a ripple of ±0.07 % in the middle of the
//                       band (reduction FlickerApproximationAvar gives it exactly; the test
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

#include "gyrolab/core/noise_spec.h"
#include "gyrolab/core/random.h"

namespace gyrolab::blocks {

// Each Add* adds its term's samples ω̄_k (see the methods above) to rate[k], k = 0 … n − 1,
// sampled every dt_s, drawing from `random`. Coefficients as in NoiseSpec.
void AddWhiteRate(double N, double dt_s, RandomStream& random, std::span<double> rate);
void AddRateRandomWalk(double K, double dt_s, RandomStream& random, std::span<double> rate);
// Exact discretisation of the state x and its interval mean (DiscretiseGaussMarkovWithMean,
// gauss_markov.h), x_0 ~ N(0, σ²).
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

}  // namespace gyrolab::blocks
