#include "gyrolab/io/series_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <fast_float/fast_float.h>
#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/memory.h"
#include "gyrolab/io/hdf5_series.h"
#include "gyrolab/io/record_series.h"

namespace gyrolab::io {
namespace {

// A file opened for reading, closed at scope exit.
class InputFile {
 public:
  explicit InputFile(const std::string& path) : path_(path), fd_(open(path.c_str(), O_RDONLY)) {
    struct stat info {};
    if (fd_ < 0 || fstat(fd_, &info) != 0 || S_ISDIR(info.st_mode)) {
      throw InputError(path + ": cannot open the file; check the path and permissions");
    }
    size_ = static_cast<std::size_t>(info.st_size);
  }
  ~InputFile() {
    if (fd_ >= 0) close(fd_);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  std::size_t size() const { return size_; }
  // Reads up to `bytes`; 0 at the end of the file.
  std::size_t Read(char* data, std::size_t bytes) {
    while (true) {
      const ssize_t n = read(fd_, data, bytes);
      if (n >= 0) return static_cast<std::size_t>(n);
      if (errno != EINTR) throw InputError(path_ + ": the file could not be read completely");
    }
  }

 private:
  std::string path_;
  int fd_;
  std::size_t size_ = 0;
};

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

// Splits a line into cells: on commas when the file uses them, else on runs of blanks.
void SplitCells(std::string_view line, bool comma, std::vector<std::string_view>& cells) {
  cells.clear();
  if (comma) {
    std::size_t start = 0;
    while (true) {
      const std::size_t end = line.find(',', start);
      cells.push_back(Trim(line.substr(start, end == std::string_view::npos ? end : end - start)));
      if (end == std::string_view::npos) break;
      start = end + 1;
    }
    return;
  }
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) cells.push_back(line.substr(start, i - start));
  }
}

bool ParseNumber(std::string_view cell, double& value) {
  const char* end = cell.data() + cell.size();
  const auto result = fast_float::from_chars(cell.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

// The hot path for a data row: walks the row once, parsing only the value (and time) cells.
// Returns false on anything unusual (wrong cell count, a cell that is not a finite number);
// the caller then re-reads the row the slow way to report exactly what is wrong.
bool FastRow(std::string_view line, bool comma, std::size_t columns, int value_column,
             int time_column, double& value, double& time) {
  const char* p = line.data();
  const char* const end = p + line.size();
  std::size_t cell = 0;
  bool got_value = false, got_time = time_column < 0;
  while (true) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    if (!comma && p == end) break;
    const char* cell_end;
    if (comma) {
      const void* found = std::memchr(p, ',', static_cast<std::size_t>(end - p));
      cell_end = found ? static_cast<const char*>(found) : end;
    } else {
      cell_end = p;
      while (cell_end < end && *cell_end != ' ' && *cell_end != '\t' && *cell_end != '\r') {
        ++cell_end;
      }
    }
    const int index = static_cast<int>(cell);
    if (index == value_column || index == time_column) {
      double v;
      const auto r = fast_float::from_chars(p, cell_end, v);
      if (r.ec != std::errc()) return false;
      for (const char* q = r.ptr; q < cell_end; ++q) {
        if (*q != ' ' && *q != '\t' && *q != '\r') return false;
      }
      if (!std::isfinite(v)) return false;
      if (index == value_column) {
        value = v;
        got_value = true;
      } else {
        time = v;
        got_time = true;
      }
    }
    ++cell;
    if (cell_end == end) break;
    p = comma ? cell_end + 1 : cell_end;
  }
  return cell == columns && got_value && got_time;
}

bool IsComment(std::string_view line) {
  const std::string_view t = Trim(line);
  return t.empty() || t.front() == '#' || t.front() == '%';
}

// Index of `wanted` among header names or as a 1-based number; -1 when absent.
int FindColumn(const std::vector<std::string>& names, std::size_t columns,
               const std::string& wanted) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == wanted) return static_cast<int>(i);
  }
  double index = 0;
  if (ParseNumber(wanted, index) && index >= 1 && index == std::floor(index) &&
      index <= static_cast<double>(columns)) {
    return static_cast<int>(index) - 1;
  }
  return -1;
}

