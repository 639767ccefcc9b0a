// Multi-position rate test: weighted least squares (declared in multi_position_rate.h).
#include "gyrolab/reduction/gyro/multi_position_rate.h"

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>
#include <Eigen/QR>

#include "gyrolab/core/constants.h"
#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_constants.h"
#include "gyrolab/earth/earth_rate.h"
#include "gyrolab/reduction/common/least_squares.h"
#include "gyrolab/reduction/gyro/rate_test_notes.h"

namespace gyrolab::reduction {
namespace {

constexpr int kParameters = 5;  // x = (s, sR, sU_s, sU_i, sS)
constexpr std::size_t kMinSegments = 4;

// A column whose largest entry is below this fraction of its physical scale (ω_e, 1, g, g, g²)
// is zero: exact axis codes give exact zeros, rotation matrices rounding of order 1e-16.
constexpr double kZeroColumnFraction = 1e-9;
// Rank threshold of the column-pivoted QR on unit-norm columns: a pivot below 1e-9 of the
// largest means the column is a combination of the others to 9 digits (not determined).
constexpr double kRankThreshold = 1e-9;
// Normal quantile of the χ² test (one-sided p = 0.001).
constexpr double kChiSquareZ = 3.090;

// Names of the fitted terms by column, and of the figure each becomes.
constexpr std::array<const char*, kParameters> kTermFigure{"K", "R", "MU_SA", "MU_IA", "S"};
// Column order x = (s, sR, sU_s, sU_i, sS) vs output order (K, R, MU_IA, MU_SA, S).
constexpr std::array<int, kParameters> kOutputOfColumn{0, 1, 3, 2, 4};

// Engineering units at the edge (units.h).
double Milliampere(double ampere) { return (ampere * units::A).in(units::mA); }
double DegPerHourPerMilliampere(double rad_per_s_per_A) {
  return (rad_per_s_per_A * (units::rad_per_s / units::A)).in(units::deg_per_h_per_mA);
}
// S in °/h per standard g² (units::deg_per_h_per_g2, g0 = 9.80665 m/s²).
double DegPerHourPerG2(double rad_per_s_per_mps2_sq) {
  return units::RatePerAccelerationSquared::FromSi(rad_per_s_per_mps2_sq)
      .in(units::deg_per_h_per_g2);
}

// Upper 99.9 % point of χ² with `dof` degrees of freedom (Wilson–Hilferty, ~1 % accurate).
double ChiSquareUpper(int dof) {
  const double k = static_cast<double>(dof);
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + kChiSquareZ * std::sqrt(a), 3.0);
}

// Why a term is not determined and how to determine it.
std::string DroppedNote(int column) {
  switch (column) {
    case 2:
      return "MU_SA (U_s) is not determined by these orientations and was dropped: the specific "
             "force along IA is the same combination in every segment; add positions with IA up "
             "and IA down";
    case 3:
      return "MU_IA (U_i) is not determined by these orientations and was dropped: add positions "
             "with SA up and SA down";
    default:
      return "S (anisoelastic drift) is not determined by these orientations and was dropped: "
             "a_i·a_s is zero (or a combination of the other terms) in every segment, as in the "
             "six handbook positions; add positions with IA and SA both tilted from the "
             "horizontal (e.g. IA 45° from vertical)";
  }
}

}  // namespace

void MultiPositionRateOptions::Validate() const {
  Require(!current_channel.empty(), "MultiPositionRateOptions.current_channel = ''",
          "must name the readout channel of the capture current");
  Require(batches >= 2, "MultiPositionRateOptions.batches = " + std::to_string(batches),
          "must be >= 2 (batch means need at least two batches)");
}

