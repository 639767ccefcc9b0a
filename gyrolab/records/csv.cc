// Record CSV reader and writer (declared in csv.h; format reference docs/reference/record-csv.md).
#include "gyrolab/records/csv.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <vector>

#include <fast_float/fast_float.h>

#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/records/six_position.h"

namespace gyrolab::records {
namespace {

// ---------------------------------------------------------------------------------------------
// Units at the file's edge.

// Decimal exponent of the milliampere: 1 mA = 10^-3 A. current_mA cells are converted to
// amperes by moving the decimal point (exact in decimal, so the double read is the one nearest
// to the written decimal value), not by a floating-point multiplication.
constexpr int kMilliExponent = -3;
static_assert(units::mA.si() == 1e-3, "kMilliExponent must match units::mA");

// ---------------------------------------------------------------------------------------------
// Text helpers.

constexpr std::string_view kBlanks = " \t\r\f\v";

std::string_view Trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(kBlanks);
  if (first == std::string_view::npos) return {};
  const std::size_t last = s.find_last_not_of(kBlanks);
  return s.substr(first, last - first + 1);
}

bool IsIdentifier(std::string_view s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

char LowerAscii(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool EqualsIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return LowerAscii(x) == LowerAscii(y);
         });
}

// A cell quoted for a message, shortened when long.
std::string Quote(std::string_view cell) {
  constexpr std::size_t kMaxShown = 40;
  if (cell.size() > kMaxShown) return "'" + std::string(cell.substr(0, kMaxShown)) + "...'";
  return "'" + std::string(cell) + "'";
}

// ---------------------------------------------------------------------------------------------
// Numbers.

enum class NumberStatus { kOk, kEmpty, kNotNumber, kNotFinite };

// A leading '+' (which fast_float, like std::from_chars, does not accept) removed when a digit
// or '.' follows it.
std::string_view StripPlus(std::string_view s) {
  if (s.size() >= 2 && s[0] == '+' && (s[1] == '.' || (s[1] >= '0' && s[1] <= '9'))) {
    s.remove_prefix(1);
  }
  return s;
}

// Parses a whole (trimmed) cell as a decimal floating-point number.
NumberStatus ParseNumber(std::string_view cell, double& value) {
  if (cell.empty()) return NumberStatus::kEmpty;
  cell = StripPlus(cell);
  const char* end = cell.data() + cell.size();
  const auto result = fast_float::from_chars(cell.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) {
    // fast_float reports overflow (e.g. 1e999) as out of range: that is a number, not finite.
    if (result.ec == std::errc::result_out_of_range && result.ptr == end) {
      return NumberStatus::kNotFinite;
    }
    return NumberStatus::kNotNumber;
  }
  return std::isfinite(value) ? NumberStatus::kOk : NumberStatus::kNotFinite;
}

// Parses a cell as a decimal number times 10^exponent_shift, by rewriting its decimal exponent
// (so "12.5" with shift -3 reads as the double nearest to 0.0125 exactly). `scratch` is reused.
NumberStatus ParseScaledNumber(std::string_view cell, int exponent_shift, std::string& scratch,
                               double& value) {
  const std::string_view original = cell;
  cell = StripPlus(cell);
  std::string_view mantissa = cell;
  long exponent = 0;
  bool rewritten = true;
  const std::size_t e = cell.find_first_of("eE");
  if (e != std::string_view::npos) {
    mantissa = cell.substr(0, e);
    std::string_view exponent_text = StripPlus(cell.substr(e + 1));
    const char* end = exponent_text.data() + exponent_text.size();
    const auto result = std::from_chars(exponent_text.data(), end, exponent);
    rewritten = result.ec == std::errc() && result.ptr == end && !exponent_text.empty();
  }
  if (rewritten && !mantissa.empty()) {
    // mantissa "e" (exponent + shift), parsed in one go; on the stack for ordinary cells.
    char exponent_text[24];
    exponent_text[0] = 'e';
    const auto written = std::to_chars(exponent_text + 1, exponent_text + sizeof exponent_text,
                                       exponent + exponent_shift);
    const std::size_t exponent_length = static_cast<std::size_t>(written.ptr - exponent_text);
    char stack[64];
    char* text = stack;
    if (mantissa.size() + exponent_length > sizeof stack) {
      scratch.resize(mantissa.size() + exponent_length);
      text = scratch.data();
    }
    std::memcpy(text, mantissa.data(), mantissa.size());
    std::memcpy(text + mantissa.size(), exponent_text, exponent_length);
    const char* end = text + mantissa.size() + exponent_length;
    const auto result = fast_float::from_chars(text, end, value);
    if (result.ec == std::errc() && result.ptr == end && std::isfinite(value)) {
      return NumberStatus::kOk;
    }
  }
  // Not parsable after rewriting: classify the cell as written, for the message.
  const NumberStatus status = ParseNumber(original, value);
  return status == NumberStatus::kOk ? NumberStatus::kNotNumber : status;
}

