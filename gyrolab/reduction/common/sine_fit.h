#pragma once
// Sine-wave fits of sampled records (IEEE Std 1057 §4.1): the three-parameter fit at a known
// angular frequency ω,
//   x(t) ≈ a cos ωt + b sin ωt + d,
// linear least squares; and the four-parameter fit that also refines ω (Gauss-Newton on
// (a, b, d, ω), started from a grid search of the three-parameter residual around a
// zero-crossing estimate). The phasor of the fitted sinusoid is X = a − j b, so that
// x(t) − d = Re(X e^{jωt}); |X| is the amplitude.
#include <complex>
#include <span>

namespace gyrolab::reduction {

struct SineFit {
  double omega = 0.0;           // rad/s
  std::complex<double> phasor;  // a − j b
  double offset = 0.0;          // d
  double residual_rms = 0.0;    // √(Σr²/(N − p)), p the number of fitted parameters
  double phasor_sigma = 0.0;    // standard uncertainty of Re X and of Im X (each)
  double omega_sigma = 0.0;     // four-parameter fit only, rad/s
};

// Times in seconds (any origin; the fit is referred to t = 0 of these times), N ≥ 4.
// Throws ReductionError when the system is singular (ω t spans less than a few samples).
SineFit FitSineKnownFrequency(std::span<const double> t, std::span<const double> x, double omega);
// Throws ReductionError when no oscillation is found (fewer than two zero crossings of the
// mean-removed record) or the iteration does not converge.
SineFit FitSine(std::span<const double> t, std::span<const double> x);

}  // namespace gyrolab::reduction
