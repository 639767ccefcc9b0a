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
#include <cstddef>
#include <limits>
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

// Sample-time problems of a series, with their sample indices.
struct TimingReport {
  double nominal_period_s = 0.0;           // median of the time steps
  std::vector<std::size_t> non_monotonic;  // index i where t[i] < t[i−1]
  std::vector<std::size_t> duplicates;     // t[i] == t[i−1]
  std::vector<std::size_t> gaps;           // t[i] − t[i−1] > 1.5 × nominal
  bool clean() const { return non_monotonic.empty() && duplicates.empty() && gaps.empty(); }
  // One line naming the first few problems by sample index and time.
  std::string Describe(const std::vector<double>& time_s) const;
};
TimingReport CheckTiming(const std::vector<double>& time_s);

}  // namespace gyrolab::io
