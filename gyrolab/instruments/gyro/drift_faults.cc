#include "gyrolab/instruments/gyro/drift_faults.h"

#include <cmath>
#include <numbers>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/random.h"
#include "gyrolab/core/units.h"

namespace gyrolab::instruments {
namespace {

// Discrete state layout.
enum State : std::size_t {
  kFrictionLeft,   // s left in the current erratic stretch (≤ 0: none)
  kFrictionValue,  // erratic drift held now, rad/s
  kFrictionHold,   // s until the next redraw
  kBubbleStart,    // time the current bubble cycle started, s (NaN: none)
  kPreviousAngle,  // angle of f in the IA–SA plane at the last update, rad (NaN: none yet)
  kPartSide,       // +1 / −1: the end the loose part sits at
  kSize
};

double WrapPi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

bool DriftFaults::any() const {
  return (friction.rate_per_hour > 0 && friction.amplitude > 0) || gas_bubble.amplitude != 0 ||
         mass_shift.drift_step != 0 ||
         (flotation.temperature_offset_K != 0 && flotation.drift_per_kelvin != 0);
}

void DriftFaults::Validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  Require(friction.rate_per_hour >= 0 && finite(friction.rate_per_hour),
          "faults.friction.rate_per_hour", "must be >= 0");
  Require(friction.duration_s > 0 && friction.hold_s > 0 && friction.amplitude >= 0,
          "faults.friction", "duration and hold must be > 0 s, amplitude >= 0");
  Require(gas_bubble.period_s > 0 && finite(gas_bubble.amplitude) &&
              finite(gas_bubble.trigger_angle_rad),
          "faults.gas_bubble", "period must be > 0 s, amplitude and angle finite");
  Require(finite(mass_shift.drift_step) && mass_shift.threshold > 0 && mass_shift.threshold < 1,
          "faults.mass_shift", "drift step finite, threshold in (0, 1) of g");
  Require(flotation.slew_period_s > 0 && flotation.decay_s > 0 &&
              finite(flotation.temperature_offset_K) && finite(flotation.drift_per_kelvin),
          "faults.flotation", "slew period and decay must be > 0 s, the rest finite");
  Require(update_period_s > 0 && update_period_s <= 1.0, "faults.update_period_s",
          "must be in (0, 1] s");
}

DriftFaultsBlock::DriftFaultsBlock(std::string name, const DriftFaults& faults)
    : Block(std::move(name)), f_(faults) {
  f_.Validate();
  f_ib_c_in_ = DeclareInputPort("f_ib_c", 3, /*feedthrough=*/false);
  fault_drift_out_ = DeclareOutputPort("fault_drift");
  DeclareDiscreteState(kSize, SecondsToNs(f_.update_period_s));
  UseRandomStream();
}

void DriftFaultsBlock::SetInitialState(std::span<double>, std::span<double> xd) const {
  xd[kFrictionLeft] = 0.0;
  xd[kFrictionValue] = 0.0;
  xd[kFrictionHold] = 0.0;
  xd[kBubbleStart] = std::nan("");
  xd[kPreviousAngle] = std::nan("");
  xd[kPartSide] = 1.0;
}

void DriftFaultsBlock::CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const {
  const double* x = c.xd();
  const double t = c.time_s();
  double drift = x[kFrictionLeft] > 0 ? x[kFrictionValue] : 0.0;
  if (!std::isnan(x[kBubbleStart])) {
    const double age = t - x[kBubbleStart];
    if (age >= 0 && age < f_.gas_bubble.period_s) {
      drift +=
          f_.gas_bubble.amplitude * std::sin(2 * std::numbers::pi * age / f_.gas_bubble.period_s);
    }
  }
  drift += 0.5 * f_.mass_shift.drift_step * x[kPartSide];
  const FlotationFault& fl = f_.flotation;
  if (fl.temperature_offset_K != 0 && fl.drift_per_kelvin != 0) {
    // Slews at k·P, alternating sign; excursion decays from each.
    const double k = std::floor(t / fl.slew_period_s);
    const double since = t - k * fl.slew_period_s;
    const double sign = std::fmod(k, 2.0) == 0.0 ? 1.0 : -1.0;
    drift += sign * fl.drift_per_kelvin * fl.temperature_offset_K * std::exp(-since / fl.decay_s);
  }
  out.scalar(fault_drift_out_) = drift;
}

void DriftFaultsBlock::DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                                      RandomStream* random) const {
  const double* x = c.xd();
  const double dt = f_.update_period_s;
  const double t = NsToSeconds(c.time_ns());
  const std::span<const double> f = c.input(f_ib_c_in_);
  // Friction: start a stretch with probability rate·dt; redraw every hold_s inside it.
  const FrictionFault& fr = f_.friction;
  const double u = random->Uniform();
  const double z = random->Gaussian();
  double left = x[kFrictionLeft] - dt, value = x[kFrictionValue], hold = x[kFrictionHold] - dt;
  if (left <= 0 && fr.rate_per_hour > 0 && u < fr.rate_per_hour * dt / units::hour.si()) {
    left = fr.duration_s;
    hold = 0.0;
  }
  if (left > 0 && hold <= 0) {
    value = fr.amplitude * z;
    hold = fr.hold_s;
  }
  xd_next[kFrictionLeft] = left;
  xd_next[kFrictionValue] = value;
  xd_next[kFrictionHold] = hold;
  // Gas bubble: the angle of f in the IA–SA plane passing the trigger angle upwards.
  const double angle = std::atan2(f[2], f[0]);
  double bubble = x[kBubbleStart];
  if (f_.gas_bubble.amplitude != 0 && !std::isnan(x[kPreviousAngle])) {
    const double before = WrapPi(x[kPreviousAngle] - f_.gas_bubble.trigger_angle_rad);
    const double after = WrapPi(angle - f_.gas_bubble.trigger_angle_rad);
    const bool busy = !std::isnan(bubble) && t - bubble < f_.gas_bubble.period_s;
    // Passing the angle in either sense (the bubble rises whichever way the case turns).
    const bool crossed =
        (before < 0) != (after < 0) && std::fabs(after - before) < std::numbers::pi;
    if (crossed && !busy) bubble = t;
  }
  xd_next[kBubbleStart] = bubble;
  xd_next[kPreviousAngle] = angle;
  // Mass shift: the part slides when f along SA passes ±threshold·|f|.
  const double magnitude = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  double side = x[kPartSide];
  if (magnitude > 0) {
    if (f[2] > f_.mass_shift.threshold * magnitude) side = 1.0;
    if (f[2] < -f_.mass_shift.threshold * magnitude) side = -1.0;
  }
  xd_next[kPartSide] = side;
}

}  // namespace gyrolab::instruments
