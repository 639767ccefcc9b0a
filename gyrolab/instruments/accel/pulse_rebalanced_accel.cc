#include "gyrolab/instruments/accel/pulse_rebalanced_accel.h"

#include <cmath>

#include "gyrolab/core/error.h"
#include "gyrolab/core/time.h"
#include "gyrolab/core/units.h"

namespace gyrolab::instruments {

void PulseRebalancedAccelParameters::Validate() const {
  if (!(clock_hz > 0 && clock_hz <= 1e6)) {
    throw ParameterError("pulse-rebalanced accelerometer clock_hz: must be > 0 and <= 1 MHz");
  }
  if (!(pulse_weight > 0)) {
    throw ParameterError("pulse-rebalanced accelerometer pulse_weight: must be > 0 m/s");
  }
  if (!(pulse_current > 0)) {
    throw ParameterError("pulse-rebalanced accelerometer pulse_current: must be > 0 A");
  }
  if (!(deadband >= 0 && deadband < pulse_weight)) {
    throw ParameterError(
        "pulse-rebalanced accelerometer deadband: must be >= 0 and below one pulse weight");
  }
  for (double k : {bias, scale_error, k2, k3}) {
    if (!std::isfinite(k)) {
      throw ParameterError("pulse-rebalanced accelerometer K0..K3: must be finite");
    }
  }
}

PulseRebalancedAccelParameters TypicalPulseRebalancedAccel() {
  namespace u = gyrolab::units;
  PulseRebalancedAccelParameters p;
  p.bias = (50 * u::ug).si();
  p.scale_error = (100 * u::ppm).value();
  p.k2 = 20e-6 / u::g0.si();                // 20 µg/g² = 20e-6 g / g² → s²/m
  p.k3 = 5e-6 / (u::g0.si() * u::g0.si());  // 5 µg/g³
  return p;
}

PulseRebalanceLoop::PulseRebalanceLoop(std::string name,
                                       const PulseRebalancedAccelParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  pulse_rate_ = p_.pulse_weight * p_.clock_hz;
  w_ib_c_in_ = DeclareInputPort("w_ib_c", 3, /*feedthrough=*/false);
  f_ib_c_in_ = DeclareInputPort("f_ib_c", 3, false);
  DeclareTimeInvariantOutputs();
  pulse_count_out_ = DeclareOutputPort("pulse_count");
  velocity_out_ = DeclareOutputPort("velocity");
  fine_velocity_out_ = DeclareOutputPort("fine_velocity");
  stored_velocity_out_ = DeclareOutputPort("stored_velocity");
  torquer_current_out_ = DeclareOutputPort("torquer_current");
  sensed_velocity_out_ = DeclareOutputPort("sensed_velocity");
  ia_velocity_out_ = DeclareOutputPort("ia_velocity");
  DeclareContinuousState(3);
  const double period_ns = 1e9 / p_.clock_hz;
  if (std::fabs(period_ns - std::round(period_ns)) > 1e-6) {
    throw ParameterError("pulse-rebalanced accelerometer clock_hz: the period " +
                         std::to_string(period_ns) + " ns must be a whole number of ns");
  }
  DeclareDiscreteState(2, static_cast<TimeNs>(std::llround(period_ns)));
}

double PulseRebalanceLoop::Polarity(const PulseRebalancedAccelParameters& p,
                                    double stored_velocity) {
  if (p.gating == PulseGating::kBinary) return stored_velocity > 0 ? 1.0 : -1.0;
  if (stored_velocity > p.deadband) return 1.0;
  if (stored_velocity < -p.deadband) return -1.0;
  return 0.0;
}

void PulseRebalanceLoop::CalcOutputs(const sim::BlockContext& c,
                                     const sim::BlockOutputs& out) const {
  const double x = c.xc()[0];
  const double n = c.xd()[1];
  out.scalar(pulse_count_out_) = n;
  out.scalar(velocity_out_) = n * p_.pulse_weight;
  out.scalar(fine_velocity_out_) = n * p_.pulse_weight + x;
  out.scalar(stored_velocity_out_) = x;
  out.scalar(torquer_current_out_) = c.xd()[0] * p_.pulse_current;
  out.scalar(sensed_velocity_out_) = c.xc()[1];
  out.scalar(ia_velocity_out_) = c.xc()[2];
}

void PulseRebalanceLoop::CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const {
  const auto f = c.input(f_ib_c_in_);
  const double f_ia = f[0];
  const double a_s = p_.Sensed(f_ia, f[1], f[2]);
  xdot[0] = a_s - c.xd()[0] * pulse_rate_;
  xdot[1] = a_s;
  xdot[2] = f_ia;
}

void PulseRebalanceLoop::DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                                        RandomStream*) const {
  // The pulse of the period just ended is complete: count it, then gate the next one.
  xd_next[1] = c.xd()[1] + c.xd()[0];
  xd_next[0] = Polarity(p_, c.xc()[0]);
}

std::shared_ptr<const sim::Diagram> BuildPulseRebalancedAccel(
    const PulseRebalancedAccelParameters& p, const std::string& name) {
  sim::DiagramBuilder b(name);
  b.Add(std::make_shared<PulseRebalanceLoop>("loop", p));
  b.ExportInput("loop", "w_ib_c", "w_ib_c");
  b.ExportInput("loop", "f_ib_c", "f_ib_c");
  for (const char* port : {"pulse_count", "velocity", "fine_velocity", "stored_velocity",
                           "torquer_current", "sensed_velocity", "ia_velocity"}) {
    b.ExportOutput("loop", port, port);
  }
  return b.Build();
}

}  // namespace gyrolab::instruments
