#include "gyrolab/instruments/gyro/rate_gyro.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/blocks/noise/noise_blocks.h"
#include "gyrolab/core/time.h"

namespace gyrolab::instruments {

RateGyroGimbal::RateGyroGimbal(std::string name, const RateGyroParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  h_ = p_.AngularMomentum();
  inv_j_ = 1.0 / p_.gimbal_inertia;
  const double w_stop = std::max(2.0 * std::numbers::pi * 200.0, 5.0 * p_.NaturalFrequency());
  stop_stiffness_ = p_.gimbal_inertia * w_stop * w_stop;
  stop_damping_ = 2.0 * p_.gimbal_inertia * w_stop;
  w_ib_c_in_ = DeclareInputPort("w_ib_c", 3, /*feedthrough=*/false);
  f_ib_c_in_ = DeclareInputPort("f_ib_c", 3, false);
  DeclareTimeInvariantOutputs();
  theta_out_ = DeclareOutputPort("theta");
  theta_dot_out_ = DeclareOutputPort("theta_dot");
  DeclareContinuousState(2);
}

void RateGyroGimbal::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  out.scalar(theta_out_) = c.xc()[0];
  out.scalar(theta_dot_out_) = c.xc()[1];
}

void RateGyroGimbal::CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const {
  const double theta = c.xc()[0];
  const double theta_dot = c.xc()[1];
  const auto w = c.input(w_ib_c_in_);
  const auto f = c.input(f_ib_c_in_);
  // Gyroscopic torque H ω_ia plus mass unbalance H (U_s a_i + U_i a_s), U_s = −mu_sa.
  const double sensed = w[0] + p_.mass_unbalance_ia * f[2] - p_.mass_unbalance_sa * f[0];
  double torque = h_ * sensed - p_.damping * theta_dot - p_.spring * theta;
  const double excess = std::fabs(theta) - p_.stop_angle;
  if (excess > 0.0) {
    torque -= std::copysign(stop_stiffness_ * excess, theta) + stop_damping_ * theta_dot;
  }
  xdot[0] = theta_dot;
  const double mf = p_.friction_torque;
  if (mf > 0.0) {
    if (std::fabs(theta_dot) < kStickVelocity) {
      if (std::fabs(torque) <= mf) {  // stuck: friction balances the applied torque
        xdot[1] = -theta_dot / kStickTime;
        return;
      }
      torque -= std::copysign(mf, torque);  // breaking away
    } else {
      torque -= std::copysign(mf, theta_dot);  // sliding
    }
  }
  xdot[1] = torque * inv_j_;
}

RatePickoff::RatePickoff(std::string name, const RateGyroParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  theta_in_ = DeclareInputPort("theta", 1, /*feedthrough=*/true);
  noise_in_ = DeclareInputPort("noise", 1, true);
  DeclareTimeInvariantOutputs();
  voltage_out_ = DeclareOutputPort("voltage");
}

double RatePickoff::Voltage(const RateGyroParameters& p, double theta) {
  const double relative =
      p.pickoff_nonlinearity == 0.0 ? 0.0 : theta / p.pickoff_nonlinearity_angle;
  return p.pickoff_null_offset +
         p.pickoff_gradient * theta * (1.0 + p.pickoff_nonlinearity * relative * relative);
}

void RatePickoff::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  out.scalar(voltage_out_) = Voltage(p_, c.scalar_input(theta_in_)) + c.scalar_input(noise_in_);
}

RateSwitchContact::RateSwitchContact(std::string name, const RateSwitchParameters& parameters)
    : Block(std::move(name)),
      close_angle_(parameters.CloseAngle()),
      open_angle_(parameters.OpenAngle()),
      load_current_(parameters.load_current_A) {
  parameters.Validate();
  theta_in_ = DeclareInputPort("theta", 1, /*feedthrough=*/false);
  DeclareTimeInvariantOutputs();
  contact_out_ = DeclareOutputPort("contact");
  contact_current_out_ = DeclareOutputPort("contact_current");
  DeclareDiscreteState(1, SecondsToNs(parameters.sample_period_s));
}

void RateSwitchContact::CalcOutputs(const sim::BlockContext& c,
                                    const sim::BlockOutputs& out) const {
  out.scalar(contact_out_) = c.xd()[0];
  out.scalar(contact_current_out_) = c.xd()[0] * load_current_;
}

void RateSwitchContact::DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                                       RandomStream*) const {
  const double angle = std::fabs(c.scalar_input(theta_in_));
  const bool closed = c.xd()[0] > 0.5;
  xd_next[0] = (closed ? angle > open_angle_ : angle >= close_angle_) ? 1.0 : 0.0;
}

namespace {

void AddGimbal(sim::DiagramBuilder& b, const RateGyroParameters& p) {
  b.Add(std::make_shared<RateGyroGimbal>("gimbal", p));
  b.ExportInput("gimbal", "w_ib_c", "w_ib_c");
  b.ExportInput("gimbal", "f_ib_c", "f_ib_c");
  b.ExportOutput("gimbal", "theta", "float_angle");
}

}  // namespace

std::shared_ptr<const sim::Diagram> BuildRateGyro(const RateGyroParameters& p,
                                                  const std::string& name) {
  p.Validate();
  sim::DiagramBuilder b(name);
  AddGimbal(b, p);
  b.Add(std::make_shared<RatePickoff>("pickoff", p));
  if (p.pickoff_noise_density > 0) {
    b.Add(std::make_shared<blocks::WhiteNoise>("pickoff_noise", p.pickoff_noise_density,
                                               SecondsToNs(p.noise_period_s)));
  } else {
    b.Add(std::make_shared<blocks::Constant>("pickoff_noise", Eigen::VectorXd::Zero(1)));
  }
  b.Connect("gimbal", "theta", "pickoff", "theta");
  b.Connect("pickoff_noise", "y", "pickoff", "noise");
  b.ExportOutput("pickoff", "voltage", "pickoff_voltage");
  b.ExportOutput("gimbal", "theta_dot", "float_rate");
  return b.Build();
}

std::shared_ptr<const sim::Diagram> BuildRateSwitch(const RateSwitchParameters& p,
                                                    const std::string& name) {
  p.Validate();
  sim::DiagramBuilder b(name);
  AddGimbal(b, p.gimbal);
  b.Add(std::make_shared<RateSwitchContact>("contact", p));
  b.Connect("gimbal", "theta", "contact", "theta");
  b.ExportOutput("contact", "contact", "contact");
  b.ExportOutput("contact", "contact_current", "contact_current");
  return b.Build();
}

}  // namespace gyrolab::instruments
