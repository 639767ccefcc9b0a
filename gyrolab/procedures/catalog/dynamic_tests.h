#pragma once
// Dynamic tests of a rate gyro on the oscillating table (lab/oscillating_table.h; handbook
// p. 7), as lab sheets. The rig's root inputs are the table commands rate (rad/s),
// rate_ramp (rad/s²), amplitude (rad) and frequency (Hz).
//
// Frequency response: for each test frequency f_k (segment k + 1) command the amplitude
// A_k = Ω / (2π f_k) (the same input-rate amplitude Ω at every frequency), settle, record a
// whole number of samples covering at least record_cycles cycles and min_record_s.
// Step response: table at rest, settle, record a baseline (segment 1), command the rate step,
// record the response (segment 2).
#include <vector>

#include "gyrolab/procedures/procedure.h"

namespace gyrolab::procedures {

struct FrequencyResponseTestOptions {
  std::vector<double> frequencies_hz = {2, 5, 10, 15, 20, 25, 30, 35, 40, 50, 70, 100};
  double rate_amplitude = 0.1;  // Ω, rad/s (5.7 °/s: well inside a ±60 °/s gyro's range)
  double settle_s = 0.5;        // per frequency, after the amplitude change
  double record_cycles = 10.0;
  double min_record_s = 0.5;
  double sample_rate_hz = 2000.0;
  void Validate() const;  // ParameterError naming the field
};

Procedure FrequencyResponseTest(const FrequencyResponseTestOptions& options = {});

struct StepResponseTestOptions {
  double rate_step = 0.5;  // rad/s (28.6 °/s)
  double settle_s = 0.5;
  double baseline_s = 0.05;
  double record_s = 0.5;
  double sample_rate_hz = 10000.0;
  void Validate() const;
};

Procedure StepResponseTest(const StepResponseTestOptions& options = {});

}  // namespace gyrolab::procedures
