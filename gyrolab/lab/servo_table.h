#pragma once
// ServoTable: the open-loop test fixture of the handbook (p. 13, p. 11): a servoed table whose
// axis carries the gyro's input axis, mounted on a rotary tilt table (the dividing head that
// sets the six positions). The gyro's pickoff drives the table motor through a servo
// compensator, so the table turns the case about IA until the float rests at null; its turn
// rate then measures the gyro's drift (plus the earth-rate component along IA).
//
//   table angle φ about +IA (state), servo integrator z = ∫V dt (state):
//     φ̇ = −G (V + z/T_i)                      PI rate servo, G rad/s per V; T_i = 0: P only
//     ż = V                                    V = pickoff voltage (fed back: FixtureFeedback)
//   case attitude  R_nc = Rz(site azimuth) · R_sc · Rx(φ − φ₀) · Exp([δ×])
//   outputs        w_ib_c = R_ncᵀ ω_ie_n + φ̇·x̂,  f_ib_c = R_ncᵀ (0, 0, −g)   (case axes)
//
// R_sc (input case_attitude, as lab::TestStand) is the tilt table's position: the case
// orientation at table angle φ₀, the angle the table had when that position was set (a new
// case_attitude is latched, with φ₀, at the next latch instant). With a PI servo the float
// comes to rest at V = 0, so −φ̇ = ω_ia,earth + ω_d exactly (type-2 loop).
//
// Encoder (the table angle readout, zeroed at each position):
//   table_angle = Q((φ − φ₀)(1 + ε) + a sin(φ − φ₀ + ψ)),  Q rounding to the resolution
// with scale error ε, a once-per-revolution cyclic error a at phase ψ. The table's own errors
// (δ, ε, a, resolution) are parameters and truth, not readouts.
// Inputs: case_attitude (9), pickoff_voltage (1). Outputs: w_ib_c (3), f_ib_c (3), R_nc (9),
// table_angle (rad, the encoder), table_rate (rad/s, the true φ̇ about +IA).
// Not modelled: table motor inertia and friction (an ideal rate servo), wobble, axis tilt
// other than δ.
#include <Eigen/Core>

#include "gyrolab/core/time.h"
#include "gyrolab/earth/site.h"
#include "gyrolab/sim/block.h"

namespace gyrolab::lab {

struct ServoTableParameters {
  earth::Site site;
  double rate_gain = 0.0;        // G, rad/s per V of pickoff signal (> 0)
  double integral_time_s = 0.0;  // T_i of the PI compensator, s (0: proportional only)
  Eigen::Vector3d mounting_misalignment = Eigen::Vector3d::Zero();  // δ, rad, case axes
  double encoder_resolution = 0.0;                                  // rad (0: exact)
  double encoder_scale_error = 0.0;                                 // ε, dimensionless
  double encoder_cyclic_error = 0.0;                                // a, rad
  double encoder_cyclic_phase = 0.0;                                // ψ, rad
  TimeNs latch_period_ns = 10'000'000;  // how often a new case_attitude is taken up
  // Throws ParameterError naming the field.
  void Validate() const;
};

// A PI servo for a gyro of gain H/B (rad of float per rad of input) and pickoff gradient K_p
// (V/rad): open-loop crossover at `bandwidth_hz`, T_i = 5/ω_c (phase margin ≈ 79°).
ServoTableParameters ServoForGyro(const earth::Site& site, double gyro_gain_h_over_b,
                                  double pickoff_gradient, double bandwidth_hz = 1.0);

class ServoTable final : public sim::Block {
 public:
  ServoTable(std::string name, const ServoTableParameters& parameters);
  void SetInitialState(std::span<double> xc, std::span<double> xd) const override;
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override;
  void DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                      RandomStream* random) const override;

  // Encoder reading for a table angle φ − φ₀ (rad), as above.
  double EncoderReading(double relative_angle) const;

 private:
  double TableRate(const sim::BlockContext& c) const;

  ServoTableParameters p_;
  Eigen::Matrix3d R_n_stand_;
  Eigen::Matrix3d misalignment_;
  Eigen::Vector3d w_ie_n_;
  Eigen::Vector3d f_n_;
  sim::InputPort case_attitude_in_, pickoff_voltage_in_;
  sim::OutputPort w_ib_c_out_, f_ib_c_out_, R_nc_out_, table_angle_out_, table_rate_out_;
};

}  // namespace gyrolab::lab