// Shortest decimal text that reads back to exactly `value` (std::to_chars, C++17).
void AppendShortest(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

// Shortest decimal of `value`, with its decimal point moved by `exponent_shift` places (the
// value times 10^exponent_shift, exactly in decimal). Plain notation for ordinary magnitudes,
// scientific otherwise.
void AppendShortestScaled(std::string& out, double value, int exponent_shift) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific);
  std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
  // text = [-]d[.ddd]e±XX: collect sign, digits and the exponent of the first digit.
  bool negative = false;
  if (!text.empty() && text.front() == '-') {
    negative = true;
    text.remove_prefix(1);
  }
  const std::size_t e = text.find('e');
  std::string digits;
  for (char c : text.substr(0, e)) {
    if (c != '.') digits += c;
  }
  int first_exponent = 0;
  std::string_view exponent_text = StripPlus(text.substr(e + 1));
  std::from_chars(exponent_text.data(), exponent_text.data() + exponent_text.size(),
                  first_exponent);
  if (digits == "0") {  // ±0 stays ±0
    out += negative ? "-0" : "0";
    return;
  }
  first_exponent += exponent_shift;
  // value = 0.d1d2d3… × 10^(point), point = position of the decimal point after digit 0.
  const int point = first_exponent + 1;
  const int count = static_cast<int>(digits.size());
  if (negative) out += '-';
  constexpr int kPlainLow = -5;   // plain notation down to 0.00000ddd
  constexpr int kPlainHigh = 16;  // and up to 16 integer digits
  if (point > kPlainHigh || point < kPlainLow) {
    out += digits[0];
    if (count > 1) {
      out += '.';
      out.append(digits, 1);
    }
    out += 'e';
    char exp_buffer[16];
    const auto written = std::to_chars(exp_buffer, exp_buffer + sizeof exp_buffer, first_exponent);
    out.append(exp_buffer, written.ptr);
  } else if (point <= 0) {
    out += "0.";
    out.append(static_cast<std::size_t>(-point), '0');
    out += digits;
  } else if (point >= count) {
    out += digits;
    out.append(static_cast<std::size_t>(point - count), '0');
  } else {
    out.append(digits, 0, static_cast<std::size_t>(point));
    out += '.';
    out.append(digits, static_cast<std::size_t>(point));
  }
}

// ---------------------------------------------------------------------------------------------
// Truth column units.

// How a truth column's unit suffix maps to an SI channel.
struct TruthUnit {
  std::string_view token;     // suffix after the last "_" of the column name, e.g. "deg_per_h"
  std::string_view si_token;  // suffix of the channel name ("" for `si`: channel has none)
  double factor;              // SI value = cell × factor (when exponent_shift is not used)
  int exponent_shift;         // or: SI value = cell × 10^shift, exactly in decimal
  bool engineering;           // true when converted (not kept in the channel name)
};

// Longest tokens first so "deg_per_h_per_mA" wins over "mA".
const std::array<TruthUnit, 16>& TruthUnits() {
  static const std::array<TruthUnit, 16> units_table{{
      {"deg_per_h_per_mA", "rad_per_s_per_A", units::deg_per_h_per_mA.si(), 0, true},
      {"rad_per_s_per_mps2", "rad_per_s_per_mps2", 1.0, 0, false},
      {"rad_per_s_per_A", "rad_per_s_per_A", 1.0, 0, false},
      {"deg_per_h", "rad_per_s", units::deg_per_h.si(), 0, true},
      {"rad_per_s", "rad_per_s", 1.0, 0, false},
      {"deg_per_s", "rad_per_s", units::deg_per_s.si(), 0, true},
      {"mps", "mps", 1.0, 0, false},
      {"V", "V", 1.0, 0, false},
      {"mps2", "mps2", 1.0, 0, false},
      {"rad", "rad", 1.0, 0, false},
      {"deg", "rad", units::deg.si(), 0, true},
      {"mA", "A", 1.0, kMilliExponent, true},
      {"si", "", 1.0, 0, false},
      {"A", "A", 1.0, 0, false},
      {"s", "s", 1.0, 0, false},
      {"m", "m", 1.0, 0, false},
  }};
  return units_table;
}

// The unit entry whose "_<token>" ends `name`, longest first; nullptr when none does.
const TruthUnit* FindTruthUnit(std::string_view name) {
  const TruthUnit* best = nullptr;
  for (const TruthUnit& unit : TruthUnits()) {
    // "<something>_<token>": at least one character, an underscore, then the token.
    const std::size_t length = unit.token.size();
    if (name.size() > length + 1 && EndsWith(name, unit.token) &&
        name[name.size() - length - 1] == '_' && (best == nullptr || length > best->token.size())) {
      best = &unit;
    }
  }
  return best;
}

std::string TruthUnitList() {
  std::string list;
  for (const TruthUnit& unit : TruthUnits()) {
    if (!list.empty()) list += ", ";
    list += unit.token;
  }
  return list;
}

// ---------------------------------------------------------------------------------------------
// Direction codes as small integers: index = 2·axis + (negative ? 1 : 0), NED axes 0, 1, 2.

int DirectionIndex(const Eigen::Vector3d& v) {
  for (int axis = 0; axis < 3; ++axis) {
    if (v[axis] != 0.0) return 2 * axis + (v[axis] < 0.0 ? 1 : 0);
  }
  return -1;
}

