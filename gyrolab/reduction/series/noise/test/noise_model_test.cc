// Tests of the Allan variance of the noise terms (noise_model.h): closed forms, their limits,
// and the IEEE 952 spectral definition σ²(τ) = 4 ∫ S(f) sin⁴(πfτ)/(πfτ)² df with two-sided S.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <boost/math/quadrature/gauss.hpp>

#include "gyrolab/core/error.h"
#include "gyrolab/reduction/series/noise/noise_model.h"

namespace gyrolab::reduction::noise {
namespace {

// Agreement of two evaluations of one closed form in double precision (a few ulp).
constexpr double kClosedFormRel = 1e-14;

double Rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// σ²(τ) = (4/(πτ)) ∫₀^∞ S(u/(πτ)) sin⁴u/u² du, u = πfτ, by 20-point Gauss-Legendre on each
// panel up to U = 4000π (see the panels below), plus the tail with sin⁴ → 3/8,
// (3/8) ∫_U^∞ S/u² du = (3/8)(1/U) ∫₀¹ S(U/(v πτ)) dv (v = U/u); the neglected oscillating
// part is O(1/U²) ≈ 6e-9 of the white-noise total.
double AvarFromTwoSidedPsd(const std::function<double(double)>& psd, double tau,
                           double f_step = 0.0) {
  using Rule = boost::math::quadrature::gauss<double, 20>;
  constexpr int kPeriods = 4000;
  const double scale = std::numbers::pi * tau;
  auto integrand = [&](double u) {
    if (u == 0) return 0.0;
    const double s = std::sin(u);
    return psd(u / scale) * s * s * s * s / (u * u);
  };
  // Panels: [kπ, (k+1)π], the first one split geometrically down to 2^-40 π (spectral knees
  // such as a Markov corner 1/(2πT_c) sit at small u), and any panel at the PSD step.
  std::vector<double> edges = {0.0};
  for (int k = 40; k >= 1; --k) edges.push_back(std::ldexp(std::numbers::pi, -k));
  for (int k = 1; k <= kPeriods; ++k) edges.push_back(k * std::numbers::pi);
  const double u_step = f_step * scale;
  if (u_step > 0 && u_step < edges.back()) edges.push_back(u_step);
  std::sort(edges.begin(), edges.end());
  double integral = 0.0;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
    integral += Rule::integrate(integrand, edges[k], edges[k + 1]);
  }
  const double upper = kPeriods * std::numbers::pi;
  integral +=
      0.375 / upper *
      Rule::integrate([&](double v) { return v > 0 ? psd(upper / (v * scale)) : 0.0; }, 0.0, 1.0);
  return 4.0 / scale * integral;
}

TEST(NoiseModel, PowerLawTermsAreTheIeee952ClosedForms) {
  const double Q = 2e-6, N = 3e-5, B = 5e-6, K = 7e-8, R = 1e-9;
  for (double tau : {0.01, 1.0, 37.5, 1e4}) {
    EXPECT_NEAR(Rel(QuantizationAvar(Q, tau), 3 * Q * Q / (tau * tau)), 0, kClosedFormRel);
    EXPECT_NEAR(Rel(AngleRandomWalkAvar(N, tau), N * N / tau), 0, kClosedFormRel);
    EXPECT_NEAR(Rel(RateRandomWalkAvar(K, tau), K * K * tau / 3), 0, kClosedFormRel);
    EXPECT_NEAR(Rel(RateRampAvar(R, tau), R * R * tau * tau / 2), 0, kClosedFormRel);
    EXPECT_NEAR(Rel(BiasInstabilityAvar(B), 2 * std::numbers::ln2 / std::numbers::pi * B * B), 0,
                kClosedFormRel);
  }
  // The read-off points of IEEE 952 C.1: σ(√3) = Q, σ(1) = N, σ(3) = K, σ(√2) = R.
  EXPECT_NEAR(std::sqrt(QuantizationAvar(Q, std::sqrt(3.0))), Q, kClosedFormRel * Q);
  EXPECT_NEAR(std::sqrt(AngleRandomWalkAvar(N, 1.0)), N, kClosedFormRel * N);
  EXPECT_NEAR(std::sqrt(RateRandomWalkAvar(K, 3.0)), K, kClosedFormRel * K);
  EXPECT_NEAR(std::sqrt(RateRampAvar(R, std::sqrt(2.0))), R, kClosedFormRel * R);
  // The basis is the unit-coefficient variance.
  EXPECT_DOUBLE_EQ(NoiseTermBasis(NoiseTerm::kAngleRandomWalk, 4.0), 0.25);
  EXPECT_DOUBLE_EQ(NoiseTermBasis(NoiseTerm::kGaussMarkov, 4.0, 2.0), GaussMarkovAvar(1, 2, 4));
  EXPECT_EQ(NoiseTermKey(NoiseTerm::kRateRandomWalk), "rate_random_walk");
}

TEST(NoiseModel, BiasInstabilityFactorIsSqrtOfTwoLn2OverPi) {
  EXPECT_NEAR(kBiasInstabilityAvarFactor, 2 * std::numbers::ln2 / std::numbers::pi, 1e-16);
  EXPECT_NEAR(kBiasInstabilityAdevFactor, std::sqrt(kBiasInstabilityAvarFactor), 1e-16);
  // The "0.664" of IEEE 952 C.1.3 and El-Sheimy 2008.
  EXPECT_NEAR(kBiasInstabilityAdevFactor, 0.664, 5e-4);
}

TEST(NoiseModel, ExactFlickerRisesAsTauSquaredAndSettlesOnTheFloor) {
  const double B = 1.0, f0 = 0.5;
  // x = π f0 τ ≪ 1: σ² → π B² f0² τ² (the x²/2 leading term of (2B²/π) ∫₀^x sin⁴u/u³ du), with
  // relative correction −x²/3 (next series term −x⁴/6).
  const double tau_small = 1e-3 / (std::numbers::pi * f0);
  EXPECT_NEAR(Rel(FlickerAvar(B, f0, tau_small),
                  std::numbers::pi * B * B * f0 * f0 * tau_small * tau_small),
              0, 1e-6);
  // x → ∞: the floor; the leftover Ci and sin³ terms are O(1/x): within 1 % at x = 100.
  EXPECT_NEAR(FlickerAvar(B, f0, 100 / (std::numbers::pi * f0)) / BiasInstabilityAvar(B), 1, 0.01);
  EXPECT_NEAR(FlickerAvar(B, f0, 1e6) / BiasInstabilityAvar(B), 1, 1e-5);
  // The series (x ≤ 1) and the closed form (x > 1) join: the slope dσ²/dx = (2B²/π) sin⁴x/x³
  // times 2e-9 is ~4e-10, so both sides agree to that.
  const double x1 = 1.0 / (std::numbers::pi * f0);
  EXPECT_NEAR(FlickerAvar(B, f0, x1 * (1 - 1e-9)), FlickerAvar(B, f0, x1 * (1 + 1e-9)), 1e-9);
  EXPECT_THROW(FlickerAvar(B, 0.0, 1.0), ParameterError);
}

TEST(NoiseModel, ClosedFormsEqualTheSpectralDefinitionWithTwoSidedPsd) {
  // Pins the PSD convention: N² is the TWO-SIDED density of white rate (one-sided 2N²), the
  // factor-of-2 trap between IEEE 952 and one-sided Welch spectra. Quadrature error ≲ 1e-8.
  constexpr double kQuadratureRel = 1e-6;
  const double N = 2.0, K = 0.3, B = 0.7, f0 = 0.05, sigma = 1.5, T = 20.0;
  for (double tau : {0.5, 10.0, 200.0}) {
    EXPECT_NEAR(
        Rel(AvarFromTwoSidedPsd([&](double) { return N * N; }, tau), AngleRandomWalkAvar(N, tau)),
        0, kQuadratureRel)
        << tau;
    EXPECT_NEAR(Rel(AvarFromTwoSidedPsd(
                        [&](double f) {
                          const double w = 2 * std::numbers::pi * f;
                          return K * K / (w * w);
                        },
                        tau),
                    RateRandomWalkAvar(K, tau)),
                0, kQuadratureRel)
        << tau;
    EXPECT_NEAR(
        Rel(AvarFromTwoSidedPsd(
                [&](double f) { return f <= f0 ? B * B / (2 * std::numbers::pi * f) : 0.0; }, tau,
                f0),
            FlickerAvar(B, f0, tau)),
        0, kQuadratureRel)
        << tau;
    EXPECT_NEAR(Rel(AvarFromTwoSidedPsd(
                        [&](double f) {
                          const double w = 2 * std::numbers::pi * f * T;
                          return 2 * sigma * sigma * T / (1 + w * w);
                        },
                        tau),
                    GaussMarkovAvar(sigma, T, tau)),
                0, kQuadratureRel)
        << tau;
  }
}

TEST(NoiseModel, GaussMarkovIsRateRandomWalkBelowAndWhiteNoiseAboveItsCorrelationTime) {
  const double sigma = 2.0, T = 50.0;
  const double qc = sigma * std::sqrt(2.0 / T);
  // τ ≪ T_c: q_c²τ/3 · (1 − (3/4)(τ/T_c) + …).
  const double tau_small = 1e-4 * T;
  EXPECT_NEAR(Rel(GaussMarkovAvar(sigma, T, tau_small), RateRandomWalkAvar(qc, tau_small)), 0,
              1e-3);
  // τ ≫ T_c: (q_c T_c)²/τ · (1 − 3T_c/(2τ) + …).
  const double tau_large = 1e5 * T;
  EXPECT_NEAR(Rel(GaussMarkovAvar(sigma, T, tau_large), AngleRandomWalkAvar(qc * T, tau_large)), 0,
              2e-5);
  // Series (τ ≤ T_c) and closed form join at τ = T_c (slope ~σ²/T_c: jump below 1e-12).
  EXPECT_NEAR(GaussMarkovAvar(sigma, T, T * (1 - 1e-12)),
              GaussMarkovAvar(sigma, T, T * (1 + 1e-12)), 1e-11);
  // At τ = T_c the bracket is 1 − (3 − 4/e + 1/e²)/2.
  EXPECT_NEAR(Rel(GaussMarkovAvar(sigma, T, T),
                  2 * sigma * sigma * (1 - (3 - 4 * std::exp(-1.0) + std::exp(-2.0)) / 2)),
              0, kClosedFormRel);
}

TEST(NoiseModel, SinusoidVanishesAtWholePeriodsAndPeaksAt0371OverF0) {
  const double amplitude = 3.0, f0 = 0.2;
  EXPECT_NEAR(SinusoidAvar(amplitude, f0, 1 / f0), 0, 1e-28);
  EXPECT_NEAR(SinusoidAvar(amplitude, f0, 3 / f0), 0, 1e-28);
  // Peak of (sin²x/x)² where d/dx = 0, tan x = 2x: x = 1.1655611852, value 0.52506161402
  // (mpmath, 25 digits).
  const double x = 1.1655611852072113;
  EXPECT_NEAR(SinusoidAvar(amplitude, f0, x / (std::numbers::pi * f0)) / (amplitude * amplitude),
              0.5250616140221142, 1e-14);
  // τ ≪ 1/f0: Ω0² (π f0 τ)² (the rate changes linearly over the cluster).
  const double tau = 1e-5;
  EXPECT_NEAR(Rel(SinusoidAvar(amplitude, f0, tau),
                  amplitude * amplitude * std::pow(std::numbers::pi * f0 * tau, 2)),
              0, 1e-8);
}

TEST(NoiseModel, CosineIntegralMatchesTabulatedValues) {
  // Abramowitz & Stegun Table 5.1; the 16 digits from mpmath.ci (20-digit arithmetic).
  const std::pair<double, double> table[] = {
      {0.5, -0.17778407880661290}, {1.0, 0.33740392290096813},    {2.0, 0.42298082877486500},
      {5.0, -0.19002974965664388}, {10.0, -0.045456433004455373}, {30.0, -0.033032417282071144}};
  for (const auto& [x, ci] : table) EXPECT_NEAR(CosineIntegral(x), ci, 2e-15) << x;
  EXPECT_THROW(CosineIntegral(0.0), ParameterError);
}

}  // namespace
}  // namespace gyrolab::reduction::noise
