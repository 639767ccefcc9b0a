#pragma once
// The vibrating-string accelerometer (handbook p. 52-53, eq 90-94): a proof mass m held
// between two taut strings along IA (length L, mass per length δ). An acceleration a along IA
// adds m·a/2 to the tension of one string and takes it from the other:
//   T₁ = T_b + m·a/2,  T₂ = T_b − m·a/2,  f_i² = T_i/(4δL²)                     eq 90-91
//   f₁² − f₂² = m·a/(4δL²)  ⇒  f₁ − f₂ = [m/((f₁ + f₂)·4δL²)]·a                  eq 92-94
// A servo tied to a reference oscillator holds f₁ + f₂ = S by trimming the bias tension T_b
// (integral law Ṫ_b = G·(S − f₁ − f₂), G = ω_s·T₀/f₀ for loop bandwidth ω_s); then eq 94 is
// exact and linear. Without the servo (servo_bandwidth_hz = 0) T_b = T₀ and
//   f₁ − f₂ = f₀(√(1 + x) − √(1 − x)) = f₀(x + x³/8 + ...),   x = m·a/(2T₀)
// (a K3-like non-linearity; eq 94 with S = 2f₀ is then the first-order approximation).
// Cycle counting: the phases φ_i = ∫ f_i dt (cycles); the velocity readout is
//   V = (φ₁ − φ₂)·4δL²S/m  (= ∫ a dt with the servo), the counted cycle difference
//   ⌊φ₁⌋ − ⌊φ₂⌋ its quantised form (one cycle = 4δL²S/m m/s).
// Derivation in docs/reference/models/accelerometer-types.md.
// Inputs: w_ib_c (3, unused), f_ib_c (3, feeds through to the frequencies).
// Outputs: f1, f2 (Hz), frequency_difference (Hz), cycle_difference (counted cycles),
// velocity (m/s, from the phases), bias_tension (N).
#include <memory>
#include <string>

#include "gyrolab/sim/block.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::instruments {

struct VibratingStringAccelParameters {
  double proof_mass = 2e-4;         // m, kg
  double mass_per_length = 6.2e-5;  // δ, kg/m (0.1 mm steel wire)
  double length = 5e-3;             // L, m
  double rest_frequency_hz = 5000;  // f₀ of each string at a = 0 (sets T₀ = 4δL²f₀²)
  double servo_bandwidth_hz = 200;  // ω_s/2π of the sum servo; 0: no servo
  void Validate() const;            // ParameterError naming the field
  double RestTension() const;       // T₀, N
  double SumFrequency() const { return 2.0 * rest_frequency_hz; }  // S, Hz
  // Velocity per cycle of difference, 4δL²S/m (m/s).
  double VelocityPerCycle() const;
  // The exact string frequencies at acceleration a with bias tension T_b (eq 90-91).
  void Frequencies(double a, double bias_tension, double& f1, double& f2) const;
  // Eq 94's f₁ − f₂ with the sum `sum_hz`.
  double Eq94Difference(double a, double sum_hz) const;
};

// xc = (T_b, φ₁, φ₂).
class VibratingStrings final : public sim::Block {
 public:
  VibratingStrings(std::string name, const VibratingStringAccelParameters& parameters);
  void SetInitialState(std::span<double> xc, std::span<double> xd) const override;
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override;

 private:
  VibratingStringAccelParameters p_;
  double gain_;  // G, N/(Hz·s)
  sim::InputPort w_ib_c_in_, f_ib_c_in_;
  sim::OutputPort f1_out_, f2_out_, frequency_difference_out_, cycle_difference_out_, velocity_out_,
      bias_tension_out_;
};

std::shared_ptr<const sim::Diagram> BuildVibratingStringAccel(
    const VibratingStringAccelParameters& p, const std::string& name = "vsa");

}  // namespace gyrolab::instruments
