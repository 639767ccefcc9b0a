#pragma once
// Parameters of a force-balance pendulous accelerometer (handbook pp. 51-63, fig 60-61,
// eq 88-89 and 101), all SI. docs/reference/models/accelerometer.md derives every relation below.
//
// Case axes (IA, PA, HA), right-handed: IA the input (sensitive) axis, PA the pendulous axis
// (hinge → centre of mass of the pendulum, at distance l), HA the hinge (output) axis. The
// pendulum turns about +HA by θ relative to the case. A specific force f (m/s², f_ib_c in
// case axes) pushes the mass with −m·f, i.e. the torque about +HA is m·l·f·s(θ), with the
// sensitive direction
//
//   s(θ) = (cos β cos(γ + θ), cos β sin(γ + θ), sin β)                    (IA, PA, HA)
//
// γ the axis error (c.g. off the pickoff null, toward −IA: couples PA), β the hinge axis
// error (hinge tilted toward IA: couples HA), θ the hang-off (pendulum deflection). Sign: +1 g
// is indicated when IA points up (f_ib_c = R_ncᵀ(0, 0, −g) in NED).
//
// Sensed acceleration (eq 101 on a_s = s(θ)·f, with a_j = f_PA, a_k = f_HA):
//   E = K0 + k_b ΔT + n(t) + (1 + ΔK1) a_s + K2 a_s² + K3 a_s³
//       + M0 a_j + M1 a_j a_s + N0 a_k + N1 a_k a_s
// Hinge torque balance (rung 3 dynamics; rung 1 is its static solution):
//   J θ̈ + D θ̇ + K_h θ = m l E − τ_coil + τ_stop
//   V = Q θ + V0 (pickoff, dead band ±V_th),  i = A·G(s)·V  (eq 88, G(0) = 1), |i| ≤ i_max
//   τ_coil = K_T' (1 − ε i) i,  K_T' = K_T / ((1 + c_s ΔT)(1 + r_a·age))
// ε is the demagnetizing coefficient: the coil current changes the magnet flux by −ε i, so
// +1 g and −1 g currents are unequal and the one-g bias B2 = (I90 + I270)/2S differs from the
// zero-g bias B1: B2 − B1 = ε S (1 g)² in acceleration, S = ScaleFactor() (bias discrepancy
// BD = B1 − B2 = −ε S g²). ΔT = temperature − reference_temperature.
#include <string>

namespace gyrolab::instruments {

struct PendulousAccelParameters {
  std::string name = "pendulous accelerometer";

  // Pendulum about HA (fig 60-61).
  double pendulous_mass = 0.0;    // m, kg
  double pendulum_length = 0.0;   // l, m (pendulosity m·l, eq 95)
  double pendulum_inertia = 0.0;  // J about HA, kg·m² (m l² for a point mass)
  double hinge_spring = 0.0;      // K_h, N·m/rad (flexure)
  double damping = 0.0;           // D, N·m·s/rad (fluid)
  double stop_angle = 0.0;        // |θ| limit of the mechanical stops, rad

  // Pickoff and capture amplifier A·G(s), G = (T1 s + 1)(T2 s + 1)/((T3 s + 1)(T4 s + 1)).
  double pickoff_gradient = 0.0;     // Q, V/rad (differential transformer)
  double pickoff_null_offset = 0.0;  // V0, V at θ = 0
  double amplifier_gain = 0.0;       // A, A/V at DC (transconductance)
  double lead_time_1 = 0.0;          // T1, s (0: no zero)
  double lead_time_2 = 0.0;          // T2, s
  double lag_time_1 = 0.0;           // T3, s (0: no pole)
  double lag_time_2 = 0.0;           // T4, s
  double saturation_voltage = 0.0;   // amplifier output limit across the coil, V (0: none)
  double current_limit = 0.0;        // amplifier current limit, A (0: none)

  // Permanent-magnet force coil.
  double torquer_scale_factor = 0.0;  // K_T, N·m/A about HA
  double coil_resistance = 0.0;       // Ω (with saturation_voltage: i_max = V_sat/R)
  double demagnetizing = 0.0;         // ε, 1/A: flux (1 − ε i)

  // Error coefficients of eq 101, on the sensed acceleration (SI).
  double bias = 0.0;                // K0, m/s² (residual spring force B of p. 56)
  double scale_factor_error = 0.0;  // ΔK1, dimensionless
  double k2 = 0.0;                  // K2, 1/(m/s²)
  double k3 = 0.0;                  // K3, 1/(m/s²)²
  double m0 = 0.0;                  // M0, PA cross-coupling (beyond γ), dimensionless
  double m1 = 0.0;                  // M1, 1/(m/s²)
  double n0 = 0.0;                  // N0, HA cross-coupling (beyond β), dimensionless
  double n1 = 0.0;                  // N1, 1/(m/s²)
  double axis_error = 0.0;          // γ, rad (p. 56)
  double hinge_axis_error = 0.0;    // β, rad (p. 59)
  // Threshold, m/s² (p. 61): a pickoff dead band ±Q θ_th with θ_th = m l · threshold / K_h,
  // inside which only the flexure restrains the pendulum and no current flows.
  double threshold = 0.0;
  // Compliance anisotropy C1 − C2, m/N (handbook p. 63, anisoelasticity): unequal compliances
  // of the sensing element along IA (C1) and PA (C2) give the torque about HA
  //   T_AE = m² (C1 − C2) f_IA f_PA
  // (m² a² (C1 − C2) sin Θ cos Θ for a at Θ from IA toward PA). 0 for the pendulous design
  // ("no compliance factor along the cross axis"); set it to model a compliant structure.
  // Rung 3 only (PendulumDynamics); at rung 1 the same static torque is the eq 101 term
  // M1 = m (C1 − C2)/l.
  double compliance_anisotropy = 0.0;

