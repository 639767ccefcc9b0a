#pragma once
// The pulse-rebalanced (pulse-torqued) pendulous accelerometer (handbook p. 52, "Pulse
// torquing"): constant-current pulses of constant width at a clock rate flow through the
// force-balance coil, their polarity gated by the pickoff; each pulse is a fixed velocity
// increment, so counting pulses gives velocity. Derivation in
// docs/reference/models/accelerometer-types.md.
//
// Pendulum (floated, viscously damped, J/B ≪ clock period): B θ̇ = m·l·a_s − K_t·I(t). In
// velocity units the pickoff reads the stored velocity x = (B/(m·l))·θ:
//   ẋ = a_s − s_k·w·f_c            on [t_k, t_k+1), s_k ∈ {−1, +1} (binary) or {−1, 0, +1}
//                                   (ternary), w = K_t·I_p/(m·l·f_c) the pulse weight (m/s)
//   a_s = f_IA + K0 + ΔK1·f_IA + K2·f_IA² + K3·f_IA³          (eq 101 along IA)
//         + M0·f_PA + M1·f_PA·f_IA + N0·f_HA + N1·f_HA·f_IA    (eq 101's cross-axis terms,
//                                                              A_j = f_PA, A_k = f_HA)
// Gating at each clock instant t_k from the pickoff sample x(t_k):
//   binary:  s_k = +1 if x > 0, else −1 (at null: alternate + and − pulses, the limit cycle)
//   ternary: s_k = +1 if x > d, −1 if x < −d, else 0 (d = deadband, m/s)
// Count: N(t_k) = Σ_{j<k} s_j, the pulses completed by t_k, so N(t_k)·w = ∫₀^t_k a_s dt − x(t_k)
// exactly: the count equals the integrated specific force within the stored velocity, which
// the loop holds within about one pulse weight while |a_s| < w·f_c (the loop's capacity).
//
// BuildPulseRebalancedAccel outputs (inputs w_ib_c, f_ib_c in case axes IA, PA, HA):
//   pulse_count       N, completed net pulses
//   velocity          N·w, m/s (the counted velocity)
//   fine_velocity     N·w + x, m/s (count plus the pickoff vernier: ∫ a_s exactly)
//   stored_velocity   x, m/s (the pickoff, in velocity units)
//   torquer_current   s_k·I_p, A (the force-coil current)
//   sensed_velocity   ∫ a_s dt, m/s (truth)
//   ia_velocity       ∫ f_IA dt, m/s (truth: what an ideal accelerometer integrates)
#include <memory>
#include <string>

#include "gyrolab/sim/block.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::instruments {

enum class PulseGating { kBinary, kTernary };

struct PulseRebalancedAccelParameters {
  PulseGating gating = PulseGating::kBinary;
  double clock_hz = 2000.0;     // f_c, pulse clock
  double pulse_weight = 0.05;   // w, velocity increment per pulse, m/s (capacity w·f_c = 10 g)
  double pulse_current = 0.02;  // I_p, force-coil current during a pulse, A
  double deadband = 0.025;      // d, ternary gating threshold on the stored velocity, m/s
  // eq 101 along IA (SI): K0 m/s², ΔK1 dimensionless, K2 s²/m, K3 s⁴/m².
  double bias = 0.0;
  double scale_error = 0.0;
  double k2 = 0.0;
  double k3 = 0.0;
  // eq 101 cross-axis terms (SI): M0, N0 dimensionless, M1, N1 s²/m.
  double m0 = 0.0;
  double m1 = 0.0;
  double n0 = 0.0;
  double n1 = 0.0;
  // Throws ParameterError naming the field for a non-positive clock, weight or current, a
  // negative deadband or a deadband of a pulse weight or more.
  void Validate() const;
  // The largest specific force the loop rebalances, w·f_c (m/s²).
  double Capacity() const { return pulse_weight * clock_hz; }
  // a_s of the header, m/s².
  double Sensed(double f_ia) const {
    return f_ia + bias + scale_error * f_ia + k2 * f_ia * f_ia + k3 * f_ia * f_ia * f_ia;
  }
  // a_s with the cross-axis terms, f_PA and f_HA the specific force along PA and HA.
  double Sensed(double f_ia, double f_pa, double f_ha) const {
    return Sensed(f_ia) + (m0 + m1 * f_ia) * f_pa + (n0 + n1 * f_ia) * f_ha;
  }
};

// A navigation-grade pulse-rebalanced accelerometer: 2 kHz clock, 5 cm/s pulses (10 g
// capacity), 50 µg bias, 100 ppm scale error, 20 µg/g², 5 µg/g³.
PulseRebalancedAccelParameters TypicalPulseRebalancedAccel();

// The pendulum and its pulse-gating electronics (one block: the gating is a discrete update
// at the clock). xc = (x, ∫a_s, ∫f_IA); xd = (s_k, N).
class PulseRebalanceLoop final : public sim::Block {
 public:
  PulseRebalanceLoop(std::string name, const PulseRebalancedAccelParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override;
  void DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                      RandomStream* random) const override;
  // The gating law s(x) and its previous polarity.
  static double Polarity(const PulseRebalancedAccelParameters& p, double stored_velocity);

 private:
  PulseRebalancedAccelParameters p_;
  double pulse_rate_;  // w·f_c, m/s²
  sim::InputPort w_ib_c_in_, f_ib_c_in_;
  sim::OutputPort pulse_count_out_, velocity_out_, fine_velocity_out_, stored_velocity_out_,
      torquer_current_out_, sensed_velocity_out_, ia_velocity_out_;
};

std::shared_ptr<const sim::Diagram> BuildPulseRebalancedAccel(
    const PulseRebalancedAccelParameters& p, const std::string& name = "accel");

}  // namespace gyrolab::instruments
