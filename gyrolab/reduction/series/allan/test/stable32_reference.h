#pragma once
// Test helpers: read the Stable32 reference tables and their input records in
// ../shared/data/stable32 (provenance: that folder's README.md).
//
// Result tables: header lines start with '#'; rows are
//   AF  Tau  #  Alpha  MinSigma  Sigma  MaxSigma
// and some rows are commented out with a leading '#' (they are kept, flagged `commented`).
// Input records: one number per line, '#' comment lines; a ".gz" file is read through
// `gzip -dc` (no zlib dependency).
#include <charconv>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace gyrolab::reduction::allan::testing {

// Absolute path of a file under ../shared/data/stable32.
inline std::string Stable32Path(std::string_view relative) {
  return std::string(GYROLAB_SOURCE_DIR "/../shared/data/stable32/") + std::string(relative);
}

// The whole content of `path`; a ".gz" file decompressed by `gzip -dc`.
inline std::string ReadText(const std::string& path) {
  if (path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0) {
    const std::string command = "gzip -dc '" + path + "'";
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) throw std::runtime_error("cannot run: " + command);
    std::string text;
    char buffer[1 << 16];
    for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
      text.append(buffer, got);
    if (pclose(pipe) != 0) throw std::runtime_error("failed: " + command);
    return text;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Splits `text` into lines without their "\n" / "\r\n".
inline std::vector<std::string_view> Lines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

// The whitespace-separated numbers of `line`; false when a field is not a number.
inline bool ParseNumbers(std::string_view line, std::vector<double>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    double v = 0;
    const char* first = line.data() + i;
    const char* last = line.data() + j;
    if (*first == '+') ++first;  // from_chars does not take a leading '+'
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || ptr != last) return false;
    out.push_back(v);
    i = j;
  }
  return true;
}

// One column of numbers (one per line; '#' lines and blank lines skipped).
inline std::vector<double> ReadSeries(const std::string& path) {
  const std::string text = ReadText(path);
  std::vector<double> values;
  std::vector<double> fields;
  int line_number = 0;
  for (std::string_view line : Lines(text)) {
    ++line_number;
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string_view::npos || line[start] == '#') continue;
    if (!ParseNumbers(line, fields) || fields.size() != 1)
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": not one number");
    values.push_back(fields[0]);
  }
  return values;
}

struct ReferenceRow {
  int m = 0;             // AF
  double tau = 0;        // Tau, s
  double terms = 0;      // "#" (Thêo1 prints it as a float)
  int alpha = 0;         // noise exponent Stable32 identified
  double sigma_min = 0;  // χ² bounds (0 when not computed)
  double sigma = 0;
  double sigma_max = 0;
  bool commented = false;  // the row starts with '#'
};

struct ReferenceTable {
  std::string path;
  std::size_t data_points = 0;  // "... Data Points 1 thru N of N"
  std::vector<ReferenceRow> rows;
};

// Reads a 7-column Stable32 result table.
inline ReferenceTable ReadReferenceTable(const std::string& path) {
  ReferenceTable table;
  table.path = path;
  const std::string text = ReadText(path);
  std::vector<double> f;
  for (std::string_view line : Lines(text)) {
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string_view::npos) continue;
    bool commented = false;
    if (line[start] == '#') {
      if (const std::size_t at = line.find("Data Points"); at != std::string_view::npos) {
        const std::size_t of = line.rfind("of ");
        std::vector<double> n;
        if (of != std::string_view::npos && ParseNumbers(line.substr(of + 3), n) && n.size() == 1)
          table.data_points = static_cast<std::size_t>(n[0]);
        continue;
      }
      line.remove_prefix(start + 1);
      commented = true;
    }
    if (!ParseNumbers(line, f) || f.size() != 7) continue;  // a title line
    ReferenceRow row;
    row.m = static_cast<int>(f[0]);
    row.tau = f[1];
    row.terms = f[2];
    row.alpha = static_cast<int>(f[3]);
    row.sigma_min = f[4];
    row.sigma = f[5];
    row.sigma_max = f[6];
    row.commented = commented;
    table.rows.push_back(row);
  }
  if (table.rows.empty()) throw std::runtime_error(path + ": no result rows");
  return table;
}

}  // namespace gyrolab::reduction::allan::testing
