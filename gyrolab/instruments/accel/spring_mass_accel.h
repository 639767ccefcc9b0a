#pragma once
// The vertical-reference spring-mass accelerometer (handbook fig 57-59, eq 87): a seismic
// mass M on a spring K with viscous damping D moving along IA, its displacement read by a
// transducer of scale factor Q (differential transformer, demodulated, or potentiometer):
//
//   M ẍ + D ẋ + K x = M a_i        x: displacement toward −IA (the sag under +a_i), m
//   E = Q x                        output voltage, V
//   E/a (s) = Q / (s² + (D/M) s + K/M)                                          (eq 87)
//
// a_i = f_ib_c[0], the specific force along IA (+1 g with IA up). Typical: 15-60 cps (the
// table p. 55: 9 cps), heavily over-damped (5× critical). Threshold: a transducer resolution
// (potentiometer winding) as a mid-tread quantizer of x with quantum q = 2 a_th/ω_n², so inputs
// below a_th give no output. Travel stops at ±travel_limit (a stiff, critically damped contact).
// Not modelled: cross-axis compliance, the AC carrier.
#include <memory>
#include <string>

#include "gyrolab/core/linear_systems.h"
#include "gyrolab/sim/block.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::instruments {

struct SpringMassAccelParameters {
  std::string name = "spring-mass accelerometer";
  double mass = 0.0;                 // M, kg
  double damping = 0.0;              // D, N·s/m
  double spring = 0.0;               // K, N/m
  double transducer_gradient = 0.0;  // Q, V/m
  double threshold = 0.0;            // a_th, m/s² (0: none)
  double travel_limit = 0.0;         // |x| limit, m (0: none)

  double NaturalFrequency() const;    // ω_n = √(K/M), rad/s
  double DampingRatio() const;        // ζ = D/(2√(K M))
  double DcSensitivity() const;       // E/a at s = 0: Q M/K, V per m/s²
  TransferFunction Transfer() const;  // eq 87: Q/(s² + (D/M)s + K/M), V per m/s²
  void Validate() const;
};

// The table p. 55 vertical-reference type: 9 cps, 5× critical damping, Q = 1 V/mm
// (≈ 3.07 V at 1 g), threshold 5e-4 g, M = 20 g, travel ±5 mm (±1.6 g).
SpringMassAccelParameters VerticalReferenceSpringMass();

// The mass: states x, ẋ; inputs w_ib_c (unused), f_ib_c; output displacement x.
class SpringMassDynamics final : public sim::Block {
 public:
  SpringMassDynamics(std::string name, const SpringMassAccelParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override;

 private:
  SpringMassAccelParameters p_;
  double stop_stiffness_, stop_damping_;
  sim::InputPort w_ib_c_in_, f_ib_c_in_;
  sim::OutputPort x_out_;
};

// Diagram inputs w_ib_c (3), f_ib_c (3); outputs output_voltage (V, through the threshold
// quantizer) and displacement (m).
std::shared_ptr<const sim::Diagram> BuildSpringMassAccel(const SpringMassAccelParameters& p,
                                                         const std::string& name = "accel");

}  // namespace gyrolab::instruments
