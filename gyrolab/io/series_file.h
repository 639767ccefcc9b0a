#pragma once
// Sample series from files, for the drift-analysis commands (allan, drift, psd):
//   text    CSV or whitespace/tab separated; '#' and '%' start comment lines; an optional
//           header row of column names (detected: a first row that is not all numbers);
//           the column chosen by name or 1-based index (default: the only column, or the
//           last column when the first is a time column). Parsed with fast_float from one
//           buffer (no iostream per cell).
//   f64, f32, i32  raw little-endian samples of one channel; every sample × `scale`
//           (e.g. the pulse weight of i32 counts).
//   hdf5    a one-dimensional dataset (or an N×1 / 1×N one) of a numeric type, see hdf5_series.h.
//   record  one channel of a gyrolab test record CSV (records/csv.h), optionally one segment,
//           times from its time_s column: see record_series.h.
// A time column (name time_s / time / t, or `time_column`) is read when present and checked
// for order and gaps (CheckTiming). Errors are InputError "FILE:LINE: what; how to fix".
//
// Files are read in chunks (SeriesChunkReader): ReadSeries collects every chunk into memory;
// the streamed Allan path (streamed_input.h) consumes them one at a time, in bounded memory.
// Both give the same samples and the same messages, word for word.
#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace gyrolab::io {

enum class SeriesFormat { kText, kFloat64, kFloat32, kInt32, kHdf5, kRecord };

// "text", "f64", "f32", "i32", "hdf5", "record"; throws InputError listing the formats otherwise.
SeriesFormat ParseSeriesFormat(const std::string& name);

struct SeriesReadOptions {
  SeriesFormat format = SeriesFormat::kText;
  std::string column;       // text: name or 1-based index; hdf5: dataset path ("/gyro/x");
                            // record: the channel ("torquer_current", a truth channel)
  std::string time_column;  // text: name or index of a time column in seconds; "" = auto
  double scale = 1.0;       // multiplies every sample
  // record only: the declared unit per mA of a current channel (e.g. a torquer scale factor
  // in deg/h/mA); NaN when not given (a current channel then cannot be read).
  double scale_factor_per_mA = std::numeric_limits<double>::quiet_NaN();
  // record only: 1-based index of the one segment to read, in recording order; 0 = all.
  std::size_t segment = 0;
};

struct Series {
  std::vector<double> values;  // × scale, in the file's unit
  std::vector<double> time_s;  // empty when the file has no time column
  std::string source;          // path
  std::string column;          // the column or dataset read
  // True when the values are SI of their quantity by the file's own definition (a record's
  // truth channel): PrepareAnalysisInput then accepts only the SI unit as --units.
  bool si_values = false;
};

Series ReadSeries(const std::string& path, const SeriesReadOptions& options);
// The text reader on a buffer (`source` names it in messages).
Series ParseTextSeries(const std::string& text, const std::string& source,
                       const SeriesReadOptions& options);

// File bytes per chunk of SeriesChunkReader by default.
inline constexpr std::size_t kDefaultChunkBytes = std::size_t{1} << 20;

// A series file read a chunk at a time: what ReadSeries returns, in pieces, with memory bounded
// by `chunk_bytes` (text: a buffer of chunk_bytes, grown only to hold a longer line, and the
// samples of its lines; raw: chunk_bytes of samples; HDF5: hyperslabs of chunk_bytes / 8
// samples). Errors are ReadSeries's, word for word: text messages carry the file's line number,
// raw and HDF5 ones the sample's index in the whole series.
class SeriesChunkReader {
 public:
  // Opens the file (and checks what can be checked before reading: raw file size, HDF5 dataset).
  SeriesChunkReader(const std::string& path, const SeriesReadOptions& options,
                    std::size_t chunk_bytes = kDefaultChunkBytes);
  ~SeriesChunkReader();
  SeriesChunkReader(const SeriesChunkReader&) = delete;
  SeriesChunkReader& operator=(const SeriesChunkReader&) = delete;

  // Reads the next chunk, of at least one sample; false at the end of the file. At the end of
  // a text file without samples throws ReadSeries's "no samples" InputError.
  bool Next();
  std::span<double> values() { return values_; }  // × scale, file unit; may be overwritten
  std::span<const double> values() const { return values_; }
  std::span<const double> time_s() const { return time_s_; }  // empty without a time column
  std::size_t first_sample() const { return first_sample_; }  // index of values()[0]
  // The column or dataset read (text: set by the first chunk).
  const std::string& column() const;

  struct Source;  // one per format (series_file.cc)

 private:
  std::unique_ptr<Source> source_;
  std::vector<double> values_, time_s_;
  std::size_t first_sample_ = 0;
};

// The number of samples of a file without reading it all: exact for raw and HDF5 files; for
// text (and a record CSV: all its rows) the file size over the mean length of the lines of its
// first chunk (an over-estimate by the header and comment lines). For choosing between the
// in-memory and streamed paths.
std::size_t EstimateSeriesSamples(const std::string& path, const SeriesReadOptions& options);

// Sample-time problems of a series, with their sample indices (the first kMaxListed of each
// kind; the counts are complete).
struct TimingReport {
  static constexpr std::size_t kMaxListed = 1000;
  double nominal_period_s = 0.0;           // median of the time steps
  std::vector<std::size_t> non_monotonic;  // index i where t[i] < t[i−1]
  std::vector<std::size_t> duplicates;     // t[i] == t[i−1]
  std::vector<std::size_t> gaps;           // t[i] − t[i−1] > 1.5 × nominal
  std::size_t non_monotonic_count = 0, duplicate_count = 0, gap_count = 0;
  bool clean() const { return non_monotonic_count + duplicate_count + gap_count == 0; }
  // One line naming the first few problems by sample index and time.
  std::string Describe(std::span<const double> time_s) const;
};
// In bounded memory whatever N (no copy of the steps): the median step by radix selection on
// the steps' bit patterns (four counting passes over t, exact: the value nth_element finds),
// then one pass that classifies each step. Works on a mapped file (streamed_input.h) as on
// a vector.
TimingReport CheckTiming(std::span<const double> time_s);

}  // namespace gyrolab::io
