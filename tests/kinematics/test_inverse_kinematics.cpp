#include "kinematics/inverse_kinematics.hpp"

#include <cmath>
#include <set>

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "robot/urdf_loader.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::RandomStates;

RobotModel ur(const std::string& which) {
  if (which == "ur3") return load_robot("ur3");
  return load_robot(testing::source_path("tests/data/" + which + "_kinematics.urdf"));
}

Pose fk(const RobotModel& model, const VectorX& q) {
  KinematicsData data(model);
  calc_forward_kinematics(model, q, data);
  return data.X_RTip;
}

// smallest singular value of the tip Jacobian with the linear rows scaled by 1 / reach
double conditioning(const RobotModel& model, const VectorX& q, double reach) {
  KinematicsData data(model);
  calc_forward_kinematics(model, q, data);
  Jacobian J(6, 6);
  calc_tip_jacobian(model, data, Vector3::Zero(), J);
  J.topRows<3>() /= reach;
  return Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().minCoeff();
}

// largest joint difference modulo 2 pi
double angle_distance(const VectorX& a, const VectorX& b) {
  double d = 0.0;
  for (int i = 0; i < a.size(); ++i) d = std::max(d, std::abs(std::remainder(a[i] - b[i], 2 * M_PI)));
  return d;
}

TEST(UrGeometry, DetectedFromTheJointsNotTheName) {
  for (const std::string which : {"ur3", "ur5", "ur10"}) {
    const std::optional<UrGeometry> g = detect_ur_geometry(ur(which));
    ASSERT_TRUE(g) << which;
    EXPECT_TRUE(g->exact) << which << " deviation " << g->deviation;
  }
  const std::optional<UrGeometry> calibrated = detect_ur_geometry(ur("ur3_calibrated"));
  ASSERT_TRUE(calibrated);
  EXPECT_FALSE(calibrated->exact);
  EXPECT_GT(calibrated->deviation, 1e-4);
  EXPECT_FALSE(detect_ur_geometry(load_robot(testing::source_path("tests/data/tilted_arm.urdf"))));
}

TEST(UrIk, EveryBranchReproducesThePoseAndTheGeneratingOneIsAmongThem) {
  for (const std::string which : {"ur3", "ur5", "ur10", "ur3_calibrated"}) {
    const RobotModel model = ur(which);
    const UrGeometry g = *detect_ur_geometry(model);
    RandomStates random(99);
    int generic = 0;
    for (int s = 0; s < 300; ++s) {
      const VectorX q = random.uniform(6, M_PI);
      // away from the wrist, elbow and shoulder singularities the solution set is 8 isolated points
      if (std::abs(std::sin(q[4])) < 0.05 || std::abs(std::sin(q[2])) < 0.05) continue;
      if (conditioning(model, q, 0.5) < 0.02) continue;  // near the shoulder singularity too
      const Pose X = fk(model, q);
      const std::vector<IkSolution> solutions = solve_ur_ik(model, g, X, q[5]);
      double best = 1e9;
      std::set<std::string> names;
      for (const IkSolution& sol : solutions) {
        const Eigen::Matrix<double, 6, 1> e = pose_error(X, fk(model, sol.q));
        EXPECT_LT(e.head<3>().norm(), 1e-10) << which << " " << sol.branch;
        EXPECT_LT(e.tail<3>().norm(), 1e-9) << which << " " << sol.branch;
        for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::isfinite(sol.q[i]));
        best = std::min(best, angle_distance(sol.q, q));
        names.insert(sol.branch);
      }
      EXPECT_LT(best, 1e-7) << which << " sample " << s;
      EXPECT_EQ(names.size(), solutions.size()) << which << ": branch names are distinct";
      if (solutions.size() == 8) ++generic;
    }
    EXPECT_GT(generic, 100) << which << ": most random poses have all 8 branches";
  }
}

TEST(UrIk, BranchNamesFollowTheArmsShape) {
  // all eight names on a generic pose; U exactly when the elbow is above the shoulder-wrist line
  // along the base's up (checked here by forward kinematics, not by the solver's own arithmetic)
  const RobotModel model = ur("ur3");
  const UrGeometry g = *detect_ur_geometry(model);
  RandomStates random(5);
  int checked = 0;
  for (int s = 0; s < 200 && checked < 20; ++s) {
    const VectorX q = random.uniform(6, M_PI);
    const std::vector<IkSolution> solutions = solve_ur_ik(model, g, fk(model, q), q[5]);
    if (solutions.size() != 8) continue;
    std::set<std::string> names;
    for (const IkSolution& sol : solutions) {
      names.insert(sol.branch);
      KinematicsData data(model);
      calc_forward_kinematics(model, sol.q, data);
      const Vector3 shoulder = data.X_RB[2].translation(), elbow = data.X_RB[3].translation();
      const Vector3 wrist = data.X_RB[4].translation();
      // in the arm's plane (normal to the shoulder-lift axis n)
      const Vector3 n = data.X_RB[2].linear() * model.joints[1].axis_J;
      auto planar = [&](const Vector3& v) { return Vector3(v - n * n.dot(v)); };
      const Vector3 line = planar(wrist - shoulder), to_elbow = planar(elbow - shoulder);
      const Vector3 off = to_elbow - line * (line.dot(to_elbow) / line.squaredNorm());
      const Vector3 up = data.X_RB[1].linear() * model.joints[0].axis_J;
      if (std::abs(off.dot(up)) > 1e-3) {
        EXPECT_EQ(sol.branch[1], off.dot(up) > 0 ? 'U' : 'D') << sol.branch;
      }
    }
    EXPECT_EQ(names, (std::set<std::string>{"LUF", "LUN", "LDF", "LDN", "RUF", "RUN", "RDF", "RDN"}));
    ++checked;
  }
  EXPECT_EQ(checked, 20);
}