  // Temperature and ageing about the operating point.
  double reference_temperature = 344.0;               // K (the calibration temperature)
  double temperature = 344.0;                         // K (operating point)
  double bias_temperature_coefficient = 0.0;          // k_b, m/s² per K
  double scale_factor_temperature_coefficient = 0.0;  // c_s, per K (of the current per g)
  double magnet_ageing_rate = 0.0;  // r_a, per s: scale factor grows by r_a·age (p. 58)
  double age = 0.0;                 // s since calibration (operating point)

  // Bias noise, added to E: white noise of density N (m/s²/√Hz = velocity random walk m/s/√s)
  // and a first-order Gauss-Markov bias (σ m/s², correlation time τ s), sampled and held every
  // noise_period_s.
  double velocity_random_walk = 0.0;
  double markov_sigma = 0.0;
  double markov_correlation_time = 1.0;
  double noise_period_s = 1e-3;

  // Turn-on (run-to-run) errors: at each cold start K0 and ΔK1 take a new value, constant
  // until the next one (handbook pp. 57-58, day-to-day bias and zero stability from cold
  // starts): K0 + σ_b z_b, ΔK1 + σ_s z_s with z ~ N(0, 1) drawn once (ColdStart(),
  // accel_turn_on.h). The parameters of one start are the instrument as given.
  double turn_on_bias_sigma = 0.0;          // σ_b, m/s²
  double turn_on_scale_factor_sigma = 0.0;  // σ_s, dimensionless

  // --- Derived figures ----------------------------------------------------------------------
  double Pendulosity() const { return pendulous_mass * pendulum_length; }  // m l, kg·m
  // Electrical spring Q·A·K_T, N·m/rad, and its ratio to the flexure (≥ 2000 typical, p. 58).
  double ElectricalStiffness() const;
  double StiffnessRatio() const;
  // Nominal scale factor S = m l / (K_T + K_h/(Q A)), A per m/s² (K_e/(K_e + K_h) of m l/K_T:
  // the flexure carries part of the load). Excludes ΔK1, temperature and ageing.
  double ScaleFactor() const;
  double ScaleFactorMilliampPerG() const;  // S in mA/g
  // Hang-off per unit sensed acceleration, rad per m/s²: θ = m l a / (K_e + K_h).
  double HangOffPerAcceleration() const;
  // Captured-loop natural frequency √((K_e + K_h)/J), rad/s, and damping ratio D/(2Jω_n)
  // with G = 1.
  double LoopNaturalFrequency() const;
  double LoopDampingRatio() const;
  // Largest coil current, A: min(current_limit, saturation_voltage/coil_resistance), or +inf.
  double CurrentCapacity() const;
  // Capture range ≈ CurrentCapacity()/S, m/s² (+inf without limits).
  double CaptureRange() const;
  // Pendulum angle θ_th and pickoff voltage Q θ_th of the threshold dead band.
  double ThresholdAngle() const;
  // Effective K_T' at the operating point (temperature, age), N·m/A.
  double EffectiveTorquerScaleFactor() const;
  // Bias at the operating point, K0 + k_b ΔT, m/s².
  double OperatingBias() const;

  // Throws ParameterError naming the field, its value and the rule.
  void Validate() const;
};

// The handbook's table p. 55 as presets (docs/reference/models/accelerometer.md lists every
// figure).
//
// InertialAccel(): Kearfott force-balance pendulous inertial type: loop natural frequency
// 500 Hz ("above 300 cps"), damping 0.7 of critical (fluid), electrical-to-mechanical
// stiffness ratio 5000, S = 1.5 mA/g, range ±25 g (current limit 40 mA), threshold 3e-7 g
// (dynamic range 8e7), zero uncertainty ≈ 10 arcsec (bias 20 µg, axis error 6 arcsec),
// null stability ±2 arcsec continuous (Gauss-Markov σ 1 arcsec ≈ 4.8 µg, τ 300 s),
// cross-axis error 0.005 % per g (the hang-off, 5e-5 rad/g), hinge axis error 0.02 mrad,
// linearity < 5e-5 g to 1 g (K2 5 µg/g², K3 0.5 µg/g³, demagnetizing → bias discrepancy
// 20 µg), bias 5 µg/K and scale factor 5 ppm/K, magnet ageing 400 ppm/year, ±0.5° stops,
// turn-on bias σ 2.3 arcsec ≈ 11 µg: the day-to-day null stability ±5 arcsec (read as 2σ,
// like the continuous ±2 arcsec) less the 1-arcsec wander within a run, √(2.5² − 1²).
PendulousAccelParameters InertialAccel();

// VerticalReferenceAccel(): the vertical-reference grade of the same table on the pendulous
// model (so the same tests run on it; the spring-restrained instrument itself is
// SpringMassAccel, eq 87): natural frequency 9 cps, damping 5× critical, range ±1 g
// (1.5 mA capacity at S = 1 mA/g), threshold 5e-4 g (dynamic range 2000), linearity 0.05 %
// of full scale, zero uncertainty ≈ 100 arcsec (bias 200 µg, axis error 60 arcsec), null
// stability ±50 arcsec (σ 25 arcsec), cross-axis error 1 % (the hang-off of a 9 cps loop,
// 0.01 rad/g, sets J = m l g/(0.01 ω_n²)), stiffness ratio 2000.
PendulousAccelParameters VerticalReferenceAccel();

}  // namespace gyrolab::instruments
