// Frequency-response reduction round-tripped from the closed-form transfer function (eq 27):
// exact with noise off, within 3σ of its own uncertainty over several seeds with noise on.
#include "gyrolab/reduction/gyro/frequency_response.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/second_order.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/common/sine_fit.h"

namespace gyrolab::reduction {
namespace {

struct Truth {
  double s = units::DegreesFromRadians(0.05) * 4.5;  // V per rad/s (4.5 V/deg · H/K)
  double wn = kTwoPi * 30.0;
  double zeta = 0.5;
};

records::TestRecord Synthetic(const Truth& tr, const std::vector<double>& freqs, double noise_v,
                              std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01;
  records::TestRecord r;
  r.procedure = "frequency-response";
  const double dt = 1.0 / 2000.0, rate_amp = 0.2;  // 0.2 rad/s input rate amplitude
  double t0 = 0;
  int position = 1;
  for (double f : freqs) {
    const double w = kTwoPi * f, a = rate_amp / w;
    const auto g = tr.s * second_order::FrequencyResponse(tr.zeta, tr.wn, w);
    const int n = static_cast<int>(std::ceil(std::max(10.0 / f, 0.5) / dt));
    records::Segment seg;
    seg.label = "f " + std::to_string(f);
    seg.position = position++;
    seg.begin = r.time_s.size();
    for (int k = 0; k < n; ++k) {
      const double t = t0 + k * dt;
      r.time_s.push_back(t);
      if (r.readouts.empty()) r.readouts = {{"table_angle_rad", {}}, {"pickoff_voltage_V", {}}};
      r.readouts[0].values.push_back(a * std::sin(w * t + 0.3));
      // rate a w cos(wt + 0.3): output Re(g · a w e^{j(wt+0.3)}) + null 0.01 V.
      r.readouts[1].values.push_back(
          std::real(g * a * w * std::exp(std::complex<double>(0, w * t + 0.3))) + 0.01 +
          noise_v * n01(rng));
    }
    seg.end = r.time_s.size();
    r.segments.push_back(seg);
    t0 += n * dt + 1.0;
  }
  return r;
}

const std::vector<double> kFreqs = {2, 5, 10, 15, 20, 25, 30, 35, 40, 50, 70, 100};

TEST(FrequencyResponse, ExactWithNoiseOff) {
  const Truth tr;
  const auto res = ReduceFrequencyResponse(Synthetic(tr, kFreqs, 0.0, 1));
  EXPECT_NEAR(res.sensitivity.value, tr.s, 1e-8 * tr.s);
  EXPECT_NEAR(res.natural_frequency.value, tr.wn, 1e-8 * tr.wn);
  EXPECT_NEAR(res.damping_ratio.value, tr.zeta, 1e-8);
  EXPECT_NEAR(res.characteristic_time.value, 1.0 / (2 * tr.zeta * tr.wn), 1e-10);
  ASSERT_EQ(res.points.size(), kFreqs.size());
  EXPECT_NEAR(res.points[6].phase_rad, -std::numbers::pi / 2, 1e-8);  // −90° at f_n
  EXPECT_TRUE(res.quality_flags.empty());
}

TEST(FrequencyResponse, WithinThreeSigmaOverSeeds) {
  for (double zeta : {0.2, 0.7}) {
    Truth tr;
    tr.zeta = zeta;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const auto res = ReduceFrequencyResponse(Synthetic(tr, kFreqs, 0.02, seed));
      EXPECT_NEAR(res.sensitivity.value, tr.s, 3 * res.sensitivity.uncertainty);
      EXPECT_NEAR(res.natural_frequency.value, tr.wn, 3 * res.natural_frequency.uncertainty);
      EXPECT_NEAR(res.damping_ratio.value, tr.zeta, 3 * res.damping_ratio.uncertainty);
      EXPECT_GT(res.damping_ratio.uncertainty, 0.0);
      EXPECT_LT(res.damping_ratio.uncertainty, 0.02);
    }
  }
}

TEST(FrequencyResponse, BadRecordsSayWhatIsWrong) {
  const Truth tr;
  auto r = Synthetic(tr, {5, 10}, 0.0, 1);
  EXPECT_THAT([&] { ReduceFrequencyResponse(r); },
              ::testing::ThrowsMessage<ReductionError>(::testing::HasSubstr("at least 3")));
  r = Synthetic(tr, {5, 10, 10}, 0.0, 1);
  EXPECT_THAT([&] { ReduceFrequencyResponse(r); },
              ::testing::ThrowsMessage<ReductionError>(::testing::HasSubstr("same frequency")));
  r = Synthetic(tr, {5, 10, 20}, 0.0, 1);
  for (std::size_t k = r.segments[1].begin; k < r.segments[1].end; ++k)
    r.readouts[0].values[k] = 0.001;
  EXPECT_THAT([&] { ReduceFrequencyResponse(r); },
              ::testing::ThrowsMessage<ReductionError>(::testing::HasSubstr("no oscillation")));
  FrequencyResponseOptions o;
  o.output_channel = "voltage";
  EXPECT_THROW(ReduceFrequencyResponse(Synthetic(tr, kFreqs, 0.0, 1), o), InputError);
}

TEST(SineFit, FourParameterFitRecoversFrequencyAndPhasor) {
  std::vector<double> t, x;
  for (int k = 0; k < 1000; ++k) {
    t.push_back(3.0 + k * 1e-3);
    x.push_back(0.7 * std::cos(kTwoPi * 13.3 * t.back() - 0.4) + 0.2);
  }
  const SineFit f = FitSine(t, x);
  EXPECT_NEAR(f.omega, kTwoPi * 13.3, 1e-9);
  EXPECT_NEAR(std::abs(f.phasor), 0.7, 1e-9);
  EXPECT_NEAR(std::arg(f.phasor), -0.4, 1e-9);
  EXPECT_NEAR(f.offset, 0.2, 1e-9);
}

}  // namespace
}  // namespace gyrolab::reduction
