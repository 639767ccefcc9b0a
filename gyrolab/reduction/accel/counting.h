#pragma once
// Reduction of a counting accelerometer's multi-point tilt
// (docs/accelerometer/accelerometer-counting-tests.md): the vibrating-string accelerometer (cycles
// of f₁ − f₂, handbook eq 94), the PIGA (encoder counts of the gimbal angle, eq 100) and the
// pulse-rebalanced accelerometer (net pulses, p. 52). Each dwell k at a known specific force a_k
// along IA gives a count ΔN_k over its duration T_k (last sample minus first), so the rate
//   Ṅ_k = ΔN_k/T_k + r_k   (counts/s; r_k a known rate, e.g. the PIGA's earth rate about IA / q)
// is fitted by weighted least squares (model_fit.h FitModelEquation, the eq 101 form)
//   Ṅ = K1·(K0 + a + K2·a² + K3·a³)
// K1 in counts/s per m/s², K0 in m/s², K2 in 1/(m/s²), K3 in 1/(m/s²)².
//
// Uncertainty of a dwell: quantisation, the count over the whole dwell read at its first and
// last sample, each reading an integer of one counter (uniform, 1/12 count² per counter):
//   PIGA encoder, pulse counter:  v_q = 1/6 count²,  |ΔN_k − ∫Ṅ dt| < 1 count
//   VSA ⌊φ₁⌋ − ⌊φ₂⌋ (two counters): v_q = 1/3 count², |ΔN_k − ∫Ṅ dt| < 2 counts
//   σ_q = √v_q / T_k  counts/s
// plus the noise seen in the scatter of B batch rates r_b (each of duration T_b = T_k/B):
//   σ_n² = max(0, s_b² − v_q/T_b²)/B   (s_b² the batch-rate sample variance less its own
//   quantisation)
// and σ_k² = σ_q² + σ_n². A pulse-rebalanced loop's stored velocity (within about one pulse)
// adds to the quantisation; a settled loop's store is the same at both ends to that bound.
//
// Per kind, the figures (ToFigures; per standard g0):
//   vsa:   scale factor K1 (Hz/g), velocity per cycle 1/K1 (cm/s), K0 (ug), K2 (ug/g^2), K3
//   (ug/g^3) piga:  device constant m l/H = K1·q (rad/(m/s), eq 100: Θ = (m l/H)·V), K0, K2, K3
//   pulse: scale factor K1 (pulses/s/g), pulse weight 1/K1 (cm/s), scale error K1·w_nom − 1 (ppm,
//          when the nominal weight w_nom is given), K0, K2, K3
// and for all: linearity (largest |residual|/K1, ug), residual σ, χ²/dof.
//
// Not modelled: cross-axis terms (a tilt about HA or PA determines only the IA polynomial with
// the cross terms of that plane; fit them with reduce accel-linearity's model fit if needed),
// dial errors (the dial angle is taken as true), counter dead time.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/figure.h"
#include "gyrolab/records/test_record.h"
#include "gyrolab/reduction/accel/model_fit.h"
#include "gyrolab/reduction/common/estimate.h"

namespace gyrolab::reduction::accel {

enum class CountingKind { kVsa, kPiga, kPulse };
// "vsa", "piga", "pulse"; ParseCountingKind throws InputError naming the known kinds.
std::string CountingKindName(CountingKind kind);
CountingKind ParseCountingKind(const std::string& name);

// One dwell at one dial angle.
struct CountingDwell {
  std::string label;
  int position = 0;
  double angle_rad = 0.0;                                      // dial angle
  Eigen::Vector3d specific_force_c = Eigen::Vector3d::Zero();  // (IA, PA, HA), m/s²
  double duration_s = 0.0;                                     // T_k
  double counts = 0.0;                                         // ΔN_k
  double known_rate = 0.0;                                     // r_k, counts/s
  double batch_variance = 0.0;    // s_b², (counts/s)²; 0 when too few samples for batches
  double batch_duration_s = 0.0;  // T_b
  int batches = 0;                // B
  double Rate() const { return counts / duration_s + known_rate; }
  // σ_k for the reading quantisation v_q (counts²), counts/s.
  double Sigma(double quantisation_variance) const;
};
// v_q of the kind's count (header).
double CountQuantisationVariance(CountingKind kind);

struct CountingRecordOptions {
  std::string count_channel = "count";           // counts (record CSV: readout_count_si)
  std::string angle_channel = "head_angle_rad";  // record CSV: readout_head_angle_deg
  int batches = 10;                              // for σ_n (>= 2)
  // A step between two samples that goes back from the dwell's median step m by more than
  // this many counts plus 2|m| is a counter reset or overflow (InputError).
  double reset_threshold_counts = 2.0;
};

// One dwell per segment, specific force from the tilt about HA (`tilt_about_pa` false:
// f_c = g (sin α, cos α, 0)) or PA (f_c = g (sin α, 0, cos α)), known_rate 0. InputError
// naming the source and segment: missing channel or times, a segment of fewer than 2 samples,
// the angle changing within a segment, a duplicated angle, counts stepping back (reset),
// non-increasing times, or no dwell counting a whole count.
std::vector<CountingDwell> CountingDwellsFromRecord(const records::TestRecord& record,
                                                    double gravity_mps2, bool tilt_about_pa,
                                                    const CountingRecordOptions& options = {});

// The earth rate about IA on the dividing head of the accelerometer jobs (axis east-west, IA
// north at dial 0, up at 90°: IA = N cos α + U sin α), rad/s:
//   ω_IA = Ω (cos L cos α + sin L sin α) = Ω cos(α − L)
// A PIGA's gimbal turns at (m l/H) a − ω_IA (eq 99 with the case rate), so its dwell's
// known_rate is +ω_IA/q.
double EarthRateAboutIa(double latitude_rad, double angle_rad);

struct CountingOptions {
  CountingKind kind = CountingKind::kPulse;
  std::vector<ModelTerm> terms = {ModelTerm::kK0, ModelTerm::kK1, ModelTerm::kK2, ModelTerm::kK3};
  double encoder_quantum_rad = 0.0;   // piga: q, rad per count (> 0)
  double nominal_pulse_weight = 0.0;  // pulse: w_nom, m/s (0: no scale-error figure)
  void Validate() const;              // ParameterError
};

struct CountingResult {
  CountingKind kind = CountingKind::kPulse;
  Estimate K0, K1, K2, K3;  // SI as in the header
  double encoder_quantum_rad = 0.0;
  double nominal_pulse_weight = 0.0;
  std::vector<double> rates;      // Ṅ_k, counts/s
  std::vector<double> sigmas;     // σ_k, counts/s
  std::vector<double> residuals;  // Ṅ_k − fit, counts/s
  double linearity = 0.0;         // max |residual_k|/K1, m/s²
  double chi_square = 0.0;
  int degrees_of_freedom = 0;
  std::vector<std::string> quality_flags;
  Figures ToFigures() const;
  std::string Report() const;
};

// Throws ReductionError (from the fit) when the dwells do not determine a term, ParameterError
// for bad options.
CountingResult ReduceCounting(const std::vector<CountingDwell>& dwells,
                              const CountingOptions& options);

}  // namespace gyrolab::reduction::accel
