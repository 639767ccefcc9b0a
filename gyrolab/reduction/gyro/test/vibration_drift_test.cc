// Drift change under vibration against a synthetic shaker record whose current follows the
// model i = (D_0 + S a_i a_s)/K + white noise: exact with the noise off, within 3σ over
// seeds with it, and the bad-input messages.
#include <cmath>
#include <numbers>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/reduction/gyro/vibration_drift.h"

namespace gyrolab::reduction {
namespace {

using ::testing::HasSubstr;

constexpr double kK = 1e-3;      // rad/s per A
constexpr double kD0 = 3e-6;     // rad/s
constexpr double kS = -2.8e-10;  // rad/s per (m/s²)²
constexpr double kFs = 5000.0;   // Hz

struct Level {
  double amplitude = 0.0, frequency_hz = 0.0;  // sine along d = (sin 45°, 0, cos 45°)
};

records::TestRecord Synthetic(const std::vector<Level>& levels, double noise_a,
                              std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  records::TestRecord r;
  r.source = "synthetic.csv";
  r.readouts = {{"torquer_current", {}},
                {"table_acceleration_ia_mps2", {}},
                {"table_acceleration_sa_mps2", {}}};
  const double d = std::sqrt(0.5);
  const std::size_t n = 5000;  // 1 s: whole periods of every level
  for (std::size_t k = 0; k < levels.size(); ++k) {
    records::Segment s;
    s.label = "level " + std::to_string(k + 1);
    s.position = static_cast<int>(k) + 1;
    s.begin = r.time_s.size();
    for (std::size_t j = 0; j < n; ++j) {
      const double t = static_cast<double>(k * n + j) / kFs;
      const double a =
          levels[k].amplitude * std::sin(2 * std::numbers::pi * levels[k].frequency_hz * t);
      r.time_s.push_back(t);
      r.readouts[1].values.push_back(a * d);
      r.readouts[2].values.push_back(a * d);
      r.readouts[0].values.push_back((kD0 + kS * a * a * d * d) / kK + noise_a * noise(engine));
    }
    s.end = r.time_s.size();
    r.segments.push_back(s);
  }
  return r;
}

const std::vector<Level> kLevels = {{0, 0}, {49.0, 50}, {49.0, 100}, {98.0, 200}};

TEST(VibrationDrift, ExactWithTheNoiseOff) {
  VibrationDriftOptions o;
  o.scale_factor = kK;
  const auto res = ReduceVibrationDrift(Synthetic(kLevels, 0.0, 1), o);
  ASSERT_EQ(res.levels.size(), 3u);
  EXPECT_NEAR(res.reference_drift.value, kD0, 1e-18);
  for (const auto& l : res.levels) {
    const double a = kLevels[static_cast<std::size_t>(l.position - 1)].amplitude;
    EXPECT_NEAR(l.level, 0.25 * a * a, 1e-9 * a * a);  // ½A² d_i d_s, d_i d_s = ½
    EXPECT_NEAR(l.drift_change.value, kS * l.level, 1e-12 * std::fabs(kS * l.level));
  }
  EXPECT_NEAR(res.coefficient.value, kS, 1e-10 * std::fabs(kS));
  EXPECT_TRUE(res.quality_flags.empty());
}

TEST(VibrationDrift, WithinThreeSigmaOverSeeds) {
  VibrationDriftOptions o;
  o.scale_factor = kK;
  const double noise_a = 2e-4;  // A per sample: σ of a 1 s mean ≈ 2.8e-9 rad/s ≈ 0.6 % of ΔD
  // The white-noise σ of a difference of two 1 s means.
  const double expected = kK * noise_a / std::sqrt(5000.0) * std::sqrt(2.0);
  double ratio = 0;
  int count = 0;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const auto res = ReduceVibrationDrift(Synthetic(kLevels, noise_a, seed), o);
    EXPECT_GT(res.coefficient.uncertainty, 0.0);
    EXPECT_NEAR(res.coefficient.value, kS, 3 * res.coefficient.uncertainty) << seed;
    for (const auto& l : res.levels) {
      EXPECT_NEAR(l.drift_change.value, kS * l.level, 4 * l.drift_change.uncertainty);
      ratio += l.drift_change.uncertainty / expected;
      ++count;
    }
  }
  // The batch σ (10 batches: ~17 % scatter per difference) agrees with it on average.
  EXPECT_NEAR(ratio / count, 1.0, 0.25);
}

TEST(VibrationDrift, BadInputNamesTheRecordAndTheFix) {
  VibrationDriftOptions o;
  o.scale_factor = kK;
  auto message = [&](const records::TestRecord& r, const VibrationDriftOptions& opt) {
    try {
      ReduceVibrationDrift(r, opt);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  VibrationDriftOptions other = o;
  other.reference_position = 7;
  EXPECT_THAT(message(Synthetic(kLevels, 0, 1), other),
              HasSubstr("synthetic.csv: missing position 7"));
  EXPECT_THAT(message(Synthetic({{0, 0}}, 0, 1), o), HasSubstr("no vibration level"));
  EXPECT_THAT(message(Synthetic({{0, 0}, {0, 0}}, 0, 1), o), HasSubstr("mount the gyro"));
  VibrationDriftOptions no_k;
  EXPECT_THAT(message(Synthetic(kLevels, 0, 1), no_k), HasSubstr("scale_factor"));
}

}  // namespace
}  // namespace gyrolab::reduction
