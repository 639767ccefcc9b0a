// The second-order frequency-response fit (second_order_fit.h).
#include "gyrolab/reduction/common/second_order_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "gyrolab/core/error.h"
#include "gyrolab/core/second_order.h"

namespace gyrolab::reduction {
namespace {

using Complex = std::complex<double>;

// Model S ω_n²/D and its derivatives with respect to (S, ω_n, ζ).
Complex Model(const Eigen::Vector3d& p, double w) {
  return p[0] * second_order::FrequencyResponse(p[2], p[1], w);
}

void Jacobian(const Eigen::Vector3d& p, double w, Complex d[3]) {
  const double s = p[0], wn = p[1], z = p[2];
  const Complex den(wn * wn - w * w, 2.0 * z * wn * w);
  d[0] = wn * wn / den;
  d[1] = s * wn * Complex(-2.0 * w * w, 2.0 * z * wn * w) / (den * den);
  d[2] = -s * wn * wn * Complex(0.0, 2.0 * wn * w) / (den * den);
}

double ChiSquare(const std::vector<ResponsePoint>& pts, const Eigen::Vector3d& p) {
  double chi = 0;
  for (const ResponsePoint& q : pts) chi += std::norm((q.response - Model(p, q.omega)) / q.sigma);
  return chi;
}

// Best S for fixed (ω_n, ζ): weighted linear least squares of r ≈ S g.
double BestSensitivity(const std::vector<ResponsePoint>& pts, double wn, double z) {
  double num = 0, den = 0;
  for (const ResponsePoint& q : pts) {
    const Complex g = second_order::FrequencyResponse(z, wn, q.omega);
    num += std::real(std::conj(g) * q.response) / (q.sigma * q.sigma);
    den += std::norm(g) / (q.sigma * q.sigma);
  }
  return num / den;
}

Eigen::Vector3d Fit(const std::vector<ResponsePoint>& pts, Eigen::Matrix3d& normal, double& chi) {
  double w_lo = pts.front().omega, w_hi = pts.front().omega;
  for (const ResponsePoint& q : pts) w_lo = std::min(w_lo, q.omega), w_hi = std::max(w_hi, q.omega);
  // Grid start: ω_n log-spaced over [ω_lo/3, 3 ω_hi], ζ over [0.05, 3].
  Eigen::Vector3d best(0, 0, 0);
  double best_chi = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 60; ++i) {
    const double wn = w_lo / 3.0 * std::pow(9.0 * w_hi / w_lo, i / 60.0);
    for (int j = 0; j <= 40; ++j) {
      const double z = 0.05 * std::pow(60.0, j / 40.0);
      const Eigen::Vector3d p(BestSensitivity(pts, wn, z), wn, z);
      const double c = ChiSquare(pts, p);
      if (c < best_chi) best_chi = c, best = p;
    }
  }
  // Levenberg-Marquardt.
  Eigen::Vector3d p = best;
  double lambda = 1e-3;
  chi = best_chi;
  for (int iteration = 0; iteration < 200; ++iteration) {
    Eigen::Matrix3d n = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (const ResponsePoint& q : pts) {
      Complex d[3];
      Jacobian(p, q.omega, d);
      const Complex e = (q.response - Model(p, q.omega)) / q.sigma;
      Eigen::Vector3d re, im;
      for (int k = 0; k < 3; ++k) re[k] = d[k].real() / q.sigma, im[k] = d[k].imag() / q.sigma;
      n += re * re.transpose() + im * im.transpose();
      g += re * e.real() + im * e.imag();
    }
    normal = n;
    Eigen::Matrix3d damped = n;
    damped.diagonal() *= (1.0 + lambda);
    const Eigen::Vector3d step = damped.ldlt().solve(g);
    const Eigen::Vector3d trial = p + step;
    const double c = trial[1] > 0 && trial[2] > 0 ? ChiSquare(pts, trial)
                                                  : std::numeric_limits<double>::infinity();
    if (c < chi) {
      const bool small = (step.array().abs() <= 1e-12 * p.array().abs()).all() ||
                         chi - c < 1e-14 * std::max(chi, 1e-300);
      p = trial, chi = c, lambda = std::max(lambda / 10.0, 1e-12);
      if (small) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e12) break;
    }
  }
  if (!p.allFinite() || !(p[1] > 0) || !(p[2] > 0)) {
    throw ReductionError("frequency response: the transfer-function fit did not converge");
  }
  return p;
}

}  // namespace

std::complex<double> SecondOrderFit::Model(double omega) const {
  return reduction::Model(parameters, omega);
}

SecondOrderFit FitSecondOrderResponse(const std::vector<ResponsePoint>& points) {
  SecondOrderFit fit;
  fit.parameters = Fit(points, fit.normal, fit.chi_square);
  return fit;
}

}  // namespace gyrolab::reduction
