#pragma once
// A procedure is plain labelled data a reviewer reads like a lab sheet: a list of steps,
// each moving the fixture (MoveTo, Command), dwelling (settling, not recorded) or recording
// readouts.
// Run() executes it on a simulated rig and returns the TestRecord a real lab would hold.
#include <string>
#include <variant>
#include <vector>

#include "gyrolab/records/test_record.h"

namespace gyrolab::procedures {

// Command the fixture to hold the case with these IA and OA directions (stand frame, NED).
struct MoveTo {
  records::GyroOrientation orientation;
};
// Set a fixture command (a root input of the rig, e.g. "table_rate" in rad/s) and hold it
// until the next Command to the same input. Values are SI, sized like the input.
struct Command {
  std::string input;
  std::vector<double> value;
};
// Wait, not recording (settling after a move, warm-up).
struct Dwell {
  double duration_s = 0.0;
};
// Record every readout channel at `sample_period_s` for `duration_s`; one labelled segment.
struct Record {
  double duration_s = 0.0;
  double sample_period_s = 0.0;
};

struct Step {
  std::string label;  // "position 3: OA N, IA Up, SA W"
  int position = 0;   // handbook position number carried into the segment, 0 if none
  std::variant<MoveTo, Command, Dwell, Record> action;
};

struct Procedure {
  std::string name;  // "six-position-rate"
  std::vector<Step> steps;

  // Throws ParameterError naming the step: non-positive durations, a Record before any
  // MoveTo or Command, a Command with no input name or a non-finite value, records with different
  // sample periods, a duration not a whole number of samples.
  void Validate() const;
  // The lab sheet: one line per step with its durations and orientation.
  std::string Describe() const;
};

}  // namespace gyrolab::procedures