Eigen::Vector3d DirectionVector(int index) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[index / 2] = (index % 2 == 0) ? 1.0 : -1.0;
  return v;
}

// ---------------------------------------------------------------------------------------------
// Reader.

constexpr std::string_view kProcedureSixPosition = "six-position-rate";

// Known metadata keys, in the order they are documented.
constexpr std::array<std::string_view, 6> kMetadataKeys{
    "gyrolab_record", "procedure", "latitude_deg", "longitude_deg", "height_m", "gravity_mps2"};

bool IsMetadataKey(std::string_view key) {
  return std::find(kMetadataKeys.begin(), kMetadataKeys.end(), key) != kMetadataKeys.end();
}

std::string MetadataKeyList() {
  std::string list;
  for (std::string_view key : kMetadataKeys) {
    if (!list.empty()) list += ", ";
    list += key;
  }
  return list;
}

enum class Role { kIgnored, kTime, kPosition, kCurrent, kIa, kOa, kTruth, kReadout };

struct Column {
  std::string name;
  Role role = Role::kIgnored;
  const TruthUnit* unit = nullptr;  // for kTruth, kReadout
  std::size_t truth_index = 0;      // for kTruth: index into record.truth; kReadout: readouts
};

// Identity of a segment: consecutive rows with the same key form one segment.
struct SegmentKey {
  int position = 0;
  int ia = -1;  // direction index, -1 when the file has no ia/oa columns
  int oa = -1;
  bool operator==(const SegmentKey&) const = default;
  std::uint64_t Code() const {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(position)) << 16) |
           (static_cast<std::uint64_t>(ia + 1) << 8) | static_cast<std::uint64_t>(oa + 1);
  }
};

class CsvReader {
 public:
  CsvReader(std::string_view text, const std::string& source, bool latitude_from_caller)
      : text_(text), source_(source), latitude_from_caller_(latitude_from_caller) {
    // A UTF-8 byte order mark (written by some spreadsheet programs) is not part of the data.
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
    record_.source = source;
  }

  TestRecord Read() {
    ReadMetadataAndHeader();
    ReadRows();
    Finish();
    return std::move(record_);
  }

 private:
  [[noreturn]] void Fail(std::size_t line, const std::string& message) const {
    throw InputError(source_ + ":" + std::to_string(line) + ": " + message);
  }

