// Fuzz target: the sled record CSV (gyrolab/reduction/accel/sled_record.h). An accepted record
// holds finite values, with telemetry times, station times and station positions each strictly
// increasing, as the header promises.
#include <cstddef>
#include <cstdint>
#include <span>
#include <sstream>
#include <string>

#include "gyrolab/reduction/accel/sled_record.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using gyrolab::fuzz::FuzzFinding;
using gyrolab::fuzz::RequireFinite;

void RequireIncreasing(std::span<const double> v, const std::string& what) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (!(v[i] > v[i - 1])) FuzzFinding(what + " not strictly increasing at " + std::to_string(i));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(gyrolab::fuzz::AsText(data, size)));
  gyrolab::reduction::SledRecord record;
  if (!gyrolab::fuzz::AcceptsOrRejects(
          [&] { record = gyrolab::reduction::ParseSledRecordCsv(in, "fuzz.csv"); })) {
    return 0;
  }
  RequireFinite(record.telemetry_time_s, "telemetry_time_s");
  RequireFinite(record.telemetry_velocity, "telemetry_velocity");
  RequireFinite(record.station_time_s, "station_time_s");
  RequireFinite(record.station_position_m, "station_position_m");
  if (record.telemetry_time_s.size() != record.telemetry_velocity.size() ||
      record.station_time_s.size() != record.station_position_m.size()) {
    FuzzFinding("sled record columns of different lengths");
  }
  RequireIncreasing(record.telemetry_time_s, "telemetry_time_s");
  RequireIncreasing(record.station_time_s, "station_time_s");
  RequireIncreasing(record.station_position_m, "station_position_m");
  return 0;
}
