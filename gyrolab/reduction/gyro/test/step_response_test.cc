// Step-response reduction against the closed-form second-order step (eq 29-32).
#include "gyrolab/reduction/gyro/step_response.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/second_order.h"

namespace gyrolab::reduction {
namespace {

records::TestRecord StepRecord(double zeta, double wn, double dt, double noise,
                               std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01;
  const double s = 12.9, r = 0.3, t0 = 0.05 - dt / 2;  // V per rad/s, rad/s step, step time
  records::TestRecord rec;
  rec.readouts = {{"table_rate_rad_per_s", {}}, {"pickoff_voltage_V", {}}};
  for (int k = 0; k * dt < 0.6; ++k) {
    const double t = k * dt;
    rec.time_s.push_back(t);
    rec.readouts[0].values.push_back(t >= t0 ? r : 0.0);  // the step between two samples
    rec.readouts[1].values.push_back(0.02 + s * r * second_order::StepResponse(zeta, wn, t - t0) +
                                     noise * n01(rng));
  }
  rec.segments.push_back({"step", 1, 0, rec.time_s.size(), {}});
  return rec;
}

// Closed-form time where y first reaches `level` (bisection on a fine scan).
double FirstReach(double zeta, double wn, double level) {
  double t = 0;
  while (second_order::StepResponse(zeta, wn, t) < level) t += 1e-6;
  return t;
}

TEST(StepResponse, MatchesTheClosedFormWithNoiseOff) {
  const double wn = 2 * kPi * 30;
  for (double zeta : {0.2, 0.5, 0.7}) {
    const auto res = ReduceStepResponse(StepRecord(zeta, wn, 5e-5, 0.0, 1));
    const double wd = wn * std::sqrt(1 - zeta * zeta);
    EXPECT_NEAR(res.step_time_s, 0.05 - 5e-5 / 2, 1e-9);
    EXPECT_NEAR(res.sensitivity.value, 12.9, 1e-4);
    EXPECT_NEAR(res.overshoot.value, second_order::PeakOvershoot(zeta), 1e-5) << zeta;
    EXPECT_NEAR(res.peak_time.value, kPi / wd, 1e-6);
    EXPECT_NEAR(res.damping_ratio.value, zeta, 1e-4);
    EXPECT_NEAR(res.natural_frequency.value, wn, 1e-3 * wn);
    EXPECT_NEAR(res.response_time.value, FirstReach(zeta, wn, 0.9), 2e-6);
    EXPECT_NEAR(res.rise_time.value, FirstReach(zeta, wn, 0.9) - FirstReach(zeta, wn, 0.1), 4e-6);
    // Overshoots: half-cycles with |y − 1| peaks e^{−ζω_n π k/ω_d} = M_p^k above 2 %.
    const int expected =
        static_cast<int>(std::floor(std::log(0.02) / std::log(second_order::PeakOvershoot(zeta))));
    EXPECT_EQ(res.overshoots, expected) << zeta;
    EXPECT_TRUE(std::isfinite(res.settling_time.value));
  }
}

TEST(StepResponse, WithinThreeSigmaWithNoise) {
  const double wn = 2 * kPi * 30, zeta = 0.4;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto res = ReduceStepResponse(StepRecord(zeta, wn, 5e-4, 0.002, seed));
    EXPECT_NEAR(res.overshoot.value, second_order::PeakOvershoot(zeta),
                3 * res.overshoot.uncertainty);
    EXPECT_NEAR(res.damping_ratio.value, zeta, 3 * res.damping_ratio.uncertainty);
    EXPECT_NEAR(res.natural_frequency.value, wn, 3 * res.natural_frequency.uncertainty);
    EXPECT_NEAR(res.sensitivity.value, 12.9, 3 * res.sensitivity.uncertainty);
  }
}

TEST(StepResponse, OverdampedHasNoOvershoot) {
  const auto res = ReduceStepResponse(StepRecord(1.5, 2 * kPi * 30, 5e-5, 0.0, 1));
  EXPECT_EQ(res.overshoot.value, 0.0);
  EXPECT_EQ(res.overshoots, 0);
  EXPECT_FALSE(std::isfinite(res.damping_ratio.value));
  EXPECT_NEAR(res.response_time.value, FirstReach(1.5, 2 * kPi * 30, 0.9), 2e-6);
}

TEST(StepResponse, ARecordWithoutAStepIsRefused) {
  auto rec = StepRecord(0.5, 100, 1e-3, 0.0, 1);
  for (double& r : rec.readouts[0].values) r = 0.3;
  EXPECT_THAT([&] { ReduceStepResponse(rec); },
              ::testing::ThrowsMessage<ReductionError>(::testing::HasSubstr("does not step")));
}

}  // namespace
}  // namespace gyrolab::reduction
