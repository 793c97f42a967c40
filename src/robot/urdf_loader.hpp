#pragma once
// Loading a RobotModel from a URDF file or a built-in robot (urdfdom stays inside this module).

#include <map>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "robot/robot_model.hpp"

namespace wearplace {

struct RobotLoadOptions {
  std::string tip = "tool0";               // tip frame (a link name)
  std::vector<std::string> package_paths;  // directories searched for package://NAME/... mesh URIs
  bool use_ros_package_path = true;        // also search $ROS_PACKAGE_PATH
  std::string srdf;                        // a MoveIt SRDF whose <disable_collisions> pairs are never checked
  std::map<std::string, std::string> xacro_args;  // a xacro file's NAME:=VALUE arguments (robot/xacro.hpp)
  // wear normalisation overrides by joint name (N m or N; rad/s or m/s); default: URDF effort, velocity
  std::map<std::string, double> tau_max;
  std::map<std::string, double> omega_max;
  // position limit overrides by joint name: [lower, upper] (rad or m); default: URDF lower, upper
  std::map<std::string, std::pair<double, double>> position;
  // joints held at a value and so fixed: fingers, grippers, axes not searched; the value in SI (rad or
  // m), and whether the study gave it in degrees (which a prismatic joint refuses, as metres a revolute one)
  struct HeldValue {
    double value = 0.0;
    bool degrees = false;
  };
  std::map<std::string, HeldValue> locked_joints;
  // a link's mass properties, replacing its <inertial> (or standing for a missing one): mass (kg),
  // centre of mass in the link frame (m), inertia about the centre of mass in the link's axes (kg m^2)
  struct LinkInertia {
    double mass = 0.0;
    Vector3 com = Vector3::Zero();
    Matrix3 inertia = Matrix3::Zero();
  };
  std::map<std::string, LinkInertia> links;
  // a joint's drive, replacing what the URDF's <dynamics> gives (robot.drives)
  std::map<std::string, Drive> drives;
  // where these came from, for messages: the study file, and each key's place in it ("robot.links.NAME",
  // "robot.locked_joints.NAME", "robot.limits.tau_max.NAME", ...)
  std::string options_file;
  std::map<std::string, SourceLocation> where;
};

// A URDF nested deeper than this is refused before it is parsed (the parser recurses per level).
inline constexpr int kMaxUrdfDepth = 100;

// Load a robot from `urdf`: a path to a .urdf file, or the name of a built-in robot ("ur3").
// A name without a '/' and without a file extension that matches a built-in robot means the built-in,
// even if a file of that name exists in the working directory.
// Throws InputError for a missing or malformed file, a tip frame not in the model, a movable joint off
// the chain, an unsupported joint type, or invalid mass properties. Warnings (unresolved mesh URIs,
// zero limits) go to `diagnostics` when given.
RobotModel load_robot(const std::string& urdf, const RobotLoadOptions& options = {},
                      Diagnostics* diagnostics = nullptr);

// Load from URDF text; `source` names it in messages, `base_dir` resolves relative mesh paths.
RobotModel load_robot_from_string(const std::string& xml, const std::string& source, const std::string& base_dir,
                                  const RobotLoadOptions& options = {}, Diagnostics* diagnostics = nullptr);

// The URDF text `urdf` stands for: a built-in's, a file's, or a xacro file expanded (options.xacro_args,
// options.package_paths for $(find)).
std::string robot_description_text(const std::string& urdf, const RobotLoadOptions& options = {});

// Built-in robots, compiled into the binary.
std::vector<std::string> builtin_robot_names();
bool is_builtin_robot(const std::string& name);
// the URDF text of a built-in robot; InputError if there is none of that name
const std::string& builtin_robot_urdf(const std::string& name);

// Where a mesh URI points: package://PKG/rel through the package paths (DIR/PKG/rel, DIR/share/PKG/rel,
// or DIR/rel when DIR is itself named PKG), file:///abs, or a path relative to base_dir.
// Returns "" when no such file exists.
std::string resolve_mesh_uri(const std::string& uri, const std::string& base_dir,
                             const std::vector<std::string>& package_paths);

}  // namespace wearplace
