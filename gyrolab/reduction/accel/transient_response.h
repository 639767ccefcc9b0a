#pragma once
// Transient-response test of an accelerometer (Kearfott 1967, p. 63): the feedback current
// recorded at a high rate through a step — the pendulum released from its stop by removing
// an electrical restraint torque, or a plain step of acceleration — reduced to the
// handbook's figures. Derivation and example:
// docs/accelerometer/accelerometer-transient-response.md.
//
// Release instants. The input channel u (the restraint torque, or the applied acceleration
// along IA) has two levels: a = u at the first sample and b, the sample farthest from a. A
// sample is "stepped" when |u − a| > |b − a|/2; each change from unstepped to stepped at
// sample k is one repeat, released at t₀ = (t_{k−1} + t_k)/2 ± Δt/√12 (Δt = t_k − t_{k−1}:
// the step lies somewhere between the two samples). Its baseline is the run of unstepped
// samples before k, its response the run of stepped samples from k on.
//
// Per repeat, with I the output (feedback current, A):
//   I₀ = mean of the baseline (the current while held: saturated at ±i_max on the stop)
//   I∞ = mean of the last `final_fraction` of the response, σ_n their standard deviation
//   y(t) = (I(t₀ + t) − I₀)/(I∞ − I₀), the response normalised to the applied input
//   t₆₃   first time y = 1 − 1/e (the handbook's "63 %"), t_s the time after which
//         |y − 1| ≤ band stays true, M_p = y_max − 1, overshoots = swings beyond ±band
//         (core/linear_systems.h AnalyseStep, linear interpolation between samples)
//   extrema e_j = y − 1 at the peaks of the half-cycles about y = 1 (parabola-refined);
//   those above max(3σ_y, 0.1 %) (σ_y = σ_n/|I∞ − I₀|), in order, give, for a second-order decay
//   e_j ∝ (−M)^j,
//     log decrement per half-cycle δ = ln(|e₁|/|e_m|)/(m − 1),  ζ = δ/√(π² + δ²),
//     damped half-period T_d/2 = (t_m − t₁)/(m − 1),  ω_n = (2π/T_d)/√(1 − ζ²)
//   (m ≥ 2); with one extremum only, ζ from M_p (δ = −ln M_p) and ω_n = π/(t_p √(1 − ζ²)),
//   exact only for a linear second-order system starting from rest (not a release from the
//   stops: flagged).
// Uncertainties per repeat: I₀, I∞ ± s/√n_eff, n_eff = n (1 − ρ)/(1 + ρ) with ρ the samples'
// lag-1 autocorrelation (correlated noise is not averaged down per sample); times ± hypot(Δt/√12,
// σ_y/|ẏ|) (the release instant and the noise over the local slope); M_p ± σ_y; ζ and ω_n
// propagated from the extrema (± σ_y each, their times ± Δt/√12). Over n repeats each figure is the
// mean, with
//   σ² = q² + (σ̄² + s²)/n,
// q the sampling-interval part (not reduced by repeating: a recorder synchronous with the
// release command puts t₀ at the same phase every time), σ̄ the repeats' noise part (rms) and
// s their scatter. The overshoot count is the median of the repeats.
// Not modelled: the loop is assumed linear once captured (the start of a release, saturated
// and on the stop, is not second order: t₆₃ of a release includes the slew off the stop);
// the lag-lead network makes the loop of higher order, so ζ and ω_n describe its dominant
// pole pair.
#include <string>
#include <vector>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction::accel {

struct TransientResponseOptions {
  std::string input_channel = "restraint_torque_N_m";  // marks t₀ (restraint or input)
  std::string output_channel = "torquer_current";      // feedback current, A
  double settling_band = 0.05;                         // ±5 % of the applied input (p. 63)
  double final_fraction = 0.2;                         // of each response, gives I∞
  void Validate() const;                               // ParameterError naming the field
};

// One release (or step) of the record.
struct TransientRepeat {
  double release_time_s = 0.0;   // t₀, record time
  double sample_period_s = 0.0;  // Δt at the release
  Estimate initial_value;        // I₀, A
  Estimate final_value;          // I∞, A
  double noise = 0.0;            // σ_n, A
  Estimate response_time;        // t₆₃ from t₀, s
  Estimate settling_time;        // t_s from t₀, s
  Estimate overshoot;            // M_p, fraction of the applied input
  int overshoots = 0;
  int extrema = 0;             // significant half-cycle extrema used for ζ, ω_n
  Estimate damping_ratio;      // NaN when no overshoot
  Estimate natural_frequency;  // rad/s, NaN when no overshoot
};

struct TransientResponseResult {
  std::vector<TransientRepeat> repeats;
  Estimate initial_value, final_value, applied_step;  // A
  Estimate response_time, settling_time;              // s
  Estimate overshoot;                                 // fraction
  int overshoots = 0;                                 // median of the repeats
  Estimate damping_ratio, natural_frequency;          // 1, rad/s (NaN when none)
  std::string damping_method;  // "log decrement", "peak overshoot" or "" (none)
  double settling_band = 0.05;
  std::vector<std::string> quality_flags;

  // I₀, I∞, ΔI in mA; t_63, t_settle in ms; M_p in %; zeta; f_n in Hz.
  Figures ToFigures() const;
  std::string Report() const;
};

// Throws InputError for a missing channel, no sample times or times not strictly increasing
// (naming the sample); ReductionError when no release instant is found, a baseline has fewer
// than 2 samples, the output does not step, never reaches 63 %, or the record is too short to
// settle (the response leaves the band after the final-value window begins, or the window's two
// halves differ by more than the band).
TransientResponseResult ReduceTransientResponse(const records::TestRecord& record,
                                                const TransientResponseOptions& options = {});

}  // namespace gyrolab::reduction::accel
