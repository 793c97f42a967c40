#pragma once
// `wearplace cell`: load a cell file and the robot's collision shapes, print what was understood, and
// optionally check one robot pose in the cell.

#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "core/spatial.hpp"

namespace wearplace::app {

struct CellRequest {
  std::string file;                     // cell YAML
  std::string robot = "ur3";            // URDF or built-in name
  std::string tip = "tool0";
  std::vector<std::string> package_paths;
  std::map<std::string, std::string> xacro_args;  // --xacro-arg NAME:=VALUE
  std::string srdf;                     // MoveIt SRDF (optional)
  std::vector<double> q;                // joint angles (rad); empty: no pose check
  Vector3 base_xyz = Vector3::Zero();   // base origin in the cell frame (m)
  Vector3 base_rpy = Vector3::Zero();   // base orientation (rad)
};

// Prints the objects, the robot's capsules and the allowed-collision list to `out`; with `q`, the pose's
// verdict and each link's clearance. Returns true when the pose (if any) is clear.
bool run_cell(const CellRequest& request, std::ostream& out, Diagnostics& diagnostics);

}  // namespace wearplace::app
