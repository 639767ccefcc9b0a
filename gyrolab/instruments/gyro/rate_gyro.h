#pragma once
// The spring-restrained rate gyro and the rate switch as simulation diagrams (handbook
// pp. 5-7; parameters and equations in rate_gyro_parameters.h, derivations in
// docs/reference/models/rate-gyro.md).
//
//   RateGyroGimbal  J θ̈ + B θ̇ + K θ = H ω_ia + M_u − M_f − M_stop            (eq 25)
//     inputs w_ib_c (3), f_ib_c (3), case axes; outputs theta (rad), theta_dot (rad/s).
//     Coulomb friction by Karnopp's stick band: while |θ̇| < v_stick and the applied torque
//     is below M_f, friction cancels it and θ̇ decays to 0 with τ = 1 ms (no creep).
//     Stops: a stiff critically damped contact beyond ±θ_stop (≥ 200 Hz, ≥ 5 ω_n).
//   RatePickoff     V = V_0 + K_p θ (1 + ε (θ/θ_ε)²) + n,  n white (pickoff_noise_density).
//   RateSwitchContact  contact state c ∈ {0, 1} sampled every sample_period_s:
//     c⁺ = 1 when |θ| ≥ θ_close, c⁺ = 0 when |θ| ≤ θ_open, else c⁺ = c (hysteresis).
//
// BuildRateGyro outputs: pickoff_voltage (V), float_angle (rad, truth), float_rate (rad/s).
// BuildRateSwitch outputs: contact (0/1), contact_current (A), float_angle (rad, truth).
// Both take w_ib_c and f_ib_c, so they mount on any fixture (lab::Mount).
#include <memory>

#include "gyrolab/instruments/gyro/rate_gyro_parameters.h"
#include "gyrolab/sim/block.h"
#include "gyrolab/sim/diagram.h"

namespace gyrolab::instruments {

class RateGyroGimbal final : public sim::Block {
 public:
  RateGyroGimbal(std::string name, const RateGyroParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void CalcDerivatives(const sim::BlockContext& c, std::span<double> xdot) const override;

  static constexpr double kStickVelocity = 1e-5;  // v_stick, rad/s
  static constexpr double kStickTime = 1e-3;      // τ of the stick band, s

 private:
  RateGyroParameters p_;
  double h_, inv_j_, stop_stiffness_, stop_damping_;
  sim::InputPort w_ib_c_in_, f_ib_c_in_;
  sim::OutputPort theta_out_, theta_dot_out_;
};

class RatePickoff final : public sim::Block {
 public:
  RatePickoff(std::string name, const RateGyroParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  // The noise-free pickoff law, V(θ).
  static double Voltage(const RateGyroParameters& p, double theta);

 private:
  RateGyroParameters p_;
  sim::InputPort theta_in_, noise_in_;
  sim::OutputPort voltage_out_;
};

class RateSwitchContact final : public sim::Block {
 public:
  RateSwitchContact(std::string name, const RateSwitchParameters& parameters);
  void CalcOutputs(const sim::BlockContext& c, const sim::BlockOutputs& out) const override;
  void DiscreteUpdate(const sim::BlockContext& c, std::span<double> xd_next,
                      RandomStream* random) const override;

 private:
  double close_angle_, open_angle_, load_current_;
  sim::InputPort theta_in_;
  sim::OutputPort contact_out_, contact_current_out_;
};

std::shared_ptr<const sim::Diagram> BuildRateGyro(const RateGyroParameters& p,
                                                  const std::string& name = "gyro");
std::shared_ptr<const sim::Diagram> BuildRateSwitch(const RateSwitchParameters& p,
                                                    const std::string& name = "switch");

}  // namespace gyrolab::instruments
