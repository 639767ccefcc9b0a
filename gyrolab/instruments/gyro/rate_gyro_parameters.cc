#include "gyrolab/instruments/gyro/rate_gyro_parameters.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"

namespace gyrolab::instruments {
namespace {

namespace u = gyrolab::units;

void RequireValue(double v, const std::string& field, const char* unit, bool positive,
                  bool allow_zero) {
  const bool ok = std::isfinite(v) && (!positive || v > 0.0 || (allow_zero && v == 0.0));
  std::ostringstream s;
  s << field << " = " << v << ' ' << unit;
  Require(ok, s.str(),
          positive ? (allow_zero ? "must be finite and >= 0" : "must be finite and > 0")
                   : "must be finite");
}

}  // namespace

double RateGyroParameters::NaturalFrequency() const { return std::sqrt(spring / gimbal_inertia); }

double RateGyroParameters::DampingRatio() const {
  return damping / (2.0 * std::sqrt(gimbal_inertia * spring));
}

void RateGyroParameters::Validate() const {
  const std::string g = "rate gyro '" + name + "'";
  motor.Validate(g + ".motor");
  RequireValue(gimbal_inertia, g + ".gimbal_inertia J", "kg·m²", true, false);
  RequireValue(damping, g + ".damping B", "N·m·s/rad", true, false);
  RequireValue(spring, g + ".spring K", "N·m/rad", true, false);
  RequireValue(stop_angle, g + ".stop_angle", "rad", true, false);
  Require(stop_angle < std::numbers::pi / 4, g + ".stop_angle", "must be < 45°");
  RequireValue(friction_torque, g + ".friction_torque", "N·m", true, true);
  RequireValue(mass_unbalance_ia, g + ".mass_unbalance_ia", "rad/s per m/s²", false, true);
  RequireValue(mass_unbalance_sa, g + ".mass_unbalance_sa", "rad/s per m/s²", false, true);
  RequireValue(pickoff_gradient, g + ".pickoff_gradient K_p", "V/rad", true, false);
  RequireValue(pickoff_null_offset, g + ".pickoff_null_offset", "V", false, true);
  RequireValue(pickoff_nonlinearity, g + ".pickoff_nonlinearity", "", false, true);
  Require(std::fabs(pickoff_nonlinearity) < 0.1, g + ".pickoff_nonlinearity",
          "must be within ±10 % (a pickoff, not a curve)");
  RequireValue(pickoff_nonlinearity_angle, g + ".pickoff_nonlinearity_angle", "rad", true,
               pickoff_nonlinearity == 0.0);
  RequireValue(pickoff_noise_density, g + ".pickoff_noise_density", "V/√Hz", true, true);
  RequireValue(noise_period_s, g + ".noise_period", "s", true, false);
}

RateGyroParameters TypicalRateGyro() {
  RateGyroParameters p;
  p.name = "rate gyro (30 Hz, ζ = 0.5, ±60 °/s)";
  const double h = (1.0e5 * u::g_cm2_per_s).si();  // 0.01 kg·m²/s
  p.motor.wheel_inertia_kg_m2 = h / p.motor.SpinRate();
  p.stop_angle = (3.0 * u::deg).si();
  p.spring = h * (60.0 * u::deg_per_s).si() / p.stop_angle;  // stops at 60 °/s
  const double wn = 2.0 * std::numbers::pi * 30.0;
  p.gimbal_inertia = p.spring / (wn * wn);
  p.damping = 2.0 * 0.5 * std::sqrt(p.gimbal_inertia * p.spring);
  p.friction_torque = h * (0.01 * u::deg_per_s).si();
  p.mass_unbalance_ia = (0.5 * u::deg_per_s / u::g0).si();
  p.mass_unbalance_sa = (0.3 * u::deg_per_s / u::g0).si();
  p.pickoff_gradient = (4.5 * u::V_per_deg).si();
  p.pickoff_nonlinearity = 0.0025;
  p.pickoff_nonlinearity_angle = (3.0 * u::deg).si();
  p.pickoff_noise_density = 1e-4;  // 0.1 mV/√Hz
  return p;
}

void RateSwitchParameters::Validate() const {
  gimbal.Validate();
  const std::string g = "rate switch '" + gimbal.name + "'";
  RequireValue(close_rate, g + ".close_rate", "rad/s", true, false);
  RequireValue(open_rate, g + ".open_rate", "rad/s", true, false);
  Require(open_rate < close_rate, g + ".open_rate", "must be below close_rate (hysteresis)");
  Require(CloseAngle() < gimbal.stop_angle, g + ".close_rate",
          "closes beyond the stops: lower it or stiffen the spring (H ω_close / K < stop angle)");
  RequireValue(contact_rating_A, g + ".contact_rating", "A", true, false);
  RequireValue(contact_voltage_V, g + ".contact_voltage", "V", true, false);
  RequireValue(load_current_A, g + ".load_current", "A", true, true);
  Require(load_current_A <= contact_rating_A, g + ".load_current",
          "exceeds the contact rating: the contacts would weld or burn");
  RequireValue(sample_period_s, g + ".sample_period", "s", true, false);
}

RateSwitchParameters TypicalRateSwitch() {
  RateSwitchParameters s;
  RateGyroParameters& p = s.gimbal;
  p = TypicalRateGyro();
  p.name = "rate switch (12 °/min)";
  s.close_rate = (12.0 * u::deg_per_min).si();
  s.open_rate = (9.0 * u::deg_per_min).si();
  const double h = p.AngularMomentum();
  p.spring = h * s.close_rate / (1.0 * u::deg).si();  // closes at 1° of gimbal angle
  const double wn = 2.0 * std::numbers::pi * 5.0;
  p.gimbal_inertia = p.spring / (wn * wn);
  p.damping = 2.0 * 0.6 * std::sqrt(p.gimbal_inertia * p.spring);
  p.friction_torque = h * (0.5 * u::deg_per_min).si();
  p.mass_unbalance_ia = 0.0;
  p.mass_unbalance_sa = 0.0;
  return s;
}

}  // namespace gyrolab::instruments
