#pragma once
// Capture limits of a captured accelerometer on a shaker (handbook p. 63, "Capture Limits"):
// at each selected frequency the sine amplitude along IA is stepped up (one segment per step,
// the steps of one frequency together, amplitudes increasing) until capture is lost.
// Derivation, criteria and example: docs/accelerometer/accelerometer-dynamic-tests.md ("Capture
// limits").
//
// Per segment (sine_segment.h): the input amplitude |A| (reference accelerometer), the
// feedback current's peak max|i_k|, its fitted offset d and amplitude |I|, and the pickoff
// monitor's peak max|θ_k| (when the angle channel is present). Detection criteria:
//   amplifier limiting   max|i_k| ≥ (1 − tol_i) i_max     (the waveform clipped at the
//                        amplifier's saturation current i_max, the lab's static measurement)
//   stops                max|θ_k| ≥ (1 − tol_θ) θ_stop    (the pendulum at its stops)
//   loss of capture      the first of: stops, or a DC shift of the feedback current
//                        |d_k − d_1| > dc_shift_fraction · |I_k| (the handbook's "monitoring
//                        the dc feedback current")
// Per frequency the onset of each is bracketed by the last step without it and the first step
// with it (the staircase resolution), and estimated from the last linear step k (neither
// clipped nor at the stops) by linear extrapolation:
//   a_amp  = (i_max − |d_k|) / |I_k/A_k|       the amplitude at which the peak current reaches
//                                              i_max;  σ: (σ_R/|R|) a_amp
//   a_stop = θ_stop / |Θ_k/A_k|                (angle channel only), valid when a_stop < a_amp
//                                              (the stops come first; past a_amp the loop is
//                                              open and no linear extrapolation holds: flagged)
// Refused (ReductionError naming the segment): a segment of fewer than 16 samples, amplitudes
// not increasing within a frequency, a frequency appearing again after another one, a missing
// channel (InputError). Not modelled: the audible stop-to-stop chatter of the handbook.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction::accel {

struct CaptureLimitsOptions {
  std::string input_channel = "table_acceleration_ia_mps2";  // reference accelerometer, m/s²
  std::string output_channel = "torquer_current";            // feedback current, A
  std::string angle_channel = "pendulum_angle_rad";          // pickoff monitor, rad ("": none)
  double current_limit = 0.0;                                // i_max, A (> 0)
  double stop_angle = 0.0;                                   // θ_stop, rad (0: stops not detected)
  double current_tolerance = 1e-3;                           // tol_i
  double angle_tolerance = 1e-3;                             // tol_θ
  double dc_shift_fraction = 0.01;                           // of |I_k|
  double frequency_tolerance = 0.01;  // relative: steps within it belong to one frequency
  void Validate() const;              // ParameterError naming the field
};

struct CaptureStep {
  std::string label;
  double input_amplitude = 0.0;  // m/s²
  double peak_current = 0.0;     // A
  double current_amplitude = 0.0;
  double current_offset = 0.0;
  double distortion = 0.0;
  double peak_angle = 0.0;  // rad (0 without the channel)
  bool clipped = false, at_stops = false, dc_shift = false;
};

// Onset of one criterion at one frequency: bracket (m/s²; NaN below the first step or when
// never reached) and the extrapolated estimate.
struct CaptureOnset {
  bool reached = false;
  double first_step = std::nan("");  // amplitude of the first step meeting the criterion
  double last_below = std::nan("");  // amplitude of the step before it (NaN: none)
  Estimate extrapolated;             // a_amp or a_stop, m/s² (NaN when not determinable)
};

struct CaptureStaircase {
  double frequency_hz = 0.0;
  std::vector<CaptureStep> steps;
  CaptureOnset amplifier, stops, capture_loss;
};

struct CaptureLimitsResult {
  std::vector<CaptureStaircase> staircases;  // in record order
  std::vector<std::string> quality_flags;
  // Per frequency "<f>Hz.amplifier_limit", "<f>Hz.amplifier_step", "<f>Hz.stop_limit",
  // "<f>Hz.stop_step", "<f>Hz.capture_lost_step", in g.
  Figures ToFigures() const;
  std::string Report() const;
};

CaptureLimitsResult ReduceCaptureLimits(const records::TestRecord& record,
                                        const CaptureLimitsOptions& options);

// "<f>Hz" as the figures name a frequency (shortest form, e.g. "100Hz", "12.5Hz").
std::string FrequencyTag(double frequency_hz);

}  // namespace gyrolab::reduction::accel
