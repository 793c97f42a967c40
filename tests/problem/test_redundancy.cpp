// A 7-axis arm's redundancy (robot.redundancy): each free value is the arm with that joint locked there
// (forward kinematics against the whole arm's), the values sampled over a range as computed by hand,
// the branch prefixes, and every way of asking for it wrongly, on real arms (KUKA iiwa 14, Franka Panda).

#include "problem/arms.hpp"

#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "real_robots.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

std::string study_text(const std::string& robot, const std::string& search = "") {
  return fmt::format(R"(name: seven
{}
simulation: {{collisions: false}}
trajectories:
  - {{name: A1, path: {}, speed: 0.1}}
search:
  spacing: 0.1
  region: {{min: [-0.1, -0.1, -0.9], max: [0.1, 0.1, -0.7]}}
{})",
                     robot, testing::source_path("examples/paths/A.yaml"), search);
}

std::unique_ptr<PreparedProblem> prepared(const std::string& robot, const std::string& search = "") {
  return prepare_problem(parse_study(study_text(robot, search), "study.yaml", testing::source_path(".")));
}

std::string error_of(const std::string& robot, const std::string& search = "") {
  return testing::input_error_message([&] { prepared(robot, search); });
}

TEST(Redundancy, EachFreeValueIsTheArmWithThatJointLockedThere) {
  const auto p = prepared(testing::iiwa14_robot("  redundancy: {free_joint: joint_a3, values_deg: [-30, 0, 30]}"));
  ASSERT_EQ(p->model.dof(), 7);
  ASSERT_EQ(p->arms.size(), 3u);
  const std::vector<std::string> prefixes = {"j3=-30/", "j3=0/", "j3=+30/"};
  KinematicsData whole(p->model);
  testing::RandomStates random(7);
  for (std::size_t a = 0; a < p->arms.size(); ++a) {
    const ArmVariant& arm = p->arms[a];
    SCOPED_TRACE(arm.prefix);
    EXPECT_EQ(arm.prefix, prefixes[a]);
    EXPECT_EQ(arm.held, 2);
    EXPECT_NEAR(arm.value, (static_cast<double>(a) - 1.0) * 30 * M_PI / 180, 1e-15);
    ASSERT_EQ(arm.model.dof(), 6);
    KinematicsData held(arm.model);
    for (int s = 0; s < 50; ++s) {
      const JointVector q6 = random.uniform(6, 2.0);
      JointVector q7;
      arm.expand(q6, arm.value, q7);
      ASSERT_EQ(q7.size(), 7);
      EXPECT_EQ(q7[2], arm.value);
      calc_forward_kinematics(arm.model, q6, held);
      calc_forward_kinematics(p->model, q7, whole);
      EXPECT_LT((held.X_RTip.matrix() - whole.X_RTip.matrix()).norm(), 1e-12);
    }
  }
  // with joint 3 at 0 the iiwa is an arm of the industrial structure (axes 2 and 4 parallel, a
  // spherical wrist): the closed form; off 0 it is not, and the numeric solver follows it
  EXPECT_FALSE(p->arms[0].wrist.has_value());
  EXPECT_TRUE(p->arms[1].wrist.has_value());
  EXPECT_FALSE(p->arms[2].wrist.has_value());
  EXPECT_FALSE(p->arms[1].ur.has_value());
}

// values over the range: the centres of N equal parts, rounded to whole degrees (or millimetres)
TEST(Redundancy, SampledValuesAreTheCentresOfEqualPartsOfTheRange) {
  Joint revolute;
  revolute.q_min = -2.8973;  // the Panda's joint 3: +-166.0 deg
  revolute.q_max = 2.8973;
  // step 331.99 / 7 = 47.43 deg: -142.28, -94.86, -47.43, 0, ...
  std::vector<double> deg;
  for (const double v : free_joint_samples(revolute, 7)) deg.push_back(v * 180 / M_PI);
  const std::vector<double> expected = {-142, -95, -47, 0, 47, 95, 142};
  ASSERT_EQ(deg.size(), expected.size());
  for (std::size_t i = 0; i < deg.size(); ++i) EXPECT_NEAR(deg[i], expected[i], 1e-12);
  Joint continuous;
  continuous.type = JointType::kContinuous;
  std::vector<double> turn;
  for (const double v : free_joint_samples(continuous, 4)) turn.push_back(v * 180 / M_PI);
  EXPECT_EQ(turn.size(), 4u);
  for (std::size_t i = 0; i < turn.size(); ++i) EXPECT_NEAR(turn[i], -135.0 + 90.0 * static_cast<double>(i), 1e-12);
  Joint track;
  track.type = JointType::kPrismatic;
  track.q_min = 0.0;
  track.q_max = 0.5;
  const std::vector<double> m = free_joint_samples(track, 2);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m[0], 0.125, 1e-15);
  EXPECT_NEAR(m[1], 0.375, 1e-15);
  EXPECT_EQ(held_prefix(0, track, 0.125), "j1=+0.125m/");
  EXPECT_EQ(held_prefix(2, revolute, -0.0), "j3=0/");
  EXPECT_EQ(held_prefix(2, revolute, -47 * M_PI / 180), "j3=-47/");
  // a narrow range gives each rounded value once
  Joint narrow;
  narrow.q_min = -0.01;
  narrow.q_max = 0.01;
  EXPECT_EQ(free_joint_samples(narrow, 5).size(), 1u);
}

