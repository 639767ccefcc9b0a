#include "gyrolab/instruments/accel/captured_pendulous_accel.h"

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/blocks/state_space.h"
#include "gyrolab/core/error.h"
#include "gyrolab/instruments/accel/accel_bias_noise.h"
#include "gyrolab/instruments/accel/model_equation_accel.h"

namespace gyrolab::instruments {

PendulumDynamics::PendulumDynamics(std::string name, const PendulousAccelParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  inv_j_ = 1.0 / p_.pendulum_inertia;
  // Stop contact ten times stiffer in frequency than the loop, critically damped.
  stop_stiffness_ = 100.0 * (p_.ElectricalStiffness() + p_.hinge_spring);
  stop_damping_ = 2.0 * std::sqrt(stop_stiffness_ * p_.pendulum_inertia);
  anisoelastic_ = p_.pendulous_mass * p_.pendulous_mass * p_.compliance_anisotropy;
  w_ib_c_in_ = DeclareInputPort("w_ib_c", 3, /*feedthrough=*/false);
  f_ib_c_in_ = DeclareInputPort("f_ib_c", 3, false);
  coil_torque_in_ = DeclareInputPort("coil_torque", 1, false);
  bias_noise_in_ = DeclareInputPort("bias_noise", 1, false);
  DeclareTimeInvariantOutputs();
  theta_out_ = DeclareOutputPort("theta");
  DeclareContinuousState(2);
}

void PendulumDynamics::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  out.scalar(theta_out_) = c.xc()[0];
}

void PendulumDynamics::CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const {
  const double theta = c.xc()[0];
  const double theta_dot = c.xc()[1];
  const auto f = c.input(f_ib_c_in_);
  const double e = SensedAcceleration(p_, Eigen::Vector3d(f[0], f[1], f[2]), theta,
                                      c.scalar_input(bias_noise_in_));
  double torque = p_.Pendulosity() * e - c.scalar_input(coil_torque_in_) - p_.damping * theta_dot -
                  p_.hinge_spring * theta;
  // Anisoelastic torque m² (C1 − C2) f_IA f_PA (accel_parameters.h).
  torque += anisoelastic_ * f[0] * f[1];
  const double excess = std::fabs(theta) - p_.stop_angle;
  if (excess > 0.0) {
    torque -= std::copysign(stop_stiffness_ * excess, theta) + stop_damping_ * theta_dot;
  }
  xdot[0] = theta_dot;
  xdot[1] = torque * inv_j_;
}

AccelPickoff::AccelPickoff(std::string name, const PendulousAccelParameters& parameters)
    : Block(std::move(name)),
      gradient_(parameters.pickoff_gradient),
      offset_(parameters.pickoff_null_offset),
      band_(parameters.pickoff_gradient * parameters.ThresholdAngle()) {
  theta_in_ = DeclareInputPort("theta", 1);
  DeclareTimeInvariantOutputs();
  voltage_out_ = DeclareOutputPort("voltage");
}

void AccelPickoff::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const double v = gradient_ * c.scalar_input(theta_in_) + offset_;
  out.scalar(voltage_out_) = v > band_ ? v - band_ : (v < -band_ ? v + band_ : 0.0);
}

ForceCoil::ForceCoil(std::string name, const PendulousAccelParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  current_in_ = DeclareInputPort("current", 1);
  DeclareTimeInvariantOutputs();
  torque_out_ = DeclareOutputPort("torque");
}

void ForceCoil::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  out.scalar(torque_out_) = CoilTorque(p_, c.scalar_input(current_in_));
}

TransferFunction LagLeadNetwork(const PendulousAccelParameters& p) {
  return TransferFunction{.num = Polynomial{p.lead_time_1, 1.0} * Polynomial{p.lead_time_2, 1.0},
                          .den = Polynomial{p.lag_time_1, 1.0} * Polynomial{p.lag_time_2, 1.0}};
}

