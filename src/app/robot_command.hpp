#pragma once
// `wearplace robot FILE`: what wearplace loaded from a URDF or xacro file, and the expanded URDF on request.

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace wearplace::app {

struct RobotRequest {
  std::string robot;  // URDF, xacro or built-in name
  std::string tip = "tool0";
  std::vector<std::string> package_paths;
  std::map<std::string, std::string> xacro_args;
  std::string urdf_out;  // write the (expanded) URDF here
};

// Prints the chain from root to tip (each joint's type, axis, limits, effort and velocity), each body's
// mass and collision geometry, and the locked joints.
void run_robot(const RobotRequest& request, std::ostream& out);

// NAME:=VALUE arguments of --xacro-arg; an InputError names one without ":=".
std::map<std::string, std::string> parse_xacro_args(const std::vector<std::string>& given);

}  // namespace wearplace::app
