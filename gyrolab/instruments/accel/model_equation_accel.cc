#include "gyrolab/instruments/accel/model_equation_accel.h"

#include <cmath>
#include <limits>

#include "gyrolab/instruments/accel/accel_bias_noise.h"

namespace gyrolab::instruments {
namespace {

// Eq 101 on the sensed component a_s, its derivative d/da_s into *d.
double Polynomial101(const PendulousAccelParameters& p, double k0, double a_s, double a_j,
                     double a_k, double* d) {
  if (d) {
    *d = 1.0 + p.scale_factor_error + 2.0 * p.k2 * a_s + 3.0 * p.k3 * a_s * a_s + p.m1 * a_j +
         p.n1 * a_k;
  }
  return k0 + (1.0 + p.scale_factor_error) * a_s + p.k2 * a_s * a_s + p.k3 * a_s * a_s * a_s +
         p.m0 * a_j + p.m1 * a_j * a_s + p.n0 * a_k + p.n1 * a_k * a_s;
}

// Current and dI/dθ of the DC loop with the dead band.
double LoopCurrent(const PendulousAccelParameters& p, double theta, double* slope) {
  const double v = p.pickoff_gradient * theta + p.pickoff_null_offset;
  const double band = p.pickoff_gradient * p.ThresholdAngle();
  double i = 0.0;
  if (v > band) {
    i = p.amplifier_gain * (v - band);
  } else if (v < -band) {
    i = p.amplifier_gain * (v + band);
  }
  if (slope) *slope = (v > band || v < -band) ? p.amplifier_gain * p.pickoff_gradient : 0.0;
  return i;
}

}  // namespace

double ModelEquation101(const PendulousAccelParameters& p, double a_i, double a_j, double a_k) {
  return Polynomial101(p, p.bias, a_i, a_j, a_k, nullptr);
}

Eigen::Vector3d SensitiveAxis(const PendulousAccelParameters& p, double pendulum_angle) {
  const double phi = p.axis_error + pendulum_angle;
  const double cb = std::cos(p.hinge_axis_error);
  return {cb * std::cos(phi), cb * std::sin(phi), std::sin(p.hinge_axis_error)};
}

double SensedAcceleration(const PendulousAccelParameters& p, const Eigen::Vector3d& f,
                          double pendulum_angle, double bias_noise, double* slope) {
  const double phi = p.axis_error + pendulum_angle;
  const double cb = std::cos(p.hinge_axis_error);
  const double c = std::cos(phi), s = std::sin(phi);
  const double a_s = cb * (c * f[0] + s * f[1]) + std::sin(p.hinge_axis_error) * f[2];
  double d_poly = 0.0;
  const double e =
      Polynomial101(p, p.OperatingBias() + bias_noise, a_s, f[1], f[2], slope ? &d_poly : nullptr);
  // ∂a_s/∂θ = cos β (−sin φ f_i + cos φ f_j).
  if (slope) *slope = d_poly * cb * (-s * f[0] + c * f[1]);
  return e;
}

double CoilTorque(const PendulousAccelParameters& p, double current) {
  return p.EffectiveTorquerScaleFactor() * (1.0 - p.demagnetizing * current) * current;
}

double DcLoopCurrent(const PendulousAccelParameters& p, double pendulum_angle) {
  return LoopCurrent(p, pendulum_angle, nullptr);
}

StaticCapture SolveStaticCapture(const PendulousAccelParameters& p, const Eigen::Vector3d& f,
                                 double bias_noise) {
  // F(θ) = K_h θ + K_T'(1 − ε i(θ)) i(θ) − m l E(f, θ) = 0, increasing in θ (the loop and the
  // flexure stiffen faster than the hang-off changes E). Newton with the exact slope, kept
  // inside the bracket [lo, hi] of the sign changes seen so far (bisection otherwise: the
  // dead band's kinks).
  const double ml = p.Pendulosity();
  const double kt = p.EffectiveTorquerScaleFactor();
  const double nominal_slope = p.hinge_spring + p.ElectricalStiffness();
  auto residual = [&](double theta, double& slope) {
    double di = 0.0, de = 0.0;
    const double i = LoopCurrent(p, theta, &di);
    const double e = SensedAcceleration(p, f, theta, bias_noise, &de);
    slope = p.hinge_spring + kt * (1.0 - 2.0 * p.demagnetizing * i) * di - ml * de;
    return p.hinge_spring * theta + kt * (1.0 - p.demagnetizing * i) * i - ml * e;
  };
  const double inf = std::numeric_limits<double>::infinity();
  double lo = -inf, hi = inf;
  double theta = (ml * SensedAcceleration(p, f, 0.0, bias_noise) -
                  p.ElectricalStiffness() * p.pickoff_null_offset / p.pickoff_gradient) /
                 nominal_slope;
  for (int iteration = 0; iteration < 200; ++iteration) {
    double slope = 0.0;
    const double r = residual(theta, slope);
    if (r == 0.0) break;
    if (r > 0.0) {
      hi = theta;
    } else {
      lo = theta;
    }
    double next = theta - r / (slope > 0.0 ? slope : nominal_slope);
    if (!(next > lo && next < hi)) {
      if (std::isfinite(lo) && std::isfinite(hi)) {
        next = 0.5 * (lo + hi);
      } else {
        // Expand past the open end until the sign changes.
        const double step = std::fabs(r / nominal_slope) + std::fabs(theta) + 1e-12;
        next = std::isfinite(lo) ? lo + 2.0 * step : hi - 2.0 * step;
      }
    }
    const bool converged = std::fabs(next - theta) <= 4e-16 * std::fabs(theta) + 1e-300 ||
                           (hi - lo) <= 4e-16 * std::fabs(theta);
    theta = next;
    if (converged) break;
  }
  return {.pendulum_angle = theta, .current = LoopCurrent(p, theta, nullptr)};
}

double ForceCoilCurrent(const PendulousAccelParameters& p, const Eigen::Vector3d& f) {
  return SolveStaticCapture(p, f).current;
}

double IndicatedAcceleration(const PendulousAccelParameters& p, const Eigen::Vector3d& f) {
  return ForceCoilCurrent(p, f) / p.ScaleFactor();
}

double AccelModelCoefficients::Evaluate(const Eigen::Vector3d& f) const {
  const double a_i = f[0], a_j = f[1], a_k = f[2];
  return k0 + (1.0 + dk1) * a_i + k2 * a_i * a_i + k3 * a_i * a_i * a_i + m0 * a_j +
         m1 * a_j * a_i + n0 * a_k + n1 * a_k * a_i;
}

AccelModelCoefficients EffectiveCoefficients(const PendulousAccelParameters& p) {
  const double qa = p.pickoff_gradient * p.amplifier_gain;
  const double spring_share = p.hinge_spring / qa;
  const double kt = p.EffectiveTorquerScaleFactor();
  const double gs = (p.torquer_scale_factor + spring_share) / (kt + spring_share);
  const double kappa = kt / (kt + spring_share);
  const double k1 = 1.0 + p.scale_factor_error;
  const double cb = std::cos(p.hinge_axis_error);
  // The pickoff null offset moves the pendulum's null by −(K_e'/(K_e' + K_h)) V0/Q: an axis
  // error. The hang-off θ = g_s b E (b' = g_s b at the operating point).
  const double ke = qa * kt;
  const double gamma =
      p.axis_error - ke / (ke + p.hinge_spring) * p.pickoff_null_offset / p.pickoff_gradient;
  const double hang = gs * p.HangOffPerAcceleration() * k1;  // θ per unit a_i
  const double demag = p.demagnetizing * kappa;
  const double s = p.ScaleFactor();
  AccelModelCoefficients c;
  c.k0 = gs * (p.OperatingBias() +
               p.hinge_spring * p.pickoff_null_offset / (p.pickoff_gradient * p.Pendulosity()));
  c.dk1 = gs * k1 * cb * std::cos(gamma) - 1.0;
  // K2, the demagnetizing i − εκ i² = S'E, and cos(γ + θ) ≈ cos γ − θ sin γ.
  c.k2 = gs * p.k2 + demag * gs * gs * s - gs * k1 * cb * std::sin(gamma) * hang;
  // K3, the demagnetizing's second order 2(εκ)² S'² E³/S, and −θ²/2 of cos(γ + θ).
  c.k3 = gs * p.k3 + 2.0 * demag * demag * gs * gs * gs * s * s -
         0.5 * gs * k1 * cb * std::cos(gamma) * hang * hang;
  // The hang-off of the bias itself, θ = g_s b K0', tilts s toward PA: + k1 cos β cos γ' g_s b K0'.
  c.m0 = gs * (p.m0 + k1 * cb *
                          (std::sin(gamma) +
                           std::cos(gamma) * gs * p.HangOffPerAcceleration() * p.OperatingBias()));
  c.m1 = gs * (p.m1 + k1 * cb * std::cos(gamma) * hang);
  c.n0 = gs * (p.n0 + k1 * std::sin(p.hinge_axis_error));
  c.n1 = gs * p.n1;
  return c;
}

ModelEquationAccelCapture::ModelEquationAccelCapture(std::string name,
                                                     const PendulousAccelParameters& parameters)
    : Block(std::move(name)), p_(parameters) {
  p_.Validate();
  w_ib_c_in_ = DeclareInputPort("w_ib_c", 3, /*feedthrough=*/false);
  f_ib_c_in_ = DeclareInputPort("f_ib_c", 3);
  bias_noise_in_ = DeclareInputPort("bias_noise", 1);
  DeclareTimeInvariantOutputs();
  torquer_current_out_ = DeclareOutputPort("torquer_current");
  pendulum_angle_out_ = DeclareOutputPort("pendulum_angle");
}

void ModelEquationAccelCapture::CalcOutputs(const sim::BlockContext& c,
                                            const sim::BlockOutputs& out) const {
  const auto f = c.input(f_ib_c_in_);
  const StaticCapture s =
      SolveStaticCapture(p_, Eigen::Vector3d(f[0], f[1], f[2]), c.scalar_input(bias_noise_in_));
  out.scalar(torquer_current_out_) = s.current;
  out.scalar(pendulum_angle_out_) = s.pendulum_angle;
}

std::shared_ptr<const sim::Diagram> BuildModelEquationAccel(const PendulousAccelParameters& p,
                                                            const std::string& name) {
  p.Validate();
  sim::DiagramBuilder b(name);
  b.Add(std::make_shared<ModelEquationAccelCapture>("capture", p));
  const std::string noise = AddAccelBiasNoise(b, p);
  b.Connect(noise, "y", "capture", "bias_noise");
  b.ExportInput("capture", "w_ib_c", "w_ib_c");
  b.ExportInput("capture", "f_ib_c", "f_ib_c");
  b.ExportOutput("capture", "torquer_current", "torquer_current");
  b.ExportOutput("capture", "pendulum_angle", "pendulum_angle");
  b.ExportOutput(noise, "y", "bias_noise");
  return b.Build();
}

}  // namespace gyrolab::instruments