TEST(UrIk, ABranchMaskSolvesExactlyThoseBranchesWithTheSameValues) {
  for (const char* name : {"LUF", "LUN", "LDF", "LDN", "RUF", "RUN", "RDF", "RDN"}) {
    const int i = ur_branch_index(name);
    ASSERT_GE(i, 0);
    EXPECT_EQ(i, 4 * (name[0] == 'R') + 2 * (name[1] == 'D') + (name[2] == 'N'));
  }
  EXPECT_EQ(ur_branch_index("n0"), -1);
  const RobotModel model = load_robot("ur3");
  const UrGeometry g = *detect_ur_geometry(model);
  KinematicsData data(model);
  RandomStates random(21);
  std::size_t total = 0;
  for (int s = 0; s < 200; ++s) {
    calc_forward_kinematics(model, random.uniform(6, M_PI), data);
    const std::vector<IkSolution> all = solve_ur_ik(model, g, data.X_RTip);
    total += all.size();
    for (const IkSolution& one : all) {
      const std::vector<IkSolution> masked = solve_ur_ik(model, g, data.X_RTip, 0.0, 0.0, 1u << ur_branch_index(one.branch));
      ASSERT_EQ(masked.size(), 1u);
      EXPECT_EQ(masked[0].branch, one.branch);
      EXPECT_EQ(masked[0].q, one.q);  // bit for bit
    }
    EXPECT_TRUE(solve_ur_ik(model, g, data.X_RTip, 0.0, 0.0, 0u).empty());
  }
  EXPECT_GT(total, 800u);  // most random poses have 4 to 8 branches
}

TEST(UrIk, WristSingularityKeepsTheSeedAndGivesNoNan) {
  const RobotModel model = ur("ur3");
  const UrGeometry g = *detect_ur_geometry(model);
  VectorX q(6);
  q << 0.4, -1.0, 1.2, -0.7, 0.0, 0.9;  // sin q5 = 0: axes 4 and 6 line up
  const Pose X = fk(model, q);
  const std::vector<IkSolution> solutions = solve_ur_ik(model, g, X, 0.9);
  ASSERT_FALSE(solutions.empty());
  bool found = false;
  for (const IkSolution& s : solutions) {
    for (int i = 0; i < 6; ++i) ASSERT_TRUE(std::isfinite(s.q[i]));
    EXPECT_LT(pose_error(X, fk(model, s.q)).norm(), 1e-9);
    found = found || angle_distance(s.q, q) < 1e-7;
  }
  EXPECT_TRUE(found) << "the seed's q6 reproduces the generating configuration";
}

TEST(UrIk, ShoulderSingularityGivesCoincidentRootsAndNoNan) {
  // the wrist point on the cylinder of radius |c| about axis 1 (the shoulder offset): the two shoulder
  // roots meet; build such a pose from the geometry and check every returned branch
  const RobotModel model = ur("ur3");
  const UrGeometry g = *detect_ur_geometry(model);
  RandomStates random(13);
  int checked = 0;
  for (int s = 0; s < 400 && checked < 10; ++s) {
    VectorX q = random.uniform(6, M_PI);
    const Pose X = fk(model, q);
    const Vector3 r = X * g.p_TipW - g.o[0];
    const Vector3 radial = r - g.w[0] * g.w[0].dot(r);
    if (std::abs(radial.norm() - std::abs(g.c)) > 1e-3) continue;  // want one near the cylinder
    for (const IkSolution& sol : solve_ur_ik(model, g, X, q[5], q[0])) {
      for (int i = 0; i < 6; ++i) ASSERT_TRUE(std::isfinite(sol.q[i]));
      EXPECT_LT(pose_error(X, fk(model, sol.q)).norm(), 1e-9);
    }
    ++checked;
  }
  // and exactly on it: move a generic pose radially until the wrist point sits at radius |c|
  VectorX q(6);
  q << 0.2, -1.3, 1.0, -0.8, 0.9, 0.1;
  Pose X = fk(model, q);
  const Vector3 r = X * g.p_TipW - g.o[0];
  const Vector3 radial = r - g.w[0] * g.w[0].dot(r);
  X.translation() += radial.normalized() * (std::abs(g.c) - radial.norm());
  const std::vector<IkSolution> on = solve_ur_ik(model, g, X, 0.1, 0.2);
  ASSERT_FALSE(on.empty());
  for (const IkSolution& sol : on) {
    for (int i = 0; i < 6; ++i) ASSERT_TRUE(std::isfinite(sol.q[i]));
    EXPECT_LT(pose_error(X, fk(model, sol.q)).norm(), 1e-9) << sol.branch;
  }
}

