// The streamed drift and PSD path (rate_stream.h with the reduction's streams) against the
// in-memory one: the same rates, drift statistics and Welch spectrum bit for bit, the
// autocorrelation to round-off, for every format forced through tiny chunks; and the memory
// bound: no stage ever holds more than a chunk plus its segment (PSD) or block and lags
// (autocorrelation).
#include "gyrolab/jobs/series/rate_stream.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <hdf5.h>

#include "gyrolab/core/error.h"
#include "gyrolab/io/hdf5_series.h"
#include "gyrolab/io/test/series_test_files.h"
#include "gyrolab/reduction/series/drift/autocorrelation.h"
#include "gyrolab/reduction/series/drift/drift_statistics.h"
#include "gyrolab/reduction/series/drift/psd.h"

namespace gyrolab::jobs {
namespace {

namespace d = reduction::drift;

io::SeriesReadOptions ReadAs(io::SeriesFormat format, std::string column = "", double scale = 1.0) {
  io::SeriesReadOptions o;
  o.format = format;
  o.column = std::move(column);
  o.scale = scale;
  return o;
}

io::AnalysisOptions Kind(io::DataKind kind, std::string unit, double rate_hz) {
  io::AnalysisOptions o;
  o.kind = kind;
  o.unit = std::move(unit);
  o.sample_rate_hz = rate_hz;
  return o;
}

void ExpectSameStatistics(const d::DriftStatistics& a, const d::DriftStatistics& b,
                          const std::string& what) {
  const std::vector<double> x = {
      a.duration_s,           a.mean, a.sigma, a.minimum, a.maximum, a.spread, a.integrated_drift,
      a.integrated_drift_rate};
  const std::vector<double> y = {
      b.duration_s,           b.mean, b.sigma, b.minimum, b.maximum, b.spread, b.integrated_drift,
      b.integrated_drift_rate};
  EXPECT_EQ(a.samples, b.samples) << what;
  io::ExpectSameBits(x, y, what);
  io::ExpectSameBits(a.fraction_within, b.fraction_within, what + " fractions");
}

// One file through both paths, in chunks of `chunk_bytes`.
void ExpectPathsAgree(const std::string& path, const io::SeriesReadOptions& read,
                      const io::AnalysisOptions& analysis, std::size_t chunk_bytes) {
  const std::string what = fmt::format("{} (chunks of {} bytes)", path, chunk_bytes);
  const io::AnalysisInput memory = io::LoadAnalysisInput(path, read, analysis);
  const RateStream stream(path, read, analysis, {"", chunk_bytes});
  EXPECT_EQ(std::bit_cast<std::uint64_t>(memory.tau0_s),
            std::bit_cast<std::uint64_t>(stream.tau0_s()))
      << what;
  EXPECT_EQ(memory.notes, stream.notes()) << what;
  EXPECT_EQ(memory.output_unit.name, stream.output_unit().name) << what;
  ASSERT_EQ(memory.rate.size(), stream.size()) << what;

  // The rates themselves.
  std::vector<double> rates;
  stream.ForEach([&](std::span<double> r) { rates.insert(rates.end(), r.begin(), r.end()); });
  io::ExpectSameBits(memory.rate, rates, what + " rates");
  // One chunk at a time: a chunk holds at most chunk_bytes of file (text: whole lines, so
  // fewer samples than bytes / 2).
  EXPECT_LE(stream.resident_samples(), std::max<std::size_t>(chunk_bytes / 2, 1)) << what;

  // Drift statistics of the whole record and of windows (three passes).
  const double tau0 = memory.tau0_s;
  const std::vector<double> windows_s = {7.0 * tau0, 500.0 * tau0};
  std::vector<std::size_t> lengths;
  for (double w : windows_s) lengths.push_back(d::WindowSamples(w, tau0));
  d::DriftStatisticsStream stats(stream.size(), tau0, lengths);
  for (int pass = 0; pass < d::DriftStatisticsStream::kPasses; ++pass) {
    stream.ForEach([&](std::span<double> r) { stats.Add(r); });
    stats.EndPass();
  }
  ExpectSameStatistics(d::DescribeDrift(memory.rate, tau0), stats.Whole(), what);
  for (std::size_t j = 0; j < windows_s.size(); ++j) {
    const auto in_memory = d::DescribeWindows(memory.rate, tau0, windows_s[j]);
    const auto streamed = stats.Windows(j);
    ASSERT_EQ(in_memory.size(), streamed.size()) << what;
    for (std::size_t w = 0; w < in_memory.size(); ++w) {
      ExpectSameStatistics(in_memory[w], streamed[w], what + fmt::format(" window {}", w));
    }
  }

  // Welch PSD (one pass), bit for bit, the buffer bounded by segment + chunk.
  d::WelchOptions welch;
  welch.segment_length = 256;
  d::WelchStream psd(stream.size(), 1.0 / tau0, welch);
  stream.ForEach([&](std::span<double> r) { psd.Add(r); });
  const d::Spectrum a = d::WelchPsd(memory.rate, 1.0 / tau0, welch);
  const d::Spectrum b = psd.Finish();
  EXPECT_EQ(a.segments, b.segments) << what;
  io::ExpectSameBits(a.density, b.density, what + " PSD");
  io::ExpectSameBits(a.frequency_hz, b.frequency_hz, what + " PSD frequencies");
  EXPECT_LE(psd.resident_samples(), welch.segment_length + stream.resident_samples()) << what;

  // Autocorrelation with a carried tail: to round-off of Ψ(0) (the sums are ordered
  // differently from the whole-record FFT's; 1e-12 is ~1e4 ulps of the n-term sums).
  double mean = 0.0;
  for (double x : memory.rate) mean += x;
  mean /= static_cast<double>(memory.rate.size());
  const std::size_t max_lag = 300;
  d::AutocorrelationStream acf(stream.size(), mean, max_lag, /*block=*/512);
  stream.ForEach([&](std::span<double> r) { acf.Add(r); });
  const std::vector<double> streamed_psi = acf.Finish();
  const std::vector<double> psi = d::Autocorrelation(memory.rate, max_lag);
  ASSERT_EQ(psi.size(), streamed_psi.size());
  for (std::size_t k = 0; k <= max_lag; ++k) {
    EXPECT_NEAR(streamed_psi[k], psi[k], 1e-12 * psi[0]) << what << " lag " << k;
  }
  EXPECT_LE(acf.resident_samples(), 512 + stream.resident_samples()) << what;
}

TEST(RateStream, EveryFormatGivesTheInMemoryDriftStatisticsAndPsd) {
  // 3001 samples through hundreds of chunks (sizes not multiples of a sample or a line).
  const io::TempDir dir;
  const std::vector<double> v = io::Record(3001);
  io::WriteText(dir.File("timed.csv"), io::CsvWithTime(v));
  std::string plain = "% no header, no time\n";
  for (double x : v) plain += fmt::format("{}\n", x);
  io::WriteText(dir.File("plain.txt"), plain);
  io::WriteRaw(dir.File("rate.f64"), v);
  std::vector<float> f32(v.begin(), v.end());
  io::WriteRaw(dir.File("rate.f32"), f32);
  std::vector<std::int32_t> counts(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    counts[k] = static_cast<std::int32_t>(std::lround(v[k] * 1e6));
  }
  io::WriteRaw(dir.File("counts.i32"), counts);
  io::WriteHdf5Series(dir.File("rate.h5"), "/imu/gyro_x", v);

  const auto rate = Kind(io::DataKind::kRate, "deg/h", 100.0);
  // τ0 from the time column (the counting pass sets it).
  ExpectPathsAgree(dir.File("timed.csv"), ReadAs(io::SeriesFormat::kText, "rate_deg_per_h"),
                   Kind(io::DataKind::kRate, "deg/h", 0.0), 97);
  ExpectPathsAgree(dir.File("plain.txt"), ReadAs(io::SeriesFormat::kText), rate, 61);
  ExpectPathsAgree(dir.File("rate.f64"), ReadAs(io::SeriesFormat::kFloat64), rate, 100);
  ExpectPathsAgree(dir.File("rate.f32"), ReadAs(io::SeriesFormat::kFloat32), rate, 64);
  // Pulse counts as angle increments (rates v·si/τ0) and the same record read as an angle
  // (rates from differences carried across chunk boundaries).
  ExpectPathsAgree(dir.File("counts.i32"), ReadAs(io::SeriesFormat::kInt32, "", 1e-3),
                   Kind(io::DataKind::kIncrement, "arcsec", 400.0), 68);
  ExpectPathsAgree(dir.File("counts.i32"), ReadAs(io::SeriesFormat::kInt32, "", 1e-3),
                   Kind(io::DataKind::kAngle, "arcsec", 400.0), 44);
  ExpectPathsAgree(dir.File("rate.h5"), ReadAs(io::SeriesFormat::kHdf5, "/imu/gyro_x"), rate, 128);
}

TEST(RateStream, RefusesWhatTheInMemoryPathRefuses) {
  const io::TempDir dir;
  io::WriteText(dir.File("one.txt"), "1.5\n");
  EXPECT_THROW(RateStream(dir.File("one.txt"), ReadAs(io::SeriesFormat::kText),
                          Kind(io::DataKind::kRate, "deg/h", 10.0), {"", 64}),
               InputError);
  // A time gap in a later chunk: refused with the in-memory path's message.
  std::vector<double> v = io::Record(400);
  std::string text = "time_s,rate\n";
  for (std::size_t k = 0; k < v.size(); ++k) {
    text += fmt::format("{},{}\n", static_cast<double>(k + (k >= 300 ? 5 : 0)) / 100.0, v[k]);
  }
  io::WriteText(dir.File("gap.csv"), text);
  const auto read = ReadAs(io::SeriesFormat::kText, "rate");
  const auto analysis = Kind(io::DataKind::kRate, "deg/h", 0.0);
  std::string memory_message, stream_message;
  try {
    io::LoadAnalysisInput(dir.File("gap.csv"), read, analysis);
  } catch (const InputError& e) {
    memory_message = e.what();
  }
  try {
    RateStream(dir.File("gap.csv"), read, analysis, {"", 64});
  } catch (const InputError& e) {
    stream_message = e.what();
  }
  EXPECT_NE(memory_message.find("gap"), std::string::npos) << memory_message;
  EXPECT_EQ(memory_message, stream_message);
  // No sample rate and no time column.
  io::WriteRaw(dir.File("rate.f64"), v);
  EXPECT_THROW(RateStream(dir.File("rate.f64"), ReadAs(io::SeriesFormat::kFloat64),
                          Kind(io::DataKind::kRate, "deg/h", 0.0)),
               InputError);
}

// A float64 dataset of the given shape, values 0, 1, 2, … in row-major order.
void WriteHdf5Shape(const std::string& path, const std::vector<hsize_t>& shape) {
  hsize_t count = 1;
  for (hsize_t d : shape) count *= d;
  std::vector<double> values(count);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = 1e-3 * static_cast<double>(i);
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t space = H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr);
  const hid_t data =
      H5Dcreate2(file, "/gyro", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(data, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Dclose(data);
  H5Sclose(space);
  H5Fclose(file);
}

TEST(RateStream, AnHdf5DatasetOfTheWrongRankIsRefusedByBothPathsWithItsShape) {
  // Issue 3, bad input: "an HDF5 dataset of the wrong rank" — a 40×3 table (three channels)
  // and a rank-3 cube are refused naming the shape; a 400×1 column is a series.
  const io::TempDir dir;
  const auto read = ReadAs(io::SeriesFormat::kHdf5, "/gyro");
  const auto analysis = Kind(io::DataKind::kRate, "deg/h", 10.0);
  for (const auto& [shape, text] :
       {std::pair<std::vector<hsize_t>, std::string>{{40, 3}, "has rank 2 and shape 40×3"},
        std::pair<std::vector<hsize_t>, std::string>{{4, 5, 6}, "has rank 3 and shape 4×5×6"}}) {
    WriteHdf5Shape(dir.File("bad.h5"), shape);
    for (const bool streamed : {false, true}) {
      try {
        if (streamed) {
          RateStream(dir.File("bad.h5"), read, analysis, {"", 64});
        } else {
          io::LoadAnalysisInput(dir.File("bad.h5"), read, analysis);
        }
        ADD_FAILURE() << text << ": no error";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("select one channel"), std::string::npos);
      }
    }
  }
  WriteHdf5Shape(dir.File("column.h5"), {400, 1});
  ExpectPathsAgree(dir.File("column.h5"), read, analysis, 64);
}

}  // namespace
}  // namespace gyrolab::jobs
