#include "gyrolab/lab/integrating_meter.h"

namespace gyrolab::lab {

IntegratingMeter::IntegratingMeter(std::string name, TimeNs period_ns)
    : Block(std::move(name)), period_s_(NsToSeconds(period_ns)) {
  u_in_ = DeclareInputPort("u", 1, /*feedthrough=*/false);
  DeclareTimeInvariantOutputs();
  mean_out_ = DeclareOutputPort("mean");
  DeclareContinuousState(1);           // q = ∫u dt
  DeclareDiscreteState(3, period_ns);  // q at the last sample, the held mean, started flag
}

void IntegratingMeter::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  out.scalar(mean_out_) = c.xd()[1];
}

void IntegratingMeter::CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const {
  xdot[0] = c.scalar_input(u_in_);
}

void IntegratingMeter::DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                                      RandomStream*) const {
  const double q = c.xc()[0];
  // Before the first full interval there is no mean yet: report the instantaneous input.
  xd_next[1] = c.xd()[2] != 0.0 ? (q - c.xd()[0]) / period_s_ : c.scalar_input(u_in_);
  xd_next[0] = q;
  xd_next[2] = 1.0;
}

}  // namespace gyrolab::lab
