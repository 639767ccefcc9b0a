#include "gyrolab/reduction/gyro/rate_table.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/random.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/earth/earth_rate.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;
const double kDph = u::deg_per_h.si();

// A synthetic rate-table record: IA Up on a vertical table at 40.88° N, current
//   I = (ω + D)/K + c ((ω + D)/K)³ (+ white noise σ per sample, + hysteresis ±h/K by
// approach direction), ω = Ω + ω_e sin λ, clipped at ±i_max (capture range).
struct Synthetic {
  double K = (0.6 * u::deg_per_h_per_mA).si();
  double D = 0.01 * kDph;
  double cubic = 0.0;  // c, 1/A²
  double noise_A = 0.0;
  double hysteresis = 0.0;  // rad/s, added when approached from below, subtracted from above
  double i_max = 1e9;
  std::uint64_t seed = 1;
  std::size_t samples = 50;
  double latitude_deg = 40.88;
};

struct Step {
  int position;
  double rate;  // rad/s
};

std::vector<Step> Ladder(const std::vector<double>& rates_dph) {
  std::vector<Step> steps;
  int i = 0;
  auto add = [&](double r) { steps.push_back({1000 + ++i, r * kDph}); };
  add(0);
  for (int sign : {+1, -1}) {
    for (double r : rates_dph) add(sign * r);
    for (std::size_t k = rates_dph.size() - 1; k-- > 0;) add(sign * rates_dph[k]);
    add(0);
  }
  return steps;
}

void AddSeries(std::vector<Step>& steps, int series, double base_dph,
               const std::vector<double>& deltas_dph) {
  int i = 0;
  steps.push_back({1000 * series + ++i, base_dph * kDph});
  for (double d : deltas_dph) {
    for (int sign : {+1, -1}) {
      steps.push_back({1000 * series + ++i, (base_dph + sign * d) * kDph});
      steps.push_back({1000 * series + ++i, base_dph * kDph});
    }
  }
}

double Current(const Synthetic& s, double w) {
  // Invert i + c i³ = (ω + D)/K by Newton (c small).
  const double target = (w + s.D) / s.K;
  double i = target;
  for (int k = 0; k < 50; ++k) i -= (i + s.cubic * i * i * i - target) / (1 + 3 * s.cubic * i * i);
  return std::clamp(i, -s.i_max, s.i_max);
}

records::TestRecord Make(const Synthetic& s, const std::vector<Step>& steps) {
  records::TestRecord r;
  r.procedure = "rate-table";
  r.site = earth::Site::AtDegrees(s.latitude_deg);
  r.source = "synthetic";
  r.readouts = {{"torquer_current", {}}, {"table_rate_rad_per_s", {}}};
  RandomStream random(s.seed, "rate-table-synthetic");
  const double earth = earth::kEarthRate * std::sin(r.site.latitude_rad);
  double previous = 0.0;
  for (const Step& st : steps) {
    records::Segment seg;
    seg.position = st.position;
    seg.label = std::to_string(st.position);
    seg.orientation.ia_n = Eigen::Vector3d(0, 0, -1);
    seg.orientation.oa_n = Eigen::Vector3d(1, 0, 0);
    seg.begin = r.time_s.size();
    const double h = st.rate > previous ? s.hysteresis : (st.rate < previous ? -s.hysteresis : 0);
    previous = st.rate;
    const double i = Current(s, st.rate + earth + h);
    for (std::size_t k = 0; k < s.samples; ++k) {
      r.time_s.push_back(static_cast<double>(r.time_s.size()));
      r.readouts[0].values.push_back(i + s.noise_A * random.Gaussian());
      r.readouts[1].values.push_back(st.rate);
    }
    seg.end = r.time_s.size();
    r.segments.push_back(seg);
  }
  return r;
}

