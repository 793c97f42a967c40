#include "robot/urdf_loader.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include <gtest/gtest.h>

#include "kinematics/forward_kinematics.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::read_text;
using testing::source_path;

// a two-joint arm; `extra` is spliced into <robot>, `link1_inertial` replaces link1's inertial
std::string small_arm(const std::string& extra = "", const std::string& link1_inertial =
                                                          R"(<inertial><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>)") {
  return R"(<?xml version="1.0"?>
<robot name="small">
  <link name="base"/>
  <link name="link1">)" +
         link1_inertial + R"(</link>
  <link name="link2"><inertial><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="tool0"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="2"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0.2"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="5" velocity="3"/></joint>
  <joint name="flange" type="fixed"><parent link="link2"/><child link="tool0"/><origin xyz="0 0 0.1"/></joint>
)" + extra +
         "</robot>\n";
}

const auto message_of = testing::input_error_message;

std::string load_error(const std::string& xml, const std::string& tip = "tool0") {
  RobotLoadOptions options;
  options.tip = tip;
  return message_of([&] { load_robot_from_string(xml, "arm.urdf", ".", options); });
}

TEST(UrdfLoader, BuiltinUr3HasTheChainLimitsAndMassesOfTheDatasheet) {
  const RobotModel ur3 = load_robot("ur3");
  EXPECT_EQ(ur3.name, "ur3");
  EXPECT_EQ(ur3.source, "builtin:ur3");
  ASSERT_EQ(ur3.dof(), 6);
  const std::vector<std::string> names = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                          "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  const double tau[] = {56, 56, 28, 12, 12, 12};
  const double omega[] = {M_PI, M_PI, M_PI, 2 * M_PI, 2 * M_PI, 2 * M_PI};
  for (int i = 0; i < 6; ++i) {
    const Joint& j = ur3.joints[static_cast<std::size_t>(i)];
    EXPECT_EQ(j.name, names[static_cast<std::size_t>(i)]);
    EXPECT_DOUBLE_EQ(j.tau_max, tau[i]);
    EXPECT_NEAR(j.omega_max, omega[i], 1e-15);
  }
  EXPECT_EQ(ur3.joints[5].type, JointType::kContinuous);
  EXPECT_TRUE(std::isinf(ur3.joints[5].q_max));
  EXPECT_NEAR(ur3.joints[0].q_max, 2 * M_PI, 1e-15);
  // base_link_inertia (2 kg) merges into the fixed root body; the side branch "base" is a frame on it
  EXPECT_DOUBLE_EQ(ur3.bodies[0].mass_properties.mass, 2.0);
  EXPECT_NEAR(ur3.moving_mass(), 2.0 + 3.42 + 1.26 + 0.8 + 0.8 + 0.35, 1e-12);
  ASSERT_TRUE(ur3.find_frame("base"));
  EXPECT_EQ(ur3.frames[static_cast<std::size_t>(*ur3.find_frame("base"))].body, 0);
  EXPECT_EQ(ur3.tip().name, "tool0");
  EXPECT_EQ(ur3.tip().body, 6);
  for (const Body& b : ur3.bodies) {
    if (b.name == "base_link") continue;
    EXPECT_FALSE(b.collisions.empty()) << b.name;
  }
}

TEST(UrdfLoader, Ur3FromTheAssetFileEqualsTheBuiltin) {
  const RobotModel file = load_robot(source_path("assets/robots/ur3/ur3.urdf"));
  const RobotModel builtin = load_robot("ur3");
  ASSERT_EQ(file.dof(), builtin.dof());
  for (int i = 0; i < file.dof(); ++i)
    EXPECT_TRUE(file.joints[static_cast<std::size_t>(i)].X_PJ.isApprox(builtin.joints[static_cast<std::size_t>(i)].X_PJ));
}

