#pragma once
// Synthetic accelerometer data for the reduction tests: eq 101 currents at dividing-head tilt
// angles (tilt about HA: f = g (sin α, cos α, 0); about PA: f = g (sin α, 0, cos α), case axes
// IA, PA, HA), optionally with Gaussian current noise.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gyrolab/core/units.h"
#include "gyrolab/reduction/accel/linearity.h"
#include "gyrolab/reduction/accel/model_fit.h"

namespace gyrolab::reduction::accel::testing {

using Coefficients = Eigen::Matrix<double, kModelTermCount, 1>;

// A navigation-grade pendulous accelerometer (per standard g0): K1 = 1.2 mA/g, K0 = 50 µg,
// K2 = 20 µg/g², K3 = 5 µg/g³, M0 = 30 µrad, M1 = 10 µg/g², N0 = 20 µrad, N1 = 8 µg/g².
inline Coefficients TypicalAccelerometer() {
  const double g = units::g0.si(), ug = units::ug.si();
  Coefficients c;
  c << 50 * ug, 1.2e-3 / g, 20 * ug / (g * g), 5 * ug / (g * g * g), 30e-6, 10 * ug / (g * g),
      20e-6, 8 * ug / (g * g);
  return c;
}

enum class TiltAxis { kHinge, kPendulous };

inline Eigen::Vector3d TiltSpecificForce(double angle_rad, TiltAxis axis, double g) {
  const double s = std::sin(angle_rad), c = std::cos(angle_rad);
  return axis == TiltAxis::kHinge ? Eigen::Vector3d(g * s, g * c, 0)
                                  : Eigen::Vector3d(g * s, 0, g * c);
}

// Angles 0, step, 2 step, ... < 360 deg.
inline std::vector<double> AnglesEvery(double step_deg) {
  std::vector<double> a;
  for (double d = 0; d < 360 - 1e-9; d += step_deg) a.push_back(units::RadiansFromDegrees(d));
  return a;
}

inline std::vector<ModelFitPoint> ModelPoints(const Coefficients& c,
                                              const std::vector<double>& angles, TiltAxis axis,
                                              double g, double noise_A, std::mt19937_64* rng) {
  std::vector<ModelFitPoint> pts;
  std::normal_distribution<double> normal(0.0, 1.0);
  for (double a : angles) {
    ModelFitPoint p;
    p.specific_force_c = TiltSpecificForce(a, axis, g);
    p.current_A = ModelEquationCurrent(c, p.specific_force_c);
    if (rng) p.current_A += noise_A * normal(*rng);
    p.uncertainty_A = noise_A;
    pts.push_back(p);
  }
  return pts;
}

inline std::vector<TiltPoint> TiltPoints(const Coefficients& c, const std::vector<double>& angles,
                                         double g, double noise_A, std::mt19937_64* rng) {
  std::vector<TiltPoint> out;
  const std::vector<ModelFitPoint> m = ModelPoints(c, angles, TiltAxis::kHinge, g, noise_A, rng);
  for (std::size_t k = 0; k < angles.size(); ++k) {
    TiltPoint p;
    p.angle_rad = angles[k];
    p.current_A = m[k].current_A;
    p.uncertainty_A = noise_A;
    out.push_back(p);
  }
  return out;
}

}  // namespace gyrolab::reduction::accel::testing