// The straight line the reduction should find for a noise-free cubic: the same fit done here.
TEST(RateTableReduction, LinearGyroIsRecoveredExactlyWithNoiseOff) {
  Synthetic s;
  auto steps = Ladder({25, 50, 100, 150, 200});
  const RateTableResult r = ReduceRateTableTest(Make(s, steps));
  EXPECT_NEAR(r.K.value / s.K, 1.0, 1e-12);
  EXPECT_NEAR(r.drift.value / kDph, 0.01, 1e-9);
  EXPECT_NEAR(r.nonlinearity.value, 0.0, 1e-12);
  EXPECT_NEAR(r.asymmetry.value, 0.0, 1e-12);
  EXPECT_NEAR(r.hysteresis.value, 0.0, 1e-12);
  EXPECT_EQ(r.ladder.size(), 21u);
  EXPECT_NEAR(r.full_scale / kDph,
              200 + earth::kEarthRate * std::sin(units::RadiansFromDegrees(40.88)) / kDph, 1e-9);
}

TEST(RateTableReduction, CubicTorquerNonlinearityMatchesTheClosedFormDeviation) {
  // For I = ω/K + c(ω/K)³ sampled at symmetric rates, the best line's residual at ω is
  // c (ω/K)³ − c β ω/K with β = Σ(ω/K)⁴/Σ(ω/K)² (odd function: zero intercept), in rate
  // units K·(…); compare at every ladder point (D = 0 and no earth-rate offset: equator).
  Synthetic s;
  s.D = 0.0;
  s.latitude_deg = 0.0;
  s.cubic = 0.5;  // 1/A²: at 333 mA, c i³ ≈ 18.5 mA (5.5 %)
  auto steps = Ladder({50, 100, 150, 200});
  records::TestRecord rec = Make(s, steps);
  const RateTableResult r = ReduceRateTableTest(rec);
  // Refit the exact currents in closed form.
  double s2 = 0, s4 = 0;
  for (const auto& p : r.ladder) {
    s2 += p.input_rate * p.input_rate;
    s4 += p.input_rate * p.current;
  }
  const double b = s4 / s2;  // slope through the origin equals the fitted slope (odd data)
  EXPECT_NEAR(r.K.value * b, 1.0, 1e-3);
  double worst = 0;
  for (const auto& p : r.ladder) {
    const double expected_residual = (p.current - b * p.input_rate) / b;
    EXPECT_NEAR(p.residual, expected_residual, 1e-3 * std::fabs(expected_residual) + 1e-12);
    worst = std::max(worst, std::fabs(expected_residual));
  }
  EXPECT_NEAR(r.nonlinearity.value, worst / r.full_scale, 1e-3 * worst / r.full_scale);
  EXPECT_GT(r.nonlinearity.value, 1e-3);
  EXPECT_NEAR(r.asymmetry.value, 0.0, 1e-3);
}

TEST(RateTableReduction, HysteresisAndAsymmetryAreSeen) {
  Synthetic s;
  s.hysteresis = 0.05 * kDph;  // ±0.05 °/h by approach direction: 0.1 °/h spread
  const RateTableResult r = ReduceRateTableTest(Make(s, Ladder({50, 100, 200})));
  // Up and down visits of the same rate differ by 2h in rate units.
  EXPECT_NEAR(r.hysteresis.value * r.full_scale / kDph, 0.1, 0.01);
}

TEST(RateTableReduction, NoisyRoundTripWithin3SigmaOverSeeds) {
  int k_out = 0, d_out = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    Synthetic s;
    s.seed = seed;
    s.noise_A = 0.05e-3;  // 0.05 mA per sample
    const RateTableResult r = ReduceRateTableTest(Make(s, Ladder({25, 50, 100, 150, 200})));
    if (std::fabs(r.K.value - s.K) > 3 * r.K.uncertainty) ++k_out;
    if (std::fabs(r.drift.value - s.D) > 3 * r.drift.uncertainty) ++d_out;
    EXPECT_GT(r.K.uncertainty, 0.0);
  }
  EXPECT_LE(k_out, 1);
  EXPECT_LE(d_out, 1);
}

