// The chunked forms of the drift reductions (DriftStatisticsStream, WelchStream,
// AutocorrelationStream) against their in-memory functions on the same record: bit for bit
// (statistics, spectrum) or to round-off (autocorrelation), whatever the chunk size.
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/random.h"
#include "gyrolab/reduction/series/drift/autocorrelation.h"
#include "gyrolab/reduction/series/drift/drift_statistics.h"
#include "gyrolab/reduction/series/drift/psd.h"

namespace gyrolab::reduction::drift {
namespace {

// First-order Gauss-Markov drift (φ per sample) on a large offset: correlated, and the
// compensated sums have something to compensate.
std::vector<double> Drift(std::size_t n, double phi, std::uint64_t seed) {
  RandomStream r(seed, "drift-stream");
  std::vector<double> x(n);
  double gm = 0.0;
  for (auto& v : x) {
    gm = phi * gm + std::sqrt(1 - phi * phi) * r.Gaussian();
    v = 1e3 + 0.1 * gm + 0.05 * r.Gaussian();
  }
  return x;
}

// `record` in chunks of `chunk` samples (the last one shorter).
template <class F>
void InChunks(const std::vector<double>& record, std::size_t chunk, F&& add) {
  for (std::size_t at = 0; at < record.size(); at += chunk) {
    add(std::span<const double>(record).subspan(at, std::min(chunk, record.size() - at)));
  }
}

std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }

void ExpectSame(const DriftStatistics& a, const DriftStatistics& b) {
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(Bits(a.mean), Bits(b.mean));
  EXPECT_EQ(Bits(a.sigma), Bits(b.sigma));
  EXPECT_EQ(Bits(a.spread), Bits(b.spread));
  EXPECT_EQ(Bits(a.integrated_drift), Bits(b.integrated_drift));
  EXPECT_EQ(Bits(a.integrated_drift_rate), Bits(b.integrated_drift_rate));
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(Bits(a.fraction_within[k]), Bits(b.fraction_within[k]));
  }
}

TEST(DriftStatisticsStream, ThreePassesGiveDescribeDriftAndItsWindowsBitForBit) {
  const std::vector<double> x = Drift(10'007, 0.99, 3);
  const double dt = 0.01;
  const std::vector<double> windows_s = {1.0, 13.37, 100.07};
  std::vector<std::size_t> lengths;
  for (double w : windows_s) lengths.push_back(WindowSamples(w, dt));
  for (const std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{4096}, x.size()}) {
    DriftStatisticsStream s(x.size(), dt, lengths);
    for (int pass = 0; pass < DriftStatisticsStream::kPasses; ++pass) {
      InChunks(x, chunk, [&](std::span<const double> c) { s.Add(c); });
      s.EndPass();
    }
    ExpectSame(DescribeDrift(x, dt), s.Whole());
    for (std::size_t j = 0; j < windows_s.size(); ++j) {
      const auto a = DescribeWindows(x, dt, windows_s[j]);
      const auto b = s.Windows(j);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t w = 0; w < a.size(); ++w) ExpectSame(a[w], b[w]);
    }
  }
}

TEST(DriftStatisticsStream, IntervalsGiveDescribeDriftOfTheirSamplesBitForBit) {
  const std::vector<double> x = Drift(10'007, 0.99, 7);
  const double dt = 0.01;
  // Intervals inside, at both ends, overlapping, and of one sample.
  const std::vector<SampleRange> ranges = {
      IntervalSamples(0.0, 10.0, dt, x.size()), IntervalSamples(5.005, 37.2, dt, x.size()),
      IntervalSamples(30.0, 100.07, dt, x.size()), IntervalSamples(42.0, 42.01, dt, x.size())};
  EXPECT_EQ(ranges[3].count, 1u);
  EXPECT_EQ(ranges[2].first + ranges[2].count, x.size());
  for (const std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{4096}, x.size()}) {
    DriftStatisticsStream s(x.size(), dt, {WindowSamples(13.37, dt)}, ranges);
    for (int pass = 0; pass < DriftStatisticsStream::kPasses; ++pass) {
      InChunks(x, chunk, [&](std::span<const double> c) { s.Add(c); });
      s.EndPass();
    }
    ExpectSame(DescribeDrift(x, dt), s.Whole());
    for (std::size_t j = 0; j < ranges.size(); ++j) {
      ExpectSame(
          DescribeDrift(std::span<const double>(x).subspan(ranges[j].first, ranges[j].count), dt),
          s.Interval(j));
    }
  }
}

TEST(DriftStatisticsStream, NamesANonFiniteSampleByItsIndexInTheRecord) {
  std::vector<double> x = Drift(100, 0.9, 4);
  x[77] = std::nan("");
  DriftStatisticsStream s(x.size(), 1.0);
  try {
    InChunks(x, 10, [&](std::span<const double> c) { s.Add(c); });
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("drift sample 77 is not finite"), std::string::npos)
        << e.what();
  }
}

TEST(WelchStream, GivesWelchPsdBitForBitForAnyChunkAndOverlap) {
  const std::vector<double> x = Drift(20'000, 0.9, 5);  // 2^5·5^4: a fast FFT when clipped
  for (const double overlap : {0.0, 0.5, 0.75}) {
    for (const std::size_t segment : {std::size_t{256}, std::size_t{1000}, std::size_t{50'000}}) {
      WelchOptions o;
      o.segment_length = segment;
      o.overlap = overlap;
      const Spectrum a = WelchPsd(x, 100.0, o);
      for (const std::size_t chunk : {std::size_t{1}, std::size_t{333}, std::size_t{8192}}) {
        WelchStream stream(x.size(), 100.0, o);
        InChunks(x, chunk, [&](std::span<const double> c) { stream.Add(c); });
        const Spectrum b = stream.Finish();
        ASSERT_EQ(a.segments, b.segments);
        ASSERT_EQ(a.density.size(), b.density.size());
        for (std::size_t k = 0; k < a.density.size(); ++k) {
          ASSERT_EQ(Bits(a.density[k]), Bits(b.density[k])) << segment << " " << chunk << " " << k;
        }
        // Memory: one segment plus one chunk (a segment clipped to the record: the record).
        EXPECT_LE(stream.resident_samples(), std::min(segment, x.size()) + chunk);
      }
    }
  }
}

TEST(AutocorrelationStream, EqualsTheWholeRecordFftToRoundOff) {
  // Gauss-Markov with φ = 0.99 (T_c = 100 samples), lags to 2000, blocks of 2048 to 16384
  // (the record's last block partial in each case); tolerance 1e-12 Ψ(0): both are sums of ~1e4
  // products of O(1) terms computed by FFTs, each good to ~1e-15 relative.
  const std::vector<double> x = Drift(30'001, 0.99, 6);
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  const std::size_t max_lag = 2000;
  const std::vector<double> psi = Autocorrelation(x, max_lag);
  for (const std::size_t block : {std::size_t{0}, std::size_t{2048}, std::size_t{16384}}) {
    AutocorrelationStream stream(x.size(), mean, max_lag, block);
    InChunks(x, 1234, [&](std::span<const double> c) { stream.Add(c); });
    const std::vector<double> b = stream.Finish();
    ASSERT_EQ(b.size(), psi.size());
    for (std::size_t k = 0; k <= max_lag; ++k) {
      ASSERT_NEAR(b[k], psi[k], 1e-12 * psi[0]) << "block " << block << " lag " << k;
    }
    EXPECT_LE(stream.resident_samples(), (block == 0 ? 4096 : block) + 1234);
  }
}

}  // namespace
}  // namespace gyrolab::reduction::drift
