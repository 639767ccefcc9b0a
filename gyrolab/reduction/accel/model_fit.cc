#include "gyrolab/reduction/accel/model_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>
#include <Eigen/QR>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/reduction/common/least_squares.h"

namespace gyrolab::reduction::accel {
namespace {

// Rank threshold of the column-pivoted QR on unit-norm columns: a pivot below 1e-9 of the
// largest means the column is a combination of the others to 9 digits (not determined).
constexpr double kRankThreshold = 1e-9;

constexpr std::array<const char*, kModelTermCount> kNames{"K0", "K1", "K2", "K3",
                                                          "M0", "M1", "N0", "N1"};

// The regressor of coefficient `t` at specific force f: I = K1 Σ_t c_t x_t(f), x_K1 = A_i.
double Regressor(int t, const Eigen::Vector3d& f) {
  const double ai = f[0], aj = f[1], ak = f[2];
  switch (t) {
    case 0:
      return 1.0;
    case 1:
      return ai;
    case 2:
      return ai * ai;
    case 3:
      return ai * ai * ai;
    case 4:
      return aj;
    case 5:
      return ai * aj;
    case 6:
      return ak;
    default:
      return ai * ak;
  }
}

// What makes each coefficient observable (the hint of the ReductionError).
const char* Hint(int t) {
  switch (t) {
    case 0:
      return "positions with IA both up and down (or horizontal)";
    case 1:
      return "positions with different A_i";
    case 2:
      return "A_i taking at least three values (e.g. 0, +1 g, -1 g)";
    case 3:
      return "A_i taking at least four values (intermediate tilt angles, all quadrants)";
    case 4:
      return "positions with a pendulous-axis (PA) component of gravity";
    case 5:
      return "positions with A_i and A_j (PA) both non-zero, e.g. 45 deg tilts about HA";
    case 6:
      return "positions with a hinge-axis (HA) component of gravity (tilt about PA)";
    default:
      return "positions with A_i and A_k (HA) both non-zero, e.g. 45 deg tilts about PA";
  }
}

// Engineering unit scale and name of each coefficient (per standard g0).
struct EngUnit {
  double per_si;  // value_eng = value_si * per_si
  const char* unit;
  const char* description;
};
EngUnit Eng(int t) {
  const double g = units::g0.si(), ug = units::ug.si();
  switch (t) {
    case 0:
      return {1.0 / ug, "ug", "bias K0"};
    case 1:
      return {g / units::mA.si(), "mA/g", "scale factor K1"};
    case 2:
      return {g * g / ug, "ug/g^2", "second-order non-linearity K2"};
    case 3:
      return {g * g * g / ug, "ug/g^3", "third-order non-linearity K3"};
    case 4:
      return {1e6, "urad", "IA misalignment towards PA, M0"};
    case 5:
      return {g * g / ug, "ug/g^2", "cross-coupling A_i A_j, M1"};
    case 6:
      return {1e6, "urad", "IA misalignment towards HA, N0"};
    default:
      return {g * g / ug, "ug/g^2", "cross-coupling A_i A_k, N1"};
  }
}

}  // namespace

std::string ModelTermName(ModelTerm term) { return kNames[static_cast<std::size_t>(term)]; }

ModelTerm ParseModelTerm(const std::string& name) {
  for (int t = 0; t < kModelTermCount; ++t)
    if (name == kNames[static_cast<std::size_t>(t)]) return static_cast<ModelTerm>(t);
  throw ParameterError(fmt::format(
      "model-equation term '{}' is unknown: use K0, K1, K2, K3, M0, M1, N0 or N1", name));
}

std::vector<ModelTerm> AllModelTerms() {
  std::vector<ModelTerm> all;
  for (int t = 0; t < kModelTermCount; ++t) all.push_back(static_cast<ModelTerm>(t));
  return all;
}

LinearFit FitLinear(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                    const Eigen::VectorXd& sigma, const std::vector<std::string>& names,
                    const std::string& where, const std::string& how_to_fix) {
  const Eigen::Index n = X.rows(), p = X.cols();
  if (n < p) {
    throw ReductionError(
        fmt::format("{}: {} points cannot determine {} coefficients; {}", where, n, p, how_to_fix));
  }
  // A σ at or below 1e-9 of the largest |y| is no uncertainty: the round-off that batch means
  // of a noise-free record give (exactly 0 at some points, ~1e-20 A at others). A measured σ is
  // never that small (1 µg of noise on 1 g is 1e-6).
  const double round_off = 1e-9 * (n > 0 ? y.cwiseAbs().maxCoeff() : 0.0);
  const auto has_sigma = [&](Eigen::Index k) {
    return std::isfinite(sigma[k]) && sigma[k] > round_off;
  };
  LinearFit fit;
  fit.unweighted = true;
  for (Eigen::Index k = 0; k < n; ++k)
    if (has_sigma(k)) fit.unweighted = false;
  Eigen::VectorXd w = Eigen::VectorXd::Ones(n);
  if (!fit.unweighted) {
    for (Eigen::Index k = 0; k < n; ++k) {
      if (!has_sigma(k)) {
        throw ReductionError(fmt::format(
            "{}: point {} has no uncertainty while others have one; give every point an "
            "uncertainty or none",
            where, k + 1));
      }
      w[k] = 1.0 / sigma[k];
    }
  }
  const Eigen::MatrixXd Xw = w.asDiagonal() * X;
  Eigen::VectorXd norm(p);
  Eigen::MatrixXd scaled(n, p);
  for (Eigen::Index j = 0; j < p; ++j) {
    norm[j] = Xw.col(j).norm();
    const auto name = names[static_cast<std::size_t>(j)];
    bool determined = norm[j] > 0;
    if (determined) {
      scaled.col(j) = Xw.col(j) / norm[j];
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(scaled.leftCols(j + 1));
      qr.setThreshold(kRankThreshold);
      determined = qr.rank() == j + 1;
    }
    if (!determined) {
      throw ReductionError(
          fmt::format("{}: coefficient {} is not observable from the {} points given (its "
                      "regressor is zero or a combination of the coefficients before it); {}",
                      where, name, n, how_to_fix));
    }
  }
  const Eigen::VectorXd yw = w.asDiagonal() * y;
  const LinearLeastSquaresFit ls =
      SolveLinearLeastSquares(Xw, yw, LeastSquaresMethod::kColumnScaledQr);
  fit.parameters = ls.x;
  fit.residuals = y - X * fit.parameters;
  fit.degrees_of_freedom = static_cast<int>(n - p);
  fit.chi_square = fit.residuals.cwiseProduct(w).squaredNorm();
  // Weighted: the σ_k are known; unweighted: s² = χ²/dof.
  double variance = 1.0;
  if (fit.unweighted) {
    variance = fit.degrees_of_freedom > 0 ? fit.chi_square / fit.degrees_of_freedom : kNaN;
  }
  fit.covariance = ls.Covariance(variance);
  return fit;
}

const Estimate& ModelFitResult::Coefficient(ModelTerm term) const {
  const std::array<const Estimate*, kModelTermCount> all{&K0, &K1, &K2, &K3, &M0, &M1, &N0, &N1};
  return *all[static_cast<std::size_t>(term)];
}

Estimate& ModelFitResult::Coefficient(ModelTerm term) {
  return const_cast<Estimate&>(std::as_const(*this).Coefficient(term));
}

double ModelEquationCurrent(const Eigen::Matrix<double, kModelTermCount, 1>& c,
                            const Eigen::Vector3d& f) {
  double a = 0.0;
  for (int t = 0; t < kModelTermCount; ++t) a += (t == 1 ? 1.0 : c[t]) * Regressor(t, f);
  return c[1] * a;
}

ModelFitResult FitModelEquation(const std::vector<ModelFitPoint>& points,
                                const ModelFitOptions& options) {
  std::array<bool, kModelTermCount> fitted{};
  fitted[1] = true;
  for (ModelTerm t : options.terms) fitted[static_cast<std::size_t>(t)] = true;
  std::vector<int> columns;
  std::vector<std::string> names;
  // Fit K1 first, then K0, then the others in ModelTerm order (the error names the first
  // coefficient the positions cannot separate from those before it).
  columns.push_back(1);
  for (int t = 0; t < kModelTermCount; ++t)
    if (t != 1 && fitted[static_cast<std::size_t>(t)]) columns.push_back(t);
  for (int t : columns) names.emplace_back(kNames[static_cast<std::size_t>(t)]);

  const Eigen::Index n = static_cast<Eigen::Index>(points.size());
  const Eigen::Index p = static_cast<Eigen::Index>(columns.size());
  Eigen::MatrixXd X(n, p);
  Eigen::VectorXd y(n), sigma(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const ModelFitPoint& pt = points[static_cast<std::size_t>(k)];
    Require(pt.specific_force_c.allFinite() && std::isfinite(pt.current_A),
            fmt::format("model fit point {} ({})", k + 1, pt.label),
            "specific force and current must be finite");
    for (Eigen::Index c = 0; c < p; ++c)
      X(k, c) = Regressor(columns[static_cast<std::size_t>(c)], pt.specific_force_c);
    y[k] = pt.current_A;
    sigma[k] = pt.uncertainty_A;
  }
  std::string hint;
  {
    // The hint for the first coefficient that fails is only known inside FitLinear; list all.
    hint = "positions needed:";
    for (int t : columns)
      hint += fmt::format(" {}: {};", kNames[static_cast<std::size_t>(t)], Hint(t));
    hint += " or leave the coefficient out of the fitted terms";
  }
  const LinearFit fit = FitLinear(X, y, sigma, names, "model-equation (eq 101) fit", hint);

  // c = K1 (K0, 1, K2, ...): K1 = c_K1, coefficient_t = c_t / c_K1.
  const double k1 = fit.parameters[0];
  if (!(std::fabs(k1) > 0)) throw ReductionError("model-equation fit: scale factor K1 is zero");
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(p, p);
  ModelFitResult r;
  r.covariance.setConstant(kNaN);
  Eigen::VectorXd value(p);
  value[0] = k1;
  J(0, 0) = 1.0;
  for (Eigen::Index c = 1; c < p; ++c) {
    value[c] = fit.parameters[c] / k1;
    J(c, c) = 1.0 / k1;
    J(c, 0) = -fit.parameters[c] / (k1 * k1);
  }
  const Eigen::MatrixXd cov = J * fit.covariance * J.transpose();
  for (int t = 0; t < kModelTermCount; ++t) r.Coefficient(static_cast<ModelTerm>(t)) = {0.0, kNaN};
  for (Eigen::Index a = 0; a < p; ++a) {
    const int ta = columns[static_cast<std::size_t>(a)];
    r.Coefficient(static_cast<ModelTerm>(ta)) = {value[a], std::sqrt(cov(a, a))};
    for (Eigen::Index b = 0; b < p; ++b)
      r.covariance(ta, columns[static_cast<std::size_t>(b)]) = cov(a, b);
  }
  for (int t = 0; t < kModelTermCount; ++t)
    if (fitted[static_cast<std::size_t>(t)]) r.terms.push_back(static_cast<ModelTerm>(t));
  r.residuals_A.assign(fit.residuals.data(), fit.residuals.data() + n);
  r.degrees_of_freedom = fit.degrees_of_freedom;
  r.residual_sigma_A = r.degrees_of_freedom > 0
                           ? std::sqrt(fit.residuals.squaredNorm() / r.degrees_of_freedom)
                           : kNaN;
  r.chi_square = fit.unweighted ? kNaN : fit.chi_square;
  if (fit.unweighted) {
    r.quality_flags.push_back(
        "positions without current uncertainties: unweighted fit, covariance scaled by the "
        "residual variance");
  }
  if (r.degrees_of_freedom == 0) {
    r.quality_flags.push_back("as many positions as coefficients: no residual, no uncertainty");
  }
  return r;
}

Figures ModelFitResult::ToFigures() const {
  Figures f;
  for (ModelTerm t : terms) {
    const int i = static_cast<int>(t);
    const EngUnit e = Eng(i);
    const Estimate& c = Coefficient(t);
    f.push_back({kNames[static_cast<std::size_t>(i)], c.value * e.per_si, e.unit,
                 c.uncertainty * e.per_si, std::nullopt, e.description});
  }
  f.push_back({"residual_sigma", residual_sigma_A / units::mA.si(), "mA", kNaN, std::nullopt,
               "residual standard deviation of the position currents"});
  return f;
}

std::string ModelFitResult::Report() const {
  std::string out = "accelerometer model equation (eq 101) least-squares fit\n";
  out += FigureTable(ToFigures());
  out += fmt::format("  positions {}, degrees of freedom {}, chi-square {:.4g}\n",
                     residuals_A.size(), degrees_of_freedom, chi_square);
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction::accel
