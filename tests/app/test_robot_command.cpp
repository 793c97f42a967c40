// `wearplace robot`, --xacro-arg and robot.xacro_args through the real binary, on UR's ROS 2 description;
// the drives' criterion (criterion.torque) through `run` and `inspect`.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/run_binary.hpp"
#include "io/csv.hpp"

namespace wearplace {
namespace {

using testing::CommandResult;
using testing::run;

const std::string kRobots = testing::source_path("tests/data/robots");
const std::string kXacro = kRobots + "/ur_description/urdf/ur.urdf.xacro";

std::string ur_args(const std::string& type) { return " --xacro-arg ur_type:=" + type + " --xacro-arg name:=" + type + " --package-path " + kRobots; }

// `wearplace robot` prints what was loaded and writes the expansion, which loads as the same robot
TEST(RobotCommand, PrintsTheChainAndWritesTheExpandedUrdf) {
  testing::TempDir dir("robot-cmd");
  const CommandResult r = run("robot " + kXacro + ur_args("ur5e") + " --urdf " + dir.file("ur5e.urdf"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("robot 'ur5e' from " + kXacro + " (as expanded): 6 joints from 'world' to 'tool0'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("joint 1 'shoulder_pan_joint': revolute"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("effort 150 N m, velocity 3.14159 rad/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("collision of 'forearm_link': mesh package://ur_description/meshes/ur5e/collision/forearm.obj"), std::string::npos) << r.out;
  const std::string urdf = testing::read_text(dir.file("ur5e.urdf"));
  EXPECT_EQ(urdf.find("<xacro:"), std::string::npos);
  EXPECT_EQ(urdf.find("${"), std::string::npos);
  EXPECT_EQ(urdf.find("$("), std::string::npos);
  const CommandResult again = run("robot " + dir.file("ur5e.urdf") + " --package-path " + kRobots);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  // the same chain, masses and geometry (the warnings name their own file)
  auto model_lines = [](const std::string& out) {
    std::string kept;
    std::size_t at = out.find('\n') + 1;
    for (std::size_t next; (next = out.find('\n', at)) != std::string::npos; at = next + 1) {
      const std::string line = out.substr(at, next - at);
      if (line.rfind("  warning:", 0) != 0 && line.rfind("URDF written", 0) != 0) kept += line + "\n";
    }
    return kept;
  };
  EXPECT_EQ(model_lines(again.out), model_lines(r.out));
  EXPECT_GT(model_lines(r.out).size(), 1000u);

  const CommandResult bad = run("robot " + kXacro + " --xacro-arg ur_type=ur5e");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("'ur_type=ur5e' is not NAME:=VALUE"), std::string::npos) << bad.err;
  const CommandResult missing = run("robot " + kXacro + " --package-path " + kRobots);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("ur.urdf.xacro:2: $(arg name): the argument 'name' is not defined"), std::string::npos) << missing.err;
}

// the torques of every UR type through --xacro-arg equal those of ROS's expansion, to the last digit
TEST(RobotCommand, TorquesOfEveryUrTypeAreTheSameFromTheXacroAndItsUrdf) {
  testing::TempDir dir("robot-torques");
  std::string states = "q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6\n";
  states += "0,-1.2,0.9,-1.1,1.4,0.3,0.2,-0.4,0.5,0.3,-0.2,0.6,1,-2,1.5,0.5,-1,2\n";
  states += "1.1,-0.3,-1.9,0.4,-0.8,2.2,-0.6,0.1,0.9,-0.7,0.4,-0.3,-0.5,1.2,-2.4,1.1,0.6,-1.3\n";
  testing::write_text(dir.file("states.csv"), states);
  for (const char* type : {"ur3", "ur3e", "ur5", "ur5e", "ur10", "ur10e", "ur16e", "ur20", "ur30"}) {
    const CommandResult a = run("torques --robot " + kXacro + ur_args(type) + " --states " + dir.file("states.csv"));
    const CommandResult b = run("torques --robot " + kRobots + "/ur_description/urdf/" + type + ".urdf --package-path " + kRobots + " --states " + dir.file("states.csv"));
    ASSERT_EQ(a.exit_code, 0) << type << a.err;
    ASSERT_EQ(b.exit_code, 0) << type << b.err;
    EXPECT_EQ(a.out, b.out) << type;
    EXPECT_EQ(io::parse_numeric_csv(a.out, "stdout").rows.size(), 2u);
  }
}

// a study that names the xacro and its arguments runs
TEST(RobotCommand, AStudyNamingAXacroRuns) {
  testing::TempDir dir("robot-study");
  testing::write_text(dir.file("study.yaml"), "name: xacro-ur5e\nrobot:\n  urdf: " + kXacro + "\n  package_paths: [" + kRobots +
                                                  "]\n  xacro_args: {ur_type: ur5e, name: ur5e}\ntrajectories:\n  - {name: A, path: " +
                                                  testing::source_path("examples/paths/A.yaml") +
                                                  ", speed: 0.1}\nsearch:\n  spacing: 0.2\n  region: {min: [-0.4, -0.5, -0.6], max: [0.0, -0.1, -0.2]}\n"
                                                  "simulation: {collisions: false}\n");
  const CommandResult r = run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " -q --no-report --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(testing::read_text(dir.file("out/results.json")).find("\"ur5e\""), std::string::npos);
  const CommandResult wrong = run("validate " + dir.file("study.yaml") + " --no-estimate", "");
  EXPECT_EQ(wrong.exit_code, 0) << wrong.err;
}


