// The gyro on the shaker (vibration_shaker_test.h): procedure → record → reduction against
// S ⟨a_i a_s⟩ (eq 73 at the mean-square load) exactly with the noise off and within the
// reduction's 3σ with it; a written record reduces back to the same figures.
#include <cmath>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/jobs/gyro/vibration_job.h"
#include "gyrolab/jobs/gyro/vibration_shaker_run.h"
#include "gyrolab/records/csv.h"
#include "gyrolab/reduction/gyro/vibration_drift.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

using ::testing::HasSubstr;

VibrationScenario Shipped() {
  const std::string path = std::string(GYROLAB_SOURCE_DIR) + "/scenarios/vibration.toml";
  return ParseVibrationScenario(scenario::ReadScenarioText(path), path);
}

TEST(VibrationShakerTest, ShippedLevelsMatchTheirTruthWithTheNoiseOff) {
  const ShakerTestOutcome out = RunShakerTest(Shipped());
  EXPECT_EQ(out.record.segments.size(), 5u);  // off, 3 sine frequencies, random
  int checked = 0;
  for (const Figure& f : out.figures) {
    if (!f.truth) continue;
    ++checked;
    EXPECT_NEAR(f.value, *f.truth, 1e-6 * std::fabs(*f.truth)) << f.name;
    EXPECT_NE(*f.truth, 0.0) << f.name;
  }
  EXPECT_EQ(checked, 9);
  ASSERT_EQ(out.details.size(), 4u);
  // Eq 74 with the bearing dynamics exceeds its low-frequency limit by the bearing
  // amplification ≈ 1/(1 − (f/f_b)²) per axis, f_b = √(K/m)/2π ≈ 2.1 kHz: within 1 % at 50 and
  // 100 Hz, never below it.
  for (const auto& level : out.details) {
    const double eq73 = level["eq73_mean_square_deg_per_h"], eq74 = level["eq74_deg_per_h"];
    EXPECT_GE(std::fabs(eq74), std::fabs(eq73)) << level["label"];
    if (level["position"] <= 3) {
      EXPECT_NEAR(eq74, eq73, 0.01 * std::fabs(eq73)) << level["label"];
    }
  }
}

TEST(VibrationShakerTest, WithinThreeSigmaWithAngleRandomWalk) {
  VibrationScenario s = Shipped();
  s.gyro.angle_random_walk = (0.0005 * units::deg_per_sqrt_h).si();
  s.sine.sine_amplitude = 10 * units::g0.si();
  s.shaker_test.random = false;
  s.shaker_test.record_s = 2.0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    s.seed = seed;
    const ShakerTestOutcome out = RunShakerTest(s);
    for (const Figure& f : out.figures) {
      if (!f.truth || f.name.rfind("vibration_level", 0) == 0) continue;
      ASSERT_GT(f.uncertainty, 0.0) << f.name;
      EXPECT_NEAR(f.value, *f.truth, 3 * f.uncertainty) << f.name << " seed " << seed;
    }
  }
}

TEST(VibrationShakerTest, WrittenRecordReducesToTheSameFigures) {
  VibrationScenario s = Shipped();
  s.shaker_test.sine_frequencies_hz = {100.0};
  const ShakerTestOutcome out = RunShakerTest(s);
  std::stringstream csv;
  records::WriteRecordCsv(out.record, csv);
  const records::TestRecord back = records::ReadRecordCsv(csv, "memory.csv");
  reduction::VibrationDriftOptions o;
  o.scale_factor = s.gyro.RateScaleFactor();
  const Figures again = reduction::ReduceVibrationDrift(back, o).ToFigures();
  ASSERT_EQ(again.size(), out.figures.size());
  for (std::size_t k = 0; k < again.size(); ++k) {
    EXPECT_NEAR(again[k].value, out.figures[k].value, 1e-9 * std::fabs(out.figures[k].value))
        << again[k].name;
  }
}

TEST(VibrationShakerTest, SettingsThatDoNotFitTheVibrationAreConfigErrors) {
  auto error = [](const std::string& body) {
    try {
      (void)RunScenarioText("[scenario]\nprocedure = \"vibration\"\n[shaker_test]\n" + body,
                            "v.toml", std::nullopt);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error("record_s = 0.15\n"), HasSubstr("whole number"));
  EXPECT_THAT(error("ia = \"NE\"\n"), HasSubstr("v.toml:4"));
  EXPECT_THAT(error("oa = \"Down\"\n"), HasSubstr("perpendicular"));
}

}  // namespace
}  // namespace gyrolab::jobs
