// The sled job end to end: the shipped scenario parsed, a shortened run simulated through the
// pulse-rebalanced accelerometer on the sled, reduced, K's recovered within 3σ; the sled
// record CSV round trip and its bad-input messages; scenario key errors; counted telemetry
// within 4σ; cross-axis terms absorbed as the closed form says and separated by a 180° roll;
// the run's written record reducing to the run's figures.
#include "gyrolab/jobs/accel/accel_sled_job.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/accel/sled_record.h"
#include "gyrolab/scenario/document.h"
#include "gyrolab/scenario/sections.h"

namespace gyrolab::jobs {
namespace {

constexpr double kG = 9.80665;

AccelSledScenario Shipped() {
  const std::string path = std::string(GYROLAB_SOURCE_DIR) + "/scenarios/accel_sled.toml";
  return ParseAccelSledScenario(scenario::ReadScenarioText(path), path);
}

// The shipped scenario with a 2-minute profile (thrust, coast, brake, thrust, brake).
AccelSledScenario Short(std::uint64_t seed) {
  AccelSledScenario s = Shipped();
  s.sled.phases = {lab::MakeSledPhase(2.0, 0.0),         lab::MakeSledPhase(15.0, 2.0 * kG),
                   lab::MakeSledPhase(40.0, -0.05 * kG), lab::MakeSledPhase(8.0, -2.5 * kG),
                   lab::MakeSledPhase(8.0, 3.0 * kG),    lab::MakeSledPhase(30.0, -0.1 * kG),
                   lab::MakeSledPhase(10.0, -2.9 * kG),  lab::MakeSledPhase(1.0, 0.0)};
  s.seed = s.vms.seed = seed;
  return s;
}

TEST(AccelSledJob, ShippedScenarioParses) {
  const AccelSledScenario s = Shipped();
  EXPECT_EQ(s.sled.phases.size(), 8u);
  EXPECT_NEAR(lab::SledProfile(s.sled).duration_s(), 600.0, 1e-9);
  EXPECT_NEAR(s.accelerometer.bias, 50e-6 * kG, 1e-15);
  EXPECT_EQ(s.readout, SledReadout::kVernier);
}

TEST(AccelSledJob, RecoversTheInjectedCoefficientsWithin3Sigma) {
  for (std::uint64_t seed : {1u, 2u}) {
    const AccelSledJobResult r = RunAccelSledJob(Short(seed));
    ASSERT_GT(r.reduction.stations, 100);
    for (const Figure& f : r.figures) {
      if (!f.truth || f.name == "x0") continue;
      EXPECT_LT(std::fabs(f.value - *f.truth), 3 * f.uncertainty + 1e-9 * std::fabs(*f.truth))
          << f.name << " seed " << seed << ": " << f.value << " vs " << *f.truth << " ± "
          << f.uncertainty;
    }
  }
}

TEST(AccelSledJob, ExactWithNoiseOff) {
  AccelSledScenario s = Short(1);
  s.vms.timing_error_s = 0.0;
  const AccelSledJobResult r = RunAccelSledJob(s);
  for (const Figure& f : r.figures) {
    if (!f.truth) continue;
    EXPECT_NEAR(f.value, *f.truth, 1e-5 * std::fabs(*f.truth) + 1e-6) << f.name;
  }
}

// K0 is left out: the binary loop's limit cycle sampled at the telemetry instants reads a
// mean stored velocity that differs between rest and motion (a velocity offset after
// ignition), which biases K0 by ≈ 28 µg here (5.6σ), a systematic the white quantisation
// model does not carry (docs/accelerometer/accelerometer-sled-test.md, known gap).
TEST(AccelSledJob, CountedTelemetryIsWithin4SigmaExceptTheLimitCycleBiasOfK0) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    AccelSledScenario s = Short(seed);
    s.readout = SledReadout::kCounts;
    EXPECT_EQ(SledReductionOptionsOf(s).velocity_quantum, s.accelerometer.pulse_weight);
    const AccelSledJobResult r = RunAccelSledJob(s);
    for (const Figure& f : r.figures) {
      if (!f.truth || f.name == "x0" || f.name == "K0") continue;
      EXPECT_LT(std::fabs(f.value - *f.truth), 4 * f.uncertainty) << f.name << " seed " << seed;
    }
  }
}

