#pragma once
// Vibration a shaker applies to the case of the unit under test, in case axes, SI:
//
//   sine     a(t) = A sin(2π f t) · d̂                  A m/s², d̂ unit direction in case axes
//   random   a(t) = Σ_k √(2 S(f_k) Δf) sin(2π f_k t + φ_k) · d̂
//            S(f) the acceleration PSD table (g²/Hz, log-log interpolated between points,
//            zero outside), f_k = f_min + (k + ½)Δf, φ_k uniform from the seed (stream
//            "<name>/random_phase"): deterministic, and its mean square over the common
//            period 2/Δf is exactly Σ S(f_k)Δf ≈ ∫S df
//   angular  ω(t) = Ω_f φ_j cos(Ω_f t + ψ_j) about case axis j (φ_j rad, ψ_j rad), the
//            angular vibration of a coning test; ω̇(t) its derivative
// The sum of all configured parts is applied. Inclined mounting is the direction d̂ (a sine
// at θ from SA toward IA: d̂ = (sin θ, 0, cos θ)).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gyrolab::lab {

struct PsdPoint {
  double frequency_hz = 0.0;
  double g2_per_hz = 0.0;
};

struct VibrationProfileParameters {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // d̂ in case axes (normalised)
  double sine_amplitude = 0.0;                           // A, m/s²
  double sine_frequency_hz = 0.0;
  std::vector<PsdPoint> psd;  // random part; empty: none
  double random_resolution_hz = 5.0;
  std::uint64_t seed = 1;
  Eigen::Vector3d angular_amplitude = Eigen::Vector3d::Zero();  // φ_j, rad
  Eigen::Vector3d angular_phase = Eigen::Vector3d::Zero();      // ψ_j, rad
  double angular_frequency_hz = 0.0;
  void Validate() const;  // ParameterError naming the field
};

class VibrationProfile {
 public:
  explicit VibrationProfile(const VibrationProfileParameters& parameters,
                            const std::string& name = "shaker");

  Eigen::Vector3d Acceleration(double t) const;  // linear vibration, m/s², case axes
  Eigen::Vector3d AngularRate(double t) const;   // rad/s, case axes
  Eigen::Vector3d AngularAcceleration(double t) const;

  // The random part's components: frequency (Hz) and peak amplitude (m/s²).
  const std::vector<double>& random_frequencies() const { return f_; }
  const std::vector<double>& random_amplitudes() const { return amp_; }
  double RandomRms() const;                                            // √(Σ A_k²/2), m/s²
  static double PsdAt(const std::vector<PsdPoint>& psd, double f_hz);  // g²/Hz
  const VibrationProfileParameters& parameters() const { return p_; }

 private:
  VibrationProfileParameters p_;
  std::vector<double> f_, amp_, phase_;
};

}  // namespace gyrolab::lab