TransferFunction CapturedLoopTransferFunction(const PendulousAccelParameters& p) {
  p.Validate();
  const TransferFunction g = LagLeadNetwork(p);
  const double qa = p.pickoff_gradient * p.amplifier_gain;
  const Polynomial pendulum{p.pendulum_inertia, p.damping, p.hinge_spring};
  // I/a = m l Q A N / ((J s² + D s + K_h) D_G + Q A K_T' N).
  return TransferFunction{.num = (p.Pendulosity() * qa) * g.num,
                          .den = pendulum * g.den + (qa * p.EffectiveTorquerScaleFactor()) * g.num};
}

std::shared_ptr<const sim::Diagram> BuildCapturedPendulousAccel(
    const PendulousAccelParameters& p, const std::string& name,
    const CapturedAccelOptions& options) {
  p.Validate();
  sim::DiagramBuilder b(name);
  b.Add(std::make_shared<PendulumDynamics>("pendulum", p));
  b.Add(std::make_shared<AccelPickoff>("pickoff", p));
  const TransferFunction g = LagLeadNetwork(p);
  if (g.den.degree() == 0 && g.num.degree() == 0) {
    b.Add(std::make_shared<blocks::Gain>("amplifier", p.amplifier_gain));
  } else {
    b.Add(blocks::MakeTransferFunction("amplifier", (p.amplifier_gain * g.num).coefficients(),
                                       g.den.coefficients()));
  }
  b.Add(std::make_shared<ForceCoil>("force_coil", p));
  b.Connect("pendulum", "theta", "pickoff", "theta");
  b.Connect("pickoff", "voltage", "amplifier", "u");
  std::string current = "amplifier";
  const double capacity = p.CurrentCapacity();
  if (std::isfinite(capacity)) {
    b.Add(std::make_shared<blocks::Saturation>("current_limit", -capacity, capacity));
    b.Connect("amplifier", "y", "current_limit", "u");
    current = "current_limit";
  }
  b.Connect(current, "y", "force_coil", "current");
  if (options.test_torque_input) {
    // The pendulum takes τ_coil − τ_test as its coil torque: τ_test adds to m l E.
    b.Add(std::make_shared<blocks::Gain>("test_coil", 1.0));
    b.Add(std::make_shared<blocks::Summer>("coil_and_test", std::vector<double>{1.0, -1.0}));
    b.Connect("force_coil", "torque", "coil_and_test", "in0");
    b.Connect("test_coil", "y", "coil_and_test", "in1");
    b.Connect("coil_and_test", "y", "pendulum", "coil_torque");
    b.ExportInput("test_coil", "u", "test_torque");
    b.ExportOutput("test_coil", "y", "restraint_torque");
  } else {
    b.Connect("force_coil", "torque", "pendulum", "coil_torque");
  }
  const std::string noise = AddAccelBiasNoise(b, p);
  b.Connect(noise, "y", "pendulum", "bias_noise");
  b.ExportInput("pendulum", "w_ib_c", "w_ib_c");
  b.ExportInput("pendulum", "f_ib_c", "f_ib_c");
  b.ExportOutput(current, "y", "torquer_current");
  b.ExportOutput("amplifier", "y", "current_command");
  b.ExportOutput("pendulum", "theta", "pendulum_angle");
  b.ExportOutput("pickoff", "voltage", "pickoff_voltage");
  b.ExportOutput(noise, "y", "bias_noise");
  return b.Build();
}

std::shared_ptr<const sim::Diagram> BuildPendulousAccel(const PendulousAccelParameters& p, int rung,
                                                        const std::string& name) {
  if (rung == 1) return BuildModelEquationAccel(p, name);
  if (rung == 3) return BuildCapturedPendulousAccel(p, name);
  throw ParameterError("accelerometer rung = " + std::to_string(rung) +
                       ": must be 1 (model equation) or 3 (captured pendulous loop)");
}

}  // namespace gyrolab::instruments
