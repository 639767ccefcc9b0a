#include "gyrolab/instruments/accel/spring_mass_accel.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "gyrolab/blocks/basic.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"

namespace gyrolab::instruments {
namespace {

void Positive(double v, const std::string& field, const char* unit, bool allow_zero) {
  std::ostringstream s;
  s << field << " = " << v << ' ' << unit;
  Require(std::isfinite(v) && (v > 0.0 || (allow_zero && v == 0.0)), s.str(),
          allow_zero ? "must be finite and >= 0" : "must be finite and > 0");
}

}  // namespace

double SpringMassAccelParameters::NaturalFrequency() const { return std::sqrt(spring / mass); }

double SpringMassAccelParameters::DampingRatio() const {
  return damping / (2.0 * std::sqrt(spring * mass));
}

double SpringMassAccelParameters::DcSensitivity() const {
  return transducer_gradient * mass / spring;
}

TransferFunction SpringMassAccelParameters::Transfer() const {
  return TransferFunction{.num = Polynomial{transducer_gradient},
                          .den = Polynomial{1.0, damping / mass, spring / mass}};
}

void SpringMassAccelParameters::Validate() const {
  const std::string a = "spring-mass accelerometer '" + name + "'";
  Positive(mass, a + ".mass M", "kg", false);
  Positive(damping, a + ".damping D", "N·s/m", true);
  Positive(spring, a + ".spring K", "N/m", false);
  Positive(transducer_gradient, a + ".transducer_gradient Q", "V/m", false);
  Positive(threshold, a + ".threshold", "m/s²", true);
  Positive(travel_limit, a + ".travel_limit", "m", true);
}

SpringMassAccelParameters VerticalReferenceSpringMass() {
  namespace u = gyrolab::units;
  SpringMassAccelParameters p;
  p.name = "vertical-reference spring-mass";
  p.mass = (20.0 * u::gram).si();
  const double wn = 2.0 * std::numbers::pi * 9.0;
  p.spring = p.mass * wn * wn;
  p.damping = 2.0 * 5.0 * std::sqrt(p.spring * p.mass);  // 5 times critical
  p.transducer_gradient = 1.0 / (1.0 * u::mm).si();      // 1 V/mm
  p.threshold = (5e-4 * u::g0).si();
  p.travel_limit = (5.0 * u::mm).si();
  return p;
}

SpringMassDynamics::SpringMassDynamics(std::string name,
                                       const SpringMassAccelParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  stop_stiffness_ = 100.0 * p_.spring;  // ω_s = 10 ω_n
  stop_damping_ = 2.0 * std::sqrt(stop_stiffness_ * p_.mass);
  w_ib_c_in_ = DeclareInputPort("w_ib_c", 3, /*feedthrough=*/false);
  f_ib_c_in_ = DeclareInputPort("f_ib_c", 3, false);
  DeclareTimeInvariantOutputs();
  x_out_ = DeclareOutputPort("x");
  DeclareContinuousState(2);
}

void SpringMassDynamics::CalcOutputs(const sim::BlockContext& c,
                                     const sim::BlockOutputs& out) const {
  out.scalar(x_out_) = c.xc()[0];
}

void SpringMassDynamics::CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const {
  const double x = c.xc()[0];
  const double v = c.xc()[1];
  double force = p_.mass * c.input(f_ib_c_in_)[0] - p_.damping * v - p_.spring * x;
  if (p_.travel_limit > 0.0) {
    const double excess = std::fabs(x) - p_.travel_limit;
    if (excess > 0.0) force -= std::copysign(stop_stiffness_ * excess, x) + stop_damping_ * v;
  }
  xdot[0] = v;
  xdot[1] = force / p_.mass;
}

std::shared_ptr<const sim::Diagram> BuildSpringMassAccel(const SpringMassAccelParameters& p,
                                                         const std::string& name) {
  p.Validate();
  sim::DiagramBuilder b(name);
  b.Add(std::make_shared<SpringMassDynamics>("mass", p));
  b.Add(std::make_shared<blocks::Gain>("transducer", p.transducer_gradient));
  b.Connect("mass", "x", "transducer", "u");
  std::string output = "transducer";
  if (p.threshold > 0.0) {
    const double wn = p.NaturalFrequency();
    b.Add(std::make_shared<blocks::Quantizer>(
        "resolution", p.transducer_gradient * 2.0 * p.threshold / (wn * wn)));
    b.Connect("transducer", "y", "resolution", "u");
    output = "resolution";
  }
  b.ExportInput("mass", "w_ib_c", "w_ib_c");
  b.ExportInput("mass", "f_ib_c", "f_ib_c");
  b.ExportOutput(output, "y", "output_voltage");
  b.ExportOutput("mass", "x", "displacement");
  return b.Build();
}

}  // namespace gyrolab::instruments