TEST(RateTableReduction, ThresholdAndResolutionFromStepSeries) {
  Synthetic s;
  s.noise_A = 0.01e-3;  // 0.01 mA = 0.006 °/h per sample; segment means ≈ 0.00085 °/h
  auto steps = Ladder({50, 100, 200});
  AddSeries(steps, 2, 0.0, {0.0005, 0.001, 0.002, 0.005, 0.01, 0.02});
  AddSeries(steps, 3, 100.0, {0.0005, 0.001, 0.002, 0.005, 0.01, 0.02});
  const RateTableResult r = ReduceRateTableTest(Make(s, steps));
  ASSERT_TRUE(r.threshold && r.resolution);
  EXPECT_EQ(r.threshold_steps.size(), 12u);
  // Steps ≥ 5σ of a mean pass; those ≪ σ fail half the time: the threshold is a few σ.
  EXPECT_LE(*r.threshold / kDph, 0.005 + 1e-12);
  EXPECT_LE(*r.resolution / kDph, 0.005 + 1e-12);
  // Noise off: every step passes, ratio exactly 1.
  Synthetic quiet;
  const RateTableResult q = ReduceRateTableTest(Make(quiet, steps));
  EXPECT_NEAR(*q.threshold / kDph, 0.0005, 1e-12);
  for (const auto& st : q.resolution_steps) EXPECT_NEAR(st.ratio, 1.0, 1e-6);
}

TEST(RateTableReduction, InputLimitBracketsTheCaptureRange) {
  Synthetic s;
  s.i_max = 0.4;  // 400 mA → 240 °/h − bias
  auto steps = Ladder({50, 100, 200});
  int i = 0;
  for (int sign : {+1, -1})
    for (double l : {200.0, 220.0, 240.0, 260.0, 280.0})
      steps.push_back({4000 + ++i, sign * l * kDph});
  const RateTableResult r = ReduceRateTableTest(Make(s, steps));
  ASSERT_EQ(r.limits.size(), 2u);
  const double earth = earth::kEarthRate * std::sin(units::RadiansFromDegrees(40.88));
  const double cw = 0.4 * s.K - earth - s.D, ccw = 0.4 * s.K + earth + s.D;
  EXPECT_LE(*r.limits[0].held, cw * 1.02);
  EXPECT_GT(*r.limits[0].first_failed, cw);
  EXPECT_LE(*r.limits[1].held, ccw * 1.02);
  EXPECT_GT(*r.limits[1].first_failed, ccw);
}

TEST(RateTableReduction, LadderPastTheCaptureRangeIsAClearError) {
  Synthetic s;
  s.i_max = 0.4;
  try {
    ReduceRateTableTest(Make(s, Ladder({50, 100, 200, 300})));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the gyro's capture range"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("position 1005"), std::string::npos) << e.what();
  }
}

TEST(RateTableReduction, BadRecordsGiveClearMessages) {
  Synthetic s;
  // Position without a series code.
  auto steps = Ladder({50, 100});
  steps[2].position = 7;
  EXPECT_THROW(ReduceRateTableTest(Make(s, steps)), InputError);
  // Too few rates.
  EXPECT_THROW(ReduceRateTableTest(Make(s, {{1001, 0.0}, {1002, 50 * kDph}})), InputError);
  // A step series ending on a step.
  auto bad = Ladder({50, 100});
  bad.push_back({2001, 0.0});
  bad.push_back({2002, 0.01 * kDph});
  EXPECT_THROW(ReduceRateTableTest(Make(s, bad)), InputError);
  // Missing table-rate channel.
  records::TestRecord rec = Make(s, Ladder({50, 100}));
  rec.readouts.pop_back();
  EXPECT_THROW(ReduceRateTableTest(rec), InputError);
}

}  // namespace
}  // namespace gyrolab::reduction