// The text format's state machine over lines: header and column detection on the first
// non-comment row, then one value (and time) per data row. Fed whole lines in any number of
// pieces (the last piece may end without a newline); line numbers run on across pieces.
class TextParser {
 public:
  // `reserve_for_bytes` > 0: the input's total size, to reserve the sample vectors for all of it
  // at the first data row (the in-memory readers); 0 for chunk-sized vectors.
  TextParser(std::string source, const SeriesReadOptions& options, std::size_t reserve_for_bytes)
      : source_(std::move(source)), options_(options), reserve_for_bytes_(reserve_for_bytes) {}

  // Appends the samples of the lines of `text` to values and times.
  void Parse(std::string_view text, std::vector<double>& values, std::vector<double>& times);
  // At the end of the input: throws when it held no sample.
  void Finish() const {
    if (samples_ == 0) {
      throw InputError(source_ +
                       ": no samples (the file is empty or holds only comments and a "
                       "header)");
    }
  }
  const std::string& column() const { return column_; }

 private:
  // The first non-comment row: delimiter, header, columns. True when it is a header row.
  bool Configure(std::string_view line);
  // A row the fast path refused: the exact message of what is wrong (or, if nothing is, the
  // row's samples).
  void SlowRow(std::string_view line, std::vector<double>& values, std::vector<double>& times);

  std::string source_;
  SeriesReadOptions options_;
  std::size_t reserve_for_bytes_;
  std::vector<std::string_view> cells_;
  std::vector<std::string> names_;
  std::string column_;
  std::size_t columns_ = 0;
  int value_column_ = -1, time_column_ = -1;
  bool comma_ = false, configured_ = false;
  std::size_t line_number_ = 0;
  std::size_t consumed_ = 0;  // bytes of the input before the current piece
  std::size_t samples_ = 0;
};

bool TextParser::Configure(std::string_view line) {
  comma_ = line.find(',') != std::string_view::npos;
  SplitCells(line, comma_, cells_);
  columns_ = cells_.size();
  bool numeric = true;
  double unused;
  for (auto c : cells_) numeric = numeric && ParseNumber(c, unused);
  if (!numeric) {
    for (auto c : cells_) names_.emplace_back(c);
  }
  const auto is_time = [](const std::string& n) {
    return n == "time_s" || n == "time" || n == "t";
  };
  const auto listing = [&] {
    return names_.empty() ? std::to_string(columns_) + " unnamed"
                          : fmt::format("{}", fmt::join(names_, ", "));
  };
  if (!options_.time_column.empty()) {
    time_column_ = FindColumn(names_, columns_, options_.time_column);
    if (time_column_ < 0) {
      throw InputError(fmt::format("{}:{}: no time column '{}' (columns: {})", source_,
                                   line_number_, options_.time_column, listing()));
    }
  } else {
    for (std::size_t i = 0; i < names_.size(); ++i) {
      if (is_time(names_[i])) time_column_ = static_cast<int>(i);
    }
  }
  if (!options_.column.empty()) {
    value_column_ = FindColumn(names_, columns_, options_.column);
    if (value_column_ < 0) {
      throw InputError(fmt::format(
          "{}:{}: no column '{}' (columns: {}); name one with --column NAME or a 1-based "
          "index",
          source_, line_number_, options_.column, listing()));
    }
  } else if (columns_ == 1) {
    value_column_ = 0;
  } else if (columns_ == 2 && time_column_ == 0) {
    value_column_ = 1;  // a header "time_s, <data>": the data column
  } else {
    throw InputError(fmt::format(
        "{}:{}: {} columns and none chosen; name the data column with --column NAME or a "
        "1-based index",
        source_, line_number_, columns_));
  }
  column_ = names_.empty() ? std::to_string(value_column_ + 1)
                           : names_[static_cast<std::size_t>(value_column_)];
  configured_ = true;
  return !numeric;
}

