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
#include <span>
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

// A gyro's data (rate, angle, increment), not an accelerometer's or a clock's.
inline bool IsGyro(DataKind kind) {
  return kind == DataKind::kRate || kind == DataKind::kAngle || kind == DataKind::kIncrement;
}

struct AnalysisInput {
  DataKind kind = DataKind::kRate;
  double tau0_s = 0.0;
  std::vector<double> rate;          // y, SI
  std::vector<double> phase;         // x, SI (one more sample than `rate` for rate-type kinds)
  units::NamedUnit output_unit;      // unit of y in reports
  units::NamedUnit integrated_unit;  // unit of x in reports (TDEV, integrated drift)
  std::vector<std::string> notes;    // timing problems accepted under GapPolicy::kIgnore
  bool is_gyro() const { return IsGyro(kind); }
};

// Throws InputError naming the option: a unit that does not measure the kind's quantity,
// a non-SI unit for a series whose values are SI by definition (Series::si_values: a record's
// truth channel), a non-positive sample rate, fewer than 2 samples.
AnalysisInput PrepareAnalysisInput(const Series& series, DataKind kind, const std::string& unit,
                                   double sample_rate_hz, const std::string& output_unit = "");

// What to do with the problems CheckTiming finds in a time column: stop (kRefuse: InputError
// "SOURCE: <TimingReport::Describe>; repair the record, cut it at the gap, or pass --gaps
// ignore") or analyse the samples as equally spaced and say so in a note (kIgnore).
enum class GapPolicy { kRefuse, kIgnore };

// How a file becomes an analysis input (the options of the drift-analysis commands).
struct AnalysisOptions {
  DataKind kind = DataKind::kRate;
  std::string unit;                     // of the samples (required)
  std::string output_unit;              // "" = the default above
  double sample_rate_hz = 0.0;          // 0: 1 / the median step of the time column
  GapPolicy gaps = GapPolicy::kRefuse;  // problems of the time column
};

// A file to its analysis input, in memory: the units and a given sample rate checked (before
// reading: a typo costs nothing on a large file), ReadSeries, CheckTiming and the gap policy,
// ResolveSampleRate, PrepareAnalysisInput. The streamed path is StreamAnalysisInput
// (streamed_input.h).
AnalysisInput LoadAnalysisInput(const std::string& path, const SeriesReadOptions& read,
                                const AnalysisOptions& options);

// The gap policy applied to a time column's report: "" when clean, the note under kIgnore;
// throws under kRefuse (for a test record, `record`, suggesting --record-segment N: a record's
// segments are separated by gaps).
std::string ApplyGapPolicy(const TimingReport& timing, std::span<const double> time_s,
                           GapPolicy policy, const std::string& source, bool record = false);

// The units of an analysis: `unit` of the samples (required, of the kind's quantity), the
// output unit (named or the default above) and the integrated unit (deg, m/s or s). Throws
// InputError naming --units or --output-units.
struct AnalysisUnits {
  units::NamedUnit input, output, integrated;
};
AnalysisUnits ResolveAnalysisUnits(DataKind kind, const std::string& unit,
                                   const std::string& output_unit = "");

// The sample rate of an analysis: `given_hz` when not 0, else 1 / the median step of the
// file's time column (`timing`, null without one). Throws InputError "SOURCE: no time column,
// so give the sample rate with --rate-hz" when neither gives one, and "--rate-hz F: …" when
// the rate is not a positive finite number.
double ResolveSampleRate(double given_hz, const TimingReport* timing, const std::string& source);

// Samples → x, a chunk at a time: the table above for one kind, with PrepareAnalysisInput's
// arithmetic bit for bit (rate-type kinds x_{k+1} = x_k + (v_k·si)·τ0, increments
// x_{k+1} = x_k + v_k·si, both Neumaier-compensated; angle and phase x_k = v_k·si). The
// in-memory and the streamed paths (streamed_input.h) both integrate through it.
//
// Every sample is checked first: its SI value v·si must be finite and within
// ±kMaxAnalysableSi, else InputError "SOURCE: sample K = v is not finite, or beyond …" naming
// its index in the whole series (counted across calls). Finite samples near the double range
// (random bytes read as f64 reach 1e308) would otherwise overflow the statistics' sums of
// squares to inf; the limit leaves them room: (4·1e100)² × 1e12 samples ≈ 2e213 < 1.8e308.
// No physical sample comes near it (rad/s, m/s², s).
inline constexpr double kMaxAnalysableSi = 1e100;

class PhaseIntegrator {
 public:
  // `source` (the file) names the sample in messages.
  PhaseIntegrator(DataKind kind, double input_si, double tau0_s, std::string source);
  // True when x has one point more than the samples, x_0 = 0 (every kind but angle and phase).
  bool leading_zero() const { return integrates_; }
  // True when x depends on τ0 (rate, specific force, frequency: x sums v·si·τ0).
  bool needs_tau0() const { return rate_type_; }
  // Replaces each v by its x, continuing from the previous call.
  void Convert(std::span<double> v);

 private:
  bool integrates_;  // every kind but angle and phase
  bool rate_type_;   // rate, specific force, frequency: × τ0 too
  double si_, tau0_s_;
  double sum_ = 0.0, compensation_ = 0.0;
  std::string source_;
  std::size_t converted_ = 0;  // samples converted by earlier calls
  [[noreturn]] void RejectSample(std::size_t index, double value) const;
};

}  // namespace gyrolab::io
