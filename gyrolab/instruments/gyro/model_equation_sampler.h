#pragma once
// Rung 1 with random drift: capture currents of long records straight from the model equation,
// without integrating the loop (for drift runs of hours at 100 Hz and more).
//
//   i_k = (H/K_T) · (ω_ia,k + ω_d(a_i,k, a_s,k) + w_k + m_k)
//   w_k  angle random walk: the mean of white rate noise N over the sample interval Δt,
//        σ = N/√Δt (so a mean over τ of the record has σ = N/√τ, IEEE Std 952 C.1)
//   m_k  first-order Gauss-Markov drift, exact discretisation at Δt:
//        m_k = φ m_{k−1} + σ√(1−φ²) v_k, φ = e^{−Δt/T_c}, started stationary
// The torquer is taken as linear (k3 = 0; CaptureCurrent handles k3 for single values).
// Sample values, not interval means, of m: exact when Δt ≪ T_c. Samples continue across calls.
// A sampler is one turn-on of the gyro: when turn_on_bias_sigma > 0 it draws a constant bias
// b ~ N(0, σ) once (stream "<path>/turn_on_bias") and adds it to every sample; a cold restart
// is a new sampler with another path or seed.
#include <cstdint>
#include <span>
#include <string>

#include "gyrolab/core/random.h"
#include "gyrolab/instruments/gyro/floated_gyro_parameters.h"

namespace gyrolab::instruments {

class ModelEquationSampler {
 public:
  ModelEquationSampler(const FloatedGyroParameters& parameters, double sample_period_s,
                       std::uint64_t seed, const std::string& path = "gyro");

  // Appends one capture current per input sample; all spans of equal length.
  void Sample(std::span<const double> w_ia, std::span<const double> a_i,
              std::span<const double> a_s, std::span<double> current);

  // The random drift (rad/s) added to the last sample drawn: truth for tests.
  double last_random_drift() const { return last_random_drift_; }
  // The turn-on bias of this run (rad/s, included in every sample; not in last_random_drift).
  double turn_on_bias() const { return turn_on_bias_; }

 private:
  FloatedGyroParameters p_;
  double gain_, white_sigma_, phi_, drive_sigma_, markov_ = 0.0;
  bool started_ = false;
  double last_random_drift_ = 0.0;
  double turn_on_bias_ = 0.0;
  RandomStream white_, markov_stream_;
};

}  // namespace gyrolab::instruments