TEST(UrdfLoader, FixedSubtreesMergeIntoTheBodyTheyHangOn) {
  const RobotModel arm = load_robot(source_path("tests/data/tilted_arm.urdf"));
  ASSERT_EQ(arm.dof(), 6);
  EXPECT_EQ(arm.root_link, "world");
  // pedestal (12 kg) is fixed to the root
  EXPECT_DOUBLE_EQ(arm.bodies[0].mass_properties.mass, 12.0);
  // link1 carries the camera mount and the camera
  EXPECT_NEAR(arm.bodies[1].mass_properties.mass, 3.1 + 0.9 + 0.45, 1e-12);
  EXPECT_EQ(arm.bodies[1].links, (std::vector<std::string>{"link1", "camera_mount", "camera"}));
  // link2 carries the slide housing between j2 and j3
  EXPECT_NEAR(arm.bodies[2].mass_properties.mass, 2.4 + 0.6, 1e-12);
  // the last body carries the tip, the gripper past it and the massless marker
  EXPECT_NEAR(arm.bodies[6].mass_properties.mass, 0.2 + 0.7, 1e-12);
  EXPECT_EQ(arm.tip().body, 6);
  // axes are normalised
  for (const Joint& j : arm.joints) EXPECT_NEAR(j.axis_J.norm(), 1.0, 1e-15) << j.name;
  EXPECT_EQ(arm.joints[2].type, JointType::kPrismatic);
  EXPECT_TRUE(std::isinf(arm.joints[3].q_min));
}

TEST(UrdfLoader, MergedMassPropertiesMatchABruteForceSum) {
  // body 1 of the tilted arm = link1 + camera_mount + camera; recompute COM and inertia here from the
  // URDF numbers by composing the fixed-joint poses by hand
  const RobotModel arm = load_robot(source_path("tests/data/tilted_arm.urdf"));
  auto part = [](double m, Vector3 p, Vector3 rpy, Matrix3 I) {
    const Matrix3 R = rotation_from_rpy(rpy);
    return MassProperties{m, p, R * I * R.transpose()};
  };
  Matrix3 I1, I2, I3;
  I1 << 0.021, 0.0012, -0.0008, 0.0012, 0.018, 0.0005, -0.0008, 0.0005, 0.012;
  I2 << 0.002, 0.0003, 0, 0.0003, 0.003, 0.0001, 0, 0.0001, 0.0025;
  I3 = Vector3(0.0004, 0.0003, 0.0005).asDiagonal();
  const Pose X_1M = make_pose(Vector3(0.07, 0.12, 0.1), Vector3(0.5, 0, 1.0));
  const Pose X_1C = X_1M * make_pose(Vector3(0.1, 0, 0.05), Vector3(0, -0.3, 0));
  const std::vector<std::pair<MassProperties, Pose>> parts = {
      {part(3.1, Vector3(0.02, 0.01, 0.08), Vector3(0.3, -0.2, 0.5), I1), Pose::Identity()},
      {part(0.9, Vector3(0.05, 0, 0.02), Vector3(0, 0.4, 0), I2), X_1M},
      {part(0.45, Vector3(0, 0.03, 0), Vector3::Zero(), I3), X_1C}};
  // sum of inertias about the body origin equals the merged inertia about the origin
  double m = 0;
  Vector3 first_moment = Vector3::Zero();
  Matrix3 I_origin = Matrix3::Zero();
  for (const auto& [mp, X] : parts) {
    const MassProperties in_body = mp.expressed_in(X);
    m += in_body.mass;
    first_moment += in_body.mass * in_body.p_BoBcm;
    I_origin += in_body.inertia_about_origin();
  }
  const MassProperties& merged = arm.bodies[1].mass_properties;
  EXPECT_NEAR(merged.mass, m, 1e-14);
  EXPECT_TRUE(merged.p_BoBcm.isApprox(first_moment / m, 1e-14));
  EXPECT_TRUE(merged.inertia_about_origin().isApprox(I_origin, 1e-13));
}

