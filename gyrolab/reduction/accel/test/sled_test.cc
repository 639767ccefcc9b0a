// Sled-test reduction on synthetic records built in closed form: exact recovery of K0, ΔK1,
// K2, K3 with noise off, within 3σ with station timing noise, within 4σ with counted
// (quantised) telemetry, the cross-axis closed form, the figure of merit, bad input.
#include "gyrolab/reduction/accel/sled.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/random.h"
#include "gyrolab/core/units.h"

namespace gyrolab::reduction {
namespace {

constexpr double kG = units::g0.si();

struct Truth {
  double k0 = 50e-6 * kG, k1 = 100e-6, k2 = 20e-6 / kG, k3 = 5e-6 / (kG * kG);
  double Error(double f) const { return k0 + k1 * f + k2 * f * f + k3 * f * f * f; }
};

// Phases (s, m/s² along the track), telemetry at 100 Hz, stations every 200 m; IA pitched θ.
SledRecord Synthetic(const Truth& k, double theta, double timing_sigma, std::uint64_t seed) {
  const std::vector<std::pair<double, double>> phases = {
      {5, 0},       {20, 2 * kG},    {60, -0.05 * kG}, {10, -2 * kG},
      {10, 3 * kG}, {60, -0.1 * kG}, {10, -4 * kG},    {5, 0}};
  const double dt = 0.01, g_ia = kG * std::sin(theta);
  SledRecord r;
  double t = 0, x = 0, v = 0, vel = 0;
  r.telemetry_time_s.push_back(0.0);
  r.telemetry_velocity.push_back(3.0);  // arbitrary telemetry zero
  double next_station = 200.0;
  RandomStream random(seed, "stations");
  for (const auto& [duration, a] : phases) {
    const int steps = static_cast<int>(std::lround(duration / dt));
    const double f = a * std::cos(theta) + g_ia;
    for (int s = 0; s < steps; ++s) {
      // Stations passed in this step: x + v τ + a τ²/2 = station.
      const double x_end = x + v * dt + 0.5 * a * dt * dt;
      while (next_station <= x_end && v + a * dt > 0) {
        const double d = next_station - x;
        const double tau = 2 * d / (v + std::sqrt(std::max(0.0, v * v + 2 * a * d)));
        r.station_position_m.push_back(next_station);
        r.station_time_s.push_back(t + tau + timing_sigma * random.Gaussian());
        next_station += 200.0;
      }
      x = x_end;
      v = std::max(0.0, v + a * dt);
      vel += (f + k.Error(f)) * dt;
      t += dt;
      r.telemetry_time_s.push_back(t);
      r.telemetry_velocity.push_back(3.0 + vel);
    }
  }
  return r;
}

TEST(SledReduction, RecoversTheCoefficientsExactlyWithNoiseOff) {
  for (double theta : {0.0, units::RadiansFromDegrees(1.5)}) {
    const Truth k;
    SledReductionOptions o;
    o.ia_pitch = theta;
    const SledReduction r = ReduceSledTest(Synthetic(k, theta, 0.0, 1), o);
    EXPECT_NEAR(r.bias.value, k.k0, 1e-7 * k.k0) << theta;
    EXPECT_NEAR(r.scale_error.value, k.k1, 1e-7 * k.k1);
    EXPECT_NEAR(r.k2.value, k.k2, 1e-6 * k.k2);
    EXPECT_NEAR(r.k3.value, k.k3, 1e-6 * k.k3);
    EXPECT_NEAR(r.start_position.value, 0.0, 1e-6);
    EXPECT_LT(r.residual_rms_m, 1e-6);
    EXPECT_TRUE(r.quality_flags.empty());
  }
}

TEST(SledReduction, RecoversTheCoefficientsWithin3SigmaWithTimingNoise) {
  const Truth k;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SledReductionOptions o;
    o.timing_error_s = 20e-6;
    const SledReduction r = ReduceSledTest(Synthetic(k, 0.0, o.timing_error_s, seed), o);
    EXPECT_LT(std::fabs(r.bias.value - k.k0), 3 * r.bias.uncertainty) << seed;
    EXPECT_LT(std::fabs(r.scale_error.value - k.k1), 3 * r.scale_error.uncertainty) << seed;
    EXPECT_LT(std::fabs(r.k2.value - k.k2), 3 * r.k2.uncertainty) << seed;
    EXPECT_LT(std::fabs(r.k3.value - k.k3), 3 * r.k3.uncertainty) << seed;
    // The uncertainty is small compared with the coefficients: the run separates them.
    EXPECT_LT(r.k2.uncertainty, 0.2 * k.k2);
  }
}

// Counted telemetry: each reading is floor(V/q)·q (a count of pulses of weight q, its error
// within one quantum, not accumulating), the telemetry zero a random fraction of a count so
// the quantisation pattern differs by seed.
SledRecord Counted(SledRecord r, double q, std::uint64_t seed) {
  RandomStream random(seed, "count phase");
  const double zero = q * random.Uniform();
  for (double& v : r.telemetry_velocity) v = q * std::floor((v + zero) / q);
  return r;
}

TEST(SledReduction, CountedTelemetryIsWithin4SigmaOfTheQuantisationCovariance) {
  const Truth k;
  const double q = 0.05;  // 5 cm/s per pulse
  double z2 = 0.0, z2_ignored = 0.0;
  int n = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SledReductionOptions o;
    o.timing_error_s = 1e-6;
    const SledRecord rec = Counted(Synthetic(k, 0.0, o.timing_error_s, seed), q, seed);
    SledReductionOptions ignored = o;
    o.velocity_quantum = q;
    const SledReduction r = ReduceSledTest(rec, o);
    const SledReduction w = ReduceSledTest(rec, ignored);
    const double truth[4] = {k.k0, k.k1, k.k2, k.k3};
    const Estimate* est[4] = {&r.bias, &r.scale_error, &r.k2, &r.k3};
    const Estimate* est_w[4] = {&w.bias, &w.scale_error, &w.k2, &w.k3};
    for (int j = 0; j < 4; ++j) {
      const double z = (est[j]->value - truth[j]) / est[j]->uncertainty;
      EXPECT_LT(std::fabs(z), 4.0) << "coefficient " << j << " seed " << seed;
      z2 += z * z;
      const double zw = (est_w[j]->value - truth[j]) / est_w[j]->uncertainty;
      z2_ignored += zw * zw;
      ++n;
    }
  }
  // The stated σ is safe but not vacuous: the normalised errors' mean square is ≈ 0.2 (the
  // white random walk overstates a sawtooth's integral, σ ≈ 2× the scatter); 0.08 to 2 fails
  // for a σ 3.5× too large or 1.4× too small. The white-noise σ that ignores the
  // quantisation is too small by far.
  EXPECT_GT(z2 / n, 0.08);
  EXPECT_LT(z2 / n, 2.0);
  EXPECT_GT(z2_ignored / n, 10.0);
}

