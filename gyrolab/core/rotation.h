#pragma once
// Frames and rotations on Eigen: elementary rotations, direction cosine matrices (DCM),
// quaternions, aerospace Euler angles, rotation vectors, re-orthonormalisation, and the
// local-level direction codes a lab sheet uses ("IA North, SRA Down").
//
// Conventions (the same everywhere in gyrolab; see docs/reference/frames.md):
//   - R_ab maps b-frame components of a vector to a-frame components: v_a = R_ab · v_b. Its
//     columns are b's axes resolved in a. R_ba = R_abᵀ, and R_ac = R_ab · R_bc.
//   - Quaternions are Hamilton (i² = j² = k² = ijk = -1), scalar first: q = w + x i + y j + z k.
//     q_ab has the meaning of R_ab: v_a = q_ab ⊗ v_b ⊗ q_ab*, and q_ac = q_ab ⊗ q_bc. This is
//     Eigen's Quaternion (construct as Eigen::Quaterniond(w, x, y, z); Eigen stores x, y, z, w
//     in memory, so do not use coeffs() for I/O).
//   - Rx(α), Ry(α), Rz(α) are right-handed rotations by α about x, y, z: Rx(α) is R_ab for a
//     frame b obtained by turning frame a by +α about their common x axis (the right-hand
//     rule), equivalently it turns a vector by +α about x within one frame.
//   - n is local level NED (x North, y East, z Down); b is body (x forward, y right, z down).
//     Euler angles are aerospace yaw ψ, pitch θ, roll φ (z-y-x intrinsic): b is n turned by ψ
//     about z (Down), then by θ about the new y, then by φ about the new x, so
//         R_nb = Rz(ψ) · Ry(θ) · Rx(φ)
//       = | cθcψ   sφsθcψ − cφsψ   cφsθcψ + sφsψ |
//         | cθsψ   sφsθsψ + cφcψ   cφsθsψ − sφcψ |
//         | −sθ    sφcθ            cφcθ          |
//     Positive yaw turns the nose East from North, positive pitch raises the nose, positive
//     roll lowers the right wing. Ranges returned: φ, ψ in (−π, π], θ in [−π/2, π/2].
//   - Angles are radians (lower them from units::Angle at the boundary with .in(rad)).
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

