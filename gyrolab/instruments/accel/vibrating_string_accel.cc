#include "gyrolab/instruments/accel/vibrating_string_accel.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gyrolab/core/error.h"

namespace gyrolab::instruments {

void VibratingStringAccelParameters::Validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0 && std::isfinite(v))) {
      throw ParameterError(std::string("vibrating-string accelerometer ") + name + ": must be > 0");
    }
  };
  positive(proof_mass, "proof_mass");
  positive(mass_per_length, "mass_per_length");
  positive(length, "length");
  positive(rest_frequency_hz, "rest_frequency_hz");
  if (!(servo_bandwidth_hz >= 0 && servo_bandwidth_hz < rest_frequency_hz)) {
    throw ParameterError(
        "vibrating-string accelerometer servo_bandwidth_hz: must be >= 0 and below f0");
  }
}

double VibratingStringAccelParameters::RestTension() const {
  return 4.0 * mass_per_length * length * length * rest_frequency_hz * rest_frequency_hz;
}

double VibratingStringAccelParameters::VelocityPerCycle() const {
  return 4.0 * mass_per_length * length * length * SumFrequency() / proof_mass;
}

void VibratingStringAccelParameters::Frequencies(double a, double bias_tension, double& f1,
                                                 double& f2) const {
  const double k = 4.0 * mass_per_length * length * length;
  // A slack string (T ≤ 0) does not vibrate: frequency 0.
  f1 = std::sqrt(std::max(0.0, bias_tension + 0.5 * proof_mass * a) / k);
  f2 = std::sqrt(std::max(0.0, bias_tension - 0.5 * proof_mass * a) / k);
}

double VibratingStringAccelParameters::Eq94Difference(double a, double sum_hz) const {
  return proof_mass * a / (sum_hz * 4.0 * mass_per_length * length * length);
}

VibratingStrings::VibratingStrings(std::string name,
                                   const VibratingStringAccelParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  // d(f₁ + f₂)/dT_b = f₁/(2T₁) + f₂/(2T₂) ≈ f₀/T₀ at small a: loop gain G·f₀/T₀ = ω_s.
  gain_ = 2.0 * std::numbers::pi * p_.servo_bandwidth_hz * p_.RestTension() / p_.rest_frequency_hz;
  w_ib_c_in_ = DeclareInputPort("w_ib_c", 3, /*feedthrough=*/false);
  f_ib_c_in_ = DeclareInputPort("f_ib_c", 3, true);
  DeclareTimeInvariantOutputs();
  f1_out_ = DeclareOutputPort("f1");
  f2_out_ = DeclareOutputPort("f2");
  frequency_difference_out_ = DeclareOutputPort("frequency_difference");
  cycle_difference_out_ = DeclareOutputPort("cycle_difference");
  velocity_out_ = DeclareOutputPort("velocity");
  bias_tension_out_ = DeclareOutputPort("bias_tension");
  DeclareContinuousState(3);
}

void VibratingStrings::SetInitialState(std::span<double> xc, std::span<double>) const {
  xc[0] = p_.RestTension();
  xc[1] = xc[2] = 0.0;
}

void VibratingStrings::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  double f1 = 0, f2 = 0;
  p_.Frequencies(c.input(f_ib_c_in_)[0], c.xc()[0], f1, f2);
  out.scalar(f1_out_) = f1;
  out.scalar(f2_out_) = f2;
  out.scalar(frequency_difference_out_) = f1 - f2;
  out.scalar(cycle_difference_out_) = std::floor(c.xc()[1]) - std::floor(c.xc()[2]);
  out.scalar(velocity_out_) = (c.xc()[1] - c.xc()[2]) * p_.VelocityPerCycle();
  out.scalar(bias_tension_out_) = c.xc()[0];
}

void VibratingStrings::CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const {
  double f1 = 0, f2 = 0;
  p_.Frequencies(c.input(f_ib_c_in_)[0], c.xc()[0], f1, f2);
  xdot[0] = gain_ * (p_.SumFrequency() - f1 - f2);
  xdot[1] = f1;
  xdot[2] = f2;
}

std::shared_ptr<const sim::Diagram> BuildVibratingStringAccel(
    const VibratingStringAccelParameters& p, const std::string& name) {
  sim::DiagramBuilder b(name);
  b.Add(std::make_shared<VibratingStrings>("strings", p));
  b.ExportInput("strings", "w_ib_c", "w_ib_c");
  b.ExportInput("strings", "f_ib_c", "f_ib_c");
  for (const char* port :
       {"f1", "f2", "frequency_difference", "cycle_difference", "velocity", "bias_tension"}) {
    b.ExportOutput("strings", port, port);
  }
  return b.Build();
}

}  // namespace gyrolab::instruments
