// The closed form of arms with a spherical wrist, on real industrial arms from their description
// packages (tests/data/robots): every branch's forward kinematics gives the pose back, one branch is the
// configuration the pose came from, and the numeric solver from a nearby seed lands on one of them.

#include "kinematics/wrist_ik.hpp"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "robot/urdf_loader.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::source_path;

RobotModel load_real(const std::string& file, const std::map<std::string, RobotLoadOptions::HeldValue>& locked = {}) {
  RobotLoadOptions options;
  options.use_ros_package_path = false;
  options.locked_joints = locked;
  return load_robot(source_path("tests/data/robots/" + file), options);
}

double angle_distance(const JointVector& a, const JointVector& b) {
  double d = 0.0;
  for (Eigen::Index j = 0; j < a.size(); ++j) d = std::max(d, std::abs(std::remainder(a[j] - b[j], 2.0 * M_PI)));
  return d;
}

double pose_error(const Pose& a, const Pose& b) {
  const Eigen::AngleAxisd turn(a.linear().transpose() * b.linear());
  return std::max((a.translation() - b.translation()).norm(), std::abs(turn.angle()));
}

// (and a 7-axis arm held at one value of its free joint: the KUKA iiwa with joint 3 at 0 has the
// structure, as a search over its redundancy holds it)
TEST(WristIk, EveryBranchGivesThePoseBackOnRealIndustrialArms) {
  const std::vector<RobotModel> models = {load_real("abb_irb2400_support/urdf/irb2400.urdf"), load_real("kuka_kr16_support/urdf/kr16_2.urdf"),
                                          load_real("fanuc_lrmate200id_support/urdf/lrmate200id.urdf"),
                                          load_real("kuka_lbr_iiwa_support/urdf/lbr_iiwa_14_r820.urdf", {{"joint_a3", {0.0, true}}})};
  for (const RobotModel& model : models) {
    SCOPED_TRACE(model.name);
    const std::optional<WristGeometry> g = detect_wrist_geometry(model);
    ASSERT_TRUE(g.has_value());
    EXPECT_LT(g->deviation, 1e-12);
    KinematicsData fk(model);
    testing::RandomStates random(2014);
    std::vector<IkSolution> solutions;
    int poses = 0, branches = 0, numeric_found = 0;
    double worst = 0.0, worst_numeric = 0.0;
    for (int s = 0; s < 300; ++s) {
      JointVector q = random.uniform(6, M_PI);
      for (int j = 0; j < 6; ++j) {
        const Joint& joint = model.joints[static_cast<std::size_t>(j)];
        q[j] = std::max(joint.q_min, std::min(joint.q_max, q[j]));
      }
      if (std::abs(std::sin(q[4])) < 1e-3) continue;  // (the wrist singularity has a family of solutions)
      calc_forward_kinematics(model, q, fk);
      const Pose X = fk.X_RTip;
      solve_wrist_ik(*g, X, solutions);
      ASSERT_FALSE(solutions.empty()) << s;
      ++poses;
      double nearest = INFINITY;
      for (const IkSolution& sol : solutions) {
        calc_forward_kinematics(model, sol.q, fk);
        worst = std::max(worst, pose_error(fk.X_RTip, X));
        nearest = std::min(nearest, angle_distance(sol.q, q));
        ++branches;
      }
      EXPECT_LT(nearest, 1e-9) << "the configuration the pose came from is not among the branches, pose " << s;
      // the numeric solver from a seed 0.02 rad away converges to one of the branches
      const JointVector seed = q + 0.02 * random.uniform(6, 1.0);
      if (const std::optional<VectorX> numeric = solve_numeric_ik(model, X, VectorX(seed))) {
        double d = INFINITY;
        for (const IkSolution& sol : solutions) d = std::min(d, angle_distance(sol.q, JointVector(*numeric)));
        // (the numeric solver stops at 1e-10 m / 1e-9 rad of the pose; near-singular poses magnify that in q)
        EXPECT_LT(d, 1e-6) << s;
        worst_numeric = std::max(worst_numeric, d);
        ++numeric_found;
      }
    }
    std::printf("[ figures  ] %s: %d poses, %d branches, worst pose error %.2g, the numeric solver on a branch at %d (to %.2g rad)\n",
                model.name.c_str(), poses, branches, worst, numeric_found, worst_numeric);
    EXPECT_LT(worst, 1e-10);
    EXPECT_GT(static_cast<double>(branches) / poses, 4.0);
    EXPECT_GT(numeric_found, poses / 2);
  }
}

TEST(WristIk, ArmsWithoutASphericalWristAreNotTaken) {
  EXPECT_FALSE(detect_wrist_geometry(load_robot("ur3")).has_value());
  EXPECT_FALSE(detect_wrist_geometry(load_robot(source_path("tests/data/tilted_arm.urdf"))).has_value());
  // the iiwa with joint 3 held off 0: axes 2 and 4 are no longer parallel
  EXPECT_FALSE(detect_wrist_geometry(load_real("kuka_lbr_iiwa_support/urdf/lbr_iiwa_14_r820.urdf", {{"joint_a3", {0.5, true}}})).has_value());
}

}  // namespace
}  // namespace wearplace
