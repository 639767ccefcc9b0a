#include "gyrolab/lab/vibration_profile.h"

#include <cmath>
#include <numbers>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/random.h"
#include "gyrolab/core/units.h"

namespace gyrolab::lab {
namespace {}  // namespace

void VibrationProfileParameters::Validate() const {
  Require(direction.allFinite() && direction.norm() > 0, "shaker direction",
          "must be a finite non-zero vector in case axes");
  Require(std::isfinite(sine_amplitude) && sine_amplitude >= 0, "shaker sine_amplitude",
          "must be >= 0");
  Require(sine_amplitude == 0 || (std::isfinite(sine_frequency_hz) && sine_frequency_hz > 0),
          "shaker sine_frequency", "must be > 0 Hz");
  for (std::size_t k = 0; k < psd.size(); ++k) {
    Require(psd[k].frequency_hz > 0 && std::isfinite(psd[k].frequency_hz) && psd[k].g2_per_hz > 0 &&
                std::isfinite(psd[k].g2_per_hz),
            "shaker psd point " + std::to_string(k + 1),
            "needs frequency > 0 Hz and level > 0 g²/Hz");
    Require(k == 0 || psd[k].frequency_hz > psd[k - 1].frequency_hz,
            "shaker psd point " + std::to_string(k + 1), "frequencies must increase");
  }
  Require(psd.empty() || psd.size() >= 2, "shaker psd", "needs at least two points");
  Require(std::isfinite(random_resolution_hz) && random_resolution_hz > 0,
          "shaker random_resolution", "must be > 0 Hz");
  Require(angular_amplitude.allFinite() && angular_phase.allFinite(), "shaker angular vibration",
          "must be finite");
  Require(angular_amplitude.isZero(0) ||
              (std::isfinite(angular_frequency_hz) && angular_frequency_hz > 0),
          "shaker angular_frequency", "must be > 0 Hz");
}

double VibrationProfile::PsdAt(const std::vector<PsdPoint>& psd, double f) {
  if (psd.size() < 2 || f < psd.front().frequency_hz || f > psd.back().frequency_hz) return 0.0;
  for (std::size_t k = 1; k < psd.size(); ++k) {
    if (f <= psd[k].frequency_hz) {
      // Straight line on log-log axes (the dB/octave slopes of a vibration specification).
      const double x = std::log(f / psd[k - 1].frequency_hz) /
                       std::log(psd[k].frequency_hz / psd[k - 1].frequency_hz);
      return psd[k - 1].g2_per_hz * std::pow(psd[k].g2_per_hz / psd[k - 1].g2_per_hz, x);
    }
  }
  return 0.0;
}

VibrationProfile::VibrationProfile(const VibrationProfileParameters& parameters,
                                   const std::string& name)
    : p_(parameters) {
  p_.Validate();
  p_.direction.normalize();
  if (!p_.psd.empty()) {
    const double g2 = units::g0.si() * units::g0.si();
    const double df = p_.random_resolution_hz;
    RandomStream phases(p_.seed, name + "/random_phase");
    for (double f = p_.psd.front().frequency_hz + df / 2; f < p_.psd.back().frequency_hz; f += df) {
      f_.push_back(f);
      amp_.push_back(std::sqrt(2.0 * PsdAt(p_.psd, f) * g2 * df));
      phase_.push_back(kTwoPi * phases.Uniform());
    }
  }
}

double VibrationProfile::RandomRms() const {
  double ms = 0;
  for (double a : amp_) ms += a * a / 2;
  return std::sqrt(ms);
}

Eigen::Vector3d VibrationProfile::Acceleration(double t) const {
  double a =
      p_.sine_amplitude > 0 ? p_.sine_amplitude * std::sin(kTwoPi * p_.sine_frequency_hz * t) : 0.0;
  for (std::size_t k = 0; k < f_.size(); ++k)
    a += amp_[k] * std::sin(kTwoPi * f_[k] * t + phase_[k]);
  return a * p_.direction;
}

Eigen::Vector3d VibrationProfile::AngularRate(double t) const {
  const double w = kTwoPi * p_.angular_frequency_hz;
  Eigen::Vector3d r;
  for (int j = 0; j < 3; ++j)
    r[j] = w * p_.angular_amplitude[j] * std::cos(w * t + p_.angular_phase[j]);
  return r;
}

Eigen::Vector3d VibrationProfile::AngularAcceleration(double t) const {
  const double w = kTwoPi * p_.angular_frequency_hz;
  Eigen::Vector3d r;
  for (int j = 0; j < 3; ++j)
    r[j] = -w * w * p_.angular_amplitude[j] * std::sin(w * t + p_.angular_phase[j]);
  return r;
}

}  // namespace gyrolab::lab
