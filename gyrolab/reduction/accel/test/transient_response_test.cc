// The transient-response reduction against the closed forms of a second-order step
// (ω²/(s² + 2ζωs + ω²)): t₆₃ and t_s by root solves of y(t), M_p = exp(−πζ/√(1 − ζ²)), the
// overshoot count, ζ from the log decrement and ω_n from the ringing period; a round trip
// with current noise within the stated σ; and the bad-input messages.
#include "gyrolab/reduction/accel/transient_response.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/error.h"

namespace gyrolab::reduction::accel {
namespace {

const double kWn = 2 * kPi * 500.0;  // rad/s
constexpr double kZeta = 0.25;
constexpr double kDt = 1e-5;        // 100 kHz
constexpr double kI0 = 40e-3;       // A, on the stop (the current limit)
constexpr double kStep = -38.5e-3;  // A, to the 1 g current 1.5 mA

// Unit step response of ω²/(s² + 2ζωs + ω²).
double Y(double t) {
  if (t <= 0) return 0.0;
  const double r = std::sqrt(1 - kZeta * kZeta), wd = kWn * r;
  return 1 - std::exp(-kZeta * kWn * t) * (std::cos(wd * t) + kZeta / r * std::sin(wd * t));
}

// The root of f in [a, b] (f(a), f(b) of opposite signs) by bisection to 1e-15 s.
template <class F>
double Bisect(F f, double a, double b) {
  const bool fa = f(a) > 0;
  while (b - a > 1e-15) {
    const double m = 0.5 * (a + b);
    ((f(m) > 0) == fa ? a : b) = m;
  }
  return 0.5 * (a + b);
}

// `repeats` releases at t₀ = 0.01 s + 0.1 s·k, each t₀ midway between the last held sample and
// the first released one; 2 ms on the stop, 40 ms released; noise σ (A) on the current.
records::TestRecord Record(int repeats, double sigma, unsigned seed = 1) {
  records::TestRecord r;
  r.source = "synthetic";
  r.readouts = {{"restraint_torque_N_m", {}}, {"torquer_current", {}}};
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int k = 0; k < repeats; ++k) {
    const double t0 = 0.01 + 0.1 * k;
    for (int j = 200; j >= 1; --j) {
      r.time_s.push_back(t0 - (j - 0.5) * kDt);
      r.readouts[0].values.push_back(0.16);
      r.readouts[1].values.push_back(kI0 + sigma * noise(rng));
    }
    for (int j = 0; j < 4000; ++j) {
      const double t = (j + 0.5) * kDt;
      r.time_s.push_back(t0 + t);
      r.readouts[0].values.push_back(0.0);
      r.readouts[1].values.push_back(kI0 + kStep * Y(t) + sigma * noise(rng));
    }
  }
  return r;
}

TEST(TransientResponse, SecondOrderStepGivesTheClosedForms) {
  const TransientResponseResult r = ReduceTransientResponse(Record(3, 0.0));
  ASSERT_EQ(r.repeats.size(), 3u);
  EXPECT_NEAR(r.repeats[1].release_time_s, 0.11, 1e-12);
  const double r1 = std::sqrt(1 - kZeta * kZeta);
  const double mp = std::exp(-kPi * kZeta / r1);
  const double t63 =
      Bisect([](double t) { return Y(t) - (1 - std::exp(-1.0)); }, 0, kPi / (kWn * r1));
  // Settling: the last exit from ±5 %, found on a 1 µs grid back from 40 ms, then bisected.
  double t = 0.04;
  while (std::fabs(Y(t) - 1) <= 0.05) t -= 1e-6;
  const double ts = Bisect([](double x) { return std::fabs(Y(x) - 1) - 0.05; }, t, t + 1e-6);
  // Linear interpolation between samples errs by ≤ Δt² |ÿ|/(8 |ẏ|) ≈ Δt² ω_n/8 = 4e-8 s at
  // these crossings; the parabola through the peak samples by ~M (ω Δt)⁴ ≈ 4e-7.
  EXPECT_NEAR(r.response_time.value, t63, 2e-7);
  EXPECT_NEAR(r.settling_time.value, ts, 2e-7);
  EXPECT_NEAR(r.overshoot.value, mp, 2e-6);
  // M^k > 5 % for k = 1, 2, 3 (0.444, 0.197, 0.088; 0.039 is inside).
  EXPECT_EQ(r.overshoots, 3);
  EXPECT_EQ(r.damping_method, "log decrement");
  EXPECT_NEAR(r.damping_ratio.value, kZeta, 1e-5);
  EXPECT_NEAR(r.natural_frequency.value, kWn, 1e-5 * kWn);
  EXPECT_NEAR(r.initial_value.value, kI0, 1e-15);
  EXPECT_NEAR(r.applied_step.value, kStep, 1e-12);
  // Noise off: only the sampling part Δt/√12 remains in the time σ.
  EXPECT_NEAR(r.response_time.uncertainty, kDt / std::sqrt(12.0), 1e-12);
}

TEST(TransientResponse, NoisyRoundTripIsWithinItsSigma) {
  // 0.2 % of the step per sample: extrema to ~0.6 %, five of them.
  const double sigma = 0.002 * std::fabs(kStep);
  const TransientResponseResult exact = ReduceTransientResponse(Record(5, 0.0));
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const TransientResponseResult r = ReduceTransientResponse(Record(5, sigma, seed));
    const Estimate TransientResponseResult::*fields[] = {
        &TransientResponseResult::response_time,     &TransientResponseResult::settling_time,
        &TransientResponseResult::overshoot,         &TransientResponseResult::damping_ratio,
        &TransientResponseResult::natural_frequency, &TransientResponseResult::final_value};
    for (auto f : fields) {
      // 4σ: a two-sided miss has probability 6e-5 per figure.
      EXPECT_LT(std::fabs((r.*f).value - (exact.*f).value), 4 * (r.*f).uncertainty)
          << "seed " << seed << ": " << (r.*f).value << " vs " << (exact.*f).value << " ± "
          << (r.*f).uncertainty;
    }
    EXPECT_EQ(r.overshoots, 3);
  }
}

TEST(TransientResponse, BadInputsNameTheProblem) {
  {
    records::TestRecord r = Record(1, 0.0);
    std::swap(r.time_s[10], r.time_s[11]);
    try {
      ReduceTransientResponse(r);
      FAIL();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not strictly increasing at sample 12"),
                std::string::npos)
          << e.what();
    }
  }
  {
    records::TestRecord r = Record(1, 0.0);
    for (double& v : r.readouts[0].values) v = 0.0;
    EXPECT_THROW(ReduceTransientResponse(r), ReductionError);
  }
  {
    // 0.7 ms after the release: still rising through the final value.
    records::TestRecord r = Record(1, 0.0);
    r.time_s.resize(270);
    for (auto& c : r.readouts) c.values.resize(270);
    try {
      ReduceTransientResponse(r);
      FAIL();
    } catch (const ReductionError& e) {
      EXPECT_NE(std::string(e.what()).find("too short to settle"), std::string::npos) << e.what();
    }
  }
  {
    TransientResponseOptions o;
    o.output_channel = "current_mA";
    EXPECT_THROW(ReduceTransientResponse(Record(1, 0.0), o), InputError);
  }
}

}  // namespace
}  // namespace gyrolab::reduction::accel