MultiPositionRateResult ReduceMultiPositionRateTest(const records::TestRecord& record,
                                                    const MultiPositionRateOptions& options) {
  options.Validate();
  record.Validate();
  const std::vector<double>& current = record.Readout(options.current_channel).values;
  MultiPositionRateResult result;
  const std::size_t n = record.segments.size();
  if (n < kMinSegments) {
    throw ReductionError(fmt::format(
        "the record has {} segment(s); the multi-position fit of K, R, MU_IA and MU_SA needs at "
        "least 4 positions (use the six handbook positions or more)",
        n));
  }

  // Site: earth rate in NED and the specific force at rest, g·Up.
  const double g = record.site.LocalGravity();
  result.gravity_mps2 = g;
  const Eigen::Vector3d w_ie_n = earth::EarthRateNed(record.site.latitude_rad);
  const Eigen::Vector3d f_n(0.0, 0.0, -g);

  // Per segment: mean current J_k with σ_k, and the design row
  // [ω_ie·ia, 1, a_i, a_s, a_i·a_s] of J = s ω·ia + sR + sU_s a_i + sU_i a_s + sS a_i a_s.
  const Eigen::Index rows = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd design(rows, kParameters);
  Eigen::VectorXd J(rows), sigma(rows);
  for (std::size_t k = 0; k < n; ++k) {
    const records::Segment& segment = record.segments[k];
    result.positions.push_back(
        MeanCurrentOfSegment(current, segment, options.batches, result.quality_flags));
    const Eigen::Index row = static_cast<Eigen::Index>(k);
    J[row] = result.positions.back().mean_current_A;
    sigma[row] = result.positions.back().uncertainty_A;
    const double a_i = f_n.dot(segment.orientation.ia_n);
    const double a_s = f_n.dot(segment.orientation.sa_n());
    design.row(row) << w_ie_n.dot(segment.orientation.ia_n), 1.0, a_i, a_s, a_i * a_s;
  }

  // Weights 1/σ_k; unweighted when any σ_k is zero or unknown.
  const bool weighted = (sigma.array() > 0.0).all() && sigma.allFinite();
  const Eigen::VectorXd row_weight =
      weighted ? Eigen::VectorXd(sigma.cwiseInverse()) : Eigen::VectorXd::Ones(rows);
  const Eigen::MatrixXd weighted_design = row_weight.asDiagonal() * design;
  const Eigen::VectorXd weighted_J = row_weight.asDiagonal() * J;
  if (!weighted) {
    result.quality_flags.push_back(
        "a position mean has zero or unknown uncertainty: the fit is unweighted and its "
        "covariance is scaled by the residual variance χ²/dof");
  }

  // Choose the determined columns, in the order s, sR, sU_s, sU_i, sS: a column is kept when it
  // is not zero and raises the rank of the columns kept before it.
  const std::array<double, kParameters> physical_scale{earth::kEarthRate, 1.0, g, g, g * g};
  std::vector<int> kept;
  const int last_column = options.fit_anisoelastic ? kParameters : kParameters - 1;
  for (int j = 0; j < last_column; ++j) {
    bool determined = design.col(j).cwiseAbs().maxCoeff() >
                      kZeroColumnFraction * physical_scale[static_cast<std::size_t>(j)];
    if (determined) {
      std::vector<int> candidate = kept;
      candidate.push_back(j);
      Eigen::MatrixXd scaled(rows, static_cast<Eigen::Index>(candidate.size()));
      for (std::size_t c = 0; c < candidate.size(); ++c) {
        scaled.col(static_cast<Eigen::Index>(c)) = weighted_design.col(candidate[c]).normalized();
      }
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(scaled);
      qr.setThreshold(kRankThreshold);
      determined = qr.rank() == static_cast<Eigen::Index>(candidate.size());
    }
    if (determined) {
      kept.push_back(j);
    } else if (j <= 1) {
      throw ReductionError(
          "K and R cannot be separated: the earth-rate component along IA does not vary "
          "independently of the other terms across the segments; include positions with IA "
          "north and IA south (as positions 5 and 6)");
    } else {
      result.dropped_terms.push_back(kTermFigure[static_cast<std::size_t>(j)]);
      result.quality_flags.push_back(DroppedNote(j));
    }
  }
  if (!options.fit_anisoelastic) {
    result.dropped_terms.push_back("S");
    result.quality_flags.push_back("S not fitted (fit_anisoelastic = false)");
  }

  // Weighted least squares on unit-norm columns: M y = J_w, x = y / ‖column‖ (M = scaled).
  const Eigen::Index p = static_cast<Eigen::Index>(kept.size());
  Eigen::MatrixXd weighted_kept(rows, p);
  for (Eigen::Index c = 0; c < p; ++c)
    weighted_kept.col(c) = weighted_design.col(kept[static_cast<std::size_t>(c)]);
  const LinearLeastSquaresFit fit =
      SolveLinearLeastSquares(weighted_kept, weighted_J, LeastSquaresMethod::kColumnScaledQr);

  // Residuals, χ² and degrees of freedom.
  const Eigen::VectorXd& x_kept = fit.x;
  Eigen::MatrixXd design_kept(rows, p);
  for (Eigen::Index c = 0; c < p; ++c)
    design_kept.col(c) = design.col(kept[static_cast<std::size_t>(c)]);
  const Eigen::VectorXd residual = J - design_kept * x_kept;
  result.degrees_of_freedom = static_cast<int>(rows - p);
  double variance = 1.0;  // weighted: the σ_k are known
  if (weighted) {
    result.chi_square = residual.cwiseQuotient(sigma).squaredNorm();
  } else {
    result.chi_square = kNaN;
    variance =
        result.degrees_of_freedom > 0 ? residual.squaredNorm() / result.degrees_of_freedom : kNaN;
  }
  const Eigen::MatrixXd cov_kept = fit.Covariance(variance);

  // Full parameter vector and covariance (dropped terms fixed at 0, no covariance).
  Eigen::Matrix<double, kParameters, 1> x = Eigen::Matrix<double, kParameters, 1>::Zero();
  Eigen::Matrix<double, kParameters, kParameters> cov_x =
      Eigen::Matrix<double, kParameters, kParameters>::Zero();
  for (Eigen::Index a = 0; a < p; ++a) {
    x[kept[static_cast<std::size_t>(a)]] = x_kept[a];
    for (Eigen::Index b = 0; b < p; ++b) {
      cov_x(kept[static_cast<std::size_t>(a)], kept[static_cast<std::size_t>(b)]) = cov_kept(a, b);
    }
  }

  // Transform to (K, R, MU_IA, MU_SA, S) and propagate with the Jacobian.
  const double s = x[0];
  Eigen::Matrix<double, kParameters, 1> out;
  out << 1.0 / s, x[1] / s, g * x[3] / s, -g * x[2] / s, x[4] / s;
  Eigen::Matrix<double, kParameters, kParameters> G =
      Eigen::Matrix<double, kParameters, kParameters>::Zero();
  G(0, 0) = -1.0 / (s * s);                  // K = 1/s
  G(1, 0) = -out[1] / s, G(1, 1) = 1.0 / s;  // R = sR/s
  G(2, 0) = -out[2] / s, G(2, 3) = g / s;    // MU_IA = g·sU_i/s
  G(3, 0) = -out[3] / s, G(3, 2) = -g / s;   // MU_SA = −g·sU_s/s
  G(4, 0) = -out[4] / s, G(4, 4) = 1.0 / s;  // S = sS/s
  result.covariance = G * cov_x * G.transpose();
  std::array<bool, kParameters> fitted{};
  for (int column : kept)
    fitted[static_cast<std::size_t>(kOutputOfColumn[static_cast<std::size_t>(column)])] = true;
  for (Eigen::Index i = 0; i < kParameters; ++i) {
    if (!fitted[static_cast<std::size_t>(i)]) {
      out[i] = kNaN;
      result.covariance.row(i).setConstant(kNaN);
      result.covariance.col(i).setConstant(kNaN);
    }
  }
  std::array<Estimate*, kParameters> estimates{&result.K, &result.R, &result.MU_IA, &result.MU_SA,
                                               &result.S};
  for (Eigen::Index i = 0; i < kParameters; ++i) {
    estimates[static_cast<std::size_t>(i)]->value = out[i];
    estimates[static_cast<std::size_t>(i)]->uncertainty = std::sqrt(result.covariance(i, i));
  }

  // Residuals per segment, in current and in rate.
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Index row = static_cast<Eigen::Index>(k);
    SegmentResidual r;
    r.label = record.segments[k].label;
    r.position = record.segments[k].position;
    r.residual_A = residual[row];
    r.residual_rad_per_s = result.K.value * residual[row];
    r.normalized = weighted ? residual[row] / sigma[row] : kNaN;
    result.residuals.push_back(r);
  }

  // Goodness of fit and plausibility.
  if (result.degrees_of_freedom == 0) {
    result.quality_flags.push_back(
        "no degrees of freedom (as many positions as fitted terms): χ² cannot test the model");
  } else if (weighted && result.chi_square > ChiSquareUpper(result.degrees_of_freedom)) {
    result.quality_flags.push_back(fmt::format(
        "χ² = {:.1f} for {} degrees of freedom is above its 99.9 % point ({:.1f}): the model "
        "does not fit the position means within their uncertainties (restraints that differ "
        "between positions, misalignment, or drift not captured by the batch means)",
        result.chi_square, result.degrees_of_freedom, ChiSquareUpper(result.degrees_of_freedom)));
  }
  AddRateTestNotes(s, record.site, result.quality_flags);
  return result;
}

