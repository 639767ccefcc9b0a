#include "gyrolab/instruments/gyro/vibration_response.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "gyrolab/core/contracts.h"

namespace gyrolab::instruments {
namespace {

using State = std::array<double, 4>;

// One classical RK4 step of x' = f(t, x).
template <class F>
State Rk4(const F& f, double t, const State& x, double h) {
  auto add = [](const State& a, const State& b, double k) {
    State r;
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = a[i] + k * b[i];
    return r;
  };
  const State k1 = f(t, x);
  const State k2 = f(t + h / 2, add(x, k1, h / 2));
  const State k3 = f(t + h / 2, add(x, k2, h / 2));
  const State k4 = f(t + h, add(x, k3, h));
  State r;
  for (std::size_t i = 0; i < r.size(); ++i)
    r[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return r;
}

// Accumulates the mean and the first harmonic a cos Ωt + b sin Ωt of a sampled signal.
struct Harmonic {
  double sum = 0, cos_sum = 0, sin_sum = 0;
  int n = 0;
  void Add(double omega_t, double v) {
    sum += v;
    cos_sum += v * std::cos(omega_t);
    sin_sum += v * std::sin(omega_t);
    ++n;
  }
  double Mean() const { return sum / n; }
  // v ≈ A cos(Ωt + φ): a = A cos φ, b = −A sin φ.
  double Amplitude() const { return 2.0 / n * std::hypot(cos_sum, sin_sum); }
  double Phase() const { return std::atan2(-sin_sum, cos_sum); }
};

}  // namespace

void PeriodicRun::Validate() const {
  Require(std::isfinite(frequency_hz) && frequency_hz > 0, "periodic run frequency",
          "must be > 0 Hz");
  Require(settle_periods >= 0 && average_periods >= 1 && steps_per_period >= 8, "periodic run",
          "needs settle >= 0, average >= 1 periods and >= 8 steps per period");
}

double SimulateAnisoelasticTorque(const AnisoelasticSuspension& s, const CaseVector& f_ib_c,
                                  const PeriodicRun& run) {
  s.Validate();
  run.Validate();
  if (!s.Active()) return 0.0;
  const double m = s.rotor_mass, ki = s.radial_stiffness, ks = s.axial_stiffness;
  const double ci = 2 * s.damping_ratio * std::sqrt(ki * m),
               cs = 2 * s.damping_ratio * std::sqrt(ks * m);
  // x = (δ_i, δ̇_i, δ_s, δ̇_s).
  auto rhs = [&](double t, const State& x) {
    const Eigen::Vector3d f = f_ib_c(t);
    return State{x[1], -f[0] - (ki * x[0] + ci * x[1]) / m, x[3],
                 -f[2] - (ks * x[2] + cs * x[3]) / m};
  };
  auto torque = [&](const State& x) {
    return x[2] * (ki * x[0] + ci * x[1]) - x[0] * (ks * x[2] + cs * x[3]);
  };
  const Eigen::Vector3d f0 = f_ib_c(0.0);
  State x{-m * f0[0] / ki, 0.0, -m * f0[2] / ks, 0.0};
  const double h = 1.0 / (run.frequency_hz * run.steps_per_period);
  // RK4 sub-steps of at most 0.1/ω_n keep the stiff bearing modes stable and accurate.
  const double w_max = std::sqrt(std::max(ki, ks) / m);
  const int sub = std::max(1, static_cast<int>(std::ceil(h * w_max / 0.1)));
  const double hs = h / sub;
  const int settle = run.settle_periods * run.steps_per_period;
  const int total = settle + run.average_periods * run.steps_per_period;
  double sum = 0.0;
  for (int k = 0; k < total; ++k) {
    if (k >= settle) sum += torque(x);
    for (int i = 0; i < sub; ++i) x = Rk4(rhs, k * h + i * hs, x, hs);
  }
  return sum / (total - settle);
}

ConingResponse SimulateConingFloat(const FloatedGyroParameters& p, const GyroErrorMechanisms& mech,
                                   const CaseVector& w_ib_c, const CaseVector& w_ib_c_dot,
                                   const PeriodicRun& run) {
  p.Validate();
  mech.Validate();
  run.Validate();
  const double j = p.float_inertia, b = p.float_damping, h_rotor = p.AngularMomentum();
  const double k_e = p.ElectricalSpring(), k = p.float_spring + k_e;
  // x = (θ, θ̇, unused, unused).
  auto rhs = [&](double t, const State& x) {
    const Eigen::Vector3d w = w_ib_c(t);
    const double theta = x[0], theta_dot = x[1];
    const double sensed = w[0] * std::cos(theta) - w[2] * std::sin(theta);
    const double torque = h_rotor * sensed - j * w_ib_c_dot(t)[1] - b * theta_dot - k * theta +
                          FloatErrorTorque(mech, theta, theta_dot);
    return State{theta_dot, torque / j, 0.0, 0.0};
  };
  const double omega = 2 * std::numbers::pi * run.frequency_hz;
  const double h = 1.0 / (run.frequency_hz * run.steps_per_period);
  const int settle = run.settle_periods * run.steps_per_period;
  const int total = settle + run.average_periods * run.steps_per_period;
  State x{0.0, 0.0, 0.0, 0.0};
  Harmonic theta, cross;
  for (int step = 0; step < total; ++step) {
    const double t = step * h;
    if (step >= settle) {
      const double phase = omega * t;
      theta.Add(phase, x[0]);
      cross.Add(phase, w_ib_c(t)[2]);
    }
    x = Rk4(rhs, t, x, h);
  }
  ConingResponse r;
  r.mean_indicated_rate = k_e * theta.Mean() / h_rotor;
  r.theta_peak = theta.Amplitude();
  r.theta_phase = theta.Phase();
  r.cross_rate_peak = cross.Amplitude();
  r.cross_rate_phase = cross.Phase();
  return r;
}

double ConingRectifiedRate(const FloatedGyroParameters& p, std::complex<double> w_x,
                           std::complex<double> w_y, double omega) {
  const std::complex<double> theta =
      p.AngularMomentum() * w_x /
      std::complex<double>(p.float_spring + p.ElectricalSpring() - p.float_inertia * omega * omega,
                           omega * p.float_damping);
  return -0.5 * (theta * std::conj(w_y)).real();
}

}  // namespace gyrolab::instruments
