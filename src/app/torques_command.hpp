#pragma once
// `wearplace torques`: joint torques by inverse dynamics for a CSV of joint states.

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "core/spatial.hpp"

namespace wearplace::app {

struct TorquesRequest {
  std::string robot = "ur3";  // URDF path or built-in name
  std::string tip = "tool0";
  std::vector<std::string> package_paths;
  std::map<std::string, std::string> xacro_args;  // --xacro-arg NAME:=VALUE
  Vector3 gravity = Vector3(0.0, 0.0, -9.81);  // in the robot's root frame (m/s^2)
  double payload_mass = 0.0;                   // kg
  Vector3 payload_com = Vector3::Zero();       // in the tip frame (m)
  std::string states_csv;                      // q1..qN, qd1..qdN, qdd1..qddN
  bool motor = false;                          // the motor's torque: with the drives (--torque motor)
  std::string drives_file;                     // robot.drives as a file (--drives)
};

// Reads the states, computes tau for every row and writes the CSV `tau1..tauN` (17 significant digits)
// to `out`, all at once after every row is computed. Throws InputError for bad input.
void run_torques(const TorquesRequest& request, std::ostream& out, Diagnostics& diagnostics);

// "gx,gy,gz" -> vector; InputError naming `option` otherwise
Vector3 parse_vector3(const std::string& text, const std::string& option);

}  // namespace wearplace::app
