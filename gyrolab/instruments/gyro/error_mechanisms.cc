#include "gyrolab/instruments/gyro/error_mechanisms.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "gyrolab/core/contracts.h"

namespace gyrolab::instruments {
namespace {

void RequireNonNegative(double v, const char* field) {
  Require(std::isfinite(v) && v >= 0.0, std::string("error mechanism ") + field,
          "must be finite and >= 0");
}

double Damping(const AnisoelasticSuspension& s, double k) {
  return 2.0 * s.damping_ratio * std::sqrt(k * s.rotor_mass);
}

}  // namespace

void AnisoelasticSuspension::Validate() const {
  RequireNonNegative(rotor_mass, "anisoelastic.rotor_mass");
  RequireNonNegative(damping_ratio, "anisoelastic.damping_ratio");
  if (rotor_mass == 0.0) return;
  Require(std::isfinite(axial_stiffness) && axial_stiffness > 0,
          "error mechanism anisoelastic.axial_stiffness", "must be finite and > 0");
  Require(std::isfinite(radial_stiffness) && radial_stiffness > 0,
          "error mechanism anisoelastic.radial_stiffness", "must be finite and > 0");
}

void GyroErrorMechanisms::Validate() const {
  RequireNonNegative(friction_torque, "friction_torque");
  Require(std::isfinite(friction_rate_scale) && friction_rate_scale > 0,
          "error mechanism friction_rate_scale", "must be finite and > 0");
  RequireNonNegative(stiction_torque, "stiction_torque");
  Require(std::isfinite(stiction_presliding_angle) && stiction_presliding_angle > 0,
          "error mechanism stiction_presliding_angle", "must be finite and > 0");
  Require(std::isfinite(taut_wire_bias), "error mechanism taut_wire_bias", "must be finite");
  RequireNonNegative(flex_lead_spring, "flex_lead_spring");
  RequireNonNegative(pickoff_reaction_spring, "pickoff_reaction_spring");
  Require(std::isfinite(pickoff_null_offset), "error mechanism pickoff_null_offset",
          "must be finite");
  anisoelastic.Validate();
}

double FloatErrorTorque(const GyroErrorMechanisms& m, double theta, double theta_dot) {
  double torque = m.taut_wire_bias - m.flex_lead_spring * theta -
                  m.pickoff_reaction_spring * (theta - m.pickoff_null_offset);
  if (m.friction_torque > 0.0) {
    torque -= m.friction_torque * std::tanh(theta_dot / m.friction_rate_scale);
  }
  return torque;
}

double StictionTorque(const GyroErrorMechanisms& m, double theta, double anchor) {
  if (!m.StictionActive()) return 0.0;
  return -m.stiction_torque * std::clamp((theta - anchor) / m.stiction_presliding_angle, -1.0, 1.0);
}

double StictionAnchor(const GyroErrorMechanisms& m, double theta, double anchor) {
  const double z = m.stiction_presliding_angle;
  return std::clamp(anchor, theta - z, theta + z);
}

double StictionIndicatedRate(double previous, double sensed, double half_width) {
  return std::clamp(previous, sensed - half_width, sensed + half_width);
}

double StaticErrorTorque(const GyroErrorMechanisms& m, const Eigen::Vector3d& f_ib_c) {
  double torque = FloatErrorTorque(m, 0.0, 0.0);
  if (m.anisoelastic.Active())
    torque += StaticAnisoelasticTorque(m.anisoelastic, f_ib_c[0], f_ib_c[2]);
  return torque;
}

double StaticAnisoelasticTorque(const AnisoelasticSuspension& s, double f_i, double f_s) {
  if (!s.Active()) return 0.0;
  // Rotor displacement δ = −m f/K per axis; the load −m f acts at δ: M_OA = δ_s F_i − δ_i F_s.
  return s.rotor_mass * s.rotor_mass * f_i * f_s *
         (1.0 / s.axial_stiffness - 1.0 / s.radial_stiffness);
}

double Eq73Torque(const AnisoelasticSuspension& s, double a, double theta) {
  const double m = s.rotor_mass;
  return m * m * a * a * std::sin(2.0 * theta) / 2.0 *
         (1.0 / s.axial_stiffness - 1.0 / s.radial_stiffness);
}

double AnisoelasticCoefficient(const AnisoelasticSuspension& s, double angular_momentum) {
  return StaticAnisoelasticTorque(s, 1.0, 1.0) / angular_momentum;
}

double VibratoryAnisoelasticTorque(const AnisoelasticSuspension& s, double amplitude, double omega,
                                   double theta) {
  if (!s.Active()) return 0.0;
  using C = std::complex<double>;
  const double m = s.rotor_mass, ki = s.radial_stiffness, ks = s.axial_stiffness;
  const double ci = Damping(s, ki), cs = Damping(s, ks);
  const double a_i = amplitude * std::sin(theta), a_s = amplitude * std::cos(theta);
  const C d_i = -m * a_i / C(ki - m * omega * omega, omega * ci);
  const C d_s = -m * a_s / C(ks - m * omega * omega, omega * cs);
  const C p = d_i * std::conj(d_s);
  return 0.5 * ((ki - ks) * p.real() - omega * (ci + cs) * p.imag());
}

double MassUnbalanceDriftEq66(double omega_h, double tilt_from_vertical, double g_load) {
  return omega_h * std::sin(tilt_from_vertical) * g_load;
}

double Eq77RectifiedRate(double theta_peak, double cross_rate_peak, double phase_difference) {
  return 0.5 * theta_peak * cross_rate_peak * std::cos(phase_difference);
}

}  // namespace gyrolab::instruments