  // Next line (without its end-of-line characters) into `line`; false at the end of the text.
  bool NextLine(std::string_view& line) {
    if (offset_ >= text_.size()) return false;
    const char* begin = text_.data() + offset_;
    const void* newline = std::memchr(begin, '\n', text_.size() - offset_);
    const std::size_t length =
        newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin)
                : text_.size() - offset_;
    line = std::string_view(begin, length);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    offset_ += length + 1;
    ++line_number_;
    return true;
  }

  // Splits "# key = value" into key and value; false for a free-text comment.
  static bool SplitMetadata(std::string_view comment, std::string_view& key,
                            std::string_view& value) {
    const std::size_t equals = comment.find('=');
    if (equals == std::string_view::npos) return false;
    key = Trim(comment.substr(0, equals));
    value = Trim(comment.substr(equals + 1));
    return IsIdentifier(key);
  }

  double MetadataNumber(std::string_view key, std::string_view value, const char* how) const {
    double number = 0.0;
    const NumberStatus status = ParseNumber(value, number);
    if (status != NumberStatus::kOk) {
      Fail(line_number_, "metadata " + std::string(key) + " = " + Quote(value) + " is not " +
                             (status == NumberStatus::kNotFinite ? "finite" : "a number") +
                             "; write " + how);
    }
    return number;
  }

  void ReadMetadata(std::string_view key, std::string_view value) {
    // Each key once: a second value would silently win otherwise.
    const auto [it, inserted] = metadata_lines_.emplace(std::string(key), line_number_);
    if (!inserted) {
      Fail(line_number_, "metadata " + std::string(key) + " is given again (first at line " +
                             std::to_string(it->second) + "); keep one line per key");
    }
    if (key == "gyrolab_record") {
      if (value != "1") {
        Fail(line_number_, "gyrolab_record = " + Quote(value) +
                               " is not a format version this reader knows; write "
                               "'# gyrolab_record = 1'");
      }
    } else if (key == "procedure") {
      if (value.empty()) {
        Fail(line_number_,
             "metadata procedure is empty; name the procedure, e.g. "
             "'# procedure = six-position-rate', or remove the line");
      }
      record_.procedure = std::string(value);
    } else if (key == "latitude_deg") {
      const char* how =
          "the geodetic latitude in degrees, north positive, e.g. "
          "'# latitude_deg = 40.88'";
      const double latitude_deg = MetadataNumber(key, value, how);
      if (std::fabs(latitude_deg) > 90.0) {
        Fail(line_number_,
             "latitude_deg = " + Quote(value) + " is outside [-90, 90]; write " + how);
      }
      record_.site.latitude_rad = (latitude_deg * units::deg).si();
    } else if (key == "longitude_deg") {
      record_.site.longitude_rad =
          (MetadataNumber(key, value, "the longitude in degrees, east positive") * units::deg).si();
    } else if (key == "height_m") {
      const char* how = "the height above the WGS84 ellipsoid in metres, within [-12000, 100000]";
      const double height_m = MetadataNumber(key, value, how);
      if (height_m < -12'000.0 || height_m > 100'000.0) {
        Fail(line_number_, "height_m = " + Quote(value) + " is out of range; write " + how);
      }
      record_.site.height_m = height_m;
    } else if (key == "gravity_mps2") {
      // 0 selects WGS84 normal gravity; a measured local g lies within 9-10 m/s² anywhere a lab
      // can be (this also catches values written in cm/s² or in g).
      const char* how = "the local gravity in m/s² (9 to 10), or 0 for WGS84 normal gravity";
      const double gravity = MetadataNumber(key, value, how);
      if (gravity != 0.0 && (gravity < 9.0 || gravity > 10.0)) {
        Fail(line_number_, "gravity_mps2 = " + Quote(value) + " is out of range; write " + how);
      }
      record_.site.gravity_mps2 = gravity;
    }
  }

  void ReadMetadataAndHeader() {
    std::string_view line;
    bool any_line = false;
    while (NextLine(line)) {
      const std::string_view trimmed = Trim(line);
      if (trimmed.empty()) continue;
      any_line = true;
      if (trimmed.front() == '#') {
        std::string_view key, value;
        if (!SplitMetadata(trimmed.substr(1), key, value)) continue;  // free-text comment
        if (!IsMetadataKey(key)) {
          Fail(line_number_, "unknown metadata key '" + std::string(key) +
                                 "' (known: " + MetadataKeyList() +
                                 "); correct the key, or write a free-text comment without "
                                 "'word =' (e.g. '# note: ...')");
        }
        ReadMetadata(key, value);
        continue;
      }
      ReadHeader(trimmed);
      return;
    }
    if (!any_line) {
      Fail(1,
           "the file is empty; a record CSV needs a header row (e.g. "
           "'time_s,position,current_mA') and one row per sample");
    }
    Fail(line_number_,
         "no header row after the metadata lines; add a header row of column "
         "names (e.g. 'time_s,position,current_mA') and one row per sample");
  }

  std::string HeaderList() const {
    std::string list;
    for (const Column& column : columns_) {
      if (!list.empty()) list += ", ";
      list += column.name;
    }
    return list;
  }

  // A case-insensitive look-alike of a missing column, for the message ("" when none).
  std::string LookAlike(std::string_view name) const {
    for (const Column& column : columns_) {
      if (EqualsIgnoringCase(column.name, name)) {
        return " (found '" + column.name + "': column names are case-sensitive)";
      }
    }
    return "";
  }

  void ReadHeader(std::string_view header) {
    header_line_ = line_number_;
    // Column names: trimmed, non-empty, unique.
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = header.find(',', start);
      const std::string_view name = Trim(header.substr(
          start, comma == std::string_view::npos ? header.size() - start : comma - start));
      const std::size_t number = columns_.size() + 1;
      if (name.empty()) {
        Fail(line_number_, "column " + std::to_string(number) +
                               " of the header has no name; name every column (or remove the "
                               "trailing comma)");
      }
      for (std::size_t i = 0; i < columns_.size(); ++i) {
        if (columns_[i].name == name) {
          Fail(line_number_, "duplicate column '" + std::string(name) + "' (columns " +
                                 std::to_string(i + 1) + " and " + std::to_string(number) +
                                 "); give each column a unique name");
        }
      }
      columns_.push_back(Column{std::string(name)});
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }

    // Roles of the known columns; everything else is ignored.
    bool have_time = false, have_position = false, have_current = false;
    bool have_ia = false, have_oa = false;
    for (Column& column : columns_) {
      const std::string& name = column.name;
      if (name == "time_s") {
        column.role = Role::kTime;
        have_time = true;
      } else if (name == "position") {
        column.role = Role::kPosition;
        have_position = true;
      } else if (name == "current_mA") {
        column.role = Role::kCurrent;
        have_current = true;
      } else if (name == "ia") {
        column.role = Role::kIa;
        have_ia = true;
      } else if (name == "oa") {
        column.role = Role::kOa;
        have_oa = true;
      } else if (name.rfind("truth_", 0) == 0) {
        AddChannelColumn(column, "truth_", Role::kTruth, record_.truth);
      } else if (name.rfind("readout_", 0) == 0) {
        AddChannelColumn(column, "readout_", Role::kReadout, extra_readouts_);
      }
    }
    has_time_ = have_time;
    has_orientation_ = have_ia && have_oa;

    // Required columns.
    if (!have_current && extra_readouts_.empty()) {
      Fail(line_number_,
           "missing column 'current_mA'" + LookAlike("current_mA") +
               "; add the torquer (capture) current in mA, or readout_<quantity>_<unit> columns "
               "(header has: " +
               HeaderList() + ")");
    }
    if (have_ia != have_oa) {
      Fail(line_number_, std::string("column '") + (have_ia ? "ia" : "oa") +
                             "' is given without '" + (have_ia ? "oa" : "ia") +
                             "'; give both the input and output axis directions, or neither");
    }
    if (!have_position && !has_orientation_) {
      Fail(line_number_, "missing column 'position'" + LookAlike("position") +
                             "; add the handbook position number 1-6, or 'ia' and 'oa' direction "
                             "columns (header has: " +
                             HeaderList() + ")");
    }
    // Six-position files number their positions 1-6 even when they also give ia/oa.
    six_position_numbers_ = !has_orientation_ || record_.procedure == kProcedureSixPosition;
    if (six_position_numbers_ && !have_position) {
      Fail(line_number_, "missing column 'position'" + LookAlike("position") +
                             "; a six-position-rate file numbers its positions 1-6 (handbook "
                             "p. 15): add the column, or drop the procedure line");
    }
    if (!latitude_from_caller_ && metadata_lines_.find("latitude_deg") == metadata_lines_.end()) {
      Fail(line_number_,
           "metadata latitude_deg is missing; add '# latitude_deg = <degrees "
           "north>' above the header (the reductions need the site latitude)");
    }
  }

  // A "<prefix><quantity>_<unit>" column (truth_ or readout_) and its SI channel in `channels`.
  void AddChannelColumn(Column& column, std::string_view prefix, Role role,
                        std::vector<Channel>& channels) {
    const std::string_view name = column.name;
    const std::string kind(prefix.substr(0, prefix.size() - 1));
    const TruthUnit* unit = FindTruthUnit(name);
    if (unit == nullptr || name.size() <= prefix.size() + unit->token.size() + 1) {
      Fail(line_number_, kind + " column '" + column.name + "' has no quantity and unit; name it " +
                             std::string(prefix) + "<quantity>_<unit> with <unit> one of " +
                             TruthUnitList());
    }
    // Channel name: the quantity, keeping an SI unit token, converting an engineering one.
    std::string_view quantity =
        name.substr(prefix.size(), name.size() - prefix.size() - unit->token.size() - 1);
    std::string channel(quantity);
    if (!unit->si_token.empty()) channel += "_" + std::string(unit->si_token);
    const bool clash_with_current =
        role == Role::kReadout && channel == kTorquerCurrentChannel && HasColumn("current_mA");
    const bool repeated = std::any_of(channels.begin(), channels.end(),
                                      [&](const Channel& c) { return c.quantity == channel; });
    if (repeated || clash_with_current) {
      Fail(line_number_, kind + " column '" + column.name + "' gives " + kind + " channel '" +
                             channel + "' a second time; keep one column per " + kind +
                             " quantity");
    }
    column.role = role;
    column.unit = unit;
    column.truth_index = channels.size();
    channels.push_back(Channel{channel, {}});
  }

  bool HasColumn(std::string_view name) const {
    return std::any_of(columns_.begin(), columns_.end(),
                       [&](const Column& c) { return c.name == name; });
  }

  // The reserve size: number of lines left, an upper bound on the rows.
  std::size_t LinesLeft() const {
    return static_cast<std::size_t>(std::count(
               text_.begin() + static_cast<std::ptrdiff_t>(std::min(offset_, text_.size())),
               text_.end(), '\n')) +
           1;
  }

  [[noreturn]] void FailCell(std::string_view cell, const Column& column, NumberStatus status,
                             const char* how) const {
    switch (status) {
      case NumberStatus::kEmpty:
        Fail(line_number_,
             "empty cell in column '" + column.name + "'; give every row a value (" + how + ")");
      case NumberStatus::kNotFinite:
        Fail(line_number_, "cell " + Quote(cell) + " in column '" + column.name +
                               "' is not finite (NaN or infinity); replace it with a measured "
                               "value or remove the row");
      default:
        Fail(line_number_, "cell " + Quote(cell) + " in column '" + column.name +
                               "' is not a number; write " + how);
    }
  }

  void ReadRows() {
    const std::size_t reserve = LinesLeft();
    std::vector<double>& current = current_;
    current.reserve(reserve);
    if (has_time_) record_.time_s.reserve(reserve);
    for (Channel& channel : record_.truth) channel.values.reserve(reserve);
    for (Channel& channel : extra_readouts_) channel.values.reserve(reserve);

    std::vector<std::string_view> cells;
    cells.reserve(columns_.size());
    std::string scratch;
    std::string_view previous_ia_cell, previous_oa_cell;
    int previous_ia = -1, previous_oa = -1;
    std::string_view line;
    while (NextLine(line)) {
      // Blank lines and comments between rows.
      const std::string_view trimmed = Trim(line);
      if (trimmed.empty()) continue;
      if (trimmed.front() == '#') {
        std::string_view key, value;
        if (SplitMetadata(trimmed.substr(1), key, value) && IsMetadataKey(key)) {
          Fail(line_number_, "metadata line '" + std::string(trimmed) +
                                 "' after the header row; move it above the header (line " +
                                 std::to_string(header_line_) + ")");
        }
        continue;
      }

      // Cells, one per column.
      cells.clear();
      const char* p = line.data();
      const char* end = line.data() + line.size();
      while (true) {
        const char* comma =
            static_cast<const char*>(std::memchr(p, ',', static_cast<std::size_t>(end - p)));
        cells.push_back(std::string_view(p, static_cast<std::size_t>((comma ? comma : end) - p)));
        if (comma == nullptr) break;
        p = comma + 1;
      }
      if (cells.size() != columns_.size()) {
        Fail(line_number_, "row has " + std::to_string(cells.size()) +
                               " cells but the header (line " + std::to_string(header_line_) +
                               ") has " + std::to_string(columns_.size()) +
                               " columns; give every row one cell per column");
      }

      // Values of the known columns.
      SegmentKey key;
      for (std::size_t c = 0; c < columns_.size(); ++c) {
        const Column& column = columns_[c];
        if (column.role == Role::kIgnored) continue;
        const std::string_view cell = Trim(cells[c]);
        double value = 0.0;
        switch (column.role) {
          case Role::kCurrent: {
            const NumberStatus status = ParseScaledNumber(cell, kMilliExponent, scratch, value);
            if (status != NumberStatus::kOk) {
              FailCell(cell, column, status, "the torquer current in mA, e.g. 12.5");
            }
            current.push_back(value);
            break;
          }
          case Role::kTime: {
            const NumberStatus status = ParseNumber(cell, value);
            if (status != NumberStatus::kOk) {
              FailCell(cell, column, status, "the sample time in seconds, e.g. 12.0");
            }
            record_.time_s.push_back(value);
            break;
          }
          case Role::kTruth:
          case Role::kReadout: {
            const NumberStatus status =
                column.unit->exponent_shift != 0
                    ? ParseScaledNumber(cell, column.unit->exponent_shift, scratch, value)
                    : ParseNumber(cell, value);
            if (status != NumberStatus::kOk) {
              FailCell(cell, column, status, "a decimal number");
            }
            if (column.unit->exponent_shift == 0) value *= column.unit->factor;
            (column.role == Role::kTruth ? record_.truth : extra_readouts_)[column.truth_index]
                .values.push_back(value);
            break;
          }
          case Role::kPosition:
            key.position = ParsePosition(cell, column);
            break;
          case Role::kIa:
            if (cell != previous_ia_cell) {
              previous_ia = ParseDirectionCell(cell, column);
              previous_ia_cell = cell;
            }
            key.ia = previous_ia;
            break;
          case Role::kOa:
            if (cell != previous_oa_cell) {
              previous_oa = ParseDirectionCell(cell, column);
              previous_oa_cell = cell;
            }
            key.oa = previous_oa;
            break;
          case Role::kIgnored:
            break;
        }
      }
      if (has_orientation_ && key.ia / 2 == key.oa / 2) {
        Fail(line_number_, "ia " + Quote(Trim(cells[IndexOf(Role::kIa)])) + " and oa " +
                               Quote(Trim(cells[IndexOf(Role::kOa)])) +
                               " are not perpendicular; give input and output axes along two "
                               "different axes of N/E/Down");
      }
      ++rows_;
      AddToSegment(key);
    }
    if (rows_ == 0) {
      Fail(header_line_, "the header has no data rows after it; add one row per sample");
    }
  }

  std::size_t IndexOf(Role role) const {
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      if (columns_[c].role == role) return c;
    }
    return 0;
  }

  int ParsePosition(std::string_view cell, const Column& column) const {
    const std::string_view digits = StripPlus(cell);
    int position = 0;
    const char* end = digits.data() + digits.size();
    const auto result = std::from_chars(digits.data(), end, position);
    const bool integer = !digits.empty() && result.ec == std::errc() && result.ptr == end;
    if (six_position_numbers_) {
      if (!integer || position < 1 || position > kSixPositionCount) {
        Fail(line_number_, "position " + Quote(cell) + " in column '" + column.name +
                               "' is not an integer 1-6; number the six-position test positions "
                               "1-6 as the handbook does (p. 15: (1) OA N, IA W, SA Down ...)");
      }
    } else if (!integer || position < 0) {
      Fail(line_number_, "position " + Quote(cell) + " in column '" + column.name +
                             "' is not an integer >= 0; number the positions 1, 2, ... (0 for "
                             "an unnumbered segment)");
    }
    return position;
  }

  int ParseDirectionCell(std::string_view cell, const Column& column) const {
    const std::optional<Eigen::Vector3d> direction = ParseDirection(cell);
    if (!direction) {
      Fail(line_number_, "cell " + Quote(cell) + " in column '" + column.name +
                             "' is not a direction; write N, E, S, W, Up or Down (or North, "
                             "East, South, West; any case)");
    }
    return DirectionIndex(*direction);
  }

  // Row `rows_ - 1` has key `key`: extend the current segment or start a new one.
  void AddToSegment(const SegmentKey& key) {
    const std::size_t row = rows_ - 1;
    if (row > 0 && key == key_) {
      last_row_line_ = line_number_;
      return;
    }
    if (row > 0) CloseSegment(row);
    // A key seen before, in a run that has ended: the rows of one position must be together.
    const auto seen = finished_.find(key.Code());
    if (seen != finished_.end()) {
      Fail(line_number_, Describe(key) + " appears again after its run on lines " +
                             std::to_string(seen->second.first) + "-" +
                             std::to_string(seen->second.second) +
                             " ended; keep each position's rows together in one run, or give the "
                             "repeated run its own position number");
    }
    key_ = key;
    segment_begin_ = row;
    first_row_line_ = line_number_;
    last_row_line_ = line_number_;
  }

  GyroOrientation OrientationOf(const SegmentKey& key) const {
    if (key.ia < 0) return SixPositionOrientation(key.position);
    GyroOrientation orientation;
    orientation.ia_n = DirectionVector(key.ia);
    orientation.oa_n = DirectionVector(key.oa);
    return orientation;
  }

  std::string Describe(const SegmentKey& key) const {
    const std::string axes = "(" + OrientationLabel(OrientationOf(key)) + ")";
    if (key.position != 0) return "position " + std::to_string(key.position) + " " + axes;
    return "orientation " + axes;
  }

  void CloseSegment(std::size_t end_row) {
    Segment segment;
    segment.position = key_.position;
    segment.begin = segment_begin_;
    segment.end = end_row;
    segment.orientation = OrientationOf(key_);
    segment.label = key_.position != 0
                        ? Describe(key_)
                        : "segment " + std::to_string(record_.segments.size() + 1) + " " +
                              Describe(key_).substr(std::string_view("orientation ").size());
    record_.segments.push_back(std::move(segment));
    finished_.emplace(key_.Code(), std::make_pair(first_row_line_, last_row_line_));
  }

  void Finish() {
    CloseSegment(rows_);
    if (HasColumn("current_mA")) {
      record_.readouts.push_back(Channel{std::string(kTorquerCurrentChannel), std::move(current_)});
    }
    for (Channel& channel : extra_readouts_) record_.readouts.push_back(std::move(channel));
    record_.Validate();
  }

  std::string_view text_;
  const std::string& source_;
  bool latitude_from_caller_;  // the latitude comes from the caller (e.g. --latitude)
  std::size_t offset_ = 0;
  std::size_t line_number_ = 0;
  std::size_t header_line_ = 0;
  std::unordered_map<std::string, std::size_t> metadata_lines_;
  std::vector<Column> columns_;
  bool has_time_ = false;
  bool has_orientation_ = false;
  bool six_position_numbers_ = true;
  TestRecord record_;
  std::vector<double> current_;
  std::vector<Channel> extra_readouts_;  // readout_ columns, in header order
  std::size_t rows_ = 0;                 // data rows read
  SegmentKey key_;
  std::size_t segment_begin_ = 0;
  std::size_t first_row_line_ = 0;
  std::size_t last_row_line_ = 0;
  std::unordered_map<std::uint64_t, std::pair<std::size_t, std::size_t>> finished_;
};

