#include "core/spatial.hpp"

#include <cmath>

namespace wearplace {

Matrix3 rotation_from_vector(const Vector3& rv) {
  const double angle = rv.norm();
  return angle > 0 ? Matrix3(Eigen::AngleAxisd(angle, rv / angle)) : Matrix3::Identity();
}

Matrix3 rotation_from_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vector3::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3::UnitY()) *
          Eigen::AngleAxisd(roll, Vector3::UnitX()))
      .toRotationMatrix();
}

Pose make_pose(const Vector3& p, const Vector3& rpy) {
  Pose X = Pose::Identity();
  X.linear() = rotation_from_rpy(rpy);
  X.translation() = p;
  return X;
}

namespace {
// inertia of a point mass m at offset d about the origin: m (|d|^2 E - d d^T)
Matrix3 point_inertia(double m, const Vector3& d) {
  return m * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose());
}
}  // namespace

Matrix3 MassProperties::inertia_about_origin() const { return I_Bcm + point_inertia(mass, p_BoBcm); }

MassProperties MassProperties::expressed_in(const Pose& X_AB) const {
  const Matrix3 R_AB = X_AB.linear();
  return {mass, X_AB * p_BoBcm, R_AB * I_Bcm * R_AB.transpose()};
}

MassProperties MassProperties::combined_with(const MassProperties& other) const {
  const double m = mass + other.mass;
  if (m == 0.0) return {0.0, Vector3::Zero(), I_Bcm + other.I_Bcm};
  const Vector3 com = (mass * p_BoBcm + other.mass * other.p_BoBcm) / m;
  const Matrix3 I = I_Bcm + point_inertia(mass, p_BoBcm - com) + other.I_Bcm +
                    point_inertia(other.mass, other.p_BoBcm - com);
  return {m, com, I};
}

}  // namespace wearplace
