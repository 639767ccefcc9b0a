#pragma once
// Turns a sample series into what the drift analyses need, from an explicitly declared data
// kind (never guessed: feeding rate as phase is the classic error) and unit:
//
//   kind                 unit quantity   rate-type samples y_k      integrated x_k
//   rate                 angular rate    v_k                        x_0 = 0, x_{k+1} = x_k + y_k τ0
//   angle                angle           (x_{k+1} − x_k)/τ0         v_k
//   increment            angle           v_k / τ0                   Σ increments
//   specific-force       acceleration    v_k                        Σ y τ0 (velocity)
//   velocity-increment   velocity        v_k / τ0                   Σ increments
//   phase                time            (x_{k+1} − x_k)/τ0         v_k (seconds)
//   frequency            dimensionless   v_k (fractional)           Σ y τ0 (seconds)
//
// Everything is SI inside (rad/s, rad, m/s², m/s, s). Cumulative sums are Neumaier-compensated
// (prefix sums of 1e9 samples keep their digits). The output unit — the unit deviations and
// drift figures are reported in — defaults to the input unit for rate-type kinds, deg/h for
// angle and increment kinds, m/s2 for velocity increments and 1 for phase.
#include <string>
#include <vector>

#include "gyrolab/core/unit_names.h"
#include "gyrolab/io/series_file.h"

namespace gyrolab::io {

enum class DataKind {
  kRate,
  kAngle,
  kIncrement,
  kSpecificForce,
  kVelocityIncrement,
  kPhase,
  kFrequency
};

// "rate", "angle", "increment", "specific-force", "velocity-increment", "phase", "frequency".
DataKind ParseDataKind(const std::string& name);

struct AnalysisInput {
  DataKind kind = DataKind::kRate;
  double tau0_s = 0.0;
  std::vector<double> rate;          // y, SI
  std::vector<double> phase;         // x, SI (one more sample than `rate` for rate-type kinds)
  units::NamedUnit output_unit;      // unit of y in reports
  units::NamedUnit integrated_unit;  // unit of x in reports (TDEV, integrated drift)
  bool is_gyro() const {
    return kind == DataKind::kRate || kind == DataKind::kAngle || kind == DataKind::kIncrement;
  }
};

// Throws InputError naming the option: a unit that does not measure the kind's quantity,
// a non-SI unit for a series whose values are SI by definition (Series::si_values: a record's
// truth channel), a non-positive sample rate, fewer than 2 samples.
AnalysisInput PrepareAnalysisInput(const Series& series, DataKind kind, const std::string& unit,
                                   double sample_rate_hz, const std::string& output_unit = "");

}  // namespace gyrolab::io
