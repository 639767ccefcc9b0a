#pragma once
// Faults of a floated gyro as they show in a drift record taken while the gyro turns through
// one cycle after another (handbook fig 22-28), injected as an extra drift rate (rad/s):
//
//  anisoelasticity   a second harmonic: FloatedGyroParameters::anisoelastic S (S a_i a_s),
//                    not here.
//  friction/binding  "somewhat erratic drift-rate pattern for short time": stretches starting
//                    at random (Poisson, `rate_per_hour`), lasting `duration_s`, in which the
//                    drift jumps to a fresh N(0, amplitude²) value every `hold_s`.
//  gas bubble        "a single cyclic variation whose period is much shorter than one hour",
//                    when the rising bubble passes the stops: one sine cycle A sin(2π t'/P)
//                    each time the specific force in the case's IA–SA plane turns through
//                    `trigger_angle_rad` (angle atan2(f_s, f_i)), in either sense.
//  mass shift        "an abrupt change in drift rate ... once per cycle": a loose part that
//                    slides to the end gravity pulls it to when the specific force along SA
//                    changes sign (hysteresis ±`threshold` of g), drift ±step/2.
//  flotation         off the optimum flotation temperature the float is not neutrally buoyant
//  temperature       and the drift does not follow the normal curve after the periodic slewing
//                    signals: after each slew (every `slew_period_s`, alternating direction)
//                    the drift takes an excursion ±(drift_per_kelvin·ΔT)·e^{−t'/decay_s}.
// Inputs: f_ib_c (3, m/s², case axes IA, OA, SA). Output: fault_drift (rad/s). Draws random
// numbers only at its discrete updates (every `update_period_s`).
#include <string>

#include "gyrolab/sim/block.h"

namespace gyrolab::instruments {

struct FrictionFault {
  double rate_per_hour = 0.0;  // expected stretches per hour; 0: off
  double duration_s = 60.0;
  double amplitude = 0.0;  // σ of the erratic drift, rad/s
  double hold_s = 2.0;     // the erratic value is redrawn this often
};
struct GasBubbleFault {
  double amplitude = 0.0;  // rad/s; 0: off
  double period_s = 300.0;
  double trigger_angle_rad = 0.0;
};
struct MassShiftFault {
  double drift_step = 0.0;  // rad/s between the two ends; 0: off
  double threshold = 0.2;   // of the local specific force magnitude
};
struct FlotationFault {
  double temperature_offset_K = 0.0;  // from the optimum; 0: at optimum
  double drift_per_kelvin = 0.0;      // rad/s/K
  double slew_period_s = 600.0;
  double decay_s = 60.0;
};

struct DriftFaults {
  FrictionFault friction;
  GasBubbleFault gas_bubble;
  MassShiftFault mass_shift;
  FlotationFault flotation;
  double update_period_s = 0.1;
  bool any() const;
  void Validate() const;  // ParameterError naming the field
};

class DriftFaultsBlock final : public sim::Block {
 public:
  DriftFaultsBlock(std::string name, const DriftFaults& faults);
  void SetInitialState(std::span<double> xc, std::span<double> xd) const override;
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                      RandomStream* random) const override;

 private:
  DriftFaults f_;
  sim::InputPort f_ib_c_in_;
  sim::OutputPort fault_drift_out_;
};

}  // namespace gyrolab::instruments
