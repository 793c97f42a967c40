// Robot data that cannot be true, on the real arms of tests/data/robots as their packages ship them:
// KUKA's experimental KR 16 and KR 120 give every link 2 kg and the same inertia (the KR 16's 12 kg in 135 l
// of links), Motoman's SIA10D every joint an effort of 100; example-robot-data's UR5 wrists and Panda link 1
// have inertias no body of their mass and size can have; the UR3e and the Staubli TX90 pass.

#include "problem/robot_checks.hpp"

#include <iostream>
#include <map>

#include <gtest/gtest.h>

#include "real_robots.hpp"

namespace wearplace {
namespace {

using testing::real_arm_options;
using testing::real_arms;
using testing::real_robot;

std::string joined(const std::vector<RobotDataWarning>& warnings) {
  std::string all;
  for (const RobotDataWarning& w : warnings) all += w.message + "\n";
  return all;
}

TEST(RobotChecks, PlaceholdersInRealPackagesAreFoundAndVendorDataPasses) {
  std::map<std::string, std::string> found;
  for (const auto& arm : real_arms()) {
    const RobotModel model = load_robot(real_robot(arm.urdf), real_arm_options(arm));
    CollisionSettings settings;
    settings.self_collision = false;
    Diagnostics notes;
    const RobotShapes shapes = make_robot_shapes(model, {}, model.tip_index, settings, notes);
    found[arm.name] = joined(check_robot_data(model, &shapes, {}, {}));
    std::cout << arm.name << ":\n" << found[arm.name];
  }
  for (const char* kuka : {"KUKA KR 16-2", "KUKA KR 120 R2500 pro"})
    EXPECT_NE(found[kuka].find("every moving link has mass 2 kg and the same inertia: placeholders"), std::string::npos) << found[kuka];
  EXPECT_NE(found["KUKA KR 16-2"].find("lighter than any arm is built"), std::string::npos) << found["KUKA KR 16-2"];
  EXPECT_NE(found["Motoman SIA10D"].find("every joint's effort is 100 N m: a placeholder"), std::string::npos) << found["Motoman SIA10D"];
  EXPECT_NE(found["UR5"].find("link 'wrist_1_link': its inertia (trace 0.442 kg m^2)"), std::string::npos) << found["UR5"];
  EXPECT_NE(found["Franka Panda"].find("link 'panda_link1': its inertia"), std::string::npos) << found["Franka Panda"];
  // (no visual meshes are kept in tests/data/robots: that warning aside)
  for (const char* good : {"UR3e", "Staubli TX90"}) {
    const std::string& all = found[good];
    EXPECT_EQ(all.substr(all.find('\n') + 1), "") << good;
    EXPECT_NE(all.find("visual meshes not found"), std::string::npos) << good;
  }
}

TEST(RobotChecks, ALinkWithoutCollisionAndAVisualMeshNotFoundAreNamed) {
  const auto arms = real_arms();
  RobotLoadOptions options = real_arm_options(arms[0]);
  RobotModel model = load_robot(real_robot(arms[0].urdf), options);
  model.bodies[3].collisions.clear();
  Geometry visual;
  visual.kind = Geometry::Kind::kMesh;
  visual.link = model.bodies[2].name;
  visual.mesh_uri = "package://ur_description/meshes/ur3e/visual/upperarm.dae";
  model.bodies[2].visuals = {visual};
  CollisionSettings settings;
  settings.self_collision = false;
  Diagnostics notes;
  const RobotShapes shapes = make_robot_shapes(model, {}, model.tip_index, settings, notes);
  const std::string all = joined(check_robot_data(model, &shapes, {}, {}));
  EXPECT_NE(all.find("link '" + model.bodies[3].name + "' has no <collision>: it is never checked"), std::string::npos) << all;
  EXPECT_NE(all.find("visual meshes not found (package://ur_description/meshes/ur3e/visual/"), std::string::npos) << all;
  // a placeholder effort given by the study is the study's, not the URDF's: no warning
  std::vector<std::string> every;
  for (const Joint& j : model.joints) every.push_back(j.name);
  for (Joint& j : model.joints) j.effort_limit = 10.0;
  EXPECT_NE(joined(check_robot_data(model, &shapes, {}, {})).find("every joint's effort is 10 N m"), std::string::npos);
  EXPECT_EQ(joined(check_robot_data(model, &shapes, every, {})).find("effort"), std::string::npos);
}

TEST(RobotChecks, AnInertiaFarFromTheLinksSizeAndAnArmDenserThanSteelAreNamed) {
  const auto arms = real_arms();
  RobotModel model = load_robot(real_robot(arms[0].urdf), real_arm_options(arms[0]));
  CollisionSettings settings;
  settings.self_collision = false;
  Diagnostics notes;
  const RobotShapes shapes = make_robot_shapes(model, {}, model.tip_index, settings, notes);
  EXPECT_EQ(joined(check_robot_data(model, &shapes, {}, {})).find("inertia"), std::string::npos);
  RobotModel wide = model;
  wide.bodies[2].mass_properties.I_Bcm = Matrix3::Identity();  // 1 kg m^2 each way on a 3.4 kg upper arm of 0.3 m
  const std::string inertia = joined(check_robot_data(wide, &shapes, {}, {}));
  EXPECT_NE(inertia.find("link '" + model.bodies[2].name + "': its inertia (trace 3 kg m^2)"), std::string::npos) << inertia;
  EXPECT_NE(inertia.find("more than any body of that mass and size can have"), std::string::npos) << inertia;
  RobotModel heavy = model;
  for (std::size_t b = 1; b < heavy.bodies.size(); ++b) heavy.bodies[b].mass_properties.mass *= 40.0;
  EXPECT_NE(joined(check_robot_data(heavy, &shapes, {}, {})).find("denser than steel"), std::string::npos);
}

}  // namespace
}  // namespace wearplace
