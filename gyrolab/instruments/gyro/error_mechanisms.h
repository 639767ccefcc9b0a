#pragma once
// Drift error mechanisms of a floated single-degree-of-freedom gyro (handbook pp. 32-35), all
// SI, as torques about the output axis OA (positive about +OA, equivalent to a rate +M/H
// about IA, eq 34). Kept apart from FloatedGyroParameters so that the rung 1-3 models are
// unchanged; every default is zero (no mechanism).
//
//   bearing friction     M_f = −M_c · tanh(θ̇/θ̇_ε)   (Coulomb pivot friction, smoothed over
//                        θ̇_ε so that the ODE stays Lipschitz; |M_f| ≤ M_c: < 10 dyne·cm, p. 32)
//   pivot stiction       elasto-plastic (Dupont) Coulomb friction M_s with a pre-sliding
//                        angle z: M_s = −M_s sat((θ − a)/z), the anchor a following θ
//                        whenever |θ − a| > z. A stuck float holds any net torque up to M_s:
//                        quasi-statically the indicated rate ω_ind = K(i + k3 i³) follows
//                        the sensed rate ω as a play operator of half-width w = M_s/H,
//                        ω_ind ← clamp(ω_ind, ω − w, ω + w)  (StictionIndicatedRate), the
//                        gyro's threshold/resolution mechanism (docs/gyro/rate-table-tests.md)
//   taut-wire bias       M_tw, a residual torsional bias of the suspension: a directional
//                        torque, the same sign whichever way the case turns, so CW and CCW
//                        drifts differ by 2 M_tw/H (p. 32)
//   flex-lead restraint  M_fl = −K_fl θ (residual spring of the dead-soft leads, < 0.1 dyne·cm
//                        over the float travel, p. 33)
//   pickoff reaction     M_po = −K_po (θ − θ_0): the microsyn's elastic reaction, whose zero
//                        lies θ_0 away from the signal null, a bias K_po θ_0 at null (< 1 dyne·cm)
//   mass unbalance       ω_T = ω_H sin Θ · n                                       (eq 66)
//                        Θ: tilt of OA from vertical in the plane of the rotor, n: g-load
//   anisoelasticity      a rotor of mass m on bearings with axial (along SA) stiffness K_s
//                        and radial (along IA) stiffness K_i, loaded by −m f:
//                        M = m² f_i f_s (1/K_s − 1/K_i)                    (eq 67-73, static)
//                        = m² a² (sin 2θ / 2)(1/K_x − 1/K_y), θ from SA to the load
//                        drift S a_i a_s with S = m² (1/K_s − 1/K_i)/H              (eq 75)
//   rectification        a float at angle θ senses ω_ia cos θ − ω_sa sin θ: under angular
//                        vibration ⟨−θ ω_sa⟩ = −½ Θ_peak Ω_sa,peak cos(Δphase)   (eq 76-77)
#include <Eigen/Core>

