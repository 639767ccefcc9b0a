#include "gyrolab/reduction/gyro/servo.h"

#include <cmath>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/records/servo_positions.h"
#include "gyrolab/reduction/gyro/torquer_linearity.h"

namespace gyrolab::reduction {
namespace {

constexpr double kDegPerHour = units::deg_per_h.si();

struct Coefficients {
  double r_iav, r_savn, r_savs, mu_ia, mu_sa;  // rad/s
};

// A record whose table angle turns at the closed-form rate of each servo position about a
// vertical IA (positions 1, 2: exact) or a horizontal IA with MU_IA·cos φ (positions 3-6,
// integrated exactly: dφ/dt = −S(φ)), sampled at 10 Hz.
records::TestRecord SyntheticServoRecord(const Coefficients& c, int series, double alpha) {
  records::TestRecord rec;
  rec.procedure = "six-position-servo";
  rec.site = earth::Site::AtDegrees(40.88);
  const double lat = rec.site.latitude_rad;
  const double v = earth::kEarthRate * std::sin(lat), h = earth::kEarthRate * std::cos(lat);
  rec.readouts.push_back({"table_angle_rad", {}});
  double t = 0;
  for (int s = 1; s <= series; ++s) {
    for (int p = 1; p <= 6; ++p) {
      records::Segment seg;
      seg.position = records::ServoSegmentCode(s, p);
      seg.label = records::ServoPositionLabel(p);
      seg.orientation = records::ServoPositionOrientation(p);
      seg.begin = rec.time_s.size();
      auto rate = [&](double phi) {
        const double cs = std::cos(phi);
        switch (p) {
          case 1:
            return v + c.r_iav - c.mu_sa;
          case 2:
            return -v + c.r_iav + c.mu_sa;
          case 3:
            return h + c.r_savn + c.mu_ia * cs;
          case 4:
            return h + c.r_savn - c.mu_ia * cs;
          case 5:
            return -h + c.r_savs + c.mu_ia * cs;
          default:
            return -h + c.r_savs - c.mu_ia * cs;
        }
      };
      double phi = 0;
      const double dt = 0.1;
      const double duration = 8 * alpha / std::fabs(rate(0.0));
      for (double tau = 0; tau < duration; tau += dt) {
        rec.time_s.push_back(t + tau);
        rec.readouts[0].values.push_back(phi);
        // RK4 substeps of dφ/dt = −S(φ).
        const int n = 20;
        const double hh = dt / n;
        for (int k = 0; k < n; ++k) {
          const double k1 = -rate(phi), k2 = -rate(phi + hh / 2 * k1),
                       k3 = -rate(phi + hh / 2 * k2), k4 = -rate(phi + hh * k3);
          phi += hh / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
      }
      t += duration + 10;
      seg.end = rec.time_s.size();
      rec.segments.push_back(seg);
    }
  }
  return rec;
}

TEST(ServoTestReduction, RecoversTheCoefficientsOfTheTorqueSum) {
  const Coefficients c{0.01 * kDegPerHour, 0.012 * kDegPerHour, 0.008 * kDegPerHour,
                       0.5 * kDegPerHour, -0.3 * kDegPerHour};
  ServoReductionOptions o;
  o.precise_angle_rad = units::RadiansFromDegrees(0.5);  // large: c̄ matters
  const ServoTestResult r = ReduceServoTest(SyntheticServoRecord(c, 2, o.precise_angle_rad), o);
  ASSERT_EQ(r.series.size(), 2u);
  EXPECT_NEAR(r.R_IAV.value / kDegPerHour, 0.01, 1e-9);
  EXPECT_NEAR(r.R_SAVN.value / kDegPerHour, 0.012, 1e-6);
  EXPECT_NEAR(r.R_SAVS.value / kDegPerHour, 0.008, 1e-6);
  EXPECT_NEAR(r.MU_IA.value / kDegPerHour, 0.5, 1e-6);
  EXPECT_NEAR(r.MU_SA.value / kDegPerHour, -0.3, 1e-9);
  EXPECT_EQ(r.timings.size(), 60u);
  // Only the cos φ trend over the 3° the table turns: MU_IA·(1 − cos 3°) ≈ 7e-4 °/h.
  EXPECT_LT(r.short_term_sigma / kDegPerHour, 1e-3);
}

TEST(ServoTestReduction, NamesAMissingOrRepeatedPositionAndAShortSegment) {
  const Coefficients c{0, 0, 0, 0, 0};
  ServoReductionOptions o;
  o.precise_angle_rad = units::RadiansFromDegrees(0.01);
  records::TestRecord rec = SyntheticServoRecord(c, 1, o.precise_angle_rad);
  rec.source = "lab.csv";
  records::TestRecord repeated = rec;
  repeated.segments[3].position = 12;
  try {
    ReduceServoTest(repeated, o);
    FAIL();
  } catch (const ReductionError& e) {
    EXPECT_NE(std::string(e.what()).find("series 1 position 2 appears twice"), std::string::npos)
        << e.what();
  }
  records::TestRecord bad = rec;
  bad.segments[0].position = 7;
  EXPECT_THROW(ReduceServoTest(bad, o), ReductionError);
  ServoReductionOptions wide = o;
  wide.precise_angle_rad *= 10;
  try {
    ReduceServoTest(rec, wide);
    FAIL();
  } catch (const ReductionError& e) {
    EXPECT_NE(std::string(e.what()).find("lab.csv: segment"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("record longer"), std::string::npos) << e.what();
  }
  ServoReductionOptions none = o;
  none.precise_angle_rad = 0;
  EXPECT_THROW(ReduceServoTest(rec, none), ParameterError);
}

records::TestRecord SyntheticTorquerRecord(double K, double k3, double s0, double i0,
                                           const std::vector<double>& steps) {
  records::TestRecord rec;
  rec.procedure = "torquer-linearity";
  rec.site = earth::Site::AtDegrees(40.88);
  rec.readouts = {{"table_angle_rad", {}}, {"torquer_current", {}}};
  std::vector<double> levels = {i0};
  for (double d : steps) {
    levels.push_back(i0 + d);
    levels.push_back(i0 - d);
  }
  double t = 0;
  for (std::size_t l = 0; l < levels.size(); ++l) {
    const double i = levels[l];
    const double rate = s0 - K * (i + k3 * i * i * i);
    records::Segment seg;
    seg.position = static_cast<int>(l) + 1;
    seg.label = "level " + std::to_string(l + 1);
    seg.begin = rec.time_s.size();
    for (int k = 0; k < 100; ++k) {
      rec.time_s.push_back(t + 0.1 * k);
      rec.readouts[0].values.push_back(0.3 - rate * 0.1 * k);
      rec.readouts[1].values.push_back(i);
    }
    seg.end = rec.time_s.size();
    rec.segments.push_back(seg);
    t += 20;
  }
  return rec;
}

TEST(TorquerLinearityReduction, RecoversScaleFactorCubicAndAsymmetry) {
  const double K = 0.6 * kDegPerHour / 1e-3, k3 = 0.05, s0 = 9.8 * kDegPerHour, i0 = 0.0164;
  const std::vector<double> steps = {0.005, 0.01, 0.02, 0.04, 0.08};
  const TorquerLinearityResult r =
      ReduceTorquerLinearity(SyntheticTorquerRecord(K, k3, s0, i0, steps));
  EXPECT_NEAR(r.K.value / K, 1.0, 1e-10);
  EXPECT_NEAR(r.k3.value, k3, 1e-8);
  EXPECT_NEAR(r.null_rate.value / s0, 1.0, 1e-10);
  ASSERT_EQ(r.pairs.size(), 5u);
  for (const auto& p : r.pairs) {
    EXPECT_NEAR(p.scale_factor / K, 1 + k3 * (3 * i0 * i0 + p.step_A * p.step_A), 1e-10);
  }
  // K₊ − K₋ = 6 K k3 i0 ⟨Δ⟩ for the cubic.
  double mean_step = 0;
  for (double d : steps) mean_step += d / 5;
  const double expected = 6 * k3 * i0 * mean_step;  // relative to K, first order
  EXPECT_NEAR(r.asymmetry, expected, 0.02 * expected);
  EXPECT_GT(r.nonlinearity, 0.0);
}

TEST(TorquerLinearityReduction, RejectsAnUnpairedLevel) {
  records::TestRecord rec = SyntheticTorquerRecord(1e-3, 0, 1e-5, 0.01, {0.005, 0.01});
  rec.source = "t.csv";
  // Drop level 3 (i0 − 5 mA).
  records::TestRecord cut;
  cut.procedure = rec.procedure;
  cut.site = rec.site;
  cut.source = rec.source;
  cut.readouts = {{"table_angle_rad", {}}, {"torquer_current", {}}};
  for (std::size_t s = 0; s < rec.segments.size(); ++s) {
    if (s == 2) continue;
    records::Segment seg = rec.segments[s];
    const std::size_t begin = cut.time_s.size();
    for (std::size_t k = seg.begin; k < seg.end; ++k) {
      cut.time_s.push_back(rec.time_s[k]);
      for (int c = 0; c < 2; ++c)
        cut.readouts[static_cast<std::size_t>(c)].values.push_back(
            rec.readouts[static_cast<std::size_t>(c)].values[k]);
    }
    seg.begin = begin;
    seg.end = cut.time_s.size();
    cut.segments.push_back(seg);
  }
  try {
    ReduceTorquerLinearity(cut);
    FAIL();
  } catch (const ReductionError& e) {
    EXPECT_NE(std::string(e.what()).find("no partner"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gyrolab::reduction
