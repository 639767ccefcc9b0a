#pragma once
// The one discretisation of first-order Gauss-Markov noise, used by the GaussMarkov block
// (noise_blocks.h), the rung-1 gyro sampler (instruments/gyro/model_equation_sampler.h) and the
// rate-noise generator (rate_noise.h).
//
// Process (σ stationary standard deviation, T_c correlation time, s):
//   dx = −x/T_c dt + q_c dW,  q_c = σ √(2/T_c),  E[x(t) x(t')] = σ² e^{−|t−t'|/T_c}.
// Sampled every Δt it is exactly the AR(1) sequence (the discrete form of the shaping filter,
// A. Gelb (ed.), "Applied Optimal Estimation" (1974), ch. 3 and 4):
//   x_{k+1} = φ x_k + u_k,  φ = e^{−Δt/T_c},  var u = σ² (1 − φ²).
// A rate output that is the interval MEAN of x over [t_k, t_k + Δt) (an integrating
// instrument's Δθ/Δt) needs the joint Gaussian of (u_k, v_k), with a = Δt/T_c:
//   ω̄_k = x_k (1 − φ)/a + v_k,
//   var v = 2σ² h(a)/a²,  cov(u, v) = σ² (1 − φ)²/a,
//   h(a) = a − 2(1 − e^{−a}) + (1 − e^{−2a})/2 = ∫₀^a (1 − e^{−v})² dv.
// The two functions give the same φ; the state drive √var u is computed as σ √(1 − φ²) by
// DiscretiseGaussMarkov and as √(σ² (1 − e^{−2a})) with expm1 by
// DiscretiseGaussMarkovWithMean (equal in exact arithmetic, different in the last bits; each
// keeps the form its callers' outputs were made with).
namespace gyrolab::blocks {

// x_{k+1} = phi·x_k + drive_sigma·w_k, w_k ~ N(0, 1); start x_0 = σ w (stationary).
struct GaussMarkovStep {
  double phi = 0.0;          // e^{−Δt/T_c}
  double drive_sigma = 0.0;  // σ √(1 − φ²), same unit as σ
};
// Throws ParameterError unless σ ≥ 0, T_c > 0 and Δt > 0, all finite.
GaussMarkovStep DiscretiseGaussMarkov(double sigma, double correlation_time_s, double dt_s);

// x_{k+1} = phi·x_k + l11·w_k and ω̄_k = mean_gain·x_k + l21·w_k + l22·w'_k (w, w' independent
// N(0, 1)): [l11 0; l21 l22] is the Cholesky factor of the covariance of (u_k, v_k) above.
struct GaussMarkovMeanStep {
  double phi = 0.0;        // e^{−a}
  double mean_gain = 0.0;  // (1 − φ)/a = E[ω̄_k | x_k]/x_k
  double l11 = 0.0;        // √var u
  double l21 = 0.0;        // cov(u, v)/l11 (0 when l11 = 0)
  double l22 = 0.0;        // √(var v − l21²)
};
// Throws ParameterError unless T_c > 0 and finite (σ and Δt are checked by the caller).
GaussMarkovMeanStep DiscretiseGaussMarkovWithMean(double sigma, double correlation_time_s,
                                                  double dt_s);

}  // namespace gyrolab::blocks