void TextParser::Parse(std::string_view text, std::vector<double>& values,
                       std::vector<double>& times) {
  // The row layout and counters in locals for the hot loop (members are reloaded after every
  // push_back otherwise); written back before anything that reads them.
  bool comma = comma_;
  std::size_t columns = columns_;
  int value_column = value_column_, time_column = time_column_;
  const double scale = options_.scale;
  std::size_t line_number = line_number_, samples = samples_;
  std::size_t offset = 0;
  while (offset < text.size()) {
    const char* begin = text.data() + offset;
    const void* newline = std::memchr(begin, '\n', text.size() - offset);
    const std::size_t length =
        newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin)
                : text.size() - offset;
    const std::string_view line(begin, length);
    const std::size_t line_start = consumed_ + offset;
    offset += length + 1;
    ++line_number;
    if (IsComment(line)) continue;
    if (!configured_) {
      line_number_ = line_number;
      const bool header = Configure(line);
      comma = comma_;
      columns = columns_;
      value_column = value_column_;
      time_column = time_column_;
      if (header) continue;
    }
    if (samples == 0 && reserve_for_bytes_ > 0) {
      // Reserve for the rest of the input from the first data row's length (+25 %): one
      // allocation instead of log₂(n) reallocations and copies.
      const std::size_t expected = (std::max(reserve_for_bytes_, line_start) - line_start) /
                                       std::max<std::size_t>(length + 1, 2) * 5 / 4 +
                                   16;
      values.reserve(expected);
      AdviseHugePages(values.data(), expected * sizeof(double));
      if (time_column >= 0) {
        times.reserve(expected);
        AdviseHugePages(times.data(), expected * sizeof(double));
      }
    }
    ++samples;
    double value = 0, time = 0;
    // The fast path, unless the sample × scale overflows (SlowRow then says so).
    if (FastRow(line, comma, columns, value_column, time_column, value, time) &&
        std::isfinite(value * scale)) {
      values.push_back(value * scale);
      if (time_column >= 0) times.push_back(time);
      continue;
    }
    line_number_ = line_number;
    SlowRow(line, values, times);
  }
  line_number_ = line_number;
  samples_ = samples;
  consumed_ += text.size();
}

void TextParser::SlowRow(std::string_view line, std::vector<double>& values,
                         std::vector<double>& times) {
  SplitCells(line, comma_, cells_);
  if (cells_.size() != columns_) {
    throw InputError(fmt::format("{}:{}: {} cells where the file has {} columns", source_,
                                 line_number_, cells_.size(), columns_));
  }
  double value;
  const auto cell = cells_[static_cast<std::size_t>(value_column_)];
  if (!ParseNumber(cell, value)) {
    throw InputError(fmt::format("{}:{}: column '{}' holds '{}', which is not a number", source_,
                                 line_number_, column_, cell));
  }
  if (!std::isfinite(value)) {
    throw InputError(
        fmt::format("{}:{}: column '{}' holds {}; samples must be finite (cut or "
                    "repair the record)",
                    source_, line_number_, column_, cell));
  }
  if (!std::isfinite(value * options_.scale)) {
    throw InputError(
        fmt::format("{}:{}: column '{}' holds {}, which × --scale {} is not finite; check --scale",
                    source_, line_number_, column_, cell, options_.scale));
  }
  values.push_back(value * options_.scale);
  if (time_column_ >= 0) {
    double t;
    const auto tcell = cells_[static_cast<std::size_t>(time_column_)];
    if (!ParseNumber(tcell, t) || !std::isfinite(t)) {
      throw InputError(
          fmt::format("{}:{}: time '{}' is not a finite number", source_, line_number_, tcell));
    }
    times.push_back(t);
  }
}

