#include "gyrolab/reduction/gyro/rate_gyro_mass_unbalance.h"

#include <cmath>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/error.h"
#include "gyrolab/core/units.h"
#include "gyrolab/earth/earth_rate.h"

namespace gyrolab::reduction {

RateGyroMassUnbalanceResult ReduceRateGyroMassUnbalance(
    const records::TestRecord& record, const RateGyroMassUnbalanceOptions& options) {
  Require(std::isfinite(options.sensitivity) && options.sensitivity > 0,
          "rate-gyro mass unbalance sensitivity", "must be > 0 V per rad/s");
  record.Validate();
  const std::string where = record.source.empty() ? "record" : record.source;
  const auto& v = record.Readout(options.output_channel).values;
  const std::size_t m = record.segments.size();
  if (m < 3) {
    throw ReductionError(where +
                         ": the mass-unbalance test needs at least 3 positions about OA, "
                         "found " +
                         std::to_string(m));
  }
  const double s = options.sensitivity;
  const double g = record.site.LocalGravity();
  const Eigen::Vector3d w_n = earth::EarthRateNed(record.site.latitude_rad);
  const Eigen::Vector3d f_n(0, 0, -g);
  Eigen::MatrixXd a(static_cast<Eigen::Index>(m), 3);
  Eigen::VectorXd y(static_cast<Eigen::Index>(m)), sigma(static_cast<Eigen::Index>(m));
  for (std::size_t k = 0; k < m; ++k) {
    const auto& seg = record.segments[k];
    const std::size_t n = seg.end - seg.begin;
    if (n < 2) {
      throw ReductionError(where + ": segment '" + seg.label + "' has fewer than 2 samples");
    }
    double mean = 0, var = 0;
    for (std::size_t i = seg.begin; i < seg.end; ++i) mean += v[i];
    mean /= static_cast<double>(n);
    for (std::size_t i = seg.begin; i < seg.end; ++i) var += (v[i] - mean) * (v[i] - mean);
    var /= static_cast<double>(n - 1);
    const auto& o = seg.orientation;
    const auto r = static_cast<Eigen::Index>(k);
    y[r] = mean - s * w_n.dot(o.ia_n);
    a.row(r) << 1.0, f_n.dot(o.ia_n), f_n.dot(o.sa_n());
    sigma[r] = std::max(std::sqrt(var / static_cast<double>(n)), 1e-12);
  }
  const Eigen::MatrixXd aw = sigma.cwiseInverse().asDiagonal() * a;
  const Eigen::VectorXd yw = y.cwiseQuotient(sigma);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(aw);
  qr.setThreshold(1e-9);
  if (qr.rank() < 3) {
    throw ReductionError(where +
                         ": the positions do not separate the IA and SA unbalances; turn "
                         "the gyro about a horizontal OA through at least 3 positions");
  }
  const Eigen::Vector3d x = qr.solve(yw);
  RateGyroMassUnbalanceResult res;
  res.degrees_of_freedom = static_cast<int>(m) - 3;
  res.chi_square = (aw * x - yw).squaredNorm();
  Eigen::Matrix3d cov = (aw.transpose() * aw).inverse();
  if (res.degrees_of_freedom > 0) cov *= std::max(1.0, res.chi_square / res.degrees_of_freedom);
  res.null_voltage = {x[0], std::sqrt(cov(0, 0))};
  // x1 = S U_s, x2 = S U_i: MU_SA = −U_s g, MU_IA = U_i g.
  res.MU_SA = {-x[1] * g / s, std::sqrt(cov(1, 1)) * g / s};
  res.MU_IA = {x[2] * g / s, std::sqrt(cov(2, 2)) * g / s};
  return res;
}

Figures RateGyroMassUnbalanceResult::ToFigures() const {
  const double unit = units::deg_per_s.si();
  return {
      {"MU_IA", MU_IA.value / unit, "deg/s/g", MU_IA.uncertainty / unit, std::nullopt,
       "mass unbalance along IA (drift at 1 local g)"},
      {"MU_SA", MU_SA.value / unit, "deg/s/g", MU_SA.uncertainty / unit, std::nullopt,
       "mass unbalance along SA (drift at 1 local g)"},
      {"V_null", null_voltage.value, "V", null_voltage.uncertainty, std::nullopt, "pickoff null"},
  };
}

std::string RateGyroMassUnbalanceResult::Report() const {
  return "rate-gyro mass unbalance (360° about OA)\n" + FigureTable(ToFigures()) +
         fmt::format("χ² = {:.4g} with {} degrees of freedom\n", chi_square, degrees_of_freedom);
}

}  // namespace gyrolab::reduction
