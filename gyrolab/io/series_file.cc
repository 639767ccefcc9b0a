#include "gyrolab/io/series_file.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

#include <fast_float/fast_float.h>
#include <fmt/format.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/memory.h"
#include "gyrolab/io/hdf5_series.h"
#include "gyrolab/io/record_series.h"

namespace gyrolab::io {
namespace {

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file; check the path and permissions");
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::string buffer(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)), '\0');
  in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  if (!in) throw InputError(path + ": the file could not be read completely");
  return buffer;
}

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

template <class T>
Series ReadBinary(const std::string& path, double scale) {
  const std::string bytes = ReadWholeFile(path);
  if (bytes.size() % sizeof(T) != 0) {
    throw InputError(
        fmt::format("{}: {} bytes is not a whole number of {}-byte samples; check "
                    "--format (f64, f32, i32)",
                    path, bytes.size(), sizeof(T)));
  }
  static_assert(std::endian::native == std::endian::little, "raw formats are little-endian");
  Series s;
  s.source = path;
  s.column = "raw";
  s.values.resize(bytes.size() / sizeof(T));
  for (std::size_t i = 0; i < s.values.size(); ++i) {
    T v;
    std::memcpy(&v, bytes.data() + i * sizeof(T), sizeof(T));
    const double x = static_cast<double>(v) * scale;
    if (!std::isfinite(x)) {
      throw InputError(
          fmt::format("{}: sample {} is not finite; repair or cut the record", path, i));
    }
    s.values[i] = x;
  }
  return s;
}

}  // namespace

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
  std::vector<std::string_view> cells;
  std::vector<std::string> names;
  std::size_t columns = 0;
  int value_column = -1, time_column = -1;
  bool comma = false, configured = false;
  std::size_t line_number = 0, offset = 0;
  while (offset < text.size()) {
    const char* begin = text.data() + offset;
    const void* newline = std::memchr(begin, '\n', text.size() - offset);
    const std::size_t length =
        newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin)
                : text.size() - offset;
    const std::string_view line(begin, length);
    offset += length + 1;
    ++line_number;
    if (IsComment(line)) continue;
    if (!configured) {
      // First non-comment row: delimiter, header, columns.
      comma = line.find(',') != std::string_view::npos;
      SplitCells(line, comma, cells);
      columns = cells.size();
      bool numeric = true;
      double unused;
      for (auto c : cells) numeric = numeric && ParseNumber(c, unused);
      if (!numeric) {
        for (auto c : cells) names.emplace_back(c);
      }
      const auto is_time = [](const std::string& n) {
        return n == "time_s" || n == "time" || n == "t";
      };
      if (!options.time_column.empty()) {
        time_column = FindColumn(names, columns, options.time_column);
        if (time_column < 0) {
          throw InputError(fmt::format("{}:{}: no time column '{}' (columns: {})", source,
                                       line_number, options.time_column,
                                       names.empty() ? std::to_string(columns) + " unnamed"
                                                     : fmt::format("{}", fmt::join(names, ", "))));
        }
      } else {
        for (std::size_t i = 0; i < names.size(); ++i) {
          if (is_time(names[i])) time_column = static_cast<int>(i);
        }
      }
      if (!options.column.empty()) {
        value_column = FindColumn(names, columns, options.column);
        if (value_column < 0) {
          throw InputError(fmt::format(
              "{}:{}: no column '{}' (columns: {}); name one with --column NAME or a 1-based "
              "index",
              source, line_number, options.column,
              names.empty() ? std::to_string(columns) + " unnamed"
                            : fmt::format("{}", fmt::join(names, ", "))));
        }
      } else if (columns == 1) {
        value_column = 0;
      } else if (columns == 2 && time_column == 0) {
        value_column = 1;  // a header "time_s, <data>": the data column
      } else {
        throw InputError(fmt::format(
            "{}:{}: {} columns and none chosen; name the data column with --column NAME or a "
            "1-based index",
            source, line_number, columns));
      }
      s.column = names.empty() ? std::to_string(value_column + 1)
                               : names[static_cast<std::size_t>(value_column)];
      configured = true;
      if (!numeric) continue;
    }
    if (s.values.empty()) {
      // Reserve for the rest of the file from the first data row's length (+25 %): one
      // allocation instead of log₂(n) reallocations and copies.
      const std::size_t expected =
          (text.size() - offset + length + 1) / std::max<std::size_t>(length + 1, 2) * 5 / 4 + 16;
      s.values.reserve(expected);
      AdviseHugePages(s.values.data(), expected * sizeof(double));
      if (time_column >= 0) {
        s.time_s.reserve(expected);
        AdviseHugePages(s.time_s.data(), expected * sizeof(double));
      }
    }
    {
      double value = 0, time = 0;
      if (FastRow(line, comma, columns, value_column, time_column, value, time)) {
        s.values.push_back(value * options.scale);
        if (time_column >= 0) s.time_s.push_back(time);
        continue;
      }
    }
    // Something is off in this row: find it and say exactly what.
    SplitCells(line, comma, cells);
    if (cells.size() != columns) {
      throw InputError(fmt::format("{}:{}: {} cells where the file has {} columns", source,
                                   line_number, cells.size(), columns));
    }
    double value;
    const auto cell = cells[static_cast<std::size_t>(value_column)];
    if (!ParseNumber(cell, value)) {
      throw InputError(fmt::format("{}:{}: column '{}' holds '{}', which is not a number", source,
                                   line_number, s.column, cell));
    }
    if (!std::isfinite(value)) {
      throw InputError(
          fmt::format("{}:{}: column '{}' holds {}; samples must be finite (cut or "
                      "repair the record)",
                      source, line_number, s.column, cell));
    }
    s.values.push_back(value * options.scale);
    if (time_column >= 0) {
      double t;
      const auto tcell = cells[static_cast<std::size_t>(time_column)];
      if (!ParseNumber(tcell, t) || !std::isfinite(t)) {
        throw InputError(
            fmt::format("{}:{}: time '{}' is not a finite number", source, line_number, tcell));
      }
      s.time_s.push_back(t);
    }
  }
  if (s.values.empty()) {
    throw InputError(source +
                     ": no samples (the file is empty or holds only comments and a "
                     "header)");
  }
  return s;
}

