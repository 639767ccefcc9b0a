#include "gyrolab/lab/table_geometry.h"

#include <cmath>

#include <Eigen/Geometry>

#include "gyrolab/core/contracts.h"
#include "gyrolab/core/rotation.h"

namespace gyrolab::lab {
namespace {

bool Unit(const Eigen::Vector3d& v) { return v.allFinite() && std::fabs(v.norm() - 1.0) < 1e-9; }

}  // namespace

void TableGeometry::Validate(const std::string& where) const {
  Require(Unit(axis_n), where + " axis", "must be a unit vector in NED");
  Require(zero_mark_n.allFinite() && zero_mark_n.cross(axis_n).norm() > 1e-3 * zero_mark_n.norm(),
          where + " zero mark", "must be a direction not parallel to the table axis");
  Require(alignment_error.allFinite() && alignment_error.norm() < 0.1,
          where + " axis alignment error", "must be finite and below 0.1 rad");
  Require(Unit(case_ia_t) && Unit(case_oa_t) && std::fabs(case_ia_t.dot(case_oa_t)) < 1e-9,
          where + " case mounting", "IA and OA must be orthogonal unit vectors in table axes");
  Require(std::isfinite(wobble_rad) && std::fabs(wobble_rad) < 0.1, where + " wobble",
          "must be finite and below 0.1 rad");
  Require(std::isfinite(wobble_phase_rad), where + " wobble phase", "must be finite");
}

Eigen::Matrix3d TableGeometry::TableToNed() const {
  Eigen::Matrix3d R;
  R.col(2) = axis_n;
  R.col(0) = (zero_mark_n - zero_mark_n.dot(axis_n) * axis_n).normalized();
  R.col(1) = R.col(2).cross(R.col(0));
  return RotationFromRotationVector(alignment_error) * R;
}

Eigen::Matrix3d TableGeometry::Wobble() const {
  return RotationFromRotationVector(
      wobble_rad * Eigen::Vector3d(std::cos(wobble_phase_rad), std::sin(wobble_phase_rad), 0.0));
}

Eigen::Matrix3d TableGeometry::CaseToTable() const {
  Eigen::Matrix3d R;
  R.col(0) = case_ia_t;
  R.col(1) = case_oa_t;
  R.col(2) = case_ia_t.cross(case_oa_t);
  return R;
}

Eigen::Matrix3d TableGeometry::CaseToNed(double table_angle_rad) const {
  return TableToNed() * Rz(table_angle_rad) * Wobble() * CaseToTable();
}

Eigen::Vector3d TableGeometry::NominalIaNed() const {
  TableGeometry g = *this;
  g.alignment_error.setZero();
  return g.TableToNed() * case_ia_t;
}

Eigen::Vector3d TableGeometry::NominalOaNed() const {
  TableGeometry g = *this;
  g.alignment_error.setZero();
  return g.TableToNed() * case_oa_t;
}

Eigen::Vector3d PolarAxisNed(double latitude_rad) {
  return {std::cos(latitude_rad), 0.0, -std::sin(latitude_rad)};
}

}  // namespace gyrolab::lab
