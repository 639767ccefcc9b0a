#pragma once
// Reduction of gyro drift runs (handbook pp. 29-32, fig 17, eq 63-65): a record of torquer
// current from one or more runs (one segment per run, each run a turn-on after a cold restart)
// on a fixed stand. For every run:
//
//   drift rate  ω_d(t) = K·i(t) − ω_ref       K = rate scale factor, ω_ref = the known input
//                                             (earth rate along IA at the stand position)
//   readings    means of ω_d over `averaging_s` (the handbook's one-minute readings)
//   statistics  DescribeDrift of the readings (μ, σ of eq 63, ±kσ fractions, spread,
//               integrated drift rate); short-term: the same over consecutive 1-h windows;
//               long-term: over 8-h windows (runs of 8 h and more)
// Over the runs: day-to-day drift, the scatter of the run means (DescribeDayToDay).
// Noise terms: the overlapping Allan deviation of the first run's full-rate drift rate on an
// octave grid, fitted with the IEEE 952 terms (noise/noise_fit.h).
// Bad input (InputError, naming the record source): a missing torquer_current channel, no
// segments, unequal sample spacing, a run shorter than two readings.
#include <string>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/series/drift/drift_statistics.h"
#include "gyrolab/reduction/series/noise/noise_fit.h"

namespace gyrolab::reduction {

struct DriftRunOptions {
  double rate_scale_factor = 0.0;  // K, rad/s per A (> 0)
  double reference_rate = 0.0;     // ω_ref, rad/s, removed from K·i
  double averaging_s = 60.0;       // reading interval, s
  double short_term_window_s = 3600.0;
  double long_term_window_s = 8.0 * 3600.0;
  bool fit_noise = true;
  void Validate() const;
};

struct DriftRun {
  std::string label;
  drift::DriftStatistics readings;                 // of the averaged readings
  std::vector<drift::DriftStatistics> short_term;  // per short-term window
  std::vector<drift::DriftStatistics> long_term;   // per long-term window
};

struct DriftRunReduction {
  double sample_period_s = 0.0;
  std::vector<DriftRun> runs;
  drift::DayToDay day_to_day;  // runs ≥ 2
  bool has_noise_fit = false;
  noise::NoiseFitResult noise;  // of the first run
  std::vector<std::string> notes;
  // drift_mean, drift_sigma, drift_spread, integrated_drift_rate, within_1sigma (run 1),
  // short_term_sigma (mean over windows), long_term_sigma, day_to_day_sigma,
  // day_to_day_max_change, then the noise figures: deg/h, deg/sqrt(h), s.
  Figures figures;
};

DriftRunReduction ReduceDriftRun(const records::TestRecord& record, const DriftRunOptions& options);

}  // namespace gyrolab::reduction
