#pragma once
// Forward kinematics of every body and frame, and the geometric Jacobian of a point on the tip.
//
// Model/data split: the RobotModel is shared and immutable; a KinematicsData is per thread and is
// reused across calls without allocating.

#include <vector>

#include "core/spatial.hpp"
#include "robot/robot_model.hpp"

namespace wearplace {

// 6 x N Jacobian: rows 0-2 map qdot to the linear velocity of a point, rows 3-5 to the angular velocity,
// both expressed in the robot's root frame R.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

struct KinematicsData {
  explicit KinematicsData(const RobotModel& model);
  std::vector<Pose, Eigen::aligned_allocator<Pose>> X_RB;  // pose of each body in the root frame
  Pose X_RTip = Pose::Identity();                          // pose of the tip frame in the root frame

  // A fixed rotation that turns axes onto axes (a URDF rpy of multiples of pi/2): column j is
  // sign[j] times axis index[j]. URDFs write pi/2 to 17 digits, whose cosine is 6e-17, not 0: entries
  // within 1e-15 of 0 or +-1 are taken as exact, a change below the rounding of any product with them.
  // R_A B is then R_A's columns picked and signed: no arithmetic.
  struct AxisMap {
    bool exact = false;  // the rotation is such a map
    int index[3] = {0, 1, 2};
    double sign[3] = {1.0, 1.0, 1.0};
  };
  // A fixed offset with its nonzero components listed: R p is the sum of those columns of R, in the
  // order of a matrix product, so the numbers are the same as R * p's
  struct SparseOffset {
    int count = 0;
    int axis[3] = {0, 1, 2};
    double value[3] = {0.0, 0.0, 0.0};
  };

  // How joint i places its child body, taken from the (immutable) model when the data is made, with
  // the cases that need no arithmetic marked: a joint frame not turned or not moved from its parent's
  // (skipping a product with an identity or a zero leaves every number as it was), an axis along z, a
  // frame turned by quarter turns
  struct Link {
    Matrix3 R_PJ = Matrix3::Identity();
    Vector3 p_PJ = Vector3::Zero();
    Vector3 axis_J = Vector3::UnitZ();
    bool revolute = true;
    bool about_z = true;   // axis_J is exactly z
    bool turned = false;   // R_PJ is not exactly the identity
    bool moved = false;    // p_PJ is not exactly zero
    AxisMap turn;          // R_PJ as an axis map, where it is one
    SparseOffset offset;   // p_PJ
    bool mapped = false;   // revolute about z with R_PJ the identity or an axis map (turn): no product
  };
  std::vector<Link> links;  // per joint
  int tip_body = 0;
  Pose X_BTip = Pose::Identity();  // the tip frame in its body
  AxisMap tip_turn;                // X_BTip's rotation as an axis map, where it is one
  SparseOffset tip_offset;         // X_BTip's translation
};

// Pose of joint i's child body relative to the joint frame J for position q_i.
Pose joint_motion(const Joint& joint, double q);

// Poses of every body and of the tip for joint positions q (rad, m).
void calc_forward_kinematics(const RobotModel& model, const Eigen::Ref<const VectorX>& q, KinematicsData& data);
// The same with the cosines and sines of q given (revolute joints; ignored for prismatic ones): the
// trigonometric calls are most of the work, and the UR closed form has them already. The caller vouches
// that they are those of q; the two forms agree to rounding.
void calc_forward_kinematics(const RobotModel& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& cos_q,
                             const Eigen::Ref<const VectorX>& sin_q, KinematicsData& data);
// The same for an arm of 6 joints (`data` made for it): the loop unrolled, the same numbers.
void calc_forward_kinematics(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& cos_q,
                             const Eigen::Matrix<double, 6, 1>& sin_q, KinematicsData& data);

// Joint i's axis in the root frame from its child body's pose X_RC (the axis is fixed in that body):
// a column of the rotation for the usual z axis, no product.
inline Vector3 joint_axis_in_root(const KinematicsData::Link& link, const Pose& X_RC) {
  if (link.about_z) return X_RC.linear().col(2);
  return X_RC.linear() * link.axis_J;
}

// Pose of any frame (URDF link) in the root frame; needs calc_forward_kinematics first.
Pose get_frame_pose(const RobotModel& model, const KinematicsData& data, int frame_index);

// Geometric Jacobian of the point p_TipP (given in the tip frame) in the root frame; needs
// calc_forward_kinematics first. J must be 6 x dof.
void calc_tip_jacobian(const RobotModel& model, const KinematicsData& data, const Vector3& p_TipP,
                       Eigen::Ref<Jacobian> J);
// The same for an arm of 6 joints (`data` made for it), into a fixed-size matrix: the loop unrolled,
// the same numbers
void calc_tip_jacobian(const KinematicsData& data, const Vector3& p_TipP, Eigen::Matrix<double, 6, 6>& J);

}  // namespace wearplace
