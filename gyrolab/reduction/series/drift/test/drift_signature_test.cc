// Drift-signature diagnosis on synthetic records: each fault of fig 22-28 added to a healthy
// record (white noise and the normal curve) is named, and the healthy record is not.
#include "gyrolab/reduction/series/drift/drift_signature.h"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"

namespace gyrolab::reduction::drift {
namespace {

constexpr double kDt = 1.0, kCycle = 3600.0, kNoise = 0.002;

// Three cycles of the normal curve 0.05 + 0.1 sin θ plus white noise σ = 0.002 (°/h).
std::vector<double> Healthy(unsigned seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> noise(0.0, kNoise);
  std::vector<double> v(static_cast<std::size_t>(3 * kCycle / kDt));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double theta = 2 * std::numbers::pi * static_cast<double>(i) * kDt / kCycle;
    v[i] = 0.05 + 0.1 * std::sin(theta + 0.3) + noise(engine);
  }
  return v;
}

double Theta(std::size_t i) { return 2 * std::numbers::pi * static_cast<double>(i) * kDt / kCycle; }

std::string Faults(const SignatureResult& r) {
  std::string s;
  for (const auto& f : r.findings) s += f.fault + " (" + f.evidence + "); ";
  return s;
}

TEST(DriftSignature, AHealthyRecordFollowsTheNormalCurve) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const SignatureResult r = DiagnoseDriftSignature(Healthy(seed), kDt, {});
    EXPECT_TRUE(r.findings.empty()) << "seed " << seed << ": " << Faults(r);
    EXPECT_NEAR(r.noise_sigma, kNoise, 0.1 * kNoise);
    EXPECT_NEAR(r.first_harmonic, 0.1, 1e-3);
  }
}

TEST(DriftSignature, SecondHarmonicIsAnisoelasticity) {
  std::vector<double> v = Healthy(2);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] += 0.002 * std::cos(2 * Theta(i));
  const SignatureResult r = DiagnoseDriftSignature(v, kDt, {});
  EXPECT_TRUE(r.Has("anisoelasticity")) << Faults(r);
  EXPECT_NEAR(r.second_harmonic, 0.002, 4 * r.second_harmonic_se);
  EXPECT_EQ(r.findings.size(), 1u) << Faults(r);
  // Below the engineering limit it is not a fault.
  SignatureOptions limit;
  limit.anisoelastic_limit = 0.005;
  EXPECT_FALSE(DiagnoseDriftSignature(v, kDt, limit).Has("anisoelasticity"));
}

TEST(DriftSignature, ErraticStretchesAreFrictionAndBinding) {
  std::vector<double> v = Healthy(3);
  std::mt19937_64 engine(99);
  std::normal_distribution<double> burst(0.0, 0.02);
  double held = 0.0;
  for (std::size_t i = 4000; i < 4090; ++i) {
    if (i % 2 == 0) held = burst(engine);
    v[i] += held;
  }
  const SignatureResult r = DiagnoseDriftSignature(v, kDt, {});
  ASSERT_TRUE(r.Has("friction-binding")) << Faults(r);
  EXPECT_NEAR(r.findings.front().time_s, 4000.0, 120.0);
  EXPECT_FALSE(r.Has("mass-shift") || r.Has("gas-bubble")) << Faults(r);
}

TEST(DriftSignature, AStepOncePerCycleIsAMassShift) {
  std::vector<double> v = Healthy(4);
  // The part slides at θ = 100° and back at 280°: ±0.01 °/h.
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double phase = units::DegreesFromRadians(std::fmod(Theta(i), 2 * std::numbers::pi));
    v[i] += (phase >= 100.0 && phase < 280.0) ? 0.005 : -0.005;
  }
  const SignatureResult r = DiagnoseDriftSignature(v, kDt, {});
  ASSERT_TRUE(r.Has("mass-shift")) << Faults(r);
  for (const auto& f : r.findings) {
    if (f.fault == "mass-shift") {
      EXPECT_NEAR(f.magnitude, 0.01, 0.002);
    }
  }
  EXPECT_FALSE(r.Has("gas-bubble") || r.Has("friction-binding")) << Faults(r);
}

TEST(DriftSignature, OneShortCycleIsAGasBubble) {
  std::vector<double> v = Healthy(5);
  for (std::size_t i = 5000; i < 5300; ++i) {
    v[i] += 0.004 * std::sin(2 * std::numbers::pi * static_cast<double>(i - 5000) / 300.0);
  }
  const SignatureResult r = DiagnoseDriftSignature(v, kDt, {});
  ASSERT_TRUE(r.Has("gas-bubble")) << Faults(r);
  EXPECT_FALSE(r.Has("mass-shift")) << Faults(r);
}

TEST(DriftSignature, ExcursionsAfterSlewsAreAnOffOptimumFlotationTemperature) {
  SignatureOptions o;
  o.slew_period_s = 600.0;
  std::vector<double> v = Healthy(6);
  EXPECT_FALSE(DiagnoseDriftSignature(v, kDt, o).Has("flotation-temperature"));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double t = static_cast<double>(i) * kDt;
    const double k = std::floor(t / 600.0);
    v[i] += (std::fmod(k, 2.0) == 0.0 ? 1.0 : -1.0) * 0.003 * std::exp(-(t - k * 600.0) / 60.0);
  }
  const SignatureResult r = DiagnoseDriftSignature(v, kDt, o);
  EXPECT_TRUE(r.Has("flotation-temperature")) << Faults(r);
  EXPECT_FALSE(r.Has("gas-bubble")) << Faults(r);
}

TEST(DriftSignature, ShortRecordsAndBadOptionsAreRefused) {
  const std::vector<double> one_cycle(3600, 0.0);
  EXPECT_THROW(DiagnoseDriftSignature(one_cycle, kDt, {}), InputError);
  std::vector<double> v = Healthy(1);
  v[10] = std::nan("");
  EXPECT_THROW(DiagnoseDriftSignature(v, kDt, {}), InputError);
  SignatureOptions bad;
  bad.window_s = 1000.0;
  EXPECT_THROW(DiagnoseDriftSignature(Healthy(1), kDt, bad), ParameterError);
}

}  // namespace
}  // namespace gyrolab::reduction::drift