// no robot.redundancy: the chain's third joint at 7 values over its range, and a note that says so
TEST(Redundancy, ASevenAxisArmWithoutRedundancyHoldsItsThirdJointAtSevenValues) {
  const auto p = prepared(testing::panda_robot());
  ASSERT_EQ(p->arms.size(), 7u);
  EXPECT_EQ(p->arms.front().prefix, "j3=-142/");
  EXPECT_EQ(p->arms.back().prefix, "j3=+142/");
  bool noted = false;
  for (const Diagnostic& d : p->diagnostics.items())
    noted = noted || d.message.find("joint 3 'panda_joint3' is held at 7 values over its range (-142, -95, -47, 0, +47, +95, +142 deg)") !=
                         std::string::npos;
  EXPECT_TRUE(noted);
  const auto four = prepared(testing::panda_robot("  redundancy: {free_joint: panda_joint7, samples: 4}"));
  ASSERT_EQ(four->arms.size(), 4u);
  EXPECT_EQ(four->arms[0].held, 6);
  EXPECT_EQ(four->arms[0].prefix.substr(0, 3), "j7=");
}

TEST(Redundancy, EveryWrongWayToAskForItIsAnErrorThatSaysHow) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {testing::iiwa14_robot("  redundancy: {free_joint: joint_3, values_deg: [0]}"),
       "'robot.redundancy': free_joint: no joint 'joint_3' on the chain (did you mean 'joint_a3'?)"},
      {testing::iiwa14_robot("  redundancy: {free_joint: joint_a3, values_deg: [0, 200]}"),
       "'robot.redundancy': 200 deg is outside the limits of 'joint_a3' [-169.985, 169.985] deg"},
      {testing::iiwa14_robot("  redundancy: {free_joint: joint_a3, values_m: [0.1]}"), "'robot.redundancy': values_m for the revolute joint 'joint_a3'"},
      {testing::iiwa14_robot("  redundancy: {values_deg: [0], samples: 3}"), "give one of values_deg, values_m (a prismatic free joint) or samples"},
      {testing::iiwa14_robot("  redundancy: {samples: 0}"), "'robot.redundancy.samples': must be 1 to 64, got 0"},
      {testing::iiwa14_robot("  redundancy: {values_deg: []}"), "'robot.redundancy.values_deg': a list of one or more values"},
      {testing::iiwa14_robot("  redundancy: {values_deg: [10, 10]}"), "10 is given twice"},
      {testing::iiwa14_robot("  redundancy: {free: joint_a3}"), "free"},
      {fmt::format("robot:\n  urdf: {}\n  tip: panda_hand_tcp\n  locked_joints: {{panda_joint3: {{value_deg: 0}}, panda_finger_joint1: {{value_m: 0.02}}, "
                   "panda_finger_joint2: {{value_m: 0.02}}}}\n  redundancy: {{free_joint: panda_joint3}}",
                   testing::real_robot("example-robot-data/robots/panda_description/urdf/panda.urdf")),
       "'robot.redundancy': free_joint 'panda_joint3' is locked (robot.locked_joints)"},
      {testing::iiwa14_robot("  locked_joints: {joint_a3: {value_deg: 0}}"),
       "'robot.limits.tau_max.joint_a3': 'joint_a3' is locked (robot.locked_joints): a locked joint has no limits to set"},
      {fmt::format("robot:\n  urdf: ur3\n  redundancy: {{samples: 3}}"), "the chain from 'base_link' to 'tool0' has 6 movable joints, none of them redundant"},
      // the Panda to a finger: 8 movable joints (the other finger locked)
      {fmt::format("robot:\n  urdf: {}\n  tip: panda_leftfinger\n  locked_joints: {{panda_finger_joint2: {{value_m: 0.02}}}}",
                   testing::real_robot("example-robot-data/robots/panda_description/urdf/panda.urdf")),
       "has 8 movable joints"},
  };
  for (const auto& [robot, expected] : cases) {
    SCOPED_TRACE(robot);
    const std::string m = error_of(robot);
    EXPECT_NE(m.find(expected), std::string::npos) << m;
  }
}

// search.branches names a 7-axis arm's branches with the held value first; a name without it, or with a
// value not held, is an error that lists the prefixes
TEST(Redundancy, BranchListsNameTheHeldValue) {
  const std::string robot = testing::iiwa14_robot("  redundancy: {free_joint: joint_a3, values_deg: [0, 30]}");
  EXPECT_NO_THROW(prepared(robot, "  branches: [j3=0/BDN, j3=+30/n1]"));
  std::string m = error_of(robot, "  branches: [n1]");
  EXPECT_NE(m.find("no branch 'n1' for this robot: its names start with the held joint's value"), std::string::npos) << m;
  EXPECT_NE(m.find("'j3=0/', 'j3=+30/'"), std::string::npos) << m;
  m = error_of(robot, "  branches: [j3=0/n1]");
  EXPECT_NE(m.find("no branch 'j3=0/n1' for this robot"), std::string::npos) << m;
  m = error_of(robot, "  branches: [j3=+45/n0]");
  EXPECT_NE(m.find("no branch 'j3=+45/n0'"), std::string::npos) << m;
}

}  // namespace
}  // namespace wearplace
