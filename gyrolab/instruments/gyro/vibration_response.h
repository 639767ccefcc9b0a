#pragma once
// Time simulations of the two vibration-driven drift mechanisms of pp. 33-35, integrated by
// RK4 rather than taken from their formulas, so that the tests can hold the simulation
// against eq 73-74 and eq 77 (docs/gyro/error-mechanisms.md):
//
// 1. Anisoelastic rotor (fig 44): the rotor, of mass m, displaced δ = (δ_i, δ_s) on its
//    bearings in the IA-SA plane by the load of the case's specific force f(t):
//      m δ̈_k = −m f_k − K_k δ_k − c_k δ̇_k        k = i (radial, IA), s (axial, SA)
//    The bearing reaction on the float has the OA moment (δ × (Kδ + Cδ̇))_OA
//      M(t) = δ_s (K_i δ_i + c_i δ̇_i) − δ_i (K_s δ_s + c_s δ̇_s)
//    (the load's moment δ × (−m f) less the rate of the rotor's translational momentum moment).
//
// 2. Coning float (eq 76): the float at angle θ about OA in a case turning at ω_c(t) senses
//    ω_ia cos θ − ω_sa sin θ:
//      J (θ̈ + ω̇_oa) + B θ̇ + (K + K_e) θ = H (ω_ia cos θ − ω_sa sin θ) + M_err(θ, θ̇)
//    with the capture loop as its DC electrical spring K_e = A K_p K_T (compensation network
//    left out; rung 3 in captured_gyro has it) and indicated rate ω_ind = K_e θ / H (the
//    torquer current times K). M_err: FloatErrorTorque (friction, taut wire, flex leads, pickoff).
#include <complex>
#include <functional>

#include <Eigen/Core>

#include "gyrolab/instruments/gyro/error_mechanisms.h"
#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"

namespace gyrolab::instruments {

using CaseVector = std::function<Eigen::Vector3d(double t)>;  // case axes IA, OA, SA, SI

struct PeriodicRun {
  double frequency_hz = 0.0;   // the excitation frequency: averages over whole periods
  int settle_periods = 50;     // transients die out
  int average_periods = 50;    // mean and harmonic fit over these periods
  int steps_per_period = 200;  // RK4 step = period / steps_per_period
  void Validate() const;
};

// Mean OA torque (N·m) of the anisoelastic rotor under specific force f_ib_c(t), started at
// rest at its static deflection under f_ib_c(0).
double SimulateAnisoelasticTorque(const AnisoelasticSuspension& s, const CaseVector& f_ib_c,
                                  const PeriodicRun& run);

struct ConingResponse {
  double mean_indicated_rate = 0.0;  // ⟨K_e θ⟩/H over whole periods, rad/s
  double theta_peak = 0.0;           // first harmonic of θ: Θ cos(Ωt + α)
  double theta_phase = 0.0;          // α, rad
  double cross_rate_peak = 0.0;      // first harmonic of ω_sa: W cos(Ωt + β)
  double cross_rate_phase = 0.0;     // β, rad
};

// Runs the coning float under case rate w_ib_c(t) and its derivative, from θ = θ̇ = 0.
ConingResponse SimulateConingFloat(const FloatedGyroParameters& p, const GyroErrorMechanisms& m,
                                   const CaseVector& w_ib_c, const CaseVector& w_ib_c_dot,
                                   const PeriodicRun& run);

// The linear closed form of the same float, for the check of the simulation: with
// ω_ia = Re(W_x e^{jΩt}), ω_sa = Re(W_y e^{jΩt}), ω_oa = 0 and no error torques,
//   θ̂ = H W_x / (K + K_e − JΩ² + jΩB),   ⟨ω_ind⟩ = −⟨θ ω_sa⟩ = −½ Re(θ̂ W_y*)   (eq 77)
double ConingRectifiedRate(const FloatedGyroParameters& p, std::complex<double> w_x,
                           std::complex<double> w_y, double omega);

}  // namespace gyrolab::instruments
