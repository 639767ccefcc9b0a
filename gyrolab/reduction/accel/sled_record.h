#pragma once
// The sled record CSV (docs/accelerometer/accelerometer-sled-test.md): one row per telemetry sample
// and per station pass, in any interleaving:
//   kind,time_s,value
//   telemetry,0.01,0.000981      value = telemetered velocity, m/s
//   station,12.3456789,200       value = surveyed station position, m
// '#' lines are comments. Telemetry times, station times and station positions must each
// increase strictly; a violation is an InputError "file:line: ..." saying how to fix it.
#include <iosfwd>
#include <string>

#include "gyrolab/reduction/accel/sled.h"

namespace gyrolab::reduction {

reduction::SledRecord LoadSledRecordCsv(const std::string& path);
reduction::SledRecord ParseSledRecordCsv(std::istream& in, const std::string& source);
void WriteSledRecordCsv(const reduction::SledRecord& record, std::ostream& out);

}  // namespace gyrolab::reduction
