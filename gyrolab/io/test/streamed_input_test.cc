// The streamed path (streamed_input.h) against the in-memory one (LoadAnalysisInput): the same
// x and the same deviations bit for bit for every format, the same messages (file lines in
// later chunks, sample indices, timing problems across chunk boundaries), no scratch file left
// behind, and resident anonymous memory that does not grow with the record.
#include "gyrolab/io/streamed_input.h"

#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/memory.h"
#include "gyrolab/io/hdf5_series.h"
#include "gyrolab/io/test/series_test_files.h"
#include "gyrolab/reduction/series/allan/deviations.h"
#include "gyrolab/reduction/series/allan/noise_id.h"
#include "gyrolab/reduction/series/allan/tau_grid.h"

namespace gyrolab::io {
namespace {

namespace a = reduction::allan;

// Every requested statistic on its octave grid.
std::vector<std::vector<a::AllanPoint>> Deviations(std::span<const double> x, double tau0,
                                                   const ArrayStorage& storage,
                                                   const std::vector<a::Statistic>& stats) {
  const a::PhaseSeries series(x, tau0, storage);
  std::vector<a::AllanRequest> requests;
  for (a::Statistic s : stats) {
    requests.push_back({s, a::AveragingFactors(a::TauGrid::kOctave, s, x.size())});
  }
  return series.Compute(requests);
}

void ExpectSameDeviations(const std::vector<std::vector<a::AllanPoint>>& p,
                          const std::vector<std::vector<a::AllanPoint>>& q,
                          const std::string& what) {
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t s = 0; s < p.size(); ++s) {
    ASSERT_EQ(p[s].size(), q[s].size()) << what;
    ASSERT_FALSE(p[s].empty()) << what;
    for (std::size_t k = 0; k < p[s].size(); ++k) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(p[s][k].deviation),
                std::bit_cast<std::uint64_t>(q[s][k].deviation))
          << what << " statistic " << s << " m " << p[s][k].m;
      EXPECT_EQ(p[s][k].terms, q[s][k].terms);
    }
  }
}

const std::vector<a::Statistic> kAllStatistics = {
    a::Statistic::kAdev,    a::Statistic::kOadev,   a::Statistic::kMdev,   a::Statistic::kTdev,
    a::Statistic::kHdev,    a::Statistic::kOhdev,   a::Statistic::kTotdev, a::Statistic::kMtotdev,
    a::Statistic::kTtotdev, a::Statistic::kHtotdev, a::Statistic::kTheo1};

SeriesReadOptions Read(SeriesFormat format, std::string column = "", double scale = 1.0) {
  SeriesReadOptions o;
  o.format = format;
  o.column = std::move(column);
  o.scale = scale;
  return o;
}

AnalysisOptions Analysis(DataKind kind, std::string unit, double rate_hz) {
  AnalysisOptions o;
  o.kind = kind;
  o.unit = std::move(unit);
  o.sample_rate_hz = rate_hz;
  return o;
}

// One file through both paths: x, τ0, notes and every statistic must agree bit for bit.
void ExpectPathsAgree(const std::string& path, const SeriesReadOptions& read,
                      const AnalysisOptions& analysis, std::size_t chunk_bytes,
                      const std::string& scratch, const std::vector<a::Statistic>& stats) {
  const std::string what = fmt::format("{} (chunks of {} bytes)", path, chunk_bytes);
  const AnalysisInput memory = LoadAnalysisInput(path, read, analysis);
  const StreamedInput streamed = StreamAnalysisInput(path, read, analysis, {scratch, chunk_bytes});
  EXPECT_EQ(std::bit_cast<std::uint64_t>(memory.tau0_s),
            std::bit_cast<std::uint64_t>(streamed.tau0_s))
      << what;
  EXPECT_EQ(memory.notes, streamed.notes) << what;
  EXPECT_EQ(memory.output_unit.name, streamed.output_unit.name);
  ExpectSameBits(memory.phase, streamed.phase(), what);
  ExpectSameDeviations(Deviations(memory.phase, memory.tau0_s, {}, stats),
                       Deviations(streamed.phase(), streamed.tau0_s, streamed.storage, stats),
                       what);
}

