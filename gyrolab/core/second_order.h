#pragma once
// The standard second-order system ω_n² / (s² + 2ζω_n s + ω_n²) — the spring-restrained rate
// gyro's Θ(s)/ω(s) divided by its static gain H/K (handbook eq 27-33) — in closed form, for
// the instrument tests and the dynamic-test reductions alike.
//
//   unit step response y(t), y(∞) = 1:
//     ζ < 1:  1 − e^{−ζω_n t} (cos ω_d t + ζ/√(1−ζ²) sin ω_d t),  ω_d = ω_n √(1−ζ²)
//     ζ = 1:  1 − e^{−ω_n t} (1 + ω_n t)
//     ζ > 1:  1 − (s₂ e^{s₁t} − s₁ e^{s₂t}) / (s₂ − s₁),  s₁,₂ = −ω_n (ζ ∓ √(ζ²−1))
//   impulse response g(t) = dy/dt; for ζ < 1: ω_n²/ω_d e^{−ζω_n t} sin ω_d t — handbook eq 32
//     is (H/K)·φ̇·g(t): the gimbal's answer to an angle step φ̇ (rate impulse) about IA
//   frequency response G(jω) = ω_n² / (ω_n² − ω² + 2jζω_nω)
//   peak overshoot (ζ < 1) M_p = exp(−πζ/√(1−ζ²)) at t_p = π/ω_d; and the inverse ζ(M_p).
#include <cmath>
#include <complex>
#include <numbers>

namespace gyrolab::second_order {

inline double StepResponse(double zeta, double wn, double t) {
  if (t <= 0.0) return 0.0;
  if (zeta < 1.0) {
    const double r = std::sqrt(1.0 - zeta * zeta);
    const double wd = wn * r;
    return 1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / r * std::sin(wd * t));
  }
  if (zeta == 1.0) return 1.0 - std::exp(-wn * t) * (1.0 + wn * t);
  const double q = std::sqrt(zeta * zeta - 1.0);
  const double s1 = -wn * (zeta - q), s2 = -wn * (zeta + q);
  return 1.0 - (s2 * std::exp(s1 * t) - s1 * std::exp(s2 * t)) / (s2 - s1);
}

inline double ImpulseResponse(double zeta, double wn, double t) {
  if (t <= 0.0) return 0.0;
  if (zeta < 1.0) {
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    return wn * wn / wd * std::exp(-zeta * wn * t) * std::sin(wd * t);
  }
  if (zeta == 1.0) return wn * wn * t * std::exp(-wn * t);
  const double q = std::sqrt(zeta * zeta - 1.0);
  const double s1 = -wn * (zeta - q), s2 = -wn * (zeta + q);
  return s1 * s2 * (std::exp(s2 * t) - std::exp(s1 * t)) / (s2 - s1);
}

inline std::complex<double> FrequencyResponse(double zeta, double wn, double w) {
  return wn * wn / std::complex<double>(wn * wn - w * w, 2.0 * zeta * wn * w);
}

inline double PeakOvershoot(double zeta) {
  return zeta >= 1.0 ? 0.0 : std::exp(-std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta));
}

inline double DampingFromOvershoot(double overshoot) {
  const double l = std::log(overshoot);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

}  // namespace gyrolab::second_order