// ---------------------------------------------------------------------------------------------
// Writer helpers.

[[noreturn]] void FailWrite(const std::string& message) {
  throw ParameterError("WriteRecordCsv: " + message);
}

// Column name of a truth channel: its SI unit token kept when its name ends with one, `_si`
// appended otherwise (so reading gives the same channel name back).
std::string ChannelColumnName(std::string_view prefix, const std::string& quantity) {
  const TruthUnit* unit = FindTruthUnit(quantity);
  if (unit != nullptr && !unit->engineering && !unit->si_token.empty() &&
      unit->token == unit->si_token) {
    return std::string(prefix) + quantity;
  }
  return std::string(prefix) + quantity + "_si";
}

bool SafeName(std::string_view name) {
  return !name.empty() && name.find_first_of(",#\r\n") == std::string_view::npos &&
         Trim(name) == name;
}

}  // namespace

TestRecord ParseRecordCsv(std::string_view text, const std::string& source_name,
                          bool latitude_from_caller) {
  return CsvReader(text, source_name, latitude_from_caller).Read();
}

TestRecord ReadRecordCsv(std::istream& in, const std::string& source_name,
                         bool latitude_from_caller) {
  // Whole stream into one buffer; no iostream work per cell.
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) {
    throw InputError(source_name + ":1: the stream could not be read; check the file or device");
  }
  return ParseRecordCsv(text, source_name, latitude_from_caller);
}