TEST(StreamedInput, EveryFormatGivesTheInMemoryPhaseAndDeviationsBitForBit) {
  // 3001 samples over hundreds of chunks (chunk sizes not multiples of a sample or a line),
  // all eleven statistics on their octave grids.
  const TempDir dir, scratch;
  const std::vector<double> v = Record(3001);
  WriteText(dir.File("timed.csv"), CsvWithTime(v));
  std::string plain = "% no header, no time\n";
  for (double x : v) plain += fmt::format("{}\n", x);
  WriteText(dir.File("plain.txt"), plain);
  WriteRaw(dir.File("rate.f64"), v);
  std::vector<float> f32(v.begin(), v.end());
  WriteRaw(dir.File("rate.f32"), f32);
  std::vector<std::int32_t> counts(v.size());
  for (std::size_t k = 0; k < v.size(); ++k)
    counts[k] = static_cast<std::int32_t>(std::lround(v[k] * 1e6));
  WriteRaw(dir.File("counts.i32"), counts);
  WriteHdf5Series(dir.File("rate.h5"), "/imu/gyro_x", v);

  const auto rate = Analysis(DataKind::kRate, "deg/h", 100.0);
  // τ0 from the time column: the streamed path integrates in a second pass.
  ExpectPathsAgree(dir.File("timed.csv"), Read(SeriesFormat::kText, "rate_deg_per_h"),
                   Analysis(DataKind::kRate, "deg/h", 0.0), 97, scratch.path(), kAllStatistics);
  ExpectPathsAgree(dir.File("plain.txt"), Read(SeriesFormat::kText), rate, 61, scratch.path(),
                   kAllStatistics);
  ExpectPathsAgree(dir.File("rate.f64"), Read(SeriesFormat::kFloat64), rate, 100, scratch.path(),
                   kAllStatistics);
  ExpectPathsAgree(dir.File("rate.f32"), Read(SeriesFormat::kFloat32), rate, 100, scratch.path(),
                   kAllStatistics);
  // Counts of 1e-6 deg as angle increments (scale = pulse weight).
  ExpectPathsAgree(dir.File("counts.i32"), Read(SeriesFormat::kInt32, "", 1e-6),
                   Analysis(DataKind::kIncrement, "deg", 100.0), 100, scratch.path(),
                   kAllStatistics);
  ExpectPathsAgree(dir.File("rate.h5"), Read(SeriesFormat::kHdf5, "/imu/gyro_x"), rate, 100,
                   scratch.path(), kAllStatistics);
  // Angle and phase kinds (no integration, N points of x).
  ExpectPathsAgree(dir.File("rate.f64"), Read(SeriesFormat::kFloat64),
                   Analysis(DataKind::kAngle, "arcsec", 100.0), 100, scratch.path(),
                   kAllStatistics);
  ExpectPathsAgree(dir.File("plain.txt"), Read(SeriesFormat::kText, "", 1e-9),
                   Analysis(DataKind::kPhase, "s", 1.0), 61, scratch.path(), kAllStatistics);
  EXPECT_TRUE(scratch.empty());
}

