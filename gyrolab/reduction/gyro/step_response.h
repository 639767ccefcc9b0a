#pragma once
// Step-response test of a rate gyro (handbook p. 7: "natural frequency and damping are
// sometimes measured by recording the output voltage of the pickoff with a step function
// applied about the sensitive axis"). Derivation: docs/gyro/dynamic-tests.md.
//
// The record holds the table rate (readout) and the gyro output around one rate step. The
// step instant t₀ is the midpoint between the last sample at the old rate and the first whose
// rate has moved more than half-way from the first sample's rate to the last sample's
// (± Δt/√12, inherited by every time below); the output before it gives the baseline V₀ and its
// noise σ, the last `final_fraction` of the record the final value V∞. With the normalised
// response y = (V − V₀)/(V∞ − V₀), times measured from t₀ and linear interpolation between
// samples:
//   response time  t₉₀ : y first reaches 90 %;  rise time t₁₀→t₉₀
//   peak time t_p and overshoot M_p = y_max − 1 (parabola through the three highest samples)
//   overshoots     the number of half-cycles about y = 1 that leave the ±band
//   settling time  t_s : after it |y − 1| ≤ band
//   step sensitivity (V∞ − V₀)/(r₁ − r₀), V per rad/s
//   from M_p > 0 (second-order model, eq 27-32): ζ = −ln M_p / √(π² + ln² M_p),
//   ω_n = π / (t_p √(1 − ζ²))
// Uncertainties: times ±√2·(sample period)/√12 (step instant and crossing) combined with σ_y
// divided by the local slope; M_p ± σ_y; ζ and ω_n propagated from M_p and t_p.
#include <string>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction {

struct StepResponseOptions {
  std::string rate_channel = "table_rate_rad_per_s";
  std::string output_channel = "pickoff_voltage_V";
  double settling_band = 0.02;  // ±2 % of the step
  double final_fraction = 0.2;  // last 20 % of the samples after the step give V∞
  void Validate() const;
};

struct StepResponseResult {
  double step_time_s = 0.0;     // t₀ in record time
  double rate_step = 0.0;       // r₁ − r₀, rad/s
  Estimate sensitivity;         // (V∞ − V₀)/(r₁ − r₀), V per rad/s
  Estimate response_time;       // t₉₀, s
  Estimate rise_time;           // t₉₀ − t₁₀, s
  Estimate peak_time;           // t_p, s (NaN without overshoot)
  Estimate overshoot;           // M_p, fraction of the step (0 when none)
  int overshoots = 0;           // half-cycles beyond the band
  Estimate settling_time;       // s
  Estimate damping_ratio;       // from M_p (NaN without overshoot)
  Estimate natural_frequency;   // rad/s, from t_p and ζ (NaN without overshoot)
  double baseline_noise = 0.0;  // σ of V before the step, V
  std::vector<std::string> quality_flags;

  Figures ToFigures() const;  // times in ms, M_p in %, S in V/(deg/s), f_n in Hz
  std::string Report() const;
};

// Throws InputError for a missing channel or no times; ReductionError when the rate does not
// step, fewer than 5 samples lie before the step, or the output never reaches 90 %.
StepResponseResult ReduceStepResponse(const records::TestRecord& record,
                                      const StepResponseOptions& options = {});

}  // namespace gyrolab::reduction
