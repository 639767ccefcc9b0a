#pragma once
// Geometry shared by the rotary fixtures (rate table, dividing head): where the table axis
// points, where its zero mark is, how the case is mounted on the platter.
//
//   R_nc(θ) = Exp([δ×]) · R_nt · Rz(θ) · W · R_tc
//
// R_nt: table frame t to NED; its z column is the nominal table axis (`axis_n`), its x column
// the zero mark (`zero_mark_n` made orthogonal to the axis), y = z × x. δ: the axis alignment
// error, a small rotation vector in NED (rad). θ: the table angle about t_z. W = Exp([β u×]),
// u = (cos φ_w, sin φ_w, 0): the platter's wobble, a tilt β of the mounting face fixed in
// the rotating table (once-per-revolution tilt of the case seen from the earth). R_tc: the
// case mounting, columns IA, OA, SA = IA × OA in table axes (default IA along the axis).
#include <string>

#include <Eigen/Core>

namespace gyrolab::lab {

struct TableGeometry {
  Eigen::Vector3d axis_n = Eigen::Vector3d(0, 0, -1);         // table axis in NED (default Up)
  Eigen::Vector3d zero_mark_n = Eigen::Vector3d(1, 0, 0);     // θ = 0 direction (default N)
  Eigen::Vector3d alignment_error = Eigen::Vector3d::Zero();  // δ, rad, NED
  Eigen::Vector3d case_ia_t = Eigen::Vector3d(0, 0, 1);       // IA in table axes
  Eigen::Vector3d case_oa_t = Eigen::Vector3d(1, 0, 0);       // OA in table axes
  double wobble_rad = 0.0;                                    // β
  double wobble_phase_rad = 0.0;                              // φ_w

  // Throws ParameterError naming `where` and the field.
  void Validate(const std::string& where) const;
  Eigen::Matrix3d TableToNed() const;   // Exp([δ×]) R_nt
  Eigen::Matrix3d Wobble() const;       // W
  Eigen::Matrix3d CaseToTable() const;  // R_tc
  // R_nc at table angle θ.
  Eigen::Matrix3d CaseToNed(double table_angle_rad) const;
  // Nominal IA and OA directions in NED at θ = 0 without alignment error or wobble (what a
  // procedure writes into the record's segments).
  Eigen::Vector3d NominalIaNed() const;
  Eigen::Vector3d NominalOaNed() const;
};

// The celestial pole direction in NED at latitude λ: (cos λ, 0, −sin λ), the axis of a
// polar-mounted table (parallel to the earth's rotation).
Eigen::Vector3d PolarAxisNed(double latitude_rad);

}  // namespace gyrolab::lab