// Raw little-endian samples of type T × scale into out; InputError at a non-finite one.
template <class T>
void ConvertRaw(const char* bytes, std::size_t count, double scale, std::size_t first,
                const std::string& path, double* out) {
  static_assert(std::endian::native == std::endian::little, "raw formats are little-endian");
  for (std::size_t i = 0; i < count; ++i) {
    T v;
    std::memcpy(&v, bytes + i * sizeof(T), sizeof(T));
    const double x = static_cast<double>(v) * scale;
    if (!std::isfinite(x)) {
      throw InputError(
          fmt::format("{}: sample {} is not finite; repair or cut the record", path, first + i));
    }
    out[i] = x;
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Chunked reading: one source per format

// Appends at least one sample per Read, false at the end of the input.
struct SeriesChunkReader::Source {
  virtual ~Source() = default;
  virtual bool Read(std::vector<double>& values, std::vector<double>& times) = 0;
  // The number of samples when the format tells it before reading (raw, HDF5), else 0.
  virtual std::size_t known_samples() const { return 0; }
  std::string column;
};

namespace {

class TextSource final : public SeriesChunkReader::Source {
 public:
  TextSource(const std::string& path, const SeriesReadOptions& options, std::size_t chunk_bytes,
             bool reserve_all)
      : file_(path),
        parser_(path, options, reserve_all ? file_.size() : 0),
        buffer_(std::max<std::size_t>(chunk_bytes, 64)) {}

  bool Read(std::vector<double>& values, std::vector<double>& times) override {
    const std::size_t before = values.size();
    while (values.size() == before) {
      if (done_) return false;
      const std::size_t n = file_.Read(buffer_.data() + carry_, buffer_.size() - carry_);
      if (n == 0) {
        // End of file: the last line, without its newline.
        parser_.Parse(std::string_view(buffer_.data(), carry_), values, times);
        carry_ = 0;
        done_ = true;
        parser_.Finish();
        column = parser_.column();
        return values.size() > before;
      }
      const std::size_t filled = carry_ + n;
      const void* last = memrchr(buffer_.data(), '\n', filled);
      if (last == nullptr) {
        // No complete line yet: keep reading, in a larger buffer when this one is full.
        carry_ = filled;
        if (carry_ == buffer_.size()) buffer_.resize(2 * buffer_.size());
        continue;
      }
      // Whole lines to the parser; the partial last line moves to the front.
      const auto lines =
          static_cast<std::size_t>(static_cast<const char*>(last) - buffer_.data()) + 1;
      parser_.Parse(std::string_view(buffer_.data(), lines), values, times);
      column = parser_.column();
      carry_ = filled - lines;
      std::memmove(buffer_.data(), buffer_.data() + lines, carry_);
    }
    return true;
  }

 private:
  InputFile file_;
  TextParser parser_;
  std::vector<char> buffer_;
  std::size_t carry_ = 0;
  bool done_ = false;
};

template <class T>
class RawSource final : public SeriesChunkReader::Source {
 public:
  RawSource(const std::string& path, const SeriesReadOptions& options, std::size_t chunk_bytes)
      : path_(path),
        file_(path),
        scale_(options.scale),
        buffer_(std::max<std::size_t>(chunk_bytes / sizeof(T), 1) * sizeof(T)) {
    column = "raw";
    if (file_.size() % sizeof(T) != 0) {
      throw InputError(
          fmt::format("{}: {} bytes is not a whole number of {}-byte samples; check "
                      "--format (f64, f32, i32)",
                      path, file_.size(), sizeof(T)));
    }
  }

  std::size_t known_samples() const override { return file_.size() / sizeof(T); }

  bool Read(std::vector<double>& values, std::vector<double>&) override {
    std::size_t filled = 0;
    while (filled < buffer_.size()) {
      const std::size_t n = file_.Read(buffer_.data() + filled, buffer_.size() - filled);
      if (n == 0) break;
      filled += n;
    }
    if (filled % sizeof(T) != 0) {
      throw InputError(path_ + ": the file could not be read completely");
    }
    const std::size_t count = filled / sizeof(T);
    if (count == 0) return false;
    const std::size_t at = values.size();
    values.resize(at + count);
    ConvertRaw<T>(buffer_.data(), count, scale_, read_, path_, values.data() + at);
    read_ += count;
    return true;
  }

 private:
  std::string path_;
  InputFile file_;
  double scale_;
  std::vector<char> buffer_;
  std::size_t read_ = 0;
};

class Hdf5Source final : public SeriesChunkReader::Source {
 public:
  Hdf5Source(const std::string& path, const SeriesReadOptions& options, std::size_t chunk_bytes)
      : data_(path, options.column),
        scale_(options.scale),
        chunk_(std::max<std::size_t>(chunk_bytes / sizeof(double), 1)) {
    column = options.column;
  }

  std::size_t known_samples() const override { return data_.size(); }

  bool Read(std::vector<double>& values, std::vector<double>&) override {
    const std::size_t count = std::min(chunk_, data_.size() - read_);
    if (count == 0) return false;
    const std::size_t at = values.size();
    values.resize(at + count);
    data_.Read(read_, count, scale_, values.data() + at);
    read_ += count;
    return true;
  }

 private:
  Hdf5SeriesDataset data_;
  double scale_;
  std::size_t chunk_;
  std::size_t read_ = 0;
};

std::unique_ptr<SeriesChunkReader::Source> MakeSource(const std::string& path,
                                                      const SeriesReadOptions& options,
                                                      std::size_t chunk_bytes, bool reserve_all) {
  switch (options.format) {
    case SeriesFormat::kText:
      return std::make_unique<TextSource>(path, options, chunk_bytes, reserve_all);
    case SeriesFormat::kFloat64:
      return std::make_unique<RawSource<double>>(path, options, chunk_bytes);
    case SeriesFormat::kFloat32:
      return std::make_unique<RawSource<float>>(path, options, chunk_bytes);
    case SeriesFormat::kInt32:
      return std::make_unique<RawSource<std::int32_t>>(path, options, chunk_bytes);
    case SeriesFormat::kHdf5:
      return std::make_unique<Hdf5Source>(path, options, chunk_bytes);
    case SeriesFormat::kRecord:
      // ReadSeries reads a record whole; it is not read in chunks.
      throw InputError(path +
                       ": --format record is read whole, not in chunks; analyse it without "
                       "--stream (a record fits in memory)");
  }
  throw InputError(path + ": unknown format");
}

}  // namespace

SeriesChunkReader::SeriesChunkReader(const std::string& path, const SeriesReadOptions& options,
                                     std::size_t chunk_bytes)
    : source_(MakeSource(path, options, chunk_bytes, false)) {}

SeriesChunkReader::~SeriesChunkReader() = default;

bool SeriesChunkReader::Next() {
  first_sample_ += values_.size();
  values_.clear();
  time_s_.clear();
  return source_->Read(values_, time_s_);
}

const std::string& SeriesChunkReader::column() const { return source_->column; }

// ---------------------------------------------------------------------------------------------

SeriesFormat ParseSeriesFormat(const std::string& name) {
  if (name == "text") return SeriesFormat::kText;
  if (name == "f64") return SeriesFormat::kFloat64;
  if (name == "f32") return SeriesFormat::kFloat32;
  if (name == "i32") return SeriesFormat::kInt32;
  if (name == "hdf5") return SeriesFormat::kHdf5;
  if (name == "record") return SeriesFormat::kRecord;
  throw InputError("--format " + name + ": unknown; use text, f64, f32, i32, hdf5 or record");
}

Series ParseTextSeries(const std::string& text, const std::string& source,
                       const SeriesReadOptions& options) {
  Series s;
  s.source = source;
  TextParser parser(source, options, text.size());
  parser.Parse(text, s.values, s.time_s);
  parser.Finish();
  s.column = parser.column();
  return s;
}

Series ReadSeries(const std::string& path, const SeriesReadOptions& options) {
  // A test record is one CSV of many channels: read whole (records/csv.h), then the channel.
  if (options.format == SeriesFormat::kRecord) return ReadRecordSeries(path, options);
  // The chunked source with every chunk appended (raw and HDF5: reserved exactly; text: from
  // the first data row's length and the file size).
  Series s;
  s.source = path;
  const auto source = MakeSource(path, options, kDefaultChunkBytes, true);
  if (const std::size_t n = source->known_samples(); n > 0) {
    s.values.reserve(n);
    AdviseHugePages(s.values.data(), n * sizeof(double));
  }
  while (source->Read(s.values, s.time_s)) {
  }
  s.column = source->column;
  return s;
}

std::size_t EstimateSeriesSamples(const std::string& path, const SeriesReadOptions& options) {
  if (options.format != SeriesFormat::kText && options.format != SeriesFormat::kRecord) {
    return MakeSource(path, options, kDefaultChunkBytes, false)->known_samples();
  }
  // Text and record CSV: the lines of the first chunk give the mean line length.
  InputFile file(path);
  std::vector<char> head(std::min(file.size(), kDefaultChunkBytes));
  std::size_t filled = 0;
  while (filled < head.size()) {
    const std::size_t n = file.Read(head.data() + filled, head.size() - filled);
    if (n == 0) break;
    filled += n;
  }
  const auto lines = static_cast<std::size_t>(
      std::count(head.begin(), head.begin() + static_cast<long>(filled), '\n'));
  if (filled == file.size()) return lines + 1;
  return lines == 0 ? 1 : file.size() / std::max<std::size_t>(filled / lines, 1);
}

// ---------------------------------------------------------------------------------------------
// Timing

namespace {

// Order-preserving key of a double: unsigned comparison of keys is the numeric order
// (−0 just below +0).
std::uint64_t OrderKey(double v) {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
  return (bits & kSign) != 0 ? ~bits : bits | kSign;
}

double FromOrderKey(std::uint64_t key) {
  constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
  return std::bit_cast<double>((key & kSign) != 0 ? key & ~kSign : ~key);
}

// The step t[i] − t[i−1] of rank `rank` (0-based, in ascending order) among i = 1..n−1: radix
// selection, 16 bits of the order key per counting pass, most significant first.
double StepOfRank(std::span<const double> t, std::size_t rank) {
  std::vector<std::size_t> counts(std::size_t{1} << 16);
  std::uint64_t prefix = 0;  // the key's digits chosen so far
  for (int shift = 48; shift >= 0; shift -= 16) {
    std::fill(counts.begin(), counts.end(), 0);
    const std::uint64_t chosen = shift == 48 ? 0 : ~std::uint64_t{0} << (shift + 16);
    for (std::size_t i = 1; i < t.size(); ++i) {
      const std::uint64_t key = OrderKey(t[i] - t[i - 1]);
      if ((key & chosen) == prefix) ++counts[(key >> shift) & 0xFFFF];
    }
    std::size_t digit = 0;
    while (rank >= counts[digit]) rank -= counts[digit++];
    prefix |= static_cast<std::uint64_t>(digit) << shift;
  }
  return FromOrderKey(prefix);
}

}  // namespace

TimingReport CheckTiming(std::span<const double> time_s) {
  TimingReport r;
  if (time_s.size() < 2) return r;
  // The median of the n − 1 steps: the element of rank (n − 1)/2 ("+0" for a zero median).
  r.nominal_period_s = StepOfRank(time_s, (time_s.size() - 1) / 2) + 0.0;
  auto note = [](std::vector<std::size_t>& where, std::size_t& count, std::size_t i) {
    if (count++ < TimingReport::kMaxListed) where.push_back(i);
  };
  const double gap = 1.5 * r.nominal_period_s;
  for (std::size_t i = 1; i < time_s.size(); ++i) {
    const double step = time_s[i] - time_s[i - 1];
    if (step < 0) {
      note(r.non_monotonic, r.non_monotonic_count, i);
    } else if (step == 0) {
      note(r.duplicates, r.duplicate_count, i);
    } else if (step > gap) {
      note(r.gaps, r.gap_count, i);
    }
  }
  return r;
}

std::string TimingReport::Describe(std::span<const double> time_s) const {
  std::string out;
  auto list = [&](const std::string& what, const std::vector<std::size_t>& where,
                  std::size_t count) {
    if (count == 0) return;
    out += fmt::format("{}{} {} (first at sample {}, t = {} s)", out.empty() ? "" : "; ", count,
                       what, where.front(), time_s[where.front()]);
  };
  list("time step(s) backwards", non_monotonic, non_monotonic_count);
  list("duplicated time(s)", duplicates, duplicate_count);
  list(fmt::format("gap(s) longer than 1.5 × the {} s sample period", nominal_period_s), gaps,
       gap_count);
  return out;
}

}  // namespace gyrolab::io
