#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/units.h"

namespace gyrolab::instruments {
namespace {

std::string Value(double v, const char* unit) {
  std::ostringstream s;
  s << v << ' ' << unit;
  return s.str();
}

void RequireFinite(double v, const std::string& field, const char* unit, bool positive,
                   bool allow_zero) {
  const bool ok = std::isfinite(v) && (!positive || v > 0.0 || (allow_zero && v == 0.0));
  Require(ok, field + " = " + Value(v, unit),
          positive ? (allow_zero ? "must be finite and >= 0" : "must be finite and > 0")
                   : "must be finite");
}

}  // namespace

double SpinMotor::SpeedRpm() const {
  return 2.0 * phases / poles * excitation_hz * units::min.si();
}

double SpinMotor::SpinRate() const { return SpeedRpm() * kTwoPi / units::min.si(); }

double SpinMotor::AngularMomentum() const { return wheel_inertia_kg_m2 * SpinRate(); }

void SpinMotor::Validate(const std::string& where) const {
  Require(phases >= 1, where + ".phases = " + std::to_string(phases), "must be >= 1");
  Require(poles >= 2 && poles % 2 == 0, where + ".poles = " + std::to_string(poles),
          "must be an even number >= 2");
  RequireFinite(excitation_hz, where + ".excitation_frequency", "Hz", true, false);
  RequireFinite(wheel_inertia_kg_m2, where + ".wheel_inertia", "kg·m²", true, false);
}

double FloatedGyroParameters::ElectricalSpring() const {
  return amplifier_gain * pickoff_gradient * torquer_scale_factor;
}

void FloatedGyroParameters::Validate() const {
  const std::string g = "gyro '" + name + "'";
  motor.Validate(g + ".motor");
  RequireFinite(float_inertia, g + ".float_inertia J", "kg·m²", true, false);
  RequireFinite(float_damping, g + ".float_damping B", "N·m·s/rad", true, false);
  RequireFinite(float_spring, g + ".float_spring K", "N·m/rad", true, true);
  RequireFinite(stop_angle, g + ".stop_angle", "rad", true, false);
  Require(stop_angle < std::numbers::pi / 2, g + ".stop_angle = " + Value(stop_angle, "rad"),
          "must be < 90°");
  RequireFinite(fixed_drift, g + ".fixed_drift", "rad/s", false, true);
  RequireFinite(mass_unbalance_ia, g + ".mass_unbalance_ia", "rad/s per m/s²", false, true);
  RequireFinite(mass_unbalance_sa, g + ".mass_unbalance_sa", "rad/s per m/s²", false, true);
  RequireFinite(anisoelastic, g + ".anisoelastic", "rad/s per (m/s²)²", false, true);
  RequireFinite(angle_random_walk, g + ".angle_random_walk", "rad/√s", true, true);
  RequireFinite(markov_sigma, g + ".markov_sigma", "rad/s", true, true);
  RequireFinite(markov_correlation_time, g + ".markov_correlation_time", "s", true, false);
  RequireFinite(noise_period_s, g + ".noise_period", "s", true, false);
  RequireFinite(turn_on_bias_sigma, g + ".turn_on_bias_sigma", "rad/s", true, true);
  RequireFinite(pickoff_gradient, g + ".pickoff_gradient K_p", "V/rad", true, false);
  RequireFinite(pickoff_null_offset, g + ".pickoff_null_offset", "V", false, true);
  RequireFinite(amplifier_gain, g + ".amplifier_gain A", "A/V", true, false);
  RequireFinite(compensation_lead_s, g + ".compensation_lead", "s", true, true);
  RequireFinite(compensation_lag_s, g + ".compensation_lag", "s", true, true);
  Require(compensation_lag_s > 0 || compensation_lead_s == 0,
          g + ".compensation_lead = " + Value(compensation_lead_s, "s"),
          "needs compensation_lag > 0 (a pure lead is not realisable)");
  RequireFinite(torquer_scale_factor, g + ".torquer_scale_factor K_T", "N·m/A", true, false);
  RequireFinite(torquer_cubic_nonlinearity, g + ".torquer_cubic_nonlinearity", "1/A²", false, true);
  RequireFinite(current_limit, g + ".current_limit", "A", true, true);
  mechanisms.Validate();
}

FloatedGyroParameters NavigationGradeFloatedGyro() {
  // The handbook's figures in its units, lowered to SI once here through core/units.h.
  namespace u = gyrolab::units;
  FloatedGyroParameters p;
  p.name = "navigation-grade floated RIG";
  p.motor = {.phases = 3, .poles = 6, .excitation_hz = 400.0, .wheel_inertia_kg_m2 = 0.0};
  // H = 1.0e6 g·cm²/s (handbook p. 12) at 24,000 rpm (2513.3 rad/s): I = H/Ω.
  const double h = (1.0e6 * u::g_cm2_per_s).si();
  p.motor.wheel_inertia_kg_m2 = h / p.motor.SpinRate();
  p.float_inertia = (200.0 * u::g_cm2).si();
  p.float_damping = p.float_inertia / (2.5 * u::ms).si();  // characteristic time J/B = 2.5 ms
  p.float_spring = 0.0;
  p.stop_angle = (2.0 * u::deg).si();
  p.fixed_drift = (0.01 * u::deg_per_h).si();
  p.mass_unbalance_ia = (0.015 * u::deg_per_h_per_g).si();
  p.mass_unbalance_sa = (0.020 * u::deg_per_h_per_g).si();
  p.anisoelastic = (0.002 * u::deg_per_h_per_g2).si();
  // ARW 0.0005 °/√h and a Gauss-Markov drift of 0.003 °/h with T_c = 5 s: one-minute means
  // scatter by ≈ 0.0014 °/h, inside the handbook's short-term random drift of 0.002-0.006 °/h
  // σ for a one-hour run (fig 17).
  p.angle_random_walk = (0.0005 * u::deg_per_sqrt_h).si();
  p.markov_sigma = (0.003 * u::deg_per_h).si();
  p.markov_correlation_time = 5.0;
  p.noise_period_s = (1.0 * u::ms).si();
  p.pickoff_gradient = (20.0 * u::V_per_rad).si();  // 20 mV/mrad microsyn
  // K = K_T/H = 0.6 °/h/mA → K_T = 0.6 °/h/mA · H (≈ 2.9 dyne·cm/mA).
  p.torquer_scale_factor = (0.6 * u::deg_per_h_per_mA).si() * h;
  // Electrical spring for ω_n = 2π·50 Hz: A·K_p·K_T = J ω_n².
  const double wn = 2.0 * std::numbers::pi * 50.0;
  p.amplifier_gain = p.float_inertia * wn * wn / (p.pickoff_gradient * p.torquer_scale_factor);
  p.compensation_lead_s = (2.0 * u::ms).si();
  p.compensation_lag_s = (0.5 * u::ms).si();
  p.current_limit = (400.0 * u::mA).si();  // ≈ 240 °/h capture range
  return p;
}

FloatedGyroParameters WideAngleFloatedGyro() {
  // Strap-down ("gimbal-less platform") use needs ±10° of float freedom (handbook p. 11).
  FloatedGyroParameters p = NavigationGradeFloatedGyro();
  p.name = "wide-angle floated RIG";
  p.stop_angle = (10.0 * gyrolab::units::deg).si();
  return p;
}

}  // namespace gyrolab::instruments