namespace gyrolab::instruments {

// Rotor on anisoelastic bearings (fig 44): the lumped rotor mass and the bearing stiffness
// along the spin axis (axial, K_x of eq 69) and along IA (radial, K_y of eq 70), with viscous
// bearing damping as a fraction of critical on each axis.
struct AnisoelasticSuspension {
  double rotor_mass = 0.0;        // m, kg
  double axial_stiffness = 0.0;   // K_s = K_x, N/m (along SA)
  double radial_stiffness = 0.0;  // K_i = K_y, N/m (along IA)
  double damping_ratio = 0.0;     // ζ on each axis, c = 2ζ√(K m)
  bool Active() const { return rotor_mass > 0.0; }
  void Validate() const;  // ParameterError naming the field
};

struct GyroErrorMechanisms {
  double friction_torque = 0.0;       // M_c, N·m (Coulomb pivot friction)
  double friction_rate_scale = 1e-4;  // θ̇_ε, rad/s
  double stiction_torque = 0.0;       // M_s, N·m (pivot breakaway = sliding friction)
  // Pre-sliding angle z, rad: the pivot's elastic stiffness M_s/z must be far stiffer than
  // the capture loop's electrical spring (leak A K_p K_T z/M_s of a step while stuck).
  // 1e-10 rad: 50 times the navigation-grade loop's spring for M_s = 0.06 dyne·cm, and a
  // pre-sliding mode (≈ 350 Hz) that the 100 µs RK4 step resolves.
  double stiction_presliding_angle = 1e-10;
  double taut_wire_bias = 0.0;           // M_tw, N·m
  double flex_lead_spring = 0.0;         // K_fl, N·m/rad
  double pickoff_reaction_spring = 0.0;  // K_po, N·m/rad
  double pickoff_null_offset = 0.0;      // θ_0 between zero-torque point and signal null, rad
  AnisoelasticSuspension anisoelastic;
  bool StictionActive() const { return stiction_torque > 0.0; }
  void Validate() const;
};

// The stiction torque −M_s sat((θ − a)/z) at float angle θ and anchor a (0 when inactive).
double StictionTorque(const GyroErrorMechanisms& m, double theta, double anchor);
// The anchor after the float reached θ: a moves to θ ∓ z when |θ − a| > z.
double StictionAnchor(const GyroErrorMechanisms& m, double theta, double anchor);
// Quasi-static stiction (the float at rest in a slow, settled loop): the indicated rate
// follows the sensed rate ω as a play operator of half-width w = M_s/H,
//   ω_ind = clamp(previous, ω − w, ω + w), rad/s.
double StictionIndicatedRate(double previous, double sensed, double half_width);

// The OA torque of friction, taut wire, flex leads and pickoff at float angle θ and rate θ̇.
double FloatErrorTorque(const GyroErrorMechanisms& m, double theta, double theta_dot);

// The static torque (θ = θ̇ = 0 and the rotor at rest on its bearings) under specific force
// f_ib_c (case axes IA, OA, SA): taut-wire bias + pickoff reaction at null + eq 73.
double StaticErrorTorque(const GyroErrorMechanisms& m, const Eigen::Vector3d& f_ib_c);

// Eq 73 in the case form: M = m² f_i f_s (1/K_s − 1/K_i), N·m.
double StaticAnisoelasticTorque(const AnisoelasticSuspension& s, double f_i, double f_s);
// Eq 73 in the handbook's form: load of magnitude a at angle θ from the spin axis.
double Eq73Torque(const AnisoelasticSuspension& s, double a, double theta);
// The anisoelastic coefficient S = m²(1/K_s − 1/K_i)/H, rad/s per (m/s²)² (eq 75, static).
double AnisoelasticCoefficient(const AnisoelasticSuspension& s, double angular_momentum);

// Mean torque under a sinusoidal load f = A cos ωt along the direction at θ from SA in the
// IA-SA plane, from the steady-state bearing response (eq 74 with damping; the derivation is
// in docs/gyro/error-mechanisms.md): with D_k = −m A_k /(K_k − mω² + jωc_k) and P = D_i D_s*,
//   ⟨M⟩ = ½ [(K_i − K_s) Re P − ω (c_i + c_s) Im P]
// which tends to ½ × eq 73 (the mean of cos²) as ω → 0 and vanishes for K_i = K_s, ζ = 0.
double VibratoryAnisoelasticTorque(const AnisoelasticSuspension& s, double amplitude, double omega,
                                   double theta);

// Eq 66: mass-unbalance drift ω_H sin Θ scaled by the g-load n.
double MassUnbalanceDriftEq66(double omega_h, double tilt_from_vertical, double g_load);

// Eq 77: mean rectified rate ½ Θ_peak Ω_y,peak cos(Δ) for a float angle Θ_peak cos(Ωt + α)
// and a cross-axis rate Ω_y,peak cos(Ωt + β), Δ = α − β. The gyro indicates −that value.
double Eq77RectifiedRate(double theta_peak, double cross_rate_peak, double phase_difference);

}  // namespace gyrolab::instruments