TEST(UrdfLoader, MissingFileNamesItAndTheBuiltins) {
  const std::string msg = message_of([] { load_robot("/no/such/robot.urdf"); });
  EXPECT_NE(msg.find("/no/such/robot.urdf: no such file"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'ur3'"), std::string::npos) << msg;
  const std::string typo = message_of([] { load_robot("ur33"); });
  EXPECT_NE(typo.find("ur33: is not a built-in robot"), std::string::npos) << typo;
  EXPECT_NE(typo.find("did you mean 'ur3'?"), std::string::npos) << typo;
}

TEST(UrdfLoader, MalformedUrdfNamesTheFileAndWhy) {
  testing::TempDir dir("urdf");
  testing::write_text(dir.file("broken.urdf"), "<robot name=\"x\"><link name=\"a\"></robot>");
  const std::string msg = message_of([&] { load_robot(dir.file("broken.urdf")); });
  EXPECT_NE(msg.find(dir.file("broken.urdf") + ": not a valid URDF"), std::string::npos) << msg;
  // a joint naming a link that does not exist: urdfdom's message is passed on
  const std::string bad_link = load_error(small_arm(
      R"(<joint name="jx" type="fixed"><parent link="link2"/><child link="nowhere"/></joint>)"));
  EXPECT_NE(bad_link.find("not a valid URDF: "), std::string::npos) << bad_link;
  EXPECT_NE(bad_link.find("nowhere"), std::string::npos) << bad_link;
  EXPECT_NE(message_of([&] { load_robot(dir.path().string()); }).find("is a directory"), std::string::npos);
}

TEST(UrdfLoader, AXacroFileIsExpandedAndItsErrorsNameTheConstruct) {
  testing::TempDir dir("xacro");
  testing::write_text(dir.file("ur.urdf.xacro"),
                      "<robot name=\"ur\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n<xacro:include filename=\"x\"/></robot>");
  const std::string msg = message_of([&] { load_robot(dir.file("ur.urdf.xacro")); });
  EXPECT_NE(msg.find("ur.urdf.xacro:2: xacro:include: no file '" + dir.file("x") + "'"), std::string::npos) << msg;
}

TEST(UrdfLoader, TipNotInTheModelListsTheFrames) {
  const std::string msg = load_error(small_arm(), "tool");
  EXPECT_NE(msg.find("tip frame 'tool' is not a link of robot 'small' (did you mean 'tool0'?)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("frames in the model: 'base', 'link1', 'link2', 'tool0'"), std::string::npos) << msg;
}

TEST(UrdfLoader, MovableJointOffTheChainIsNamed) {
  const std::string msg = load_error(small_arm(R"(<link name="finger"/>
  <joint name="finger_joint" type="prismatic"><parent link="link2"/><child link="finger"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.04" effort="10" velocity="0.1"/></joint>)"));
  EXPECT_NE(msg.find("movable joint 'finger_joint' (prismatic, from 'link2' to 'finger') is off the chain 'base' -> 'tool0'"),
            std::string::npos)
      << msg;
}

TEST(UrdfLoader, UnsupportedJointTypeIsNamed) {
  const std::string msg = load_error(small_arm(R"(<link name="free"/>
  <joint name="free_joint" type="floating"><parent link="link1"/><child link="free"/></joint>)"));
  EXPECT_NE(msg.find("'free_joint': unsupported joint type 'floating'"), std::string::npos) << msg;
}

TEST(UrdfLoader, InvalidMassPropertiesAreErrors) {
  auto inertial = [](const std::string& mass, const std::string& diag, const std::string& off = "0 0 0") {
    std::istringstream d(diag), o(off);
    std::string ixx, iyy, izz, ixy, ixz, iyz;
    d >> ixx >> iyy >> izz;
    o >> ixy >> ixz >> iyz;
    return "<inertial><mass value=\"" + mass + "\"/><inertia ixx=\"" + ixx + "\" iyy=\"" + iyy + "\" izz=\"" + izz +
           "\" ixy=\"" + ixy + "\" ixz=\"" + ixz + "\" iyz=\"" + iyz + "\"/></inertial>";
  };
  const std::string negative = load_error(small_arm("", inertial("-1", "0.01 0.01 0.01")));
  EXPECT_NE(negative.find("'link1 <inertial>': negative mass -1 kg"), std::string::npos) << negative;
  const std::string massless = load_error(small_arm("", inertial("0", "0.01 0.01 0.01")));
  EXPECT_NE(massless.find("zero mass with a non-zero inertia"), std::string::npos) << massless;
  const std::string not_psd = load_error(small_arm("", inertial("1", "0.01 0.01 0.01", "0.02 0 0")));
  EXPECT_NE(not_psd.find("not positive semi-definite"), std::string::npos) << not_psd;
  const std::string triangle = load_error(small_arm("", inertial("1", "0.01 0.01 0.05")));
  EXPECT_NE(triangle.find("break the triangle inequality"), std::string::npos) << triangle;
  // zero mass with zero inertia is a massless link, which is fine; so is a thin rod (on the boundary)
  EXPECT_NO_THROW(load_robot_from_string(small_arm("", inertial("0", "0 0 0")), "a.urdf", "."));
  EXPECT_NO_THROW(load_robot_from_string(small_arm("", inertial("1", "0.01 0.01 0")), "a.urdf", "."));
}

TEST(UrdfLoader, BadJointDataIsNamed) {
  std::string swapped = small_arm();
  swapped.replace(swapped.find("lower=\"-1\" upper=\"1\""), 20, "lower=\"1\" upper=\"-1\"");
  EXPECT_NE(load_error(swapped).find("'j1 <limit>': lower limit 1 is above upper limit -1"), std::string::npos);
  std::string zero_axis = small_arm();
  zero_axis.replace(zero_axis.find("<axis xyz=\"0 0 1\"/>"), 19, "<axis xyz=\"0 0 0\"/>");
  EXPECT_NE(load_error(zero_axis).find("'j1 <axis>': the axis is zero"), std::string::npos);
  const std::string no_joint = load_error(small_arm(), "base");
  EXPECT_NE(no_joint.find("no movable joint between root 'base' and tip 'base'"), std::string::npos) << no_joint;
}

TEST(UrdfLoader, WearLimitsCanBeOverriddenByJointName) {
  RobotLoadOptions options;
  options.tau_max = {{"elbow_joint", 30.0}};
  options.omega_max = {{"wrist_3_joint", 3.0}};
  const RobotModel ur3 = load_robot("ur3", options);
  EXPECT_DOUBLE_EQ(ur3.joints[2].tau_max, 30.0);
  EXPECT_DOUBLE_EQ(ur3.joints[2].effort_limit, 28.0);  // the URDF's own limit is kept
  EXPECT_DOUBLE_EQ(ur3.joints[5].omega_max, 3.0);
  EXPECT_DOUBLE_EQ(ur3.joints[0].tau_max, 56.0);

  RobotLoadOptions bad;
  bad.tau_max = {{"elbow", 30.0}, {"wrist_1_joint", -1.0}};
  const std::string msg = message_of([&] { load_robot("ur3", bad); });
  EXPECT_NE(msg.find("'robot.limits.tau_max.elbow': no movable joint 'elbow' on the chain"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'robot.limits.tau_max.wrist_1_joint': tau_max must be a positive number, got -1"), std::string::npos) << msg;
}

TEST(UrdfLoader, PackageUrisResolveThroughPackagePaths) {
  testing::TempDir dir("pkg");
  std::filesystem::create_directories(dir.path() / "ws" / "my_robot" / "meshes");
  testing::write_text((dir.path() / "ws" / "my_robot" / "meshes" / "link1.stl").string(), "solid x\nendsolid x\n");
  const std::string xml = small_arm(R"(<link name="shell"><collision><geometry>
      <mesh filename="package://my_robot/meshes/link1.stl" scale="0.001 0.001 0.001"/></geometry></collision>
      <visual><geometry><mesh filename="package://other_robot/meshes/nope.dae"/></geometry></visual></link>
  <joint name="shell_joint" type="fixed"><parent link="link1"/><child link="shell"/></joint>)");
  RobotLoadOptions options;
  options.package_paths = {(dir.path() / "ws").string()};
  options.use_ros_package_path = false;
  Diagnostics diagnostics;
  const RobotModel arm = load_robot_from_string(xml, "arm.urdf", ".", options, &diagnostics);
  ASSERT_EQ(arm.bodies[1].collisions.size(), 1u);
  const Geometry& g = arm.bodies[1].collisions[0];
  EXPECT_EQ(g.kind, Geometry::Kind::kMesh);
  EXPECT_EQ(g.mesh_path, (dir.path() / "ws" / "my_robot" / "meshes" / "link1.stl").string());
  EXPECT_DOUBLE_EQ(g.mesh_scale.x(), 0.001);
  // the unresolved visual mesh is neither an error nor a warning (visuals are drawn only where found)
  EXPECT_EQ(diagnostics.warning_count(), 0u);
  EXPECT_EQ(arm.bodies[1].visuals.at(0).mesh_path, "");
  // the package folder itself as a search path also works
  EXPECT_EQ(resolve_mesh_uri("package://my_robot/meshes/link1.stl", ".", {(dir.path() / "ws" / "my_robot").string()}),
            g.mesh_path);
  EXPECT_EQ(resolve_mesh_uri("meshes/link1.stl", (dir.path() / "ws" / "my_robot").string(), {}), g.mesh_path);
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

using testing::source_path;

const std::string kRobots = "tests/data/robots";

RobotModel load_real(const std::string& relative, RobotLoadOptions options = {}) {
  options.package_paths = {source_path(kRobots)};
  options.use_ros_package_path = false;
  return load_robot(source_path(kRobots + "/" + relative), options);
}

std::vector<std::string> joint_names_of(const RobotModel& m) {
  std::vector<std::string> names;
  for (const Joint& j : m.joints) names.push_back(j.name);
  return names;
}

// URDFs as xacro writes them (xmlns:xacro kept on <robot>) from public description packages load
TEST(RealUrdfs, ExpandedFilesFromDescriptionPackagesLoad) {
  const std::vector<std::string> six = {"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"};
  for (const char* file : {"abb_irb2400_support/urdf/irb2400.urdf", "kuka_kr16_support/urdf/kr16_2.urdf",
                           "fanuc_lrmate200id_support/urdf/lrmate200id.urdf"}) {
    SCOPED_TRACE(file);
    const RobotModel m = load_real(file);
    EXPECT_EQ(m.dof(), 6);
    if (std::string(file).find("kuka") == std::string::npos) {
      EXPECT_EQ(joint_names_of(m), six);
    }
    EXPECT_NE(testing::read_text(source_path(kRobots + "/" + file)).find("xmlns:xacro"), std::string::npos);
  }
  const RobotModel ur5 = load_real("example-robot-data/robots/ur_description/urdf/ur5_robot.urdf");
  EXPECT_EQ(ur5.dof(), 6);
  EXPECT_GT(ur5.moving_mass(), 15.0);
  const RobotModel iiwa = load_real("kuka_lbr_iiwa_support/urdf/lbr_iiwa_14_r820.urdf");
  EXPECT_EQ(iiwa.dof(), 7);
}

TEST(UrdfLoader, OnlyXacroElementsOrSubstitutionsMakeAFileXacro) {
  const std::string ns = small_arm();
  std::string with_ns = ns;
  with_ns.replace(with_ns.find("<robot name=\"small\">"), 20, "<robot name=\"small\" xmlns:xacro=\"http://ros.org/wiki/xacro\">");
  EXPECT_NO_THROW(load_robot_from_string(with_ns, "expanded.urdf", "."));
  // a generated URDF's comment that quotes the command that made it keeps it a plain URDF
  const RobotModel quoted = load_robot_from_string(small_arm("<!-- made by: xacro $(find pkg)/r.xacro prefix:=${p} -->"), "made.urdf", ".");
  EXPECT_EQ(quoted.source, "made.urdf");
  // a xacro element or substitution is expanded (here, or refused by what it names)
  EXPECT_NO_THROW(load_robot_from_string(small_arm("<xacro:property name=\"a\" value=\"1\"/>"), "arm.urdf", "."));
  EXPECT_NE(load_error(small_arm("<link name=\"${prefix}x\"/>")).find("name 'prefix' is not defined"), std::string::npos);
  EXPECT_NE(load_error(small_arm("<link name=\"$(arg name)\"/>")).find("the argument 'name' is not defined"), std::string::npos);
}

// every problem of the file at once, each with its line
TEST(UrdfLoader, EveryProblemIsListedAtOnceWithItsLine) {
  std::string text = small_arm();
  text.replace(text.find("<axis xyz=\"0 0 1\"/>"), 19, "<axis xyz=\"0 0 0\"/>");
  text.replace(text.find("<mass value=\"0.5\"/>"), 19, "<mass value=\"-2\"/>");
  try {
    load_robot_from_string(text, "arm.urdf", ".");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 2u) << e.what();
    auto line_of = [&](const std::string& what) {
      const std::size_t at = text.find(what);
      return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
    };
    std::map<std::string, int> lines;
    for (const Problem& p : e.problems()) lines[p.where.key] = p.where.line;
    ASSERT_EQ(lines.count("link2 <inertial>") + lines.count("j1 <axis>"), 2u) << e.what();
    EXPECT_EQ(lines.at("link2 <inertial>"), line_of("<link name=\"link2\">"));
    EXPECT_EQ(lines.at("j1 <axis>"), line_of("<joint name=\"j1\""));
    for (const Problem& p : e.problems()) EXPECT_EQ(p.where.file, "arm.urdf");
  }
}

// a locked joint is a fixed joint at its value: every frame of the locked model is where the full
// model puts it with that joint at that value
TEST(UrdfLoader, ALockedJointIsFixedAtItsValue) {
  RobotLoadOptions locked;
  locked.locked_joints = {{"elbow_joint", {0.7, true}}};
  const RobotModel full = load_robot("ur3");
  const RobotModel five = load_robot("ur3", locked);
  ASSERT_EQ(five.dof(), 5);
  EXPECT_EQ(five.locked, (std::vector<std::pair<std::string, double>>{{"elbow_joint", 0.7}}));
  KinematicsData fk_full(full), fk_five(five);
  testing::RandomStates random(5);
  for (int s = 0; s < 50; ++s) {
    const VectorX q5 = random.uniform(5, M_PI);
    VectorX q6(6);
    q6 << q5[0], q5[1], 0.7, q5[2], q5[3], q5[4];
    calc_forward_kinematics(full, q6, fk_full);
    calc_forward_kinematics(five, q5, fk_five);
    EXPECT_LT((fk_full.X_RTip.matrix() - fk_five.X_RTip.matrix()).norm(), 1e-12);
  }
  // the masses of the bodies it joined go together
  EXPECT_NEAR(five.moving_mass(), full.moving_mass(), 1e-12);
  RobotLoadOptions bad;
  bad.locked_joints = {{"elbow", {0.1, true}}, {"shoulder_lift_joint", {9.0, true}}, {"wrist_1_joint", {0.1, false}}};
  const std::string msg = message_of([&] { load_robot("ur3", bad); });
  EXPECT_NE(msg.find("'robot.locked_joints.elbow': no movable joint 'elbow' in the URDF (did you mean 'elbow_joint'?)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'robot.locked_joints.shoulder_lift_joint': 515.662 deg is outside the joint's limits [-360, 360] deg"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'robot.locked_joints.wrist_1_joint': value_m for the revolute joint 'wrist_1_joint'"), std::string::npos) << msg;
}

// the Panda's fingers off the chain: locked, the arm loads
TEST(RealUrdfs, ThePandasFingersLockedTheArmLoads) {
  RobotLoadOptions options;
  options.tip = "panda_hand_tcp";
  EXPECT_THROW(load_real("example-robot-data/robots/panda_description/urdf/panda.urdf", options), InputError);
  options.locked_joints = {{"panda_finger_joint1", {0.02, false}}, {"panda_finger_joint2", {0.02, false}}};
  const RobotModel panda = load_real("example-robot-data/robots/panda_description/urdf/panda.urdf", options);
  EXPECT_EQ(panda.dof(), 7);
}

TEST(UrdfLoader, LinksAndPositionLimitsFromTheStudyReplaceTheUrdfs) {
  RobotLoadOptions options;
  RobotLoadOptions::LinkInertia in;
  in.mass = 12.0;
  in.com = Vector3(0.1, 0.0, 0.2);
  in.inertia = Vector3(0.3, 0.4, 0.2).asDiagonal();
  options.links = {{"link_2", in}};
  options.position = {{"joint_1", {-1.0, 1.5}}};
  const RobotModel m = load_real("abb_irb2400_support/urdf/irb2400.urdf", options);
  EXPECT_DOUBLE_EQ(m.bodies[2].mass_properties.mass, 12.0);
  EXPECT_LT((m.bodies[2].mass_properties.p_BoBcm - in.com).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(m.bodies[1].mass_properties.mass, 0.0);
  EXPECT_DOUBLE_EQ(m.joints[0].q_min, -1.0);
  EXPECT_DOUBLE_EQ(m.joints[0].q_max, 1.5);
  // a point mass is implausible for a link: a warning; an impossible inertia an error
  RobotLoadOptions point = options;
  point.links["link_2"].inertia.setZero();
  Diagnostics d;
  point.package_paths = {source_path(kRobots)};
  point.use_ros_package_path = false;
  load_robot(source_path(kRobots + "/abb_irb2400_support/urdf/irb2400.urdf"), point, &d);
  EXPECT_EQ(d.warning_count(), 1u);
  RobotLoadOptions impossible = options;
  impossible.links["link_2"].inertia = Vector3(0.1, 0.1, 0.5).asDiagonal();
  impossible.links["nowhere"] = in;
  const std::string msg = message_of([&] { load_real("abb_irb2400_support/urdf/irb2400.urdf", impossible); });
  EXPECT_NE(msg.find("'robot.links.link_2': principal moments"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'robot.links.nowhere': no link 'nowhere' in the URDF"), std::string::npos) << msg;
}

TEST(RobotModel, ARobotWithoutMassesIsNamedLinkByLink) {
  const RobotModel m = load_real("abb_irb2400_support/urdf/irb2400.urdf");
  const std::vector<Problem> problems = missing_mass_problems(m);
  ASSERT_EQ(problems.size(), 6u);
  EXPECT_EQ(problems[0].where.key, "link_1");
  EXPECT_GT(problems[0].where.line, 0);
  EXPECT_NE(problems[0].hint.find("robot.links.link_1"), std::string::npos);
  EXPECT_TRUE(missing_mass_problems(load_robot("ur3")).empty());
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// a link with two parents made the loader recurse without end; now it is refused with the link named
TEST(UrdfLoader, ALinkReachedTwiceIsRefused) {
  const std::string two_parents = R"(<robot name="bad">
  <link name="base"/><link name="a"/><link name="b"/><link name="tool0"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="b"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j4" type="fixed"><parent link="b"/><child link="tool0"/></joint>
</robot>)";
  const std::string m = load_error(two_parents);
  EXPECT_TRUE(m.find("cycle") != std::string::npos || m.find("two parents") != std::string::npos || m.find("not a valid URDF") != std::string::npos) << m;
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// a fuzz finding (CI, 2026-12-22): a URDF cut after a UTF-8 lead byte inside a tag made TinyXML read
// past the end of the text (ASan: heap-buffer-overflow in TiXmlBase::ReadName); now an InputError
TEST(UrdfLoader, AFileCutAfterAUtf8LeadByteIsAnErrorNotAnOverread) {
  const std::string file = std::string(WEARPLACE_SOURCE_DIR) + "/tests/data/fuzz/urdf_utf8_lead_at_end.urdf";
  EXPECT_THROW(load_robot(file), InputError);
}

}  // namespace
}  // namespace wearplace