// Cross-axis terms injected into the instrument, noise off: the run recovers K' of the closed
// form (reduction::SledApparentCoefficients) exactly, and a second run with the case rolled
// 180° about IA reverses the cross terms, so half the sum of the two is the injected K and
// half the difference of K0 is −N0·g/cos θ (independent of the closed-form function).
TEST(AccelSledJob, CrossAxisTermsAreAbsorbedAndSeparatedByA180DegreeRoll) {
  AccelSledScenario s = Short(1);
  s.vms.timing_error_s = 0.0;
  s.sled.ia_pitch = 3.0 * units::kRadiansPerDegree;
  s.accelerometer.m0 = 200e-6;  // along PA: f_PA = 0 on the sled, no effect at roll 0
  s.accelerometer.m1 = 30e-6 / kG;
  s.accelerometer.n0 = -100e-6;  // 100 µg per g along HA: K0' = K0 + 100 µg/cos θ
  s.accelerometer.n1 = 40e-6 / kG;
  auto k_of = [](const AccelSledJobResult& r) {
    return Eigen::Vector4d(r.reduction.bias.value, r.reduction.scale_error.value,
                           r.reduction.k2.value, r.reduction.k3.value);
  };
  const AccelSledJobResult up = RunAccelSledJob(s);
  const double g = s.site.LocalGravity(), th = s.sled.ia_pitch;
  const Eigen::Vector4d k(s.accelerometer.bias, s.accelerometer.scale_error, s.accelerometer.k2,
                          s.accelerometer.k3);
  const Eigen::Vector4d k_up = k_of(up);
  EXPECT_NEAR(k_up[0], k[0] - s.accelerometer.n0 * g / std::cos(th), 1e-6 * std::fabs(k[0]));
  EXPECT_NEAR(k_up[1],
              k[1] + s.accelerometer.n0 * std::tan(th) - s.accelerometer.n1 * g / std::cos(th),
              1e-5 * std::fabs(k[1]));
  EXPECT_NEAR(k_up[2], k[2] + s.accelerometer.n1 * std::tan(th), 1e-5 * std::fabs(k[2]));
  for (const Figure& f : up.figures) {
    if (f.truth) {
      EXPECT_NEAR(f.value, *f.truth, 1e-5 * std::fabs(*f.truth) + 1e-6) << f.name;
    }
  }
  s.sled.case_roll = std::numbers::pi;
  const Eigen::Vector4d k_down = k_of(RunAccelSledJob(s));
  const Eigen::Vector4d mean = 0.5 * (k_up + k_down);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(mean[j], k[j], 1e-5 * std::fabs(k[j])) << j;
  EXPECT_NEAR(0.5 * (k_up[0] - k_down[0]), -s.accelerometer.n0 * g / std::cos(th),
              1e-5 * std::fabs(s.accelerometer.n0 * g));
}

TEST(AccelSledJob, TheWrittenRecordReducesToTheRunsFigures) {
  const std::string path = std::string(GYROLAB_SOURCE_DIR) + "/scenarios/accel_sled.toml";
  const std::string text = scenario::ReadScenarioText(path);
  const JobOutput run = RunAccelSledScenario(scenario::ParseScenarioDocument(text, path), 3);
  ASSERT_EQ(run.record_file_name, "sled_record.csv");
  std::stringstream csv(run.record_file_text);
  const reduction::SledRecord record = reduction::ParseSledRecordCsv(csv, "sled_record.csv");
  const AccelSledScenario s = ParseAccelSledScenario(text, path);
  const Figures again = reduction::ReduceSledTest(record, SledReductionOptionsOf(s)).ToFigures();
  ASSERT_EQ(again.size(), run.figures.size());
  for (std::size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].name, run.figures[i].name);
    EXPECT_NEAR(again[i].value, run.figures[i].value, 1e-6 * std::fabs(run.figures[i].value))
        << again[i].name;
    if (std::isfinite(run.figures[i].uncertainty)) {
      EXPECT_NEAR(again[i].uncertainty, run.figures[i].uncertainty,
                  1e-6 * run.figures[i].uncertainty)
          << again[i].name;
    }
  }
}

TEST(AccelSledRecord, RoundTripsAndNamesTheLineOfBadRows) {
  const reduction::SledRecord r = SimulateSledRun(Short(1));
  std::stringstream csv;
  reduction::WriteSledRecordCsv(r, csv);
  const reduction::SledRecord back = reduction::ParseSledRecordCsv(csv, "run.csv");
  ASSERT_EQ(back.telemetry_time_s.size(), r.telemetry_time_s.size());
  ASSERT_EQ(back.station_time_s.size(), r.station_time_s.size());
  EXPECT_EQ(back.telemetry_velocity[100], r.telemetry_velocity[100]);
  EXPECT_NEAR(back.station_time_s[10], r.station_time_s[10], 1e-12);

  auto message = [](const std::string& text) {
    std::stringstream in(text);
    try {
      reduction::ParseSledRecordCsv(in, "bad.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("kind,time_s,value\ntelemetry,0,0\ntelemetry,0,1\n").find("bad.csv:3"),
            std::string::npos);
  EXPECT_NE(message("kind,time_s,value\nstation,1,400\nstation,2,200\n").find("out of order"),
            std::string::npos);
  EXPECT_NE(message("kind,time_s,value\nstation,2,200\nstation,1,400\n").find("bad.csv:3"),
            std::string::npos);
  EXPECT_NE(message("kind,time_s,value\nwheel,1,2\n").find("bad.csv:2"), std::string::npos);
  EXPECT_NE(message("time,value\n").find("header"), std::string::npos);
}

TEST(AccelSledScenario, KeyErrorsNameTheLine) {
  auto message = [](const std::string& text) {
    try {
      ParseAccelSledScenario(text, "s.toml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("[scenario]\nprocedure = \"accel-sled\"\n[vms]\nstation_spacing = 3\n")
                .find("s.toml:4"),
            std::string::npos);
  EXPECT_NE(message("[scenario]\nprocedure = \"accel-sled\"\n[sled]\nphase_durations_s = [10, "
                    "10]\nphase_accelerations_g = [1, -2]\n")
                .find("reverse"),
            std::string::npos);
  EXPECT_NE(message("[scenario]\nprocedure = \"accel-sled\"\n[telemetry]\nreadout = \"x\"\n")
                .find("s.toml:4"),
            std::string::npos);
}

}  // namespace
}  // namespace gyrolab::jobs
