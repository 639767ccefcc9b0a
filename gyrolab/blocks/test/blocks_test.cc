#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/blocks/noise/noise_blocks.h"
#include "gyrolab/blocks/state_space.h"
#include "gyrolab/core/linear_systems.h"
#include "gyrolab/sim/simulator.h"

namespace gyrolab::blocks {
namespace {

// Logs `block`'s output driven by a unit step, every `period`.
std::vector<double> StepResponseOf(std::shared_ptr<const sim::Block> block, double t_end,
                                   TimeNs period, TimeNs step) {
  sim::DiagramBuilder b("root");
  b.Add(std::make_shared<Constant>("step", Eigen::VectorXd::Ones(1)));
  b.Add(block);
  b.Connect("step", "y", block->name(), "u");
  sim::Simulator sim(b.Build(), {.step_ns = step});
  auto& log = sim.AddLog(block->name() + ".y", period);
  sim.AdvanceTo(SecondsToNs(t_end));
  return log.Component(0);
}

TEST(TransferFunctionBlock, SecondOrderStepMatchesTheExactZeroOrderHoldResponse) {
  // ω²/(s² + 2ζωs + ω²) with ω = 10 rad/s, ζ = 0.3 (handbook Laplace pairs, p. 64).
  const double w = 10.0, z = 0.3;
  auto block = MakeTransferFunction("g", {w * w}, {1.0, 2 * z * w, w * w});
  const auto y = StepResponseOf(block, 2.0, 10'000'000, 100'000);
  const TransferFunction tf{Polynomial({w * w}), Polynomial({1.0, 2 * z * w, w * w})};
  const TimeResponse exact = StepResponse(tf, 2.0, 0.01);
  ASSERT_GE(exact.y.size(), y.size());
  for (std::size_t k = 0; k < y.size(); ++k) {
    // RK4 at h = 0.1 ms on poles |λ| = 10: global error ~ (hλ)⁴ ≈ 1e-12.
    EXPECT_NEAR(y[k], exact.y[k], 1e-10) << "k = " << k;
  }
  // Approaching the final value 1 (final value theorem) inside the envelope e^{−ζωt}/√(1−ζ²).
  EXPECT_LE(std::fabs(y.back() - 1.0), std::exp(-z * w * 1.99) / std::sqrt(1 - z * z));
}

TEST(LeadLag, StepStartsAtTheHighFrequencyGainAndEndsAtTheDcGain) {
  // 2·(0.02 s + 1)/(0.005 s + 1): y(0+) = 2·0.02/0.005 = 8, y(∞) = 2,
  // y(t) = 2 + 6 e^{-t/0.005}.
  auto block = MakeLeadLag("c", 2.0, 0.02, 0.005);
  const auto y = StepResponseOf(block, 0.05, 1'000'000, 10'000);
  EXPECT_NEAR(y.front(), 8.0, 1e-12);
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double t = 1e-3 * static_cast<double>(k);
    EXPECT_NEAR(y[k], 2.0 + 6.0 * std::exp(-t / 0.005), 1e-9);
  }
}

TEST(StateSpace, StrictlyProperSystemsDoNotFeedThrough) {
  EXPECT_FALSE(MakeTransferFunction("p", {1.0}, {1.0, 1.0})->input_ports()[0].feedthrough);
  EXPECT_TRUE(MakeLeadLag("l", 1.0, 0.1, 0.01)->input_ports()[0].feedthrough);
  EXPECT_THROW(MakeTransferFunction("bad", {1.0, 0.0, 0.0}, {1.0, 1.0}), ParameterError);
}

TEST(Quantizer, RoundsToTheNearestQuantumAndSaturationClamps) {
  sim::DiagramBuilder b("root");
  b.Add(std::make_shared<Constant>("u", Eigen::VectorXd::Constant(1, 0.74)));
  b.Add(std::make_shared<Quantizer>("q", 0.25));
  b.Add(std::make_shared<Saturation>("s", -0.5, 0.5));
  b.Connect("u", "y", "q", "u");
  b.Connect("q", "y", "s", "u");
  sim::Simulator sim(b.Build());
  EXPECT_DOUBLE_EQ(sim.Evaluate("q.y")[0], 0.75);
  EXPECT_DOUBLE_EQ(sim.Evaluate("s.y")[0], 0.5);
}

// n samples of a noise block's held output, one per period.
std::vector<double> Samples(std::shared_ptr<const sim::Block> block, std::size_t n, TimeNs period,
                            std::uint64_t seed = 1) {
  sim::DiagramBuilder b("root");
  b.Add(block);
  sim::Simulator sim(b.Build(), {}, seed);
  auto& log = sim.AddLog(block->name() + ".y", period);
  sim.AdvanceTo(period * static_cast<TimeNs>(n - 1));
  return log.Component(0);
}

double Mean(const std::vector<double>& x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

TEST(WhiteNoise, MeanOverTauHasStandardDeviationNOverSqrtTau) {
  // N = 0.01 per √Hz held at 1 ms; means over τ = 0.1 s (100 samples) have σ = N/√τ.
  const double n_density = 0.01;
  const TimeNs period = 1'000'000;
  const auto x = Samples(std::make_shared<WhiteNoise>("w", n_density, period), 400'000, period);
  std::vector<double> means;
  for (std::size_t k = 0; k + 100 <= x.size(); k += 100) {
    means.push_back(std::accumulate(x.begin() + static_cast<long>(k),
                                    x.begin() + static_cast<long>(k + 100), 0.0) /
                    100.0);
  }
  const double m = Mean(means);
  double var = 0;
  for (double v : means) var += (v - m) * (v - m);
  var /= static_cast<double>(means.size() - 1);
  const double expected = n_density / std::sqrt(0.1);
  // 4000 means: the sample σ has relative standard error 1/√(2·3999) ≈ 1.1 %; allow 4σ.
  EXPECT_NEAR(std::sqrt(var) / expected, 1.0, 0.045);
}

TEST(GaussMarkov, HasItsVarianceAndLagOneCorrelation) {
  const double sigma = 2.0, tc = 0.05;
  const TimeNs period = 1'000'000;
  auto block = std::make_shared<GaussMarkov>("gm", sigma, tc, period);
  const auto x = Samples(block, 200'000, period);
  const double m = Mean(x);
  double var = 0, cov = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    var += (x[k] - m) * (x[k] - m);
    if (k > 0) cov += (x[k] - m) * (x[k - 1] - m);
  }
  // Effective independent samples ≈ n·Δt/(2 T_c) = 2000: σ² to ±3 %·2 (4σ), ρ₁ to ±0.005.
  EXPECT_NEAR(var / static_cast<double>(x.size()) / (sigma * sigma), 1.0, 0.13);
  EXPECT_NEAR(cov / var, std::exp(-1e-3 / tc), 0.005);
}

TEST(RandomWalk, IncrementsHaveVarianceKSquaredDt) {
  const double k_coeff = 0.5;
  const TimeNs period = 10'000'000;
  const auto x = Samples(std::make_shared<RandomWalk>("rw", k_coeff, period), 100'001, period);
  EXPECT_DOUBLE_EQ(x[0], 0.0);
  double var = 0;
  for (std::size_t k = 2; k < x.size(); ++k) var += (x[k] - x[k - 1]) * (x[k] - x[k - 1]);
  var /= static_cast<double>(x.size() - 2);
  // 1e5 increments: relative σ of the variance √(2/n) ≈ 0.45 %; allow 4σ.
  EXPECT_NEAR(var / (k_coeff * k_coeff * 0.01), 1.0, 0.018);
}

TEST(NoiseBlocks, SameSeedSameStreamDifferentSeedDifferentStream) {
  const TimeNs period = 1'000'000;
  auto a = Samples(std::make_shared<WhiteNoise>("w", 1.0, period), 100, period, 7);
  auto b = Samples(std::make_shared<WhiteNoise>("w", 1.0, period), 100, period, 7);
  auto c = Samples(std::make_shared<WhiteNoise>("w", 1.0, period), 100, period, 8);
  auto d = Samples(std::make_shared<WhiteNoise>("other", 1.0, period), 100, period, 7);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_NE(a, d);  // the stream is derived from the block path too
}

}  // namespace
}  // namespace gyrolab::blocks