TEST(UrIk, OutOfReachGivesNoSolution) {
  const RobotModel model = ur("ur3");
  const UrGeometry g = *detect_ur_geometry(model);
  Pose X = Pose::Identity();
  X.translation() = Vector3(0.9, 0.0, 0.2);  // beyond the 0.5 m reach
  EXPECT_TRUE(solve_ur_ik(model, g, X).empty());
}

TEST(NumericIk, AgreesWithTheClosedFormFromTheSameSeed) {
  const RobotModel model = ur("ur3");
  const UrGeometry g = *detect_ur_geometry(model);
  RandomStates random(7);
  int compared = 0;
  for (int s = 0; s < 60; ++s) {
    const VectorX q = random.uniform(6, M_PI);
    if (std::abs(std::sin(q[4])) < 0.1 || std::abs(std::sin(q[2])) < 0.1) continue;
    const Pose X = fk(model, q);
    for (const IkSolution& closed : solve_ur_ik(model, g, X, q[5])) {
      // seeded near the branch, the numeric solver lands on the same branch
      const VectorX seed = closed.q + random.uniform(6, 0.05);
      const std::optional<VectorX> numeric = solve_numeric_ik(model, X, seed);
      ASSERT_TRUE(numeric) << closed.branch;
      EXPECT_LT(angle_distance(*numeric, closed.q), 1e-6) << closed.branch;  // same branch; 1e-10 m in pose
      const Eigen::Matrix<double, 6, 1> e = pose_error(X, fk(model, *numeric));
      EXPECT_LT(e.head<3>().norm(), 1e-10);
      EXPECT_LT(e.tail<3>().norm(), 1e-9);
      ++compared;
    }
  }
  EXPECT_GT(compared, 200);
}

TEST(NumericIk, FindsSeveralSolutionsOfAGenericArm) {
  const RobotModel model = load_robot(testing::source_path("tests/data/tilted_arm.urdf"));
  VectorX q(6);
  q << 0.3, -0.5, 0.05, 0.8, 0.4, -0.6;
  const Pose X = fk(model, q);
  const std::vector<IkSolution> solutions = solve_numeric_ik_all(model, X);
  ASSERT_FALSE(solutions.empty());
  EXPECT_EQ(solutions[0].branch, "n0");
  for (const IkSolution& s : solutions) EXPECT_LT(pose_error(X, fk(model, s.q)).norm(), 1.1e-9);
}

// The stop at a stalled seed is a speed-up: on poses in reach and poses near or past its edge, of the
// UR3, the tilted arm and the Panda held at two values of joint 3, every seed finds what it finds without
// the stop (each run to its last iteration): the same solutions in the same order (to the solver's
// tolerance: a solution a stalled seed would have crawled to is found by a later one)
TEST(NumericIk, StoppingStalledSeedsFindsTheSameSolutions) {
  RobotLoadOptions panda;
  panda.use_ros_package_path = false;
  panda.tip = "panda_hand_tcp";
  panda.locked_joints = {{"panda_joint3", {0.0, true}}, {"panda_finger_joint1", {0.02, false}}, {"panda_finger_joint2", {0.02, false}}};
  const std::string panda_urdf = testing::source_path("tests/data/robots/example-robot-data/robots/panda_description/urdf/panda.urdf");
  std::vector<RobotModel> models = {load_robot("ur3"), load_robot(testing::source_path("tests/data/tilted_arm.urdf")), load_robot(panda_urdf, panda)};
  panda.locked_joints["panda_joint3"] = {0.7, true};
  models.push_back(load_robot(panda_urdf, panda));
  NumericIkOptions crawl;
  crawl.stop_when_stalled = false;
  long solutions = 0, poses_without = 0;
  for (const RobotModel& model : models) {
    SCOPED_TRACE(model.name);
    KinematicsData data(model);
    testing::RandomStates random(11);
    for (int s = 0; s < 150; ++s) {
      calc_forward_kinematics(model, random.uniform(6, 2.5), data);
      Pose X = data.X_RTip;
      if (s % 2) X.translation() *= 1.8;  // near or past the edge of the reach
      const std::vector<IkSolution> stopped = solve_numeric_ik_all(model, X), full = solve_numeric_ik_all(model, X, 32, crawl);
      ASSERT_EQ(stopped.size(), full.size()) << s;
      for (std::size_t i = 0; i < full.size(); ++i) EXPECT_LT((stopped[i].q - full[i].q).cwiseAbs().maxCoeff(), 1e-8) << s;
      solutions += static_cast<long>(full.size());
      poses_without += full.empty();
    }
  }
  std::printf("[ figures  ] %ld solutions over %zu poses (%ld without any), the same with the stop\n", solutions, 150 * models.size(), poses_without);
  EXPECT_GT(solutions, 2000);
  EXPECT_GT(poses_without, 50);
}

}  // namespace
}  // namespace wearplace