TestRecord LoadRecordCsv(const std::string& path, bool latitude_from_caller) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw InputError(path + ":1: cannot open the file (" + std::strerror(errno) +
                     "); check the path and the read permission");
  }
  // One read of the whole file.
  file.seekg(0, std::ios::end);
  const std::streamoff size = file.tellg();
  file.seekg(0, std::ios::beg);
  if (size < 0) return ReadRecordCsv(file, path, latitude_from_caller);
  std::string text(static_cast<std::size_t>(size), '\0');
  file.read(text.data(), size);
  if (file.gcount() != size) {
    throw InputError(path + ":1: the file could not be read completely; check the file");
  }
  return ParseRecordCsv(text, path, latitude_from_caller);
}

void WriteRecordCsv(const TestRecord& record, std::ostream& out) {
  record.Validate();
  const std::size_t count = record.sample_count();

  // Readouts: the torquer current as current_mA, every other channel as readout_<name>.
  if (record.readouts.empty()) FailWrite("the record has no readout channel");
  const std::vector<double>* current = nullptr;
  std::vector<const Channel*> other_readouts;
  std::vector<std::string> readout_names;
  for (const Channel& channel : record.readouts) {
    if (channel.quantity == kTorquerCurrentChannel) {
      current = &channel.values;
      continue;
    }
    if (!SafeName(channel.quantity)) {
      FailWrite("readout channel '" + channel.quantity +
                "' has a comma, '#', line break or surrounding blanks in its name");
    }
    other_readouts.push_back(&channel);
    readout_names.push_back(ChannelColumnName("readout_", channel.quantity));
  }

  // Segments: cover every sample, in order, none empty, each key once.
  const bool six_position = record.procedure == kProcedureSixPosition;
  std::vector<std::pair<std::string, std::string>> codes;
  bool any_position = false;
  std::size_t next = 0;
  for (std::size_t k = 0; k < record.segments.size(); ++k) {
    const Segment& segment = record.segments[k];
    if (segment.begin != next || segment.end <= segment.begin) {
      FailWrite("segment '" + segment.label +
                "' leaves samples outside every segment or is empty; the CSV format puts every "
                "sample in exactly one non-empty segment");
    }
    next = segment.end;
    const std::optional<std::string> ia = DirectionCode(segment.orientation.ia_n);
    const std::optional<std::string> oa = DirectionCode(segment.orientation.oa_n);
    if (!ia || !oa) {
      FailWrite("segment '" + segment.label +
                "' has an axis that is not along N, E, S, W, Up or Down; the CSV format stores "
                "axis directions only");
    }
    if (segment.position < 0 || (six_position && (segment.position < 1 || segment.position > 6))) {
      FailWrite("segment '" + segment.label + "' has position " + std::to_string(segment.position) +
                (six_position ? "; six-position-rate records number positions 1-6"
                              : "; positions are integers >= 0"));
    }
    for (std::size_t j = 0; j < k; ++j) {
      if (record.segments[j].position == segment.position && codes[j].first == *ia &&
          codes[j].second == *oa) {
        FailWrite("segments '" + record.segments[j].label + "' and '" + segment.label +
                  "' have the same position and orientation; the CSV format would merge or "
                  "reject them: number them differently");
      }
    }
    codes.emplace_back(*ia, *oa);
    any_position = any_position || segment.position != 0;
  }
  if (next != count) {
    FailWrite("samples from " + std::to_string(next) +
              " on are outside every segment; the CSV format puts every sample in a segment");
  }
  if (!SafeName(record.procedure) && !record.procedure.empty()) {
    FailWrite("procedure name '" + record.procedure +
              "' has a comma, '#', line break or surrounding blanks");
  }
  std::vector<std::string> truth_names;
  for (const Channel& channel : record.truth) {
    if (!SafeName(channel.quantity)) {
      FailWrite("truth channel '" + channel.quantity +
                "' has a comma, '#', line break or surrounding blanks in its name");
    }
    truth_names.push_back(ChannelColumnName("truth_", channel.quantity));
  }

  std::string text;
  text.reserve(64 * (count + 8));
  // Metadata.
  text += "# gyrolab_record = 1\n";
  if (!record.procedure.empty()) text += "# procedure = " + record.procedure + "\n";
  text += "# latitude_deg = ";
  AppendShortest(text, (record.site.latitude_rad * units::rad).in(units::deg));
  text += "\n# longitude_deg = ";
  AppendShortest(text, (record.site.longitude_rad * units::rad).in(units::deg));
  text += "\n# height_m = ";
  AppendShortest(text, record.site.height_m);
  text += "\n# gravity_mps2 = ";
  AppendShortest(text, record.site.gravity_mps2);
  text += '\n';

  // Header.
  const bool has_time = !record.time_s.empty();
  std::string header;
  if (has_time) header += "time_s,";
  if (any_position) header += "position,";
  header += "ia,oa";
  if (current != nullptr) header += ",current_mA";
  for (const std::string& name : readout_names) header += "," + name;
  for (const std::string& name : truth_names) header += "," + name;
  text += header + '\n';

  // Rows.
  for (std::size_t k = 0; k < record.segments.size(); ++k) {
    const Segment& segment = record.segments[k];
    std::string orientation;
    if (any_position) orientation = std::to_string(segment.position) + ",";
    orientation += codes[k].first + "," + codes[k].second;
    for (std::size_t i = segment.begin; i < segment.end; ++i) {
      if (has_time) {
        AppendShortest(text, record.time_s[i]);
        text += ',';
      }
      text += orientation;
      if (current != nullptr) {
        text += ',';
        AppendShortestScaled(text, (*current)[i], -kMilliExponent);
      }
      for (const Channel* channel : other_readouts) {
        text += ',';
        AppendShortest(text, channel->values[i]);
      }
      for (const Channel& channel : record.truth) {
        text += ',';
        AppendShortest(text, channel.values[i]);
      }
      text += '\n';
    }
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace gyrolab::records