TEST(StreamedInput, LongRecordsWithFileBackedPrefixSumsGiveTheSameDeviations) {
  // 600k samples: the prefix sums (4.8 MB hi, 2.4 MB lo) are beyond LargeArray's heap limit
  // (2 MiB), so the streamed PhaseSeries maps them from scratch files. The O(N) statistics.
  const TempDir dir, scratch;
  const std::vector<double> v = Record(600'000, 7);
  WriteRaw(dir.File("long.f64"), v);
  WriteText(dir.File("long.csv"), CsvWithTime(v));
  const std::vector<a::Statistic> linear = {
      a::Statistic::kAdev, a::Statistic::kOadev, a::Statistic::kMdev,  a::Statistic::kTdev,
      a::Statistic::kHdev, a::Statistic::kOhdev, a::Statistic::kTotdev};
  ExpectPathsAgree(dir.File("long.f64"), Read(SeriesFormat::kFloat64),
                   Analysis(DataKind::kRate, "deg/h", 100.0), 65536 + 8, scratch.path(), linear);
  ExpectPathsAgree(dir.File("long.csv"), Read(SeriesFormat::kText, "rate_deg_per_h"),
                   Analysis(DataKind::kRate, "deg/h", 0.0), 10'000, scratch.path(), linear);
  // The noise identification reads the mapped x the same way.
  const StreamedInput in =
      StreamAnalysisInput(dir.File("long.f64"), Read(SeriesFormat::kFloat64),
                          Analysis(DataKind::kRate, "deg/h", 100.0), {scratch.path(), 1 << 16});
  const AnalysisInput memory = LoadAnalysisInput(dir.File("long.f64"), Read(SeriesFormat::kFloat64),
                                                 Analysis(DataKind::kRate, "deg/h", 100.0));
  for (int m : {1, 16, 1024}) {
    EXPECT_EQ(a::IdentifyNoise(in.phase(), m, a::Statistic::kOadev).alpha_estimate,
              a::IdentifyNoise(memory.phase, m, a::Statistic::kOadev).alpha_estimate);
  }
  EXPECT_TRUE(scratch.empty());
}

// The message of what throws, "" when nothing does.
std::string Message(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Both paths' messages for one file; they must be equal and non-empty.
std::string SameMessage(const std::string& path, const SeriesReadOptions& read,
                        const AnalysisOptions& analysis, std::size_t chunk_bytes,
                        const std::string& scratch) {
  const std::string memory = Message([&] { LoadAnalysisInput(path, read, analysis); });
  const std::string streamed = Message([&] {
    StreamAnalysisInput(path, read, analysis, {scratch, chunk_bytes});
  });
  EXPECT_FALSE(memory.empty()) << path;
  EXPECT_EQ(memory, streamed) << path;
  return streamed;
}

TEST(StreamedInput, ErrorsInALaterChunkNameTheFileLineAndTheSampleIndex) {
  const TempDir dir, scratch;
  const std::vector<double> v = Record(5000);
  const auto rate = Analysis(DataKind::kRate, "deg/h", 0.0);
  const auto column = Read(SeriesFormat::kText, "rate_deg_per_h");
  // Lines of the CSV: 1 comment, 2 header, 3 + k sample k.
  auto broken = [&](std::size_t line, const std::string& row) {
    std::string text = CsvWithTime(v);
    std::size_t at = 0;
    for (std::size_t l = 1; l < line; ++l) at = text.find('\n', at) + 1;
    text.replace(at, text.find('\n', at) - at, row);
    WriteText(dir.File("broken.csv"), text);
    return dir.File("broken.csv");
  };
  EXPECT_NE(SameMessage(broken(4321, "43.18,oops"), column, rate, 64, scratch.path())
                .find("broken.csv:4321: column 'rate_deg_per_h' holds 'oops'"),
            std::string::npos);
  EXPECT_NE(SameMessage(broken(3999, "39.96"), column, rate, 64, scratch.path())
                .find("broken.csv:3999: 1 cells where the file has 2 columns"),
            std::string::npos);
  EXPECT_NE(SameMessage(broken(2500, "24.97,nan"), column, rate, 64, scratch.path())
                .find("broken.csv:2500: column 'rate_deg_per_h' holds nan"),
            std::string::npos);
  EXPECT_NE(SameMessage(broken(4990, "inf,1"), column, rate, 64, scratch.path())
                .find("broken.csv:4990: time 'inf' is not a finite number"),
            std::string::npos);
  // A line longer than a chunk, and the last line without its newline.
  EXPECT_NE(SameMessage(broken(3000, "29.97," + std::string(300, '1') + ",2"), column, rate, 64,
                        scratch.path())
                .find("broken.csv:3000: 3 cells"),
            std::string::npos);
  {
    std::string text = CsvWithTime(v);
    text.back() = 'x';  // "…,<value>x" without a newline
    WriteText(dir.File("tail.csv"), text);
    EXPECT_NE(SameMessage(dir.File("tail.csv"), column, rate, 64, scratch.path())
                  .find("tail.csv:5002: column"),
              std::string::npos);
  }
  // Raw and HDF5: the index of the sample in the whole file.
  std::vector<double> with_nan = v;
  with_nan[4097] = std::nan("");
  WriteRaw(dir.File("nan.f64"), with_nan);
  EXPECT_NE(SameMessage(dir.File("nan.f64"), Read(SeriesFormat::kFloat64),
                        Analysis(DataKind::kRate, "deg/h", 100), 64, scratch.path())
                .find("nan.f64: sample 4097 is not finite"),
            std::string::npos);
  WriteHdf5Series(dir.File("nan.h5"), "/x", with_nan);
  EXPECT_NE(SameMessage(dir.File("nan.h5"), Read(SeriesFormat::kHdf5, "/x"),
                        Analysis(DataKind::kRate, "deg/h", 100), 64, scratch.path())
                .find("dataset '/x' sample 4097 is not finite"),
            std::string::npos);
  // A raw file that is not whole samples, an empty text file, a single sample, no rate.
  WriteText(dir.File("odd.f32"), std::string(4 * 100 + 2, '\0'));
  EXPECT_NE(SameMessage(dir.File("odd.f32"), Read(SeriesFormat::kFloat32),
                        Analysis(DataKind::kRate, "deg/h", 100), 64, scratch.path())
                .find("402 bytes is not a whole number of 4-byte samples"),
            std::string::npos);
  WriteText(dir.File("empty.txt"), "# nothing\n");
  EXPECT_NE(SameMessage(dir.File("empty.txt"), Read(SeriesFormat::kText),
                        Analysis(DataKind::kRate, "deg/h", 100), 64, scratch.path())
                .find("no samples"),
            std::string::npos);
  WriteText(dir.File("one.txt"), "1.5\n");
  EXPECT_NE(SameMessage(dir.File("one.txt"), Read(SeriesFormat::kText),
                        Analysis(DataKind::kRate, "deg/h", 100), 64, scratch.path())
                .find("1 sample(s); an analysis needs at least 2"),
            std::string::npos);
  WriteRaw(dir.File("clean.f64"), v);
  EXPECT_NE(SameMessage(dir.File("clean.f64"), Read(SeriesFormat::kFloat64),
                        Analysis(DataKind::kRate, "deg/h", -1), 64, scratch.path())
                .find("--rate-hz -1"),
            std::string::npos);
  WriteText(dir.File("untimed.txt"), "1\n2\n3\n");
  EXPECT_NE(SameMessage(dir.File("untimed.txt"), Read(SeriesFormat::kText),
                        Analysis(DataKind::kRate, "deg/h", 0), 64, scratch.path())
                .find("no time column, so give the sample rate with --rate-hz"),
            std::string::npos);
  EXPECT_TRUE(scratch.empty());
}

TEST(StreamedInput, TimingProblemsAcrossChunkBoundariesAreFoundAtTheirSamples) {
  // Times with a duplicate, a backward step and a gap, some of them on the boundary between
  // two chunks (every chunk holds a few lines): the same report and message as in memory.
  const TempDir dir, scratch;
  const std::vector<double> v = Record(3000);
  std::string text = "time_s,rate_deg_per_h\n";
  for (std::size_t k = 0; k < v.size(); ++k) {
    // In steps of 0.01 s: sample 700 repeats 699 (and the clock continues from there), the
    // clock steps back by 2 ms at sample 1500 and jumps by 0.05 s before sample 2000.
    double ticks = static_cast<double>(k <= 700 ? std::min<std::size_t>(k, 699) : k - 1);
    if (k >= 1500) ticks -= 1.2;
    if (k >= 2000) ticks += 5;
    text += fmt::format("{},{}\n", ticks / 100.0, v[k]);
  }
  WriteText(dir.File("timing.csv"), text);
  const auto column = Read(SeriesFormat::kText, "rate_deg_per_h");
  auto analysis = Analysis(DataKind::kRate, "deg/h", 0.0);
  for (std::size_t chunk : {std::size_t{23}, std::size_t{64}, std::size_t{4096}}) {
    const std::string refused =
        SameMessage(dir.File("timing.csv"), column, analysis, chunk, scratch.path());
    EXPECT_NE(refused.find("1 time step(s) backwards (first at sample 1500, t = 14.978 s)"),
              std::string::npos)
        << refused;
    EXPECT_NE(refused.find("1 duplicated time(s) (first at sample 700"), std::string::npos);
    EXPECT_NE(refused.find("1 gap(s) longer than 1.5 × the 0.00999"), std::string::npos) << refused;
    EXPECT_NE(refused.find("first at sample 2000"), std::string::npos);
  }
  analysis.gaps = GapPolicy::kIgnore;
  ExpectPathsAgree(dir.File("timing.csv"), column, analysis, 64, scratch.path(),
                   {a::Statistic::kOadev, a::Statistic::kMdev});
  const StreamedInput in =
      StreamAnalysisInput(dir.File("timing.csv"), column, analysis, {scratch.path(), 64});
  ASSERT_TRUE(in.timing.has_value());
  EXPECT_EQ(in.timing->non_monotonic, (std::vector<std::size_t>{1500}));
  EXPECT_EQ(in.timing->duplicates, (std::vector<std::size_t>{700}));
  EXPECT_EQ(in.timing->gaps, (std::vector<std::size_t>{2000}));
  ASSERT_EQ(in.notes.size(), 1u);
  EXPECT_EQ(in.time_s().size(), 3000u);
  EXPECT_TRUE(scratch.empty());
}

TEST(StreamedInput, NoScratchFileIsLeftBehindAfterSuccessOrFailure) {
  const TempDir dir, scratch;
  const std::vector<double> v = Record(20'000);
  WriteText(dir.File("good.csv"), CsvWithTime(v));
  std::string bad = CsvWithTime(v);
  bad.replace(bad.rfind('\n', bad.size() - 2) + 1, std::string::npos, "199.99,oops\n");
  WriteText(dir.File("bad.csv"), bad);
  const auto column = Read(SeriesFormat::kText, "rate_deg_per_h");
  const auto analysis = Analysis(DataKind::kRate, "deg/h", 0.0);
  {
    const StreamedInput in =
        StreamAnalysisInput(dir.File("good.csv"), column, analysis, {scratch.path(), 4096});
    EXPECT_EQ(in.phase().size(), 20'001u);
    // The files exist (mapped) but have no name.
    EXPECT_TRUE(scratch.empty());
  }
  EXPECT_TRUE(scratch.empty());
  // The bad line is the last one: the scratch files have been written when it throws.
  EXPECT_THROW(StreamAnalysisInput(dir.File("bad.csv"), column, analysis, {scratch.path(), 4096}),
               InputError);
  EXPECT_TRUE(scratch.empty());
  // A scratch directory that does not exist: a message naming it and the option.
  const std::string message = Message([&] {
    StreamAnalysisInput(dir.File("good.csv"), column, analysis, {dir.File("nope"), 4096});
  });
  EXPECT_NE(message.find("scratch directory " + dir.File("nope")), std::string::npos) << message;
  EXPECT_NE(message.find("--scratch-dir"), std::string::npos);
}

// A test record (--format record) is read whole by the in-memory path (segment by segment:
// a gap between segments names --record-segment); the streamed path refuses it by name.
TEST(StreamedInput, ATestRecordIsReadInMemoryAndNotStreamed) {
  const TempDir dir, scratch;
  WriteText(dir.File("rec.csv"),
            "# gyrolab_record = 1\n"
            "# procedure = six-position-rate\n"
            "time_s,position,current_mA,truth_drift_si\n"
            "0,1,1.5,1e-6\n0.1,1,2.5,2e-6\n0.2,1,3.5,3e-6\n"
            "1.0,2,-1,4e-6\n1.1,2,-2,5e-6\n1.2,2,-3,6e-6\n");
  SeriesReadOptions read = Read(SeriesFormat::kRecord, "drift");
  read.segment = 2;
  const auto analysis = Analysis(DataKind::kRate, "rad/s", 0.0);
  const AnalysisInput in = LoadAnalysisInput(dir.File("rec.csv"), read, analysis);
  ASSERT_EQ(in.rate.size(), 3u);
  EXPECT_DOUBLE_EQ(in.rate[0], 4e-6);
  EXPECT_NEAR(in.tau0_s, 0.1, 1e-12);
  read.segment = 0;
  const std::string gap = Message([&] { LoadAnalysisInput(dir.File("rec.csv"), read, analysis); });
  EXPECT_NE(gap.find("--record-segment N"), std::string::npos) << gap;
  const std::string refused = Message([&] {
    StreamAnalysisInput(dir.File("rec.csv"), read, analysis, {scratch.path(), 4096});
  });
  EXPECT_NE(refused.find("--format record is read whole"), std::string::npos) << refused;
  EXPECT_TRUE(scratch.empty());
}

// Writes n f64 rate samples to `path` in pieces (the test itself holds no O(N) buffer).
void WriteBigRecord(const std::string& path, std::size_t n) {
  std::ofstream out(path, std::ios::binary);
  RateRecord r(3);
  std::vector<double> piece(1 << 16);
  for (std::size_t k = 0; k < n; k += piece.size()) {
    const std::size_t count = std::min(piece.size(), n - k);
    for (std::size_t i = 0; i < count; ++i) piece[i] = r.Next();
    out.write(reinterpret_cast<const char*>(piece.data()),
              static_cast<std::streamsize>(count * sizeof(double)));
  }
}

// Peak growth of resident anonymous memory over the analysis of n f64 samples: read,
// integrate, prefix sums, OADEV and MDEV on their octave grids and the noise identification at
// every OADEV τ (what `gyrolab allan --stats oadev,mdev` does), streamed or in memory.
std::size_t PeakGrowth(const TempDir& dir, std::size_t n, bool streamed) {
  const std::string path = dir.File(fmt::format("big{}.f64", n));
  WriteBigRecord(path, n);
  const auto read = Read(SeriesFormat::kFloat64);
  const auto analysis = Analysis(DataKind::kRate, "deg/h", 100.0);
  auto analyse = [](std::span<const double> x, double tau0, const ArrayStorage& storage) {
    const auto curves = Deviations(x, tau0, storage, {a::Statistic::kOadev, a::Statistic::kMdev});
    for (const a::AllanPoint& p : curves[0]) (void)a::IdentifyNoise(x, p.m, a::Statistic::kOadev);
    return x.size();
  };
  const std::size_t before = ResidentAnonymousBytes();
  AnonymousMemoryPeak peak;
  std::size_t points = 0;
  if (streamed) {
    const StreamedInput in =
        StreamAnalysisInput(path, read, analysis, {dir.path(), kDefaultChunkBytes});
    points = analyse(in.phase(), in.tau0_s, in.storage);
  } else {
    const AnalysisInput in = LoadAnalysisInput(path, read, analysis);
    points = analyse(in.phase, in.tau0_s, {});
  }
  const std::size_t top = peak.Stop();
  EXPECT_EQ(points, n + 1);
  std::filesystem::remove(path);
  return top > before ? top - before : 0;
}

TEST(StreamedInput, ResidentAnonymousMemoryStaysFlatFrom2e6To2e7Samples) {
  // In memory, 2e7 samples take 8 B × N = 160 MB for x alone (~44 B × N in all: samples, rates,
  // x, prefix sums), and the probe sees it (at 2e6: more than 8 B × N). Streamed, the peak
  // growth of RssAnon is a few chunks, threads and result vectors whatever N: below 32 MiB
  // (measured 1.5-2 MiB: see the print) and the same within 8 MiB at N = 2e6 and 2e7.
  if (ResidentAnonymousBytes() == 0) GTEST_SKIP() << "no RssAnon in /proc/self/status";
  const TempDir dir;
  const std::size_t small = PeakGrowth(dir, 2'000'000, true);
  const std::size_t large = PeakGrowth(dir, 20'000'000, true);
  const std::size_t memory = PeakGrowth(dir, 2'000'000, false);
  std::printf(
      "  peak RssAnon growth: streamed N = 2e6 %.1f MiB, N = 2e7 %.1f MiB (8 B x N = %.0f MiB); "
      "in memory N = 2e6 %.1f MiB\n",
      static_cast<double>(small) / (1 << 20), static_cast<double>(large) / (1 << 20),
      8.0 * 2e7 / (1 << 20), static_cast<double>(memory) / (1 << 20));
  EXPECT_GT(memory, std::size_t{8} * 2'000'000);
  EXPECT_LT(large, std::size_t{32} << 20);
  EXPECT_LT(large, small + (std::size_t{8} << 20));
  EXPECT_TRUE(dir.empty());
}

}  // namespace
}  // namespace gyrolab::io
