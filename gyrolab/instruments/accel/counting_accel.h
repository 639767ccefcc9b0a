#pragma once
// The counting accelerometers (handbook p. 52-53) behind one interface, for the lab jobs
// (jobs/accel/accel_counting_job.h): the vibrating-string accelerometer (VSA, eq 90-94), the PIGA
// (eq 95-100) and the pulse-rebalanced pendulous accelerometer (p. 52). Each gives an
// integer count whose rate is its output, and each count rate obeys the eq 101 form
//   Ṅ = K1·(K0 + a + K2·a² + K3·a³),   a = f_IA (m/s²), Ṅ in counts/s          (*)
// with K1 in counts/s per m/s². The closed forms of (*) from the instrument parameters:
//   VSA, sum servo on (eq 94):   Ṅ = f₁ − f₂ = a·m/(4δL²S): K1 = 1/(4δL²S/m), K0 = K2 = K3 = 0
//   VSA, no servo (T_b = T₀):    f₁ − f₂ = f₀(√(1+x) − √(1−x)), x = m a/(2T₀):
//                                K1 = f₀ m/(2T₀), K3 = (m/(2T₀))²/8 (x⁵ terms dropped), K0 = K2 = 0
//   PIGA (eq 99-100):            encoder counts of the gimbal angle Θ (q rad per count):
//                                Θ̇ = (m l/H)·a − ω_IA: K1 = (m l/H)/q, K0 = K2 = K3 = 0; the
//                                case's inertial rate about IA ω_IA (earth rate on a lab
//                                fixture) is a known input the reduction removes
//   pulse rebalanced:            Ṅ = a_s/w, a_s = K0' + (1 + ΔK1) a + K2' a² + K3' a³ (eq 101):
//                                K1 = (1 + ΔK1)/w, K0 = K0'/(1 + ΔK1), K2 = K2'/(1 + ΔK1),
//                                K3 = K3'/(1 + ΔK1)
// The VSA and PIGA models have no bias source: their K0 is zero by their physics (a real
// string pair's mismatch or a PIGA's float unbalance drift would add one).
//
// Optional specific-force noise on IA (white, density N m/s²/√Hz, sampled and held every
// noise_period_s: blocks::WhiteNoise) is added to the case's f_ib_c before the mechanism, so
// every mechanism sees the same noise a seismic floor or a noisy pickoff would give.
//
// BuildCountingAccel outputs: "count" (counts: VSA ⌊φ₁⌋ − ⌊φ₂⌋; PIGA round(Θ/q); pulse N),
// "ia_noise" (m/s², the injected noise: truth) and every output of the mechanism's own diagram.
#include <memory>
#include <string>

#include "gyrolab/instruments/accel/piga.h"
#include "gyrolab/instruments/accel/pulse_rebalanced_accel.h"
#include "gyrolab/instruments/accel/vibrating_string_accel.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::instruments {

enum class CountingAccelType { kVibratingString, kPiga, kPulseRebalanced };
// "vibrating_string", "piga", "pulse_rebalanced".
std::string CountingAccelTypeName(CountingAccelType type);

struct CountingAccelParameters {
  CountingAccelType type = CountingAccelType::kPulseRebalanced;
  std::string name = "pulse-rebalanced accelerometer";
  VibratingStringAccelParameters vsa;
  PigaParameters piga;
  PulseRebalancedAccelParameters pulse = TypicalPulseRebalancedAccel();
  int encoder_counts_per_rev = 1 << 20;  // PIGA gimbal-angle encoder
  double velocity_random_walk = 0.0;     // N, m/s²/√Hz on IA
  double noise_period_s = 1e-3;          // sample-and-hold period of the noise
  // ParameterError naming the field (the mechanism's own Validate for its parameters).
  void Validate() const;
  // The count quantum's meaning: VSA one cycle of f₁ − f₂, PIGA q = 2π/encoder_counts_per_rev
  // rad, pulse one pulse of weight w.
  double EncoderQuantum() const;  // q, rad per count (PIGA)
};

// The presets of the lab jobs (defaults of the mechanism structs; sources in the docs):
// VSA 5 kHz strings of 0.1 mm steel wire, 5 mm long, 0.2 g proof mass, 200 Hz sum servo;
// PIGA m l = 2 g·cm, H = 1e5 g·cm²/s (m l/H = 2e-3 rad per m/s), 20 Hz gimbal loop;
// pulse TypicalPulseRebalancedAccel() (2 kHz clock, 5 cm/s pulses).
CountingAccelParameters TypicalVibratingStringAccel();
CountingAccelParameters TypicalPiga();
CountingAccelParameters TypicalPulseRebalancedCounting();

// The coefficients of (*) from the parameters (the truth of the lab jobs).
struct CountingClosedForm {
  double k0 = 0.0;  // m/s²
  double k1 = 0.0;  // counts/s per m/s²
  double k2 = 0.0;  // 1/(m/s²)
  double k3 = 0.0;  // 1/(m/s²)²
};
CountingClosedForm CountingAccelClosedForm(const CountingAccelParameters& p);

std::shared_ptr<const sim::Diagram> BuildCountingAccel(const CountingAccelParameters& p,
                                                       const std::string& name = "accel");

}  // namespace gyrolab::instruments
