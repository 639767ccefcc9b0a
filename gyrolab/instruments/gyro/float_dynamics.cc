#include "gyrolab/instruments/gyro/float_dynamics.h"

#include <cmath>
#include <numbers>

#include "gyrolab/instruments/gyro/error_mechanisms.h"
#include "gyrolab/instruments/gyro/model_equation.h"

namespace gyrolab::instruments {

FloatDynamics::FloatDynamics(std::string name, const FloatedGyroParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  h_ = p_.AngularMomentum();
  inv_j_ = 1.0 / p_.float_inertia;
  // Stop contact: natural frequency 200 Hz on the float inertia, critically damped.
  const double w_stop = 2.0 * std::numbers::pi * 200.0;
  stop_stiffness_ = p_.float_inertia * w_stop * w_stop;
  stop_damping_ = 2.0 * p_.float_inertia * w_stop;
  w_ib_c_in_ = DeclareInputPort("w_ib_c", 3, /*feedthrough=*/false);
  f_ib_c_in_ = DeclareInputPort("f_ib_c", 3, false);
  torque_in_ = DeclareInputPort("torque", 1, false);
  random_drift_in_ = DeclareInputPort("random_drift", 1, false);
  DeclareTimeInvariantOutputs();
  theta_out_ = DeclareOutputPort("theta");
  // Pivot stiction: the anchor a of the elasto-plastic friction as a third state.
  DeclareContinuousState(p_.mechanisms.StictionActive() ? 3 : 2);
}

void FloatDynamics::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  out.scalar(theta_out_) = c.xc()[0];
}

void FloatDynamics::CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const {
  const double theta = c.xc()[0];
  const double theta_dot = c.xc()[1];
  const auto w = c.input(w_ib_c_in_);
  const auto f = c.input(f_ib_c_in_);
  // Gyroscopic input torque H(ω_ia + ω_d + ω_r).
  const double sensed = w[0] + SystematicDrift(p_, f[0], f[2]) + c.scalar_input(random_drift_in_);
  double torque = h_ * sensed + c.scalar_input(torque_in_) - p_.float_damping * theta_dot -
                  p_.float_spring * theta + FloatErrorTorque(p_.mechanisms, theta, theta_dot);
  if (p_.mechanisms.StictionActive()) {
    // ȧ = θ̇ while the pivot slides (|θ − a| at the pre-sliding angle, moving outward).
    const double anchor = c.xc()[2];
    torque += StictionTorque(p_.mechanisms, theta, anchor);
    const double d = theta - anchor, z = p_.mechanisms.stiction_presliding_angle;
    xdot[2] = (d >= z && theta_dot > 0) || (d <= -z && theta_dot < 0) ? theta_dot : 0.0;
  }
  // Spring stop contact beyond ±stop_angle.
  const double excess = std::fabs(theta) - p_.stop_angle;
  if (excess > 0.0) {
    torque -= std::copysign(stop_stiffness_ * excess, theta) + stop_damping_ * theta_dot;
  }
  xdot[0] = theta_dot;
  xdot[1] = torque * inv_j_;
}

}  // namespace gyrolab::instruments
