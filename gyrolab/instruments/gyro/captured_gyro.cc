#include "gyrolab/instruments/gyro/captured_gyro.h"

#include "gyrolab/blocks/basic.h"
#include "gyrolab/blocks/state_space.h"
#include "gyrolab/core/time.h"
#include "gyrolab/instruments/electronics/pickoff.h"
#include "gyrolab/instruments/gyro/float_dynamics.h"
#include "gyrolab/instruments/gyro/random_drift.h"

namespace gyrolab::instruments {

std::shared_ptr<const sim::Diagram> BuildCapturedFloatedGyro(const FloatedGyroParameters& p,
                                                             const std::string& name) {
  p.Validate();
  sim::DiagramBuilder b(name);
  b.Add(std::make_shared<FloatDynamics>("float", p));
  b.Add(std::make_shared<MicrosynPickoff>("pickoff", p.pickoff_gradient, p.pickoff_null_offset));
  if (p.compensation_lag_s > 0) {
    b.Add(blocks::MakeLeadLag("amplifier", p.amplifier_gain, p.compensation_lead_s,
                              p.compensation_lag_s));
  } else {
    b.Add(std::make_shared<blocks::Gain>("amplifier", p.amplifier_gain));
  }
  b.Add(
      std::make_shared<DcTorquer>("torquer", p.torquer_scale_factor, p.torquer_cubic_nonlinearity));
  b.Connect("float", "theta", "pickoff", "theta");
  b.Connect("pickoff", "voltage", "amplifier", "u");
  std::string current_source = "amplifier";
  if (p.current_limit > 0) {
    b.Add(std::make_shared<blocks::Saturation>("current_limit", -p.current_limit, p.current_limit));
    b.Connect("amplifier", "y", "current_limit", "u");
    current_source = "current_limit";
  }
  b.Connect(current_source, "y", "torquer", "current");
  b.Connect("torquer", "torque", "float", "torque");

  // Random drift: ARW white rate + Gauss-Markov, summed; a zero source when both are off.
  AddRandomDrift(b, p);
  b.Connect("random_drift", "y", "float", "random_drift");

  b.ExportInput("float", "w_ib_c", "w_ib_c");
  b.ExportInput("float", "f_ib_c", "f_ib_c");
  b.ExportOutput(current_source, "y", "torquer_current");
  b.ExportOutput("float", "theta", "float_angle");
  b.ExportOutput("pickoff", "voltage", "pickoff_voltage");
  b.ExportOutput("random_drift", "y", "random_drift");
  return b.Build();
}

}  // namespace gyrolab::instruments
