#include "gyrolab/instruments/accel/piga.h"

#include <cmath>
#include <numbers>

#include "gyrolab/core/error.h"

namespace gyrolab::instruments {

void PigaParameters::Validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0 && std::isfinite(v)))
      throw ParameterError(std::string("PIGA ") + name + ": must be > 0");
  };
  positive(pendulosity, "pendulosity");
  positive(angular_momentum, "angular_momentum");
  positive(float_damping, "float_damping");
  positive(gimbal_inertia, "gimbal_inertia");
  positive(servo_bandwidth_hz, "servo_bandwidth_hz");
  positive(servo_damping_ratio, "servo_damping_ratio");
  positive(motor_constant, "motor_constant");
}

double PigaParameters::ServoGain() const {
  const double wn = 2.0 * std::numbers::pi * servo_bandwidth_hz;
  return wn * wn * float_damping * gimbal_inertia / angular_momentum;
}

double PigaParameters::GimbalDamping() const {
  return 2.0 * servo_damping_ratio * 2.0 * std::numbers::pi * servo_bandwidth_hz * gimbal_inertia;
}

PigaLoop::PigaLoop(std::string name, const PigaParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  k_a_ = p_.ServoGain();
  d_g_ = p_.GimbalDamping();
  w_ib_c_in_ = DeclareInputPort("w_ib_c", 3, /*feedthrough=*/false);
  f_ib_c_in_ = DeclareInputPort("f_ib_c", 3, false);
  DeclareTimeInvariantOutputs();
  gimbal_angle_out_ = DeclareOutputPort("gimbal_angle");
  gimbal_rate_out_ = DeclareOutputPort("gimbal_rate");
  float_angle_out_ = DeclareOutputPort("float_angle");
  velocity_out_ = DeclareOutputPort("velocity");
  torquer_current_out_ = DeclareOutputPort("torquer_current");
  DeclareContinuousState(3);
}

void PigaLoop::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const double* x = c.xc();
  out.scalar(gimbal_angle_out_) = x[2];
  out.scalar(gimbal_rate_out_) = x[1];
  out.scalar(float_angle_out_) = x[0];
  out.scalar(velocity_out_) = x[2] / p_.AnglePerVelocity();
  out.scalar(torquer_current_out_) = k_a_ * x[0] / p_.motor_constant;
}

void PigaLoop::CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const {
  const double* x = c.xc();
  const double w_ia = c.input(w_ib_c_in_)[0], f_ia = c.input(f_ib_c_in_)[0];
  xdot[0] = (p_.pendulosity * f_ia - p_.angular_momentum * (x[1] + w_ia)) / p_.float_damping;
  xdot[1] = (k_a_ * x[0] - d_g_ * x[1]) / p_.gimbal_inertia;
  xdot[2] = x[1];
}

std::shared_ptr<const sim::Diagram> BuildPiga(const PigaParameters& p, const std::string& name) {
  sim::DiagramBuilder b(name);
  b.Add(std::make_shared<PigaLoop>("loop", p));
  b.ExportInput("loop", "w_ib_c", "w_ib_c");
  b.ExportInput("loop", "f_ib_c", "f_ib_c");
  for (const char* port :
       {"gimbal_angle", "gimbal_rate", "float_angle", "velocity", "torquer_current"}) {
    b.ExportOutput("loop", port, port);
  }
  return b.Build();
}

}  // namespace gyrolab::instruments
