#pragma once
// The two robots the kinematics and dynamics tests cross-check against KDL: the built-in UR3 and the
// awkward tests/data/tilted_arm.urdf, each as URDF text (for the oracle) and as our RobotModel.

#include <string>
#include <vector>

#include "robot/urdf_loader.hpp"
#include "test_support.hpp"

namespace wearplace::testing {

struct Arm {
  std::string urdf_text;
  RobotModel model;
};

inline Arm ur3_arm() { return {builtin_robot_urdf("ur3"), load_robot("ur3")}; }

inline Arm tilted_arm() {
  const std::string path = source_path("tests/data/tilted_arm.urdf");
  return {read_text(path), load_robot(path)};
}

inline std::vector<std::string> joint_names(const RobotModel& m) {
  std::vector<std::string> names;
  for (const Joint& j : m.joints) names.push_back(j.name);
  return names;
}

}  // namespace wearplace::testing