Series ReadSeries(const std::string& path, const SeriesReadOptions& options) {
  switch (options.format) {
    case SeriesFormat::kText:
      return ParseTextSeries(ReadWholeFile(path), path, options);
    case SeriesFormat::kFloat64:
      return ReadBinary<double>(path, options.scale);
    case SeriesFormat::kFloat32:
      return ReadBinary<float>(path, options.scale);
    case SeriesFormat::kInt32:
      return ReadBinary<std::int32_t>(path, options.scale);
    case SeriesFormat::kHdf5:
      return ReadHdf5Series(path, options.column, options.scale);
    case SeriesFormat::kRecord:
      return ReadRecordSeries(path, options);
  }
  throw InputError(path + ": unknown format");
}

TimingReport CheckTiming(const std::vector<double>& time_s) {
  TimingReport r;
  if (time_s.size() < 2) return r;
  std::vector<double> steps;
  steps.reserve(time_s.size() - 1);
  for (std::size_t i = 1; i < time_s.size(); ++i) steps.push_back(time_s[i] - time_s[i - 1]);
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                   sorted.end());
  r.nominal_period_s = sorted[sorted.size() / 2];
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (steps[i] < 0) {
      r.non_monotonic.push_back(i + 1);
    } else if (steps[i] == 0) {
      r.duplicates.push_back(i + 1);
    } else if (steps[i] > 1.5 * r.nominal_period_s) {
      r.gaps.push_back(i + 1);
    }
  }
  return r;
}

std::string TimingReport::Describe(const std::vector<double>& time_s) const {
  std::string out;
  auto list = [&](const char* what, const std::vector<std::size_t>& where) {
    if (where.empty()) return;
    out += fmt::format("{}{} {} (first at sample {}, t = {} s)", out.empty() ? "" : "; ",
                       where.size(), what, where.front(), time_s[where.front()]);
  };
  list("time step(s) backwards", non_monotonic);
  list("duplicated time(s)", duplicates);
  list(fmt::format("gap(s) longer than 1.5 × the {} s sample period", nominal_period_s).c_str(),
       gaps);
  return out;
}

}  // namespace gyrolab::io
