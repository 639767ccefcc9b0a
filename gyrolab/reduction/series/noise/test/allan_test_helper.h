#pragma once
// Test helper for the noise tests: a small overlapping Allan variance on an octave grid, written
// here (not taken from reduction/allan/) so that the noise tests stand on their own.
//
//   θ_0 = 0, θ_j = Σ_{i<j} ω_i Δt  (j = 0 … n, the angle at the sample edges)
//   σ²(τ = mΔt) = Σ_{k=0}^{n−2m} (θ_{k+2m} − 2θ_{k+m} + θ_k)² / (2 τ² (n + 1 − 2m))
// (NIST SP 1065 eq 11 with N = n + 1 phase points), for m = 1, 2, 4, … ≤ n/max_divisor.
// θ is accumulated in long double so that ramps and random walks over 1e6 samples keep the
// second differences to ~1e-12 of θ.
#include <cstddef>
#include <vector>

#include "gyrolab/reduction/series/noise/noise_fit.h"

namespace gyrolab::reduction::noise::testing {

inline AllanVarianceCurve OctaveOverlappingAvar(const std::vector<double>& rate, double dt_s,
                                                std::size_t max_divisor = 8) {
  const std::size_t n = rate.size();
  std::vector<long double> theta(n + 1, 0.0L);
  for (std::size_t i = 0; i < n; ++i) {
    theta[i + 1] = theta[i] + static_cast<long double>(rate[i]) * static_cast<long double>(dt_s);
  }
  AllanVarianceCurve curve;
  curve.sample_count = n;
  curve.sample_period_s = dt_s;
  for (std::size_t m = 1; m <= n / max_divisor; m *= 2) {
    long double sum = 0.0L;
    for (std::size_t k = 0; k + 2 * m <= n; ++k) {
      const long double d = theta[k + 2 * m] - 2.0L * theta[k + m] + theta[k];
      sum += d * d;
    }
    const double tau = static_cast<double>(m) * dt_s;
    const long double terms = static_cast<long double>(n + 1 - 2 * m);
    curve.tau_s.push_back(tau);
    curve.avar.push_back(static_cast<double>(
        sum / (2.0L * static_cast<long double>(tau) * static_cast<long double>(tau) * terms)));
  }
  return curve;
}

}  // namespace gyrolab::reduction::noise::testing