// criterion.torque: motor scores the wear with the drives' torque: refused without a drive; with the
// UR3's drives (armature and friction) its ff differs from the gear's and inspect's exact dynamics at
// the best location give the search's ff; with the drives given but the gear's criterion, the bytes of
// results.json and candidates.csv are those of no drives at all
TEST(DriveCriterion, TheMotorsTorqueIsScoredOnlyWhenAsked) {
  testing::TempDir dir("motor");
  const std::string base = "name: drives\nrobot:\n  urdf: ur3\n{}trajectories:\n  - {{name: A1, path: " + testing::source_path("examples/paths/A.yaml") +
                           ", speed: 0.1}}\nsearch:\n  spacing: 0.1\n  region: {{min: [-0.3, -0.4, -0.2], max: [0.0, -0.1, 0.1]}}\n{}";
  const std::string drives =
      "  drives:\n    shoulder_pan_joint: {armature: 0.35, viscous: 3.0, coulomb: 1.2}\n    shoulder_lift_joint: {armature: 0.35, viscous: 3.0, coulomb: 1.5}\n"
      "    elbow_joint: {armature: 0.2, viscous: 2.0, coulomb: 1.0}\n    wrist_1_joint: {armature: 0.05, viscous: 0.5, coulomb: 0.4}\n"
      "    wrist_2_joint: {armature: 0.05, viscous: 0.5, coulomb: 0.4}\n    wrist_3_joint: {armature: 0.05, viscous: 0.5, coulomb: 0.4}\n";
  auto study = [&](const std::string& robot_extra, const std::string& tail) {
    std::string text = base;
    text.replace(text.find("{}"), 2, robot_extra);
    text.replace(text.find("{}"), 2, tail);
    for (std::size_t at; (at = text.find("{{")) != std::string::npos;) text.replace(at, 2, "{");
    for (std::size_t at; (at = text.find("}}")) != std::string::npos;) text.replace(at, 2, "}");
    return text;
  };
  auto run_study = [&](const std::string& name, const std::string& text) {
    testing::write_text(dir.file(name + ".yaml"), text);
    return run("run " + dir.file(name + ".yaml") + " --out " + dir.file(name) + " -q --no-report --threads 2");
  };
  const CommandResult none = run_study("none", study("", "criterion: {torque: motor}\n"));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("criterion.torque: motor, but no joint of robot 'ur3' has a drive"), std::string::npos) << none.err;

  ASSERT_EQ(run_study("plain", study("", "")).exit_code, 0);
  ASSERT_EQ(run_study("gear", study(drives, "criterion: {torque: gear}\n")).exit_code, 0);
  EXPECT_EQ(testing::read_text(dir.file("gear/results.json")), testing::read_text(dir.file("plain/results.json")));
  EXPECT_EQ(testing::read_text(dir.file("gear/candidates.csv")), testing::read_text(dir.file("plain/candidates.csv")));

  const CommandResult motor = run_study("motor", study(drives, "criterion: {torque: motor}\n"));
  ASSERT_EQ(motor.exit_code, 0) << motor.err;
  const CommandResult understood = run("validate " + dir.file("motor.yaml") + " --no-estimate");
  ASSERT_EQ(understood.exit_code, 0) << understood.err;
  EXPECT_NE(understood.out.find("criterion: the motor's torque"), std::string::npos) << understood.out;
  EXPECT_NE(understood.out.find("drive: armature 0.35, viscous 3, coulomb 1.2, offset 0"), std::string::npos) << understood.out;
  const nlohmann::json m = nlohmann::json::parse(testing::read_text(dir.file("motor/results.json")));
  const nlohmann::json g = nlohmann::json::parse(testing::read_text(dir.file("plain/results.json")));
  EXPECT_EQ(m["robot"]["criterion"]["torque"], "motor");
  EXPECT_EQ(m["robot"]["criterion"]["drives"][0]["armature"].get<double>(), 0.35);
  EXPECT_FALSE(g["robot"].contains("criterion"));
  const nlohmann::json& best = m["trajectories"][0]["best"];
  const double ff = best["ff"].get<double>(), ff_gear = g["trajectories"][0]["best"]["ff"].get<double>();
  EXPECT_GT(ff, 1.05 * ff_gear);  // friction and armature only add work here
  const std::vector<double> p = best["position_m"].get<std::vector<double>>();
  const CommandResult inspected = run(fmt::format("inspect {} --trajectory A1 --at {},{},{} --branch {}", dir.file("motor.yaml"), p[0], p[1], p[2],
                                                  best["branch"].get<std::string>()));
  ASSERT_EQ(inspected.exit_code, 0) << inspected.err;
  const std::size_t at = inspected.err.find(", ff ");
  ASSERT_NE(at, std::string::npos) << inspected.err;
  EXPECT_NEAR(std::stod(inspected.err.substr(at + 5)), ff, 0.005 * ff) << inspected.err;
}

}  // namespace
}  // namespace wearplace
