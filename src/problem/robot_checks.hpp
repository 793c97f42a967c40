#pragma once
// Robot data that cannot be true, found before a search scores it: links the collision check never
// sees, limits and mass properties that are placeholders, masses a link's size cannot hold. Each is a
// warning that says what is off and how to give the right value (docs/robot-model.md).

#include <string>
#include <vector>

#include "cell/collision_shapes.hpp"
#include "robot/robot_model.hpp"

namespace wearplace {

struct RobotDataWarning {
  SourceLocation where;  // the URDF element (or the study key) at fault
  std::string message;
};

// `shapes` may be null (collisions off): then only the limits and the mass properties are checked.
// `tau_given`, `omega_given`: joints whose tau_max / omega_max the study gives (their URDF value is not used).
std::vector<RobotDataWarning> check_robot_data(const RobotModel& model, const RobotShapes* shapes,
                                               const std::vector<std::string>& tau_given, const std::vector<std::string>& omega_given);

}  // namespace wearplace
