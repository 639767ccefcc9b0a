#include "gyrolab/instruments/gyro/open_loop_gyro.h"

#include "gyrolab/blocks/basic.h"
#include "gyrolab/blocks/noise/noise_blocks.h"
#include "gyrolab/core/time.h"
#include "gyrolab/instruments/electronics/pickoff.h"
#include "gyrolab/instruments/gyro/float_dynamics.h"

namespace gyrolab::instruments {

std::shared_ptr<const sim::Diagram> BuildOpenLoopFloatedGyro(const FloatedGyroParameters& p,
                                                             const std::string& name) {
  p.Validate();
  sim::DiagramBuilder b(name);
  b.Add(std::make_shared<FloatDynamics>("float", p));
  b.Add(std::make_shared<MicrosynPickoff>("pickoff", p.pickoff_gradient, p.pickoff_null_offset));
  b.Add(std::make_shared<blocks::Gain>("current_supply", 1.0));
  b.Add(
      std::make_shared<DcTorquer>("torquer", p.torquer_scale_factor, p.torquer_cubic_nonlinearity));
  b.Connect("float", "theta", "pickoff", "theta");
  b.Connect("current_supply", "y", "torquer", "current");
  b.Connect("torquer", "torque", "float", "torque");

  // Drift input to the float: random drift (ARW + Gauss-Markov) plus the turn-on bias.
  const TimeNs noise_period = SecondsToNs(p.noise_period_s);
  std::vector<std::string> noises;
  if (p.angle_random_walk > 0) {
    b.Add(std::make_shared<blocks::WhiteNoise>("angle_random_walk", p.angle_random_walk,
                                               noise_period));
    noises.push_back("angle_random_walk");
  }
  if (p.markov_sigma > 0) {
    b.Add(std::make_shared<blocks::GaussMarkov>("markov_drift", p.markov_sigma,
                                                p.markov_correlation_time, noise_period));
    noises.push_back("markov_drift");
  }
  if (noises.empty()) {
    b.Add(std::make_shared<blocks::Constant>("random_drift", Eigen::VectorXd::Zero(1)));
  } else {
    b.Add(
        std::make_shared<blocks::Summer>("random_drift", std::vector<double>(noises.size(), 1.0)));
    for (std::size_t i = 0; i < noises.size(); ++i) {
      b.Connect(noises[i], "y", "random_drift", "in" + std::to_string(i));
    }
  }
  b.Add(std::make_shared<blocks::Summer>("drift_input", std::vector<double>{1.0, 1.0}));
  b.Connect("random_drift", "y", "drift_input", "in0");
  b.Connect("drift_input", "y", "float", "random_drift");

  b.ExportInput("float", "w_ib_c", "w_ib_c");
  b.ExportInput("float", "f_ib_c", "f_ib_c");
  b.ExportInput("current_supply", "u", "torquer_current_command");
  b.ExportInput("drift_input", "in1", "turn_on_bias");
  b.ExportOutput("pickoff", "voltage", "pickoff_voltage");
  b.ExportOutput("float", "theta", "float_angle");
  b.ExportOutput("current_supply", "y", "torquer_current");
  b.ExportOutput("random_drift", "y", "random_drift");
  return b.Build();
}

}  // namespace gyrolab::instruments