Figures MultiPositionRateResult::ToFigures() const {
  Figures figures;
  const auto add = [&figures](const char* name, double value, double uncertainty, const char* unit,
                              const char* description) {
    if (std::isnan(value)) return;  // dropped or not fitted
    Figure figure;
    figure.name = name;
    figure.value = value;
    figure.uncertainty = uncertainty;
    figure.unit = unit;
    figure.description = description;
    figures.push_back(figure);
  };
  add("K", DegPerHourPerMilliampere(K.value), DegPerHourPerMilliampere(K.uncertainty), "deg/h/mA",
      "torquer scale factor (least squares)");
  add("R", units::DegreesPerHourFromSi(R.value), units::DegreesPerHourFromSi(R.uncertainty),
      "deg/h", "restraint, one for all positions (least squares)");
  add("MU_IA", units::DegreesPerHourFromSi(MU_IA.value),
      units::DegreesPerHourFromSi(MU_IA.uncertainty), "deg/h",
      "mass unbalance along IA, drift at 1 local g");
  add("MU_SA", units::DegreesPerHourFromSi(MU_SA.value),
      units::DegreesPerHourFromSi(MU_SA.uncertainty), "deg/h",
      "mass unbalance along SA, drift at 1 local g");
  add("S", DegPerHourPerG2(S.value), DegPerHourPerG2(S.uncertainty), "deg/h/g^2",
      "anisoelastic coefficient, per standard g² (g0 = 9.80665 m/s²)");
  return figures;
}

