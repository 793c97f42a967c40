#include "kinematics/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include "oracles/kdl_oracle.hpp"
#include "robot/urdf_loader.hpp"
#include "test_arms.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::KdlOracle;
using testing::RandomStates;

using testing::Arm;
using testing::joint_names;
using testing::tilted_arm;
using testing::ur3_arm;

TEST(ForwardKinematics, Ur3AtZeroMatchesTheHandDerivedFlangePosition) {
  const RobotModel model = load_robot("ur3");
  KinematicsData data(model);
  calc_forward_kinematics(model, VectorX::Zero(6), data);
  // docs/ur3.md: tool0 at (+0.4569, +0.19425, 0.06655) m in base_link
  EXPECT_TRUE(data.X_RTip.translation().isApprox(Vector3(0.4569, 0.19425, 0.06655), 1e-14))
      << data.X_RTip.translation().transpose();
  // straight up: the flange is above the shoulder, at height d1 + a2 + a3 + d5
  VectorX up(6);
  up << 0, -M_PI / 2, 0, -M_PI / 2, 0, 0;
  calc_forward_kinematics(model, up, data);
  EXPECT_NEAR(data.X_RTip.translation().z(), 0.1519 + 0.24365 + 0.21325 + 0.08535, 1e-14);
}

TEST(ForwardKinematics, TipPoseAndJacobianAgreeWithKdl) {
  for (const Arm& arm : {ur3_arm(), tilted_arm()}) {
    const KdlOracle kdl(arm.urdf_text, joint_names(arm.model), "tool0");
    KinematicsData data(arm.model);
    Jacobian J(6, arm.model.dof());
    RandomStates random(7);
    double worst_p = 0, worst_R = 0, worst_J = 0;
    for (int s = 0; s < 200; ++s) {
      const VectorX q = random.uniform(arm.model.dof(), 3.0);
      calc_forward_kinematics(arm.model, q, data);
      const Eigen::Isometry3d X = kdl.tip_pose(q);
      worst_p = std::max(worst_p, (data.X_RTip.translation() - X.translation()).norm());
      worst_R = std::max(worst_R, (data.X_RTip.linear() - X.linear()).norm());
      calc_tip_jacobian(arm.model, data, Vector3::Zero(), J);
      worst_J = std::max(worst_J, (J - kdl.tip_jacobian(q)).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst_p, 1e-13) << arm.model.name;
    EXPECT_LT(worst_R, 1e-13) << arm.model.name;
    EXPECT_LT(worst_J, 1e-13) << arm.model.name;
  }
}

TEST(ForwardKinematics, TheSixJointFormGivesTheGeneralFormsPosesBitForBit) {
  // the tracker's form (fixed-size angles, the loop unrolled) and the general one, on both test arms
  for (const Arm& arm : {ur3_arm(), tilted_arm()}) {
    if (arm.model.dof() != 6) continue;
    KinematicsData general(arm.model), six(arm.model);
    RandomStates random(21);
    for (int s = 0; s < 100; ++s) {
      const VectorX q = random.uniform(6, 3.0);
      const VectorX c = q.array().cos(), sn = q.array().sin();
      calc_forward_kinematics(arm.model, q, c, sn, general);
      calc_forward_kinematics(Eigen::Matrix<double, 6, 1>(q), Eigen::Matrix<double, 6, 1>(c), Eigen::Matrix<double, 6, 1>(sn), six);
      for (std::size_t b = 0; b < general.X_RB.size(); ++b)
        ASSERT_TRUE(general.X_RB[b].matrix() == six.X_RB[b].matrix()) << arm.model.name << " body " << b << " sample " << s;
      ASSERT_TRUE(general.X_RTip.matrix() == six.X_RTip.matrix()) << arm.model.name << " sample " << s;
    }
  }
}

TEST(ForwardKinematics, JacobianOfAnOffsetPointMatchesFiniteDifferences) {
  for (const Arm& arm : {ur3_arm(), tilted_arm()}) {
    const int n = arm.model.dof();
    const Vector3 p_TipP(0.03, -0.02, 0.12);
    KinematicsData data(arm.model);
    Jacobian J(6, n);
    RandomStates random(11);
    for (int s = 0; s < 20; ++s) {
      const VectorX q = random.uniform(n, 2.5);
      calc_forward_kinematics(arm.model, q, data);
      calc_tip_jacobian(arm.model, data, p_TipP, J);
      const Pose X0 = data.X_RTip;
      const double h = 1e-6;
      for (int i = 0; i < n; ++i) {
        VectorX qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        calc_forward_kinematics(arm.model, qp, data);
        const Pose Xp = data.X_RTip;
        calc_forward_kinematics(arm.model, qm, data);
        const Pose Xm = data.X_RTip;
        const Vector3 v = (Xp * p_TipP - Xm * p_TipP) / (2 * h);
        // angular velocity from the skew part of dR R^T
        const Matrix3 W = (Xp.linear() - Xm.linear()) / (2 * h) * X0.linear().transpose();
        const Vector3 w(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1)));
        EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-8) << arm.model.name << " joint " << i;
        EXPECT_LT((J.col(i).tail<3>() - w).norm(), 1e-8) << arm.model.name << " joint " << i;
      }
    }
  }
}

TEST(ForwardKinematics, FramesPastTheTipFollowTheirFixedJoints) {
  const Arm arm = tilted_arm();
  KinematicsData data(arm.model);
  const VectorX q = RandomStates(3).uniform(6, 2.0);
  calc_forward_kinematics(arm.model, q, data);
  const Pose X_tool_marker = make_pose(Vector3(0, 0, 0.02), Vector3(0, 0, 0.4)) * make_pose(Vector3(0, 0, 0.1));
  const Pose expected = data.X_RTip * X_tool_marker;
  const Pose marker = get_frame_pose(arm.model, data, *arm.model.find_frame("marker"));
  EXPECT_TRUE(marker.isApprox(expected, 1e-14));
}

}  // namespace
}  // namespace wearplace
