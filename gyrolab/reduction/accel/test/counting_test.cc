// Counting-accelerometer tilt reduction on synthetic lab records: counters that read the
// integer part of a known count polynomial Ṅ = K1 (K0 + a + K2 a² + K3 a³) at each sample.
#include "gyrolab/reduction/accel/counting.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"

namespace gyrolab::reduction::accel {
namespace {

constexpr double kG = units::g0.si();

struct Truth {
  double k0 = 5e-4, k1 = 20.0, k2 = 2e-5, k3 = 5e-6;
  double Rate(double a) const { return k1 * (k0 + a + k2 * a * a + k3 * a * a * a); }
};

// 24 dwells every 15°, `dwell_s` each at 10 Hz, the counter reading ⌊N⌋ of a running count
// that starts each dwell at a fractional phase (so the readings are not aligned to counts).
records::TestRecord Record(const Truth& t, double dwell_s) {
  records::TestRecord r;
  r.source = "synthetic.csv";
  records::Channel count{"count", {}}, angle{"head_angle_rad", {}};
  double time = 0.0, n = 0.37;
  const int samples = static_cast<int>(std::round(dwell_s * 10.0)) + 1;
  for (int k = 0; k < 24; ++k) {
    const double a = k * kPi / 12.0;
    const double rate = t.Rate(kG * std::sin(a));
    records::Segment s{"dial " + std::to_string(15 * k), k + 1, r.time_s.size(), 0, {}};
    for (int i = 0; i < samples; ++i) {
      r.time_s.push_back(time + 0.1 * i);
      count.values.push_back(std::floor(n + rate * 0.1 * i));
      angle.values.push_back(a);
    }
    s.end = r.time_s.size();
    r.segments.push_back(s);
    time += 0.1 * samples + 2.0;
    n += rate * 0.1 * (samples - 1) + 0.29;
  }
  r.readouts = {count, angle};
  return r;
}

TEST(CountingReduction, RecoversTheCountPolynomialWithinFourSigmaOfItsQuantisation) {
  const Truth t;
  const records::TestRecord record = Record(t, 60.0);
  const std::vector<CountingDwell> dwells = CountingDwellsFromRecord(record, kG, false);
  ASSERT_EQ(dwells.size(), 24u);
  CountingOptions o;
  o.kind = CountingKind::kPulse;
  const CountingResult r = ReduceCounting(dwells, o);
  // Each dwell's count within one count of ∫Ṅ dt (one counter read at both ends).
  for (const CountingDwell& d : dwells) {
    EXPECT_LT(std::fabs(d.counts - t.Rate(d.specific_force_c.x()) * d.duration_s), 1.0) << d.label;
  }
  // 4σ of the fit's own σ (quantisation only: no noise in the record).
  EXPECT_NEAR(r.K1.value, t.k1, 4.0 * r.K1.uncertainty);
  EXPECT_NEAR(r.K0.value, t.k0, 4.0 * r.K0.uncertainty);
  EXPECT_NEAR(r.K2.value, t.k2, 4.0 * r.K2.uncertainty);
  EXPECT_NEAR(r.K3.value, t.k3, 4.0 * r.K3.uncertainty);
  // σ_q of a dwell = √(1/6)/T.
  EXPECT_NEAR(r.sigmas[0], std::sqrt(1.0 / 6.0) / 60.0, 0.1 * r.sigmas[0]);
}

TEST(CountingReduction, PulseWeightIsTheInverseScaleFactor) {
  CountingResult r;
  r.kind = CountingKind::kPulse;
  r.K1 = {20.0, 0.01};
  r.K0 = r.K2 = r.K3 = {0.0, 0.0};
  r.nominal_pulse_weight = 0.05 / (1.0 + 1e-4);
  for (const Figure& f : r.ToFigures()) {
    if (f.name == "pulse_weight") {
      EXPECT_NEAR(f.value, 5.0, 1e-12);  // cm/s
    }
    if (f.name == "scale_factor_error") {
      EXPECT_NEAR(f.value, -99.99, 1e-6);  // ppm
    }
  }
}

TEST(CountingReduction, EarthRateAboutIaIsOmegaAtTheLatitudeAngle) {
  const double lat = units::RadiansFromDegrees(40.88);
  EXPECT_NEAR(EarthRateAboutIa(lat, lat), earth::kEarthRate, 1e-18);
  EXPECT_NEAR(EarthRateAboutIa(lat, lat + kPi / 2), 0.0, 1e-18);
  // Dial 0: IA north, the horizontal component Ω cos L.
  EXPECT_NEAR(EarthRateAboutIa(lat, 0.0), earth::kEarthRate * std::cos(lat), 1e-18);
}

void ExpectInputError(const records::TestRecord& record, const std::string& fragment) {
  try {
    CountingDwellsFromRecord(record, kG, false);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(CountingReduction, RejectsADuplicatedAngle) {
  records::TestRecord r = Record(Truth{}, 5.0);
  std::fill(r.readouts[1].values.begin() + static_cast<long>(r.segments[3].begin),
            r.readouts[1].values.begin() + static_cast<long>(r.segments[3].end),
            r.readouts[1].values[r.segments[1].begin]);
  ExpectInputError(r, "duplicates position 2");
}

TEST(CountingReduction, RejectsACounterReset) {
  records::TestRecord r = Record(Truth{}, 5.0);
  const records::Segment& s = r.segments[6];  // 90°: about +196 counts/s
  for (std::size_t i = s.begin + 20; i < s.end; ++i) r.readouts[0].values[i] -= 100000.0;
  ExpectInputError(r, "counter reset");
}

TEST(CountingReduction, RejectsDwellsShorterThanOneCount) {
  Truth t;
  t.k1 = 0.0;  // a counter that never moves: every dwell is shorter than one count
  ExpectInputError(Record(t, 5.0), "no dwell counted a whole count");
}

TEST(CountingReduction, RejectsAMissingCountChannelAndTimes) {
  records::TestRecord r = Record(Truth{}, 5.0);
  r.readouts[0].quantity = "counts";
  ExpectInputError(r, "readout_count_si");
  records::TestRecord untimed = Record(Truth{}, 5.0);
  untimed.time_s.clear();
  ExpectInputError(untimed, "time_s");
}

TEST(CountingReduction, UnknownKindNamesTheKnownOnes) {
  EXPECT_THROW(ParseCountingKind("strings"), InputError);
  EXPECT_EQ(ParseCountingKind("piga"), CountingKind::kPiga);
}

}  // namespace
}  // namespace gyrolab::reduction::accel
