// `wearplace cell` through the real binary: what it prints, and its exit codes.
#include <gtest/gtest.h>

#include "app/run_binary.hpp"

namespace wearplace {
namespace {

using testing::run;
using testing::source_path;

const std::string kCell = source_path("assets/cells/workcell/cell.yaml");

TEST(CellCommand, PrintsTheObjectsAndCapsulesAndChecksAPose) {
  const testing::CommandResult r = run("cell " + kCell + " --q 0,-1.5708,0,-1.5708,0,0 --base -0.3,0,0.8");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("4 objects, 132 triangles"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("units (0.001 m per unit)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(-0.6, -0.4, 0) .. (0.6, 0.4, 0.8)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("robot ur3: 9 capsules"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pose: clear"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("shoulder_link        clearance 0.02"), std::string::npos) << r.out;
}

TEST(CellCommand, ACollidingPoseExitsWithThree) {
  // the arm stretched out sideways at table height sweeps through the fence 0.7 m away
  const testing::CommandResult r = run("cell " + kCell + " --q 1.5708,0,0,0,0,0 --base 0,0.3,0.8");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("COLLISION"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'fence'"), std::string::npos) << r.out;
}

TEST(CellCommand, BadInputExitsWithTwoAndSaysWhy) {
  testing::TempDir dir("cellcmd");
  testing::write_text(dir.file("cell.yaml"), "objects:\n  - name: post\n    box: [0.1, 0.1, 1]\n    xzy: [0, 0, 0]\n");
  testing::CommandResult r = run("cell " + dir.file("cell.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cell.yaml:4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'xyz'"), std::string::npos) << r.err;
  r = run("cell " + dir.file("missing.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  r = run("cell " + kCell + " --q 0,0,0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("3 joint angles given, the robot has 6 joints"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace wearplace
