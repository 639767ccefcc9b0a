#include "gyrolab/reduction/accel/sled_record.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "gyrolab/core/error.h"

namespace gyrolab::reduction {
namespace {

double Cell(const std::string& text, const std::string& where, const char* what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v)) {
    throw InputError(fmt::format("{}: {} '{}' is not a finite number", where, what, text));
  }
  return v;
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

reduction::SledRecord ParseSledRecordCsv(std::istream& in, const std::string& source) {
  reduction::SledRecord r;
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = fmt::format("{}:{}", source, number);
    const std::string text = Trim(line);
    if (text.empty() || text[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(text);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(Trim(cell));
    if (!header) {
      if (cells != std::vector<std::string>{"kind", "time_s", "value"}) {
        throw InputError(where + ": the header must be 'kind,time_s,value' (a sled record, " +
                         "docs/accelerometer/accelerometer-sled-test.md)");
      }
      header = true;
      continue;
    }
    if (cells.size() != 3) {
      throw InputError(
          fmt::format("{}: {} cells; a row is kind,time_s,value", where, cells.size()));
    }
    const double t = Cell(cells[1], where, "time_s");
    const double v = Cell(cells[2], where, "value");
    if (cells[0] == "telemetry") {
      if (!r.telemetry_time_s.empty() && !(t > r.telemetry_time_s.back())) {
        throw InputError(fmt::format(
            "{}: telemetry time {} s is not after the previous sample's {} s; telemetry times "
            "must increase (non-monotonic times: sort the rows or remove the duplicate)",
            where, t, r.telemetry_time_s.back()));
      }
      r.telemetry_time_s.push_back(t);
      r.telemetry_velocity.push_back(v);
    } else if (cells[0] == "station") {
      if (!r.station_time_s.empty() && !(t > r.station_time_s.back())) {
        throw InputError(fmt::format(
            "{}: station time {} s is not after the previous station's {} s; station passes "
            "must be listed in time order with increasing times",
            where, t, r.station_time_s.back()));
      }
      if (!r.station_position_m.empty() && !(v > r.station_position_m.back())) {
        throw InputError(fmt::format(
            "{}: station at {} m is not beyond the previous station at {} m; stations out of "
            "order (list them in the order the sled passes them)",
            where, v, r.station_position_m.back()));
      }
      r.station_time_s.push_back(t);
      r.station_position_m.push_back(v);
    } else {
      throw InputError(
          fmt::format("{}: kind '{}' is neither 'telemetry' nor 'station'", where, cells[0]));
    }
  }
  if (!header) throw InputError(source + ": empty file, no 'kind,time_s,value' header");
  return r;
}

reduction::SledRecord LoadSledRecordCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the sled record");
  return ParseSledRecordCsv(in, path);
}

void WriteSledRecordCsv(const reduction::SledRecord& r, std::ostream& out) {
  out << "# gyrolab sled record: telemetry value = velocity m/s, station value = position m\n";
  out << "kind,time_s,value\n";
  std::size_t i = 0, j = 0;
  const std::size_t m = r.telemetry_time_s.size(), n = r.station_time_s.size();
  while (i < m || j < n) {
    if (j >= n || (i < m && r.telemetry_time_s[i] <= r.station_time_s[j])) {
      out << fmt::format("telemetry,{:.6f},{:.17g}\n", r.telemetry_time_s[i],
                         r.telemetry_velocity[i]);
      ++i;
    } else {
      out << fmt::format("station,{:.12f},{:.17g}\n", r.station_time_s[j], r.station_position_m[j]);
      ++j;
    }
  }
}

}  // namespace gyrolab::reduction