namespace gyrolab {

// Right-handed elementary rotations (see the conventions above):
//   Rx(α) = |1 0 0; 0 c −s; 0 s c|,  Ry(α) = |c 0 s; 0 1 0; −s 0 c|,  Rz(α) = |c −s 0; s c 0; 0 0
//   1|
// with c = cos α, s = sin α.
Eigen::Matrix3d Rx(double angle);
Eigen::Matrix3d Ry(double angle);
Eigen::Matrix3d Rz(double angle);

// R_nb = Rz(yaw) · Ry(pitch) · Rx(roll), the DCM from body to NED of aerospace Euler angles.
Eigen::Matrix3d DcmFromEuler(double roll, double pitch, double yaw);

// (roll φ, pitch θ, yaw ψ) of R_nb = Rz(ψ) Ry(θ) Rx(φ), the inverse of DcmFromEuler:
//   θ = atan2(−R₂₀, √(R₂₁² + R₂₂²)),  φ = atan2(R₂₁, R₂₂),  ψ = atan2(R₁₀, R₀₀).
// Gimbal lock: when cos θ = √(R₂₁² + R₂₂²) < kGimbalLockCosPitch only ψ − φ (θ = +π/2) or
// ψ + φ (θ = −π/2) is defined. Then the result is deterministic: φ = 0, θ = ±π/2 exactly, and
//   ψ = atan2(−R₀₁, R₁₁),
// which reproduces R to about √ε. `dcm` should be a rotation (see Orthonormalize).
Eigen::Vector3d EulerFromDcm(const Eigen::Matrix3d& dcm);

// cos θ below which EulerFromDcm treats the attitude as gimbal-locked: √ε ≈ 1.5e-8 (pitch
// within 1.5e-8 rad of ±90°). At this threshold the roundoff amplification of the general
// formulas, ε / cos θ, equals the reconstruction error of the locked branch, ~cos θ.
inline constexpr double kGimbalLockCosPitch = 1.4901161193847656e-08;

// The unit quaternion q with DcmFromQuaternion(q) = R (Eigen's Shepperd-type conversion, stable
// for every rotation), normalised, in the hemisphere w ≥ 0; for an exact half turn (w = 0) the
// first non-zero of x, y, z is positive. Near a half turn, roundoff in R can still pick either
// sign (q and −q are the same rotation).
Eigen::Quaterniond QuaternionFromDcm(const Eigen::Matrix3d& dcm);

// R(q) for the normalised q: R = (w² − |v|²) I + 2 v vᵀ + 2 w [v×], v = (x, y, z).
// q must be non-zero.
Eigen::Matrix3d DcmFromQuaternion(const Eigen::Quaterniond& q);

// The cross-product matrix [v×]: Skew(v) · u = v × u,
//   [v×] = | 0 −v_z v_y ; v_z 0 −v_x ; −v_y v_x 0 |.
Eigen::Matrix3d Skew(const Eigen::Vector3d& v);

// Rodrigues' formula: the rotation by θ = |φ| about the unit axis φ/θ,
//   R = exp([φ×]) = I + (sin θ / θ) [φ×] + ((1 − cos θ) / θ²) [φ×]²,
// with (1 − cos θ) evaluated as 2 sin²(θ/2), and Taylor series to θ⁴ below θ = 1e-4.
// As R_ab, it is the DCM of a frame b turned from a by θ about φ (same components in a and b).
Eigen::Matrix3d RotationFromRotationVector(const Eigen::Vector3d& rotation_vector);

// The inverse of RotationFromRotationVector (matrix logarithm): the rotation vector φ with
// |φ| in [0, π] and exp([φ×]) = R. Computed from q = QuaternionFromDcm(R) (w ≥ 0) as
//   φ = 2 atan2(|v|, w) · v / |v|,
// which is accurate near 0 and near π (at exactly π the sign of φ is QuaternionFromDcm's).
Eigen::Vector3d RotationVectorFromRotation(const Eigen::Matrix3d& dcm);

// The rotation nearest to m in the Frobenius norm (orthogonal Procrustes): with the SVD
// m = U Σ Vᵀ, R = U · diag(1, 1, det(U Vᵀ)) · Vᵀ, so det R = +1 even if m is a reflection.
// Use it to remove the drift of long products of DCMs. m must be finite.
Eigen::Matrix3d Orthonormalize(const Eigen::Matrix3d& m);

// True when m is finite, max |(mᵀm − I)ᵢⱼ| ≤ tol and |det m − 1| ≤ tol.
bool IsRotation(const Eigen::Matrix3d& m, double tol);

// NED unit vector of a one-letter direction code, upper or lower case:
//   N = (1,0,0), E = (0,1,0), S = (−1,0,0), W = (0,−1,0), D = (0,0,1), U = (0,0,−1).
// Throws ParameterError for any other character.
Eigen::Vector3d DirectionNed(char code);

// NED unit vector of "N", "North", "E", "East", "S", "South", "W", "West", "U", "Up", "D",
// "Down", compared case-insensitively and exactly (no surrounding blanks); nullopt otherwise.
std::optional<Eigen::Vector3d> ParseDirectionNed(std::string_view name);

// "North", "East", "South", "West", "Up" or "Down" when v (of any positive length) points
// along that NED axis, i.e. every component of v/|v| is within kCardinalTolerance of the
// axis; otherwise v's components as "(x, y, z)" with 6 significant figures.
std::string DirectionName(const Eigen::Vector3d& v);

// Tolerance of DirectionName on the components of the unit vector (≈ angle in rad). It
// absorbs the roundoff of a few rotations (~1e-15) but not a real misalignment (1 µrad).
inline constexpr double kCardinalTolerance = 1e-9;

}  // namespace gyrolab
