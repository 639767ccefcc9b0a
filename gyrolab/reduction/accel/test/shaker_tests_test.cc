// Frequency response and capture limits from synthetic shaker records: exact sines through a
// second-order loop (core/second_order.h), clipped at a current limit, with a pendulum angle
// reaching its stops.
#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/second_order.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/accel/capture_limits.h"
#include "gyrolab/reduction/accel/frequency_response.h"

namespace gyrolab::reduction::accel {
namespace {

const double kG = units::g0.si();
constexpr double kScale = 1.5e-3 / units::g0.si();  // S, A per m/s² (1.5 mA/g)
constexpr double kWn = kTwoPi * 500.0, kZeta = 0.3;
constexpr double kThetaPerA = 5e-5 / units::g0.si();  // static hang-off, rad per m/s²

std::complex<double> Loop(double f_hz) {
  return kScale * second_order::FrequencyResponse(kZeta, kWn, kTwoPi * f_hz);
}

struct Dwell {
  double f_hz, amplitude;
};

// Sines a(t) = A sin ωt, i(t) = Re(T A e^{j(ωt − π/2)}) clipped at ±i_max, θ = i/(S/θ_a) (G = 1:
// Θ/a = T θ_a/S) clipped at ±θ_stop; 20 kHz for 0.1 s per dwell, optional current noise.
records::TestRecord Record(const std::vector<Dwell>& dwells, double i_max = 1.0,
                           double theta_stop = 1.0, double noise_A = 0.0) {
  records::TestRecord r;
  r.readouts = {
      {"table_acceleration_ia_mps2", {}}, {"torquer_current", {}}, {"pendulum_angle_rad", {}}};
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, noise_A);
  const double dt = 5e-5;
  for (std::size_t k = 0; k < dwells.size(); ++k) {
    records::Segment s;
    s.label = "dwell " + std::to_string(k + 1);
    s.position = static_cast<int>(k) + 1;
    s.begin = r.time_s.size();
    const double w = kTwoPi * dwells[k].f_hz;
    const std::complex<double> t = Loop(dwells[k].f_hz);
    for (int n = 0; n < 2000; ++n) {
      const double time = 0.15 * static_cast<double>(k) + n * dt;
      const std::complex<double> e = std::polar(dwells[k].amplitude, w * time - kTwoPi / 4);
      const double i = (t * e).real();
      r.time_s.push_back(time);
      r.readouts[0].values.push_back(e.real());
      r.readouts[1].values.push_back(std::clamp(i, -i_max, i_max) +
                                     (noise_A > 0 ? normal(rng) : 0.0));
      r.readouts[2].values.push_back(std::clamp(i * kThetaPerA / kScale, -theta_stop, theta_stop));
    }
    s.end = r.time_s.size();
    r.segments.push_back(s);
  }
  return r;
}

std::vector<Dwell> Frequencies(std::vector<double> f, double a = kG) {
  std::vector<Dwell> d;
  for (double x : f) d.push_back({x, a});
  return d;
}

const std::vector<double> kFrequencies = {20,  50,  100, 200, 300, 400,
                                          450, 500, 600, 700, 800, 1000};

TEST(AccelFrequencyResponse, NoiseFreeSinesGiveTheLoopsDbPhaseAndSecondOrderParameters) {
  AccelFrequencyResponseOptions o;
  o.scale_factor = kScale;
  const auto r = ReduceAccelFrequencyResponse(Record(Frequencies(kFrequencies)), o);
  ASSERT_EQ(r.points.size(), kFrequencies.size());
  for (std::size_t k = 0; k < kFrequencies.size(); ++k) {
    const std::complex<double> t = Loop(kFrequencies[k]);
    // Exact sines: the fits are exact to round-off.
    EXPECT_NEAR(r.points[k].gain_db, 20 * std::log10(std::abs(t) / kScale), 1e-9);
    EXPECT_NEAR(r.points[k].phase_rad, std::arg(t), 1e-9);
  }
  // The peak test frequency of ω_n √(1 − 2ζ²) = 453 Hz: 450 Hz.
  EXPECT_EQ(r.resonant_frequency_hz, r.points[6].frequency_hz);
  EXPECT_NEAR(r.resonant_rise_db.value, r.points[6].gain_db, 1e-12);
  // Bandwidth: the (log f, dB) interpolation between 700 and 800 Hz of the exact points.
  ASSERT_TRUE(r.has_bandwidth);
  const double d0 = 20 * std::log10(std::abs(Loop(700)) / kScale);
  const double d1 = 20 * std::log10(std::abs(Loop(800)) / kScale);
  const double expected = 700 * std::pow(800.0 / 700.0, (-3 - d0) / (d1 - d0));
  EXPECT_NEAR(r.bandwidth_hz.value, expected, 1e-6);
  // The exact −3 dB frequency of the second-order loop, ω_n √(1 − 2ζ² + √((1 − 2ζ²)² + 1)):
  // the interpolation is within 0.01 Hz of it on this grid (727 Hz).
  const double q = 1 - 2 * kZeta * kZeta;
  EXPECT_NEAR(r.bandwidth_hz.value, 500 * std::sqrt(q + std::sqrt(q * q + 1)), 0.1);
  EXPECT_NEAR(r.sensitivity.value / kScale, 1.0, 1e-7);
  EXPECT_NEAR(r.natural_frequency.value / kWn, 1.0, 1e-7);
  EXPECT_NEAR(r.damping_ratio.value / kZeta, 1.0, 1e-7);
  EXPECT_NEAR(r.flat_band_gain_db.value, 20 * std::log10(std::abs(Loop(20)) / kScale), 1e-9);
}

TEST(AccelFrequencyResponse, NoisyCurrentsStayWithinFourSigmaOfTheLoop) {
  // 1 µA rms on a 1.5 mA sine: σ_dB ≈ 8.7 · 1e-6/1.5e-3 · √(2/2000) ≈ 1.8e-4 dB.
  AccelFrequencyResponseOptions o;
  o.scale_factor = kScale;
  const auto r = ReduceAccelFrequencyResponse(Record(Frequencies(kFrequencies), 1, 1, 1e-6), o);
  for (std::size_t k = 0; k < kFrequencies.size(); ++k) {
    const std::complex<double> t = Loop(kFrequencies[k]);
    EXPECT_NEAR(r.points[k].gain_db, 20 * std::log10(std::abs(t) / kScale),
                4 * r.points[k].gain_db_sigma);
    EXPECT_NEAR(r.points[k].phase_rad, std::arg(t), 4 * r.points[k].phase_sigma);
  }
  EXPECT_NEAR(r.natural_frequency.value, kWn, 4 * r.natural_frequency.uncertainty);
  EXPECT_NEAR(r.damping_ratio.value, kZeta, 4 * r.damping_ratio.uncertainty);
}

TEST(AccelFrequencyResponse, RefusesFrequenciesNotIncreasingShortAndClippedSegments) {
  auto message = [](const records::TestRecord& rec, AccelFrequencyResponseOptions o = {}) {
    try {
      ReduceAccelFrequencyResponse(rec, o);
    } catch (const ReductionError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(Record(Frequencies({20, 100, 100, 200}))).find("'dwell 3'"), std::string::npos);
  EXPECT_NE(message(Record(Frequencies({20, 200, 100}))).find("increasing frequency"),
            std::string::npos);
  records::TestRecord shortened = Record(Frequencies({20, 100, 200}));
  shortened.segments[1].end = shortened.segments[1].begin + 1;
  EXPECT_NE(message(shortened).find("'dwell 2' has 1 sample"), std::string::npos);
  AccelFrequencyResponseOptions limited;
  limited.current_limit = 2e-3;  // the 450 Hz dwell peaks at 2.6 mA
  EXPECT_NE(
      message(Record(Frequencies({20, 100, 450}), 2e-3), limited).find("'dwell 3' is saturated"),
      std::string::npos);
  records::TestRecord missing = Record(Frequencies({20, 100, 200}));
  missing.readouts.erase(missing.readouts.begin());
  EXPECT_THROW(ReduceAccelFrequencyResponse(missing), InputError);
}

TEST(CaptureLimits, ClippingOnsetIsTheCurrentLimitOverTheGainWithinTheStaircaseStep) {
  const double i_max = 40e-3;
  std::vector<Dwell> d;
  for (double f : {20.0, 450.0}) {
    for (double g = 10; g <= 40; g += 2) d.push_back({f, g * kG});
  }
  CaptureLimitsOptions o;
  o.current_limit = i_max;
  o.stop_angle = 1.0;  // never reached
  const auto r = ReduceCaptureLimits(Record(d, i_max), o);
  ASSERT_EQ(r.staircases.size(), 2u);
  for (const CaptureStaircase& c : r.staircases) {
    const double truth = i_max / std::abs(Loop(c.frequency_hz));
    ASSERT_TRUE(c.amplifier.reached);
    EXPECT_LT(c.amplifier.last_below, truth);
    EXPECT_GE(c.amplifier.first_step, truth);
    // Exact sines with no offset: the extrapolation is exact.
    EXPECT_NEAR(c.amplifier.extrapolated.value / truth, 1.0, 1e-9);
    EXPECT_FALSE(c.stops.reached);
  }
}

TEST(CaptureLimits, StopsBeforeTheAmplifierLimitGiveTheStopAmplitude) {
  // θ_stop 0.63 mrad: at 20 Hz the linear stop amplitude is ≈ 12.6 g, below i_max/S = 26.7 g.
  const double theta_stop = 6.3e-4;
  std::vector<Dwell> d;
  for (double g = 4; g <= 20; g += 2) d.push_back({20.0, g * kG});
  CaptureLimitsOptions o;
  o.current_limit = 40e-3;
  o.stop_angle = theta_stop;
  const auto r = ReduceCaptureLimits(Record(d, 40e-3, theta_stop), o);
  ASSERT_EQ(r.staircases.size(), 1u);
  const CaptureStaircase& c = r.staircases[0];
  const double truth = theta_stop / std::abs(Loop(20) * kThetaPerA / kScale);
  ASSERT_TRUE(c.stops.reached);
  EXPECT_LT(c.stops.last_below, truth);
  EXPECT_GE(c.stops.first_step, truth);
  EXPECT_NEAR(c.stops.extrapolated.value / truth, 1.0, 1e-9);
  EXPECT_TRUE(c.capture_loss.reached);
}

TEST(CaptureLimits, RefusesAStaircaseNotSteppingUpAndAFrequencyComingBack) {
  CaptureLimitsOptions o;
  o.current_limit = 40e-3;
  EXPECT_THROW(ReduceCaptureLimits(Record({{20, 10 * kG}, {20, 8 * kG}}), o), ReductionError);
  EXPECT_THROW(ReduceCaptureLimits(Record({{20, 10 * kG}, {200, 10 * kG}, {20, 12 * kG}}), o),
               ReductionError);
  o.current_limit = 0;
  EXPECT_THROW(o.Validate(), ParameterError);
}

}  // namespace
}  // namespace gyrolab::reduction::accel
