#pragma once
// Diagnosis of a drift record taken while the gyro turns through whole cycles (handbook fig
// 22-28): which fault signature the record shows, where, and how strong, or nothing for a
// healthy gyro.
//
// The "normal curve" is the drift a healthy gyro follows over a cycle of period T: a constant
// and the first harmonic of θ = 2πt/T (earth rate and mass unbalance in a tumbling
// orientation). The reduction fits it together with the second harmonic by least squares and
// reads the residual r against the noise σ_n, estimated robustly from the first differences
// of r (σ_n = 1.4826·median|Δr|/√2: white noise; bursts and steps barely move a median):
//
//  anisoelasticity        the second-harmonic amplitude A₂ = √(a₂² + b₂²) above both its
//                         standard error (significance × SE) and `anisoelastic_limit`.
//  friction/binding       stretches where the local σ of Δr/√2 over windows of `window_s`
//                         exceeds `erratic_ratio`·σ_n; "many times per cycle" (> 3 per cycle):
//                         dirt.
//  mass shift             abrupt steps: the difference of the means of r over `window_s` after
//                         and before each instant, peaking above significance × its noise and
//                         persisting (the level after stays shifted over four windows); "once
//                         per cycle" when steps recur at the same phase of the cycle.
//  gas bubble             one short cyclic excursion: after the harmonics and the steps are
//                         fitted out, r smoothed over `window_s` leaves the band of
//                         ± significance × its robust σ with a positive and a negative lobe
//                         within a quarter of the cycle, and returns.
//  flotation temperature  with `slew_period_s` given: the residual averaged over the slews
//                         (sign alternating with the slew direction) shows an excursion in the
//                         first quarter of the slew period above significance × its noise.
//
// Input: drift rate (any rate unit; figures are in it), sample period Δt, cycle period T.
#include <span>
#include <string>
#include <vector>

namespace gyrolab::reduction::drift {

struct SignatureOptions {
  double cycle_s = 3600.0;          // period of one cycle (one table revolution)
  double window_s = 60.0;           // local window for bursts, steps and smoothing
  double significance = 6.0;        // detection threshold in σ
  double erratic_ratio = 4.0;       // local σ over σ_n that marks an erratic stretch
  double anisoelastic_limit = 0.0;  // A₂ that counts as a fault, rate unit (0: any significant)
  double slew_period_s = 0.0;       // period of the slewing signals; 0: no flotation check
  void Validate() const;            // ParameterError naming the field
};

struct SignatureFinding {
  std::string fault;       // "anisoelasticity", "friction-binding", "mass-shift", "gas-bubble",
                           // "flotation-temperature"
  std::string evidence;    // one line for people, in the handbook's words
  double time_s = 0.0;     // where (start of the stretch, step, excursion); 0 for the whole record
  double magnitude = 0.0;  // rate unit: A₂, burst σ, step, lobe amplitude, excursion
  double significance = 0.0;  // magnitude over its noise
};

struct SignatureResult {
  double noise_sigma = 0.0;  // σ_n, rate unit
  double first_harmonic = 0.0, second_harmonic = 0.0, second_harmonic_se = 0.0;
  std::vector<SignatureFinding> findings;  // empty: the record follows the normal curve
  bool Has(const std::string& fault) const;
};

// Throws InputError for fewer than two cycles of samples or non-finite samples,
// ParameterError for bad options or Δt ≤ 0.
SignatureResult DiagnoseDriftSignature(std::span<const double> rate, double sample_period_s,
                                       const SignatureOptions& options);

}  // namespace gyrolab::reduction::drift
