#pragma once
// Rung 1 as a diagram: the floated gyro's model equation (model_equation.h) with the random
// drift of rung 3, so any fixture and procedure runs on it (lab::Mount, procedures::Run) at a
// fraction of the captured loop's cost — population studies, long drift runs, fast previews.
//
//   torquer_current = i with K_T (i + k3 i³) = H (ω_ia + ω_d(a_i, a_s) + random drift)
//
// No float dynamics, loop bandwidth or stops: the current follows the input instantly (read
// it through an integrating meter, as in the lab). Inputs: w_ib_c (3), f_ib_c (3), case axes
// IA, OA, SA. Outputs: torquer_current (A), random_drift (rad/s, the injected truth), and
// fault_drift (rad/s) when faults are injected.
#include <memory>
#include <string>

#include "gyrolab/instruments/gyro/drift_faults.h"
#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"
#include "gyrolab/sim/block.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::instruments {

// The static capture of eq 43-46: inputs w_ib_c, f_ib_c, random_drift; output torquer_current.
class ModelEquationCapture final : public sim::Block {
 public:
  ModelEquationCapture(std::string name, const FloatedGyroParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;

 private:
  FloatedGyroParameters p_;
  sim::InputPort w_ib_c_in_, f_ib_c_in_, random_drift_in_;
  sim::OutputPort torquer_current_out_;
};

// With `faults` (drift_faults.h) enabled, their drift joins the random drift and is also
// exported as output fault_drift (truth).
std::shared_ptr<const sim::Diagram> BuildModelEquationGyro(const FloatedGyroParameters& p,
                                                           const std::string& name = "gyro",
                                                           const DriftFaults& faults = {});

}  // namespace gyrolab::instruments
