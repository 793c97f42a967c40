#pragma once
// The immutable model of a serial robot arm from its root link to a tip frame.
//
// Bodies: body 0 is the root link (fixed in the robot's base frame) and body i (1..dof) is moved by
// joint i. Every link of the URDF that hangs on the chain through fixed joints (side branches, frames
// past the tip, links between two moving joints) is merged into the body it hangs on: its mass
// properties are added (parallel-axis theorem) and it remains addressable as a Frame.
// All poses are in SI units; a body's frame is the frame of the link that starts it.

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/spatial.hpp"
#include "robot/srdf.hpp"

namespace wearplace {

enum class JointType { kRevolute, kContinuous, kPrismatic };

const char* to_string(JointType type);

// A joint's drive, its motor and gear seen at the joint: what the motor's torque carries besides the
// links' (docs/robot-model.md, "Drives"). All zero: no drive.
struct Drive {
  double armature = 0.0;  // reflected rotor inertia, N^2 J_rotor (kg m^2; kg for a prismatic joint)
  double viscous = 0.0;   // N m s/rad (N s/m)
  double coulomb = 0.0;   // N m (N), smoothed through zero speed (friction_force)
  double offset = 0.0;    // N m (N), a constant the drive adds
  bool given() const { return armature != 0.0 || viscous != 0.0 || coulomb != 0.0 || offset != 0.0; }
};

// Which joint torque wears the joint: the one the gear transmits (the links' alone, as in Kot et al.),
// or the motor's (the links' plus the drive's armature and friction).
enum class JointTorque { kGear, kMotor };

// The speed (rad/s, m/s) over which Coulomb friction turns from -coulomb to +coulomb: tanh(qd / it).
inline constexpr double kCoulombSmoothingSpeed = 0.01;

// The drive's friction at speed qd: viscous qd + coulomb tanh(qd / kCoulombSmoothingSpeed) + offset.
double friction_force(const Drive& drive, double qd);

struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  // joint frame J in the parent body's frame at q = 0; the child body's frame is J moved by q
  Pose X_PJ = Pose::Identity();
  Vector3 axis_J = Vector3::UnitZ();  // unit axis in J (and in the child body's frame)
  // position limits (rad or m); +-infinity for a continuous joint
  double q_min = -std::numeric_limits<double>::infinity();
  double q_max = std::numeric_limits<double>::infinity();
  double velocity_limit = 0.0;  // URDF <limit velocity> (rad/s or m/s)
  double effort_limit = 0.0;    // URDF <limit effort> (N m or N)
  // wear normalisation (Kot et al., Table 1): default to the URDF effort and velocity limits
  double tau_max = 0.0;
  double omega_max = 0.0;
  Drive drive;  // from the URDF's <dynamics damping friction> (viscous, coulomb) or robot.drives

  bool is_revolute() const { return type != JointType::kPrismatic; }
};

struct Geometry {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  std::string link;           // URDF link it came from
  Pose X_BG = Pose::Identity();  // in the body frame (the cylinder's axis is z of G)
  Vector3 box_size = Vector3::Zero();  // m
  double radius = 0.0;        // cylinder, sphere (m)
  double length = 0.0;        // cylinder (m)
  std::string mesh_uri;       // as written in the URDF
  std::string mesh_path;      // resolved file, empty when it could not be resolved
  Vector3 mesh_scale = Vector3::Ones();
};

struct Body {
  std::string name;  // the link that starts the body
  MassProperties mass_properties;  // the merged links, in the body frame
  std::vector<std::string> links;  // every URDF link merged into this body, the starting link first
  std::vector<Geometry> collisions;
  std::vector<Geometry> visuals;
};

// Any URDF link as a frame fixed on a body.
struct Frame {
  std::string name;
  int body = 0;
  Pose X_BF = Pose::Identity();
};

struct RobotModel {
  std::string name;         // URDF robot name
  std::string source;       // the file loaded, or "builtin:<name>"
  std::string root_link;
  std::string tip_frame;
  std::vector<Joint> joints;  // chain order, root to tip; joint i moves body i + 1
  std::vector<Body> bodies;   // dof() + 1
  std::vector<Frame> frames;  // every link, in URDF order
  int tip_index = 0;          // index into frames
  // the line of each element in the URDF text, for messages: "joint NAME" and "link NAME" (1-based)
  std::map<std::string, int> source_lines;
  std::vector<std::pair<std::string, double>> locked;  // joints held fixed, and their values (rad or m)
  std::vector<DisabledCollision> disabled_collisions;  // the SRDF's link pairs never checked (none without one)

  int dof() const { return static_cast<int>(joints.size()); }
  const Frame& tip() const { return frames[static_cast<std::size_t>(tip_index)]; }
  // index of a frame by link name
  std::optional<int> find_frame(const std::string& link) const;
  std::vector<std::string> frame_names() const;
  // total mass of the moving bodies (kg)
  double moving_mass() const;
  // where a joint or link is written: the URDF and the element's line (0 when unknown)
  SourceLocation where(const std::string& element, const std::string& element_name, const std::string& key) const;
};

// Some joint of the chain has a drive (Joint::drive): without one a motor's torque is the gear's.
bool any_drive_given(const RobotModel& model);

// A robot whose moving links carry no mass at all has no joint torques but its payload's: one problem
// per moving body, naming its links and how to give their masses. Empty when some moving body has mass.
std::vector<Problem> missing_mass_problems(const RobotModel& model);

}  // namespace wearplace
