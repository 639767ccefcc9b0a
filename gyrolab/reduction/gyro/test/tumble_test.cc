#include "gyrolab/reduction/gyro/tumble.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"

namespace gyrolab::reduction {
namespace {

namespace u = gyrolab::units;

struct Gyro {
  double R = (0.01 * u::deg_per_h).si();
  double U_i = (0.015 * u::deg_per_h).si() / 9.8;  // per m/s²
  double U_s = (-0.02 * u::deg_per_h).si() / 9.8;
  double S = (0.002 * u::deg_per_h).si() / (9.8 * 9.8);
  double third = 0.0;  // an unmodelled cos 3θ term, rad/s
  double K = (0.6 * u::deg_per_h / u::mA).si();
};

// Rate output as a function of θ: the closed forms of docs/gyro/tumble-test.md, evaluated as the
// harmonic series y = a0 + Σ (a_k cos kθ + b_k sin kθ).
std::vector<double> Coefficients(const Gyro& gy, TumbleConfiguration c, double lat, double g) {
  const bool polar = c == TumbleConfiguration::kPolar;
  const double G = polar ? g * std::cos(lat) : g;
  const double we = earth::kEarthRate;
  return {gy.R,
          (polar ? 0.0 : we * std::sin(lat)) + gy.U_s * G,
          (polar ? 0.0 : -we * std::cos(lat)) + gy.U_i * G,
          0.0,
          gy.S * G * G / 2.0,
          gy.third,
          0.0};
}

// Mean of the series over [t0, t1] of linear motion (exact: the integrating readout).
double IntervalMean(const std::vector<double>& c, double t0, double t1) {
  double y = c[0];
  for (int k = 1; 2 * k < static_cast<int>(c.size()); ++k) {
    const auto i = static_cast<std::size_t>(2 * k - 1);
    if (t1 == t0) {
      y += c[i] * std::cos(k * t0) + c[i + 1] * std::sin(k * t0);
    } else {
      y += (c[i] * (std::sin(k * t1) - std::sin(k * t0)) -
            c[i + 1] * (std::cos(k * t1) - std::cos(k * t0))) /
           (k * (t1 - t0));
    }
  }
  return y;
}

struct Synthetic {
  TumbleConfiguration configuration = TumbleConfiguration::kPolar;
  int revolutions = 2;
  bool both = true;
  int samples_per_revolution = 600;  // 10 Hz at 6 °/s
  double noise = 0.0;                // white rate noise per sample, rad/s
  std::uint32_t seed = 1;
  double lag_s = 0.0;  // the readout lags the table by this time
};

records::TestRecord Continuous(const Gyro& gy, const Synthetic& s) {
  records::TestRecord r;
  r.procedure = TumbleProcedureName(s.configuration);
  r.site.latitude_rad = units::RadiansFromDegrees(40.88);
  const auto c = Coefficients(gy, s.configuration, r.site.latitude_rad, r.site.LocalGravity());
  r.readouts = {{"torquer_current", {}}, {"table_angle_rad", {}}};
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> normal;
  const double period = 0.1, rate = 2 * kPi / (s.samples_per_revolution * period);
  int position = 0;
  double t = 0.0;
  for (int direction : {+1, -1}) {
    if (direction < 0 && !s.both) break;
    double theta = 0.3 * direction;
    for (int rev = 0; rev < s.revolutions; ++rev) {
      records::Segment seg;
      seg.position = ++position;
      seg.label = "revolution " + std::to_string(position);
      seg.begin = r.time_s.size();
      for (int k = 0; k < s.samples_per_revolution; ++k) {
        const double next = theta + direction * rate * period;
        const double lag = direction * rate * s.lag_s;
        const double y = IntervalMean(c, theta - lag, next - lag) + s.noise * normal(rng);
        r.time_s.push_back(t += period);
        r.readouts[0].values.push_back(y / gy.K);
        r.readouts[1].values.push_back(std::fmod(next + 100 * kPi, 2 * kPi));  // wrapped
        theta = next;
      }
      seg.end = r.time_s.size();
      r.segments.push_back(seg);
    }
  }
  return r;
}

TumbleOptions Options(const Gyro& gy) {
  TumbleOptions o;
  o.scale_factor = gy.K;
  return o;
}

void ExpectRecovers(const Gyro& gy, const TumbleResult& r, double tolerance, double g) {
  EXPECT_NEAR(r.fixed_drift.value, gy.R, tolerance);
  EXPECT_NEAR(r.mass_unbalance_ia.value, gy.U_i * g, tolerance);
  EXPECT_NEAR(r.mass_unbalance_sa.value, -gy.U_s * g, tolerance);
  EXPECT_NEAR(r.anisoelastic_is.value * g * g, gy.S * g * g, 2 * tolerance);
  EXPECT_NEAR(r.anisoelastic_ii_minus_ss.value * g * g, 0.0, 2 * tolerance);
}

TEST(TumbleReduction, PolarContinuousIsExactWithoutNoise) {
  const Gyro gy;
  const records::TestRecord record = Continuous(gy, {});
  const TumbleResult r = ReduceTumbleTest(record, Options(gy));
  EXPECT_EQ(r.revolutions_positive, 2);
  EXPECT_EQ(r.revolutions_negative, 2);
  ExpectRecovers(gy, r, 1e-15, record.site.LocalGravity());
  EXPECT_FALSE(std::isfinite(r.scale_factor_check.value));
  for (const auto& h : r.harmonics) EXPECT_FALSE(h.significant);
}

TEST(TumbleReduction, EquatorialChecksTheScaleFactorAgainstEarthRate) {
  const Gyro gy;
  Synthetic s;
  s.configuration = TumbleConfiguration::kEquatorial;
  const records::TestRecord record = Continuous(gy, s);
  TumbleOptions o = Options(gy);
  o.known_mass_unbalance = Eigen::Vector2d(gy.U_i, gy.U_s);
  const TumbleResult r = ReduceTumbleTest(record, o);
  ExpectRecovers(gy, r, 1e-14, record.site.LocalGravity());
  EXPECT_NEAR(r.scale_factor_check.value / gy.K, 1.0, 1e-10);
  // Read through a nominal K 1 % high, the check finds the true K.
  // (The polar run read through the same nominal K reports ρ = 1.01 times the mass unbalance.)
  o.scale_factor = 1.01 * gy.K;
  o.known_mass_unbalance = 1.01 * Eigen::Vector2d(gy.U_i, gy.U_s);
  EXPECT_NEAR(ReduceTumbleTest(record, o).scale_factor_check.value / gy.K, 1.0, 1e-10);
  // Without the polar mass unbalance the check carries its share (≈ MU/ω_e).
  o.known_mass_unbalance.reset();
  const TumbleResult alone = ReduceTumbleTest(record, o);
  EXPECT_NEAR(alone.scale_factor_check.value / gy.K, 1.0, 3e-3);
  EXPECT_FALSE(alone.quality_flags.empty());
}

TEST(TumbleReduction, CwAndCcwCancelTheReadoutLag) {
  const Gyro gy;
  Synthetic s;
  s.configuration = TumbleConfiguration::kEquatorial;
  s.lag_s = 3e-3;
  const records::TestRecord record = Continuous(gy, s);
  const double g = record.site.LocalGravity();
  const TumbleResult r = ReduceTumbleTest(record, Options(gy));
  // The lag turns the earth-rate harmonic by ±ωτ; the mean keeps cos(ωτ) ≈ 1 − 5e-8 of it.
  EXPECT_NEAR(r.mass_unbalance_sa.value, -gy.U_s * g, 1e-11);
  EXPECT_NEAR(r.lag_time.value, 3e-3, 1e-9);
  s.both = false;
  const TumbleResult one = ReduceTumbleTest(Continuous(gy, s), Options(gy));
  EXPECT_GT(std::fabs(one.mass_unbalance_sa.value + gy.U_s * g), 1e-9);
}

TEST(TumbleReduction, ThirdHarmonicIsFlaggedAsUnmodelled) {
  Gyro gy;
  gy.third = (0.01 * u::deg_per_h).si();
  Synthetic s;
  s.noise = (0.001 * u::deg_per_h).si();
  const TumbleResult r = ReduceTumbleTest(Continuous(gy, s), Options(gy));
  EXPECT_TRUE(r.harmonics[2].significant);
  EXPECT_FALSE(r.harmonics[3].significant);
  bool flagged = false;
  for (const auto& f : r.quality_flags) flagged |= f.find("harmonic 3") != std::string::npos;
  EXPECT_TRUE(flagged);
}

// With white noise the estimates fall within 3σ of the truth, and the reported σ is right:
// the normalised errors over seeds have unit variance (within sampling error).
TEST(TumbleReduction, NoisyRecordsWithinThreeSigmaOverSeeds) {
  const Gyro gy;
  double chi2 = 0.0;
  int count = 0;
  for (auto configuration : {TumbleConfiguration::kPolar, TumbleConfiguration::kEquatorial}) {
    for (std::uint32_t seed = 1; seed <= 8; ++seed) {
      Synthetic s;
      s.configuration = configuration;
      s.noise = (0.02 * u::deg_per_h).si();
      s.seed = seed;
      const records::TestRecord record = Continuous(gy, s);
      const double g = record.site.LocalGravity();
      TumbleOptions o = Options(gy);
      o.known_mass_unbalance = Eigen::Vector2d(gy.U_i, gy.U_s);
      const TumbleResult r = ReduceTumbleTest(record, o);
      const std::pair<Estimate, double> checks[] = {{r.fixed_drift, gy.R},
                                                    {r.mass_unbalance_ia, gy.U_i * g},
                                                    {r.mass_unbalance_sa, -gy.U_s * g},
                                                    {r.anisoelastic_is, gy.S}};
      for (const auto& [e, truth] : checks) {
        ASSERT_GT(e.uncertainty, 0.0);
        const double z = (e.value - truth) / e.uncertainty;
        EXPECT_LT(std::fabs(z), 3.0) << "seed " << seed;
        chi2 += z * z;
        ++count;
      }
    }
  }
  EXPECT_NEAR(chi2 / count, 1.0, 0.45);
}

// Revolutions of n equal steps; with `both_ways` the second half steps backwards (CW).
records::TestRecord Steps(const Gyro& gy, int n, int revolutions, double spacing_error = 0.0,
                          bool both_ways = false) {
  records::TestRecord r;
  r.procedure = "tumble-polar";
  r.site.latitude_rad = units::RadiansFromDegrees(40.88);
  const auto c =
      Coefficients(gy, TumbleConfiguration::kPolar, r.site.latitude_rad, r.site.LocalGravity());
  r.readouts = {{"torquer_current", {}}, {"table_angle_rad", {}}};
  int position = 0;
  for (int rev = 0; rev < revolutions; ++rev) {
    for (int k = 0; k < n; ++k) {
      const double sense = both_ways && 2 * rev >= revolutions ? -1.0 : 1.0;
      double theta = sense * 2 * kPi * k / n;
      if (k == 1) theta += spacing_error;
      records::Segment seg;
      seg.position = ++position;
      seg.label = "step " + std::to_string(position);
      seg.begin = r.time_s.size();
      for (int j = 0; j < 30; ++j) {
        r.time_s.push_back(static_cast<double>(r.time_s.size()));
        r.readouts[0].values.push_back(IntervalMean(c, theta, theta) / gy.K);
        r.readouts[1].values.push_back(theta);
      }
      seg.end = r.time_s.size();
      r.segments.push_back(seg);
    }
  }
  return r;
}

TEST(TumbleReduction, EqualStepsAreExactWithoutNoise) {
  const Gyro gy;
  const records::TestRecord record = Steps(gy, 12, 2);
  const TumbleResult r = ReduceTumbleTest(record, Options(gy));
  EXPECT_TRUE(r.stepped);
  EXPECT_EQ(r.steps_per_revolution, 12);
  ExpectRecovers(gy, r, 1e-15, record.site.LocalGravity());
  EXPECT_EQ(r.revolutions_positive, 2);
  EXPECT_EQ(r.revolutions_negative, 0);
}

TEST(TumbleReduction, StepsBothWaysAreSplitIntoCcwAndCwRevolutions) {
  const Gyro gy;
  const records::TestRecord record = Steps(gy, 12, 4, 0.0, true);
  const TumbleResult r = ReduceTumbleTest(record, Options(gy));
  EXPECT_TRUE(r.stepped);
  EXPECT_EQ(r.revolutions_positive, 2);
  EXPECT_EQ(r.revolutions_negative, 2);
  EXPECT_TRUE(std::isnan(r.lag_time.value));  // a still table has no loop lag
  ExpectRecovers(gy, r, 1e-15, record.site.LocalGravity());
}

std::string MessageOf(const records::TestRecord& record, const TumbleOptions& o) {
  try {
    ReduceTumbleTest(record, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TumbleReduction, BadRecordsAreRejectedWithTheirFix) {
  const Gyro gy;
  const TumbleOptions o = Options(gy);
  // Not a whole revolution: drop the last 20 samples of revolution 1.
  records::TestRecord short_rev = Continuous(gy, {});
  short_rev.segments[0].end -= 20;
  EXPECT_NE(MessageOf(short_rev, o).find("must cover 360°"), std::string::npos);
  // A missing revolution.
  records::TestRecord missing = Continuous(gy, {});
  missing.segments.erase(missing.segments.begin() + 1);
  EXPECT_NE(MessageOf(missing, o).find("revolution (or step) 2 is missing"), std::string::npos);
  // Unequal steps.
  EXPECT_NE(MessageOf(Steps(gy, 12, 1, 0.05), o).find("unequal step spacing"), std::string::npos);
  // Steps not making whole revolutions.
  records::TestRecord partial = Steps(gy, 12, 2);
  partial.segments.pop_back();
  EXPECT_NE(MessageOf(partial, o).find("not whole revolutions"), std::string::npos);
  // No axis stated.
  records::TestRecord unnamed = Continuous(gy, {});
  unnamed.procedure = "tumble";
  EXPECT_NE(MessageOf(unnamed, o).find("tumble-polar"), std::string::npos);
  // Missing table angle channel.
  records::TestRecord no_angle = Continuous(gy, {});
  no_angle.readouts.pop_back();
  EXPECT_THROW(ReduceTumbleTest(no_angle, o), InputError);
}

}  // namespace
}  // namespace gyrolab::reduction
