#include "io/pose_keys.hpp"

#include <cmath>

#include <fmt/format.h>

namespace wearplace::io {

namespace {

Matrix3 read_quaternion(const YamlNode& node) {
  const std::vector<double> q = node.as_doubles(4);  // x, y, z, w
  const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
  if (std::abs(quat.norm() - 1.0) > 1e-3)
    node.fail(fmt::format("quaternion [x, y, z, w] has norm {:.6g}, not 1", quat.norm()), "normalise it");
  return quat.normalized().toRotationMatrix();
}

}  // namespace

std::optional<Matrix3> read_rotation(const YamlNode& node) {
  const auto rpy = node.find("rpy_deg");
  const auto quat = node.find("quaternion");
  if (rpy && quat) quat->fail("give either rpy_deg or quaternion, not both");
  if (rpy) return rotation_from_rpy(rpy->as_vector3());
  if (quat) return read_quaternion(*quat);
  return std::nullopt;
}

Pose read_pose(const YamlNode& node) {
  Pose X = Pose::Identity();
  X.translation() = node.get_vector3("xyz", Vector3::Zero());
  if (const std::optional<Matrix3> R = read_rotation(node)) X.linear() = *R;
  return X;
}

}  // namespace wearplace::io
