#include "kinematics/forward_kinematics.hpp"

#include <cmath>

namespace wearplace {

KinematicsData::KinematicsData(const RobotModel& model) : X_RB(model.bodies.size(), Pose::Identity()) {
  for (const Joint& joint : model.joints) {
    Link link;
    link.R_PJ = joint.X_PJ.linear();
    link.p_PJ = joint.X_PJ.translation();
    link.axis_J = joint.axis_J;
    link.revolute = joint.is_revolute();
    link.about_z = joint.axis_J == Vector3::UnitZ();
    link.turned = link.R_PJ != Matrix3::Identity();
    link.moved = link.p_PJ != Vector3::Zero();
    links.push_back(link);
  }
  const Frame& tip = model.tip();
  tip_body = tip.body;
  X_BTip = tip.X_BF;
}

Pose joint_motion(const Joint& joint, double q) {
  Pose X = Pose::Identity();
  if (joint.is_revolute()) {
    X.linear() = Eigen::AngleAxisd(q, joint.axis_J).toRotationMatrix();
  } else {
    X.translation() = q * joint.axis_J;
  }
  return X;
}

namespace {

// body i + 1 = body i * X_PJ * motion(q_i), with c, s the cosine and sine of q_i for a revolute joint
// (rotation and translation composed by hand: the same product as X_P * X_PJ * motion(q), without the
// homogeneous 4 x 4 work of Eigen's Isometry product, nor the products with an identity or a zero)
inline void place_child(const KinematicsData::Link& link, const Pose& X_RP, double q, double c, double s, Pose& X_RC) {
  Matrix3 R_RJ;
  if (link.turned) {
    R_RJ = X_RP.linear() * link.R_PJ;
  } else {
    R_RJ = X_RP.linear();
  }
  Vector3 p_RJ = X_RP.translation();
  if (link.moved) p_RJ += X_RP.linear() * link.p_PJ;
  if (link.revolute && link.about_z) {
    // about z of the joint frame (every joint of most URDFs): R_RJ Rz(q) turns two columns
    X_RC.linear().col(0) = c * R_RJ.col(0) + s * R_RJ.col(1);
    X_RC.linear().col(1) = c * R_RJ.col(1) - s * R_RJ.col(0);
    X_RC.linear().col(2) = R_RJ.col(2);
    X_RC.translation() = p_RJ;
  } else if (link.revolute) {
    X_RC.linear() = R_RJ * rotation_about(link.axis_J, c, s);
    X_RC.translation() = p_RJ;
  } else {
    X_RC.linear() = R_RJ;
    X_RC.translation() = p_RJ + R_RJ * (q * link.axis_J);
  }
}

// the tip frame's pose from its body's (the Isometry product, by its parts)
inline void place_tip(KinematicsData& data) {
  const Pose& X = data.X_RB[static_cast<std::size_t>(data.tip_body)];
  data.X_RTip.linear() = X.linear() * data.X_BTip.linear();
  data.X_RTip.translation() = X.linear() * data.X_BTip.translation() + X.translation();
}

}  // namespace

void calc_forward_kinematics(const RobotModel& model, const Eigen::Ref<const VectorX>& q, KinematicsData& data) {
  data.X_RB[0].setIdentity();  // body 0 is the root itself
  for (int i = 0; i < model.dof(); ++i) {
    const KinematicsData::Link& link = data.links[static_cast<std::size_t>(i)];
    place_child(link, data.X_RB[static_cast<std::size_t>(i)], q[i], link.revolute ? std::cos(q[i]) : 1.0,
                link.revolute ? std::sin(q[i]) : 0.0, data.X_RB[static_cast<std::size_t>(i) + 1]);
  }
  place_tip(data);
}

void calc_forward_kinematics(const RobotModel& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& cos_q,
                             const Eigen::Ref<const VectorX>& sin_q, KinematicsData& data) {
  data.X_RB[0].setIdentity();
  for (int i = 0; i < model.dof(); ++i)
    place_child(data.links[static_cast<std::size_t>(i)], data.X_RB[static_cast<std::size_t>(i)], q[i], cos_q[i], sin_q[i],
                data.X_RB[static_cast<std::size_t>(i) + 1]);
  place_tip(data);
}

Pose get_frame_pose(const RobotModel& model, const KinematicsData& data, int frame_index) {
  const Frame& frame = model.frames[static_cast<std::size_t>(frame_index)];
  return data.X_RB[static_cast<std::size_t>(frame.body)] * frame.X_BF;
}

void calc_tip_jacobian(const RobotModel& model, const KinematicsData& data, const Vector3& p_TipP,
                       Eigen::Ref<Jacobian> J) {
  const Vector3 p_RP = data.X_RTip * p_TipP;
  for (int i = 0; i < model.dof(); ++i) {
    const KinematicsData::Link& link = data.links[static_cast<std::size_t>(i)];
    // the child body's frame carries the axis and sits on it
    const Pose& X_RC = data.X_RB[static_cast<std::size_t>(i) + 1];
    const Vector3 axis_R = joint_axis_in_root(link, X_RC);
    if (link.revolute) {
      J.col(i).head<3>() = axis_R.cross(p_RP - X_RC.translation());
      J.col(i).tail<3>() = axis_R;
    } else {
      J.col(i).head<3>() = axis_R;
      J.col(i).tail<3>().setZero();
    }
  }
}

}  // namespace wearplace
