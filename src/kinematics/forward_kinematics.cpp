#include "kinematics/forward_kinematics.hpp"

#include <cmath>

namespace wearplace {

namespace {

// R as an axis map where every entry is within 1e-15 of 0 or +-1 (see KinematicsData::AxisMap)
KinematicsData::AxisMap axis_map_of(const Matrix3& R) {
  KinematicsData::AxisMap map;
  bool used[3] = {false, false, false};
  for (int j = 0; j < 3; ++j) {
    int found = -1;
    for (int i = 0; i < 3; ++i) {
      const double a = std::abs(R(i, j));
      if (a < 1e-15) continue;
      if (std::abs(a - 1.0) >= 1e-15 || found >= 0) return {};
      found = i;
    }
    if (found < 0 || used[found]) return {};
    used[found] = true;
    map.index[j] = found;
    map.sign[j] = R(found, j) > 0 ? 1.0 : -1.0;
  }
  map.exact = true;
  return map;
}

KinematicsData::SparseOffset sparse_offset_of(const Vector3& p) {
  KinematicsData::SparseOffset offset;
  for (int i = 0; i < 3; ++i)
    if (p[i] != 0.0) {
      offset.axis[offset.count] = i;
      offset.value[offset.count] = p[i];
      ++offset.count;
    }
  return offset;
}

}  // namespace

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
    link.turn = axis_map_of(link.R_PJ);
    link.offset = sparse_offset_of(link.p_PJ);
    if (!link.turned) link.turn.exact = true;  // the identity map
    link.mapped = link.revolute && link.about_z && link.turn.exact;
    links.push_back(link);
  }
  const Frame& tip = model.tip();
  tip_body = tip.body;
  X_BTip = tip.X_BF;
  tip_turn = axis_map_of(X_BTip.linear());
  tip_offset = sparse_offset_of(X_BTip.translation());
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

// R B for a fixed rotation B (turn: B as an axis map, where it is one)
inline void turn_by(const Matrix3& R, const KinematicsData::AxisMap& turn, const Matrix3& B, Matrix3& out) {
  if (turn.exact) {
    for (int j = 0; j < 3; ++j) out.col(j) = turn.sign[j] * R.col(turn.index[j]);
  } else {
    out.noalias() = R * B;
  }
}

// R p for a fixed offset p with `offset` its nonzero components (R's columns in a product's order)
inline Vector3 offset_by(const Matrix3& R, const KinematicsData::SparseOffset& offset) {
  Vector3 d = R.col(offset.axis[0]) * offset.value[0];
  for (int i = 1; i < offset.count; ++i) d += R.col(offset.axis[i]) * offset.value[i];
  return d;
}

// body i + 1 = body i * X_PJ * motion(q_i), with c, s the cosine and sine of q_i for a revolute joint
// (rotation and translation composed by hand: the same product as X_P * X_PJ * motion(q), without the
// homogeneous 4 x 4 work of Eigen's Isometry product, nor the products with an identity, a zero or a
// quarter turn)
inline void place_child(const KinematicsData::Link& link, const Pose& X_RP, double q, double c, double s, Pose& X_RC) {
  if (link.mapped) {
    // R_RJ's columns are R_RP's picked and signed: R_RJ Rz(q) straight from them (a sign is exact in
    // any product, so the numbers are those of the general form below)
    const auto R = X_RP.linear();
    const KinematicsData::AxisMap& m = link.turn;
    const auto x = R.col(m.index[0]), y = R.col(m.index[1]);
    X_RC.linear().col(0) = (c * m.sign[0]) * x + (s * m.sign[1]) * y;
    X_RC.linear().col(1) = (c * m.sign[1]) * y - (s * m.sign[0]) * x;
    X_RC.linear().col(2) = m.sign[2] * R.col(m.index[2]);
    if (link.moved) {
      X_RC.translation() = X_RP.translation() + offset_by(R, link.offset);
    } else {
      X_RC.translation() = X_RP.translation();
    }
    return;
  }
  Matrix3 R_RJ;
  if (link.turned) {
    turn_by(X_RP.linear(), link.turn, link.R_PJ, R_RJ);
  } else {
    R_RJ = X_RP.linear();
  }
  Vector3 p_RJ = X_RP.translation();
  if (link.moved) p_RJ += offset_by(X_RP.linear(), link.offset);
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
  Matrix3 R;
  turn_by(X.linear(), data.tip_turn, data.X_BTip.linear(), R);
  data.X_RTip.linear() = R;
  if (data.tip_offset.count > 0) {
    data.X_RTip.translation() = offset_by(X.linear(), data.tip_offset) + X.translation();
  } else {
    data.X_RTip.translation() = X.translation();
  }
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

void calc_forward_kinematics(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& cos_q,
                             const Eigen::Matrix<double, 6, 1>& sin_q, KinematicsData& data) {
  Pose* X = data.X_RB.data();
  const KinematicsData::Link* links = data.links.data();
  X[0].setIdentity();
  for (int i = 0; i < 6; ++i) place_child(links[i], X[i], q[i], cos_q[i], sin_q[i], X[i + 1]);
  place_tip(data);
}

Pose get_frame_pose(const RobotModel& model, const KinematicsData& data, int frame_index) {
  const Frame& frame = model.frames[static_cast<std::size_t>(frame_index)];
  return data.X_RB[static_cast<std::size_t>(frame.body)] * frame.X_BF;
}

namespace {

// the Jacobian's n columns into J (a run-time or a fixed-size matrix)
template <class Out>
inline void tip_jacobian(const KinematicsData& data, int n, const Vector3& p_TipP, Out& J) {
  const Vector3 p_RP = data.X_RTip * p_TipP;
  for (int i = 0; i < n; ++i) {
    const KinematicsData::Link& link = data.links[static_cast<std::size_t>(i)];
    // the child body's frame carries the axis and sits on it
    const Pose& X_RC = data.X_RB[static_cast<std::size_t>(i) + 1];
    const Vector3 axis_R = joint_axis_in_root(link, X_RC);
    if (link.revolute) {
      J.col(i).template head<3>() = axis_R.cross(p_RP - X_RC.translation());
      J.col(i).template tail<3>() = axis_R;
    } else {
      J.col(i).template head<3>() = axis_R;
      J.col(i).template tail<3>().setZero();
    }
  }
}

}  // namespace

void calc_tip_jacobian(const RobotModel& model, const KinematicsData& data, const Vector3& p_TipP,
                       Eigen::Ref<Jacobian> J) {
  tip_jacobian(data, model.dof(), p_TipP, J);
}

void calc_tip_jacobian(const KinematicsData& data, const Vector3& p_TipP, Eigen::Matrix<double, 6, 6>& J) {
  tip_jacobian(data, 6, p_TipP, J);
}

}  // namespace wearplace