std::string MultiPositionRateResult::Report() const {
  std::string out = "Multi-position rate test, weighted least squares (Kearfott 1967, eq 46-52)\n";
  out += FigureTable(ToFigures());
  out += fmt::format("\nχ² = {:.3g} for {} degrees of freedom; local g = {:.6g} m/s²\n", chi_square,
                     degrees_of_freedom, gravity_mps2);
  if (!dropped_terms.empty()) {
    std::string dropped;
    for (const std::string& term : dropped_terms) dropped += (dropped.empty() ? "" : ", ") + term;
    out += "dropped terms: " + dropped + "\n";
  }
  out += "\nsegments\n";
  out += fmt::format("  {:<40} {:>7} {:>13} {:>10} {:>13} {:>13} {:>8}\n", "segment", "samples",
                     "J [mA]", "1σ [mA]", "resid [mA]", "resid [deg/h]", "resid/σ");
  for (std::size_t k = 0; k < positions.size() && k < residuals.size(); ++k) {
    const PositionMean& p = positions[k];
    const SegmentResidual& r = residuals[k];
    out += fmt::format("  {:<40} {:>7} {:>13.6f} {:>10.6f} {:>13.3e} {:>13.3e} {:>8.2f}\n", p.label,
                       p.samples, Milliampere(p.mean_current_A), Milliampere(p.uncertainty_A),
                       Milliampere(r.residual_A), units::DegreesPerHourFromSi(r.residual_rad_per_s),
                       r.normalized);
  }
  out += QualityFlagText(quality_flags);
  return out;
}

}  // namespace gyrolab::reduction
