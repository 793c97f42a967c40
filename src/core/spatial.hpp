#pragma once
// Spatial vocabulary shared by every module: poses, rotations from roll-pitch-yaw, wrenches.
// Monogram notation (Drake): X_AB is the pose of frame B in frame A, p_AB the position of B's origin
// in A, R_AB the rotation. SI units, radians.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wearplace {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Pose = Eigen::Isometry3d;
using VectorX = Eigen::VectorXd;
// Joint-space vectors stored inline (no heap allocation), for the per-sample data of the inner loops:
// up to kMaxJointVector joints.
inline constexpr int kMaxJointVector = 8;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJointVector, 1>;

// Rotation from fixed-axis roll, pitch, yaw (rad): R = Rz(yaw) Ry(pitch) Rx(roll), the URDF convention.
Matrix3 rotation_from_rpy(double roll, double pitch, double yaw);
inline Matrix3 rotation_from_rpy(const Vector3& rpy) { return rotation_from_rpy(rpy.x(), rpy.y(), rpy.z()); }
// A rotation vector (axis times angle, rad; UR's rx, ry, rz) as a rotation matrix; identity for zero.
Matrix3 rotation_from_vector(const Vector3& rv);

// An angle in (-pi, pi] (rad). Inline: it sits in the inner loops of inverse kinematics; std::remainder
// is exact but several times slower.
inline double wrap_to_pi(double a) {
  if (a > -M_PI && a <= M_PI) return a;
  a -= 2.0 * M_PI * std::floor((a + M_PI) / (2.0 * M_PI));  // [-pi, pi)
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

// Rotation about the unit axis k by the angle whose cosine and sine are c and s: Rodrigues'
// c I + s [k]x + (1 - c) k k^T. Inline: forward and inverse kinematics call it per joint and sample, and
// where the cosine and sine are known already (the closed form has them without a trigonometric call)
// this is all the work.
inline Matrix3 rotation_about(const Vector3& k, double c, double s) {
  Matrix3 R = (1.0 - c) * (k * k.transpose());
  R.diagonal().array() += c;
  R(0, 1) -= s * k.z();
  R(1, 0) += s * k.z();
  R(0, 2) += s * k.y();
  R(2, 0) -= s * k.y();
  R(1, 2) -= s * k.x();
  R(2, 1) += s * k.x();
  return R;
}
// The same by `angle` (rad); an Eigen angle-axis conversion costs more.
inline Matrix3 rotation_about(const Vector3& k, double angle) { return rotation_about(k, std::cos(angle), std::sin(angle)); }

// Pose from a translation (m) and roll-pitch-yaw (rad).
Pose make_pose(const Vector3& p, const Vector3& rpy = Vector3::Zero());

// A force and a moment acting on a body, both expressed in one frame, the moment about one point.
struct Wrench {
  Vector3 force = Vector3::Zero();   // N
  Vector3 torque = Vector3::Zero();  // N m
  bool is_zero() const { return force.isZero(0.0) && torque.isZero(0.0); }
};

// Mass properties of a rigid body in its own frame B.
struct MassProperties {
  double mass = 0.0;                   // kg
  Vector3 p_BoBcm = Vector3::Zero();   // centre of mass in B (m)
  Matrix3 I_Bcm = Matrix3::Zero();     // inertia about the centre of mass, B's axes (kg m^2)

  // inertia about B's origin, B's axes (parallel-axis theorem)
  Matrix3 inertia_about_origin() const;
  // the same body seen from frame A, given X_AB
  MassProperties expressed_in(const Pose& X_AB) const;
  // two bodies in one frame as one
  MassProperties combined_with(const MassProperties& other) const;
};

}  // namespace wearplace
