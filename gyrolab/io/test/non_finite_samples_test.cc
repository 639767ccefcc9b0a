// Samples that cannot be analysed are an InputError naming the file and the sample, before any
// statistic runs (issue 11: random bytes read as f64 ended in "ChiSquareInterval: deviation =
// inf"). Found by the fuzz targets of tests/fuzz.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gyrolab/core/error.h"
#include "gyrolab/io/analysis_input.h"
#include "gyrolab/io/record_series.h"
#include "gyrolab/io/series_file.h"
#include "gyrolab/io/streamed_input.h"
#include "gyrolab/io/test/series_test_files.h"

namespace gyrolab::io {
namespace {

using ::testing::HasSubstr;

// The InputError message of `f`, "" when it does not throw one.
template <class F>
std::string InputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

AnalysisOptions RateInDegPerHourAt100Hz() {
  AnalysisOptions a;
  a.kind = DataKind::kRate;
  a.unit = "deg/h";
  a.sample_rate_hz = 100.0;
  return a;
}

TEST(NonFiniteSamples, HugeFiniteF64SamplesAreRejectedNamingTheFileAndSample) {
  // Finite samples of random bytes (1e308) would overflow the variances to inf: sample 2 is
  // the first beyond ±1e100 in SI (1e120 deg/h ≈ 4.8e114 rad/s).
  const TempDir dir;
  const std::string path = dir.File("random.bin");
  WriteRaw(path, std::vector<double>{0.01, -0.02, 1e120, 1.0e308, 0.03});
  SeriesReadOptions read;
  read.format = SeriesFormat::kFloat64;
  const std::string memory =
      InputErrorOf([&] { LoadAnalysisInput(path, read, RateInDegPerHourAt100Hz()); });
  EXPECT_THAT(memory, HasSubstr(path + ": sample 2 = 1e+120"));
  EXPECT_THAT(memory, HasSubstr("--format"));
  // The streamed path stops at the same sample with the same message.
  StreamOptions stream;
  stream.scratch_dir = dir.path();
  stream.chunk_bytes = 16;
  EXPECT_EQ(
      InputErrorOf([&] { StreamAnalysisInput(path, read, RateInDegPerHourAt100Hz(), stream); }),
      memory);
}

TEST(NonFiniteSamples, NonFiniteRawSamplesAreRejectedNamingTheFileAndSample) {
  const TempDir dir;
  const std::string f32 = dir.File("nan.f32");
  WriteRaw(f32, std::vector<float>{1.0f, std::numeric_limits<float>::quiet_NaN(), 2.0f});
  SeriesReadOptions read;
  read.format = SeriesFormat::kFloat32;
  EXPECT_THAT(InputErrorOf([&] { ReadSeries(f32, read); }),
              HasSubstr(f32 + ": sample 1 is not finite"));
  const std::string f64 = dir.File("inf.f64");
  WriteRaw(f64, std::vector<double>{1.0, 2.0, std::numeric_limits<double>::infinity()});
  read.format = SeriesFormat::kFloat64;
  EXPECT_THAT(InputErrorOf([&] { ReadSeries(f64, read); }),
              HasSubstr(f64 + ": sample 2 is not finite"));
}

TEST(NonFiniteSamples, TextSamplesThatOverflowTheScaleAreRejectedAtTheirLine) {
  SeriesReadOptions read;
  read.scale = 1e300;
  EXPECT_THAT(InputErrorOf([&] { ParseTextSeries("x\n1\n1e10\n", "s.txt", read); }),
              HasSubstr("s.txt:3: column 'x' holds 1e10, which × --scale 1e+300 is not finite"));
  // Unscaled, the same value is read, and an analysis of huge ones names the sample.
  read.scale = 1.0;
  const Series s = ParseTextSeries("x\n1\n1e200\n", "s.txt", read);
  EXPECT_THAT(InputErrorOf([&] { PrepareAnalysisInput(s, DataKind::kRate, "rad/s", 1.0); }),
              HasSubstr("s.txt: sample 1 = 1e+200 is not finite, or beyond ±1e+100 in SI"));
  EXPECT_THAT(InputErrorOf([&] { PrepareAnalysisInput(s, DataKind::kAngle, "rad", 1.0); }),
              HasSubstr("s.txt: sample 1 = 1e+200"));
}

TEST(NonFiniteSamples, RecordChannelSamplesThatOverflowTheScaleAreRejectedNamingTheSample) {
  records::TestRecord record;
  record.time_s = {0.0, 1.0};
  record.truth = {{"drift_rate", {1.0, 1e10}}};
  SeriesReadOptions read;
  read.format = SeriesFormat::kRecord;
  read.column = "drift_rate";
  read.scale = 1e300;
  EXPECT_THAT(InputErrorOf([&] { RecordChannelSeries(record, "r.csv", read); }),
              HasSubstr("r.csv: channel 'drift_rate' sample 1 = 10000000000 × the scale 1e+300"));
}

TEST(NonFiniteSamples, SamplesWithinTheLimitAreAnalysedUnchanged) {
  Series s;
  s.source = "x";
  s.values = {1e100, -1e100, 0.5};
  const AnalysisInput in = PrepareAnalysisInput(s, DataKind::kAngle, "rad", 1.0);
  EXPECT_EQ(in.phase[0], 1e100);
  EXPECT_EQ(in.phase[2], 0.5);
}

}  // namespace
}  // namespace gyrolab::io
