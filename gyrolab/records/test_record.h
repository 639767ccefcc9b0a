#pragma once
// TestRecord: what a lab holds after a test, and nothing more. It is the only boundary
// between simulation and reduction (architecture principle 6): a simulated procedure produces
// one, a lab file loads into one, and every reduction reads one.
//
// Contents, all SI inside:
//  - the site (latitude, local g) and the procedure's name;
//  - sample times and readout channels (e.g. torquer current in amperes);
//  - labelled segments (one per test position) with the commanded case orientation;
//  - truth channels, kept apart: what the simulator injected (never read by a reduction).
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/earth/site.h"

namespace gyrolab::records {

// One sampled quantity. `values` are SI; `quantity` names what it is ("torquer_current").
struct Channel {
  std::string quantity;
  std::vector<double> values;
};

// Commanded case orientation of a single-degree-of-freedom gyro during a segment: unit
// vectors of the input axis and output axis in the local-level frame n (NED). The spin
// reference axis is sa = ia × oa (IEEE Std 528 right-handed IA, OA, SRA triad).
struct GyroOrientation {
  Eigen::Vector3d ia_n = Eigen::Vector3d::UnitX();
  Eigen::Vector3d oa_n = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d sa_n() const;  // ia_n × oa_n (test_record.cc: keeps Eigen/Geometry out)
};

// A labelled stretch of samples [begin, end) recorded in one test condition.
struct Segment {
  std::string label;      // e.g. "position 3 (OA N, IA Up, SA W)"
  int position = 0;       // handbook position number (1-6 for the six-position test), 0 if none
  std::size_t begin = 0;  // first sample index
  std::size_t end = 0;    // one past the last sample index
  GyroOrientation orientation;  // commanded case orientation
};

struct TestRecord {
  std::string procedure;  // e.g. "six-position-rate"
  earth::Site site;
  std::vector<double> time_s;     // sample times, seconds from the start of the test
  std::vector<Channel> readouts;  // what the lab measured, each sized like time_s
  std::vector<Segment> segments;  // in the order they were recorded
  std::vector<Channel> truth;  // what the simulator injected (e.g. "true_drift_rate"), may be empty

  // The readout named `quantity`; throws InputError naming the missing channel.
  const Channel& Readout(const std::string& quantity) const;
  // Throws InputError when channel lengths differ from time_s or segments fall outside it.
  void Validate() const;

  // Where the record came from (a file path, "simulation"), for error messages; may be empty.
  std::string source;

  // Number of samples: time_s.size(), or the length of the first readout when the lab did not
  // record times (time_s empty; every other channel must then have that length).
  std::size_t sample_count() const;
};

}  // namespace gyrolab::records