TEST(SledReduction, CrossAxisTermsAreAbsorbedAsTheClosedFormSays) {
  // Apparent coefficients against a direct expansion of (c0 + c1 f)(f tan θ − g / cos θ).
  SledCrossAxisTerms x;
  x.m0 = 30e-6, x.m1 = 8e-6 / kG, x.n0 = -40e-6, x.n1 = 12e-6 / kG;
  const double theta = units::RadiansFromDegrees(3), phi = 0.7;
  const Eigen::Vector4d k(50e-6 * kG, 100e-6, 20e-6 / kG, 5e-6 / (kG * kG));
  const Eigen::Vector4d a = SledApparentCoefficients(k, x, theta, phi, kG);
  for (double f : {-3 * kG, -0.1, 0.0, 2.0, 5 * kG}) {
    // Specific force along the rolled cross axes from the mounting (lab/sled.h).
    const double acc = (f - kG * std::sin(theta)) / std::cos(theta);
    const double f_ha0 = acc * std::sin(theta) - kG * std::cos(theta);
    const double f_pa = std::sin(phi) * f_ha0, f_ha = std::cos(phi) * f_ha0;
    const double direct = k[0] + k[1] * f + k[2] * f * f + k[3] * f * f * f +
                          (x.m0 + x.m1 * f) * f_pa + (x.n0 + x.n1 * f) * f_ha;
    const double apparent = a[0] + a[1] * f + a[2] * f * f + a[3] * f * f * f;
    EXPECT_NEAR(apparent, direct, 1e-12 * (std::fabs(direct) + 1e-3)) << f;
  }
}

TEST(SledReduction, BallisticSensitivityIsAboutOneNmiPerFootPerSecondAt5000Nmi) {
  const BallisticSensitivity b = MinimumEnergySensitivity(5000 * 1852.0);
  const double nmi_per_fps = b.range_per_velocity * 0.3048 / 1852.0;
  EXPECT_GT(nmi_per_fps, 0.8);
  EXPECT_LT(nmi_per_fps, 1.0);
  EXPECT_GT(b.burnout_velocity / 0.3048, 20000.0);  // "more than 20,000 feet per second"
  // ∂R/∂v against a central difference of the range equation at fixed γ.
  const double r = 6371008.8, mu = 3.986004418e14, gam = b.flight_path_angle;
  auto range = [&](double v) {
    const double nu = v * v * r / mu, s = std::sin(gam), c = std::cos(gam);
    return 2 * r * std::atan2(nu * s * c, 1 - nu * c * c);
  };
  const double h = 0.01;
  EXPECT_NEAR((range(b.burnout_velocity + h) - range(b.burnout_velocity - h)) / (2 * h),
              b.range_per_velocity, 1e-4 * b.range_per_velocity);
  EXPECT_NEAR(range(b.burnout_velocity), 5000 * 1852.0, 1e-3);
}

TEST(SledReduction, MissDistanceIsTheBoostVelocityErrorTimesTheSensitivity) {
  const Truth k;
  const SledReduction r = ReduceSledTest(Synthetic(k, 0.0, 0.0, 1));
  const double a = 3 * kG, tb = r.ballistic.burnout_velocity / a;
  EXPECT_NEAR(r.boost_velocity_error.value, k.Error(a) * tb, 1e-6 * k.Error(a) * tb);
  EXPECT_NEAR(r.miss_distance.value, r.boost_velocity_error.value * r.ballistic.range_per_velocity,
              1e-9);
}

TEST(SledReduction, RejectsRecordsOutOfOrder) {
  const Truth k;
  SledRecord r = Synthetic(k, 0.0, 0.0, 1);
  std::swap(r.station_time_s[3], r.station_time_s[4]);
  EXPECT_THROW(ReduceSledTest(r), InputError);
  r = Synthetic(k, 0.0, 0.0, 1);
  std::swap(r.station_position_m[3], r.station_position_m[4]);
  EXPECT_THROW(ReduceSledTest(r), InputError);
  r = Synthetic(k, 0.0, 0.0, 1);
  r.telemetry_time_s[10] = r.telemetry_time_s[9];
  EXPECT_THROW(ReduceSledTest(r), InputError);
  r = Synthetic(k, 0.0, 0.0, 1);
  r.station_time_s.back() = 1e6;
  EXPECT_THROW(ReduceSledTest(r), InputError);
}

}  // namespace
}  // namespace gyrolab::reduction
