#pragma once
// Collision shapes of the robot and its tool: capsules (a segment and a radius) fixed on the bodies.
//
// From the URDF's collision elements: a sphere exactly; a cylinder (radius r, length l) by the capsule
// whose segment is the axis shortened by t = min(r, l) / 2 at each end and whose radius is
// R = sqrt(r^2 + t^2): it encloses the cylinder, overhangs its end faces by R - t (0.62 r when t = r / 2)
// and its side by R - r (0.12 r); a box by the same rule about its longest axis with r the half diagonal
// of its cross-section; a mesh by a few capsules fitted to its own points (cell/capsule_fit.hpp).

#include <string>
#include <utility>
#include <vector>

#include "cell/cell.hpp"
#include "robot/robot_model.hpp"

namespace wearplace {

struct Capsule {
  int body = 0;          // robot body it is fixed on (0 = the root link)
  bool tool = false;     // part of the tool (may touch a workpiece)
  std::string link;      // URDF link (or "tool")
  Vector3 a = Vector3::Zero(), b = Vector3::Zero();  // segment ends in the body frame (m)
  double radius = 0.0;   // m
};

// The enclosing capsule of a cylinder of `radius` and `length` along z of X_BG (see above).
Capsule fit_cylinder_capsule(const Pose& X_BG, double radius, double length);

// Why a pair of groups is not checked for self-collision.
enum class UncheckedReason { kAdjacent, kSrdf, kStudy, kSampledAlwaysTouching, kSampledNeverNear };
const char* to_string(UncheckedReason why);

struct UncheckedPair {
  std::string first, second;  // group names
  UncheckedReason why = UncheckedReason::kAdjacent;
  std::string detail;         // the SRDF's reason (Adjacent, Never, Default, ...)
};

struct RobotShapes {
  std::vector<Capsule> capsules;
  // groups for self-collision: one per body, and the tool as group dof() + 1
  std::vector<std::string> group_names;
  std::vector<int> group_of;                    // per capsule
  std::vector<std::pair<int, int>> checked;     // capsule pairs checked for self-collision
  std::vector<UncheckedPair> unchecked;         // group pairs never checked, and why (groups with capsules only)
  // per body: its collision mesh in the body frame (its primitives meshed) where any of its collision
  // elements is a mesh, for the exact narrow phase behind the capsules; empty where the capsules are the
  // shape (bodies of primitives only)
  std::vector<TriangleMesh> body_meshes;
};

// Capsules of every body from the model's collision elements (meshes loaded to fit their bounds) and of
// the tool (given in the tool0 frame: `tool_frame` is that frame's index in the model). The pairs not
// checked for self-collision, together: adjacent groups; the model's SRDF pairs (a link it does not have
// is a warning); `settings.allowed_pairs` (an unknown link is an InputError); and the pairs that touch in
// all of `settings.allowed_samples` seeded random joint poses within the limits, or in none while never
// coming within 0.05 m (a near miss keeps a pair checked).
RobotShapes make_robot_shapes(const RobotModel& model, const std::vector<Capsule>& tool_capsules_in_tool0, int tool_frame,
                              const CollisionSettings& settings, Diagnostics& diagnostics);

// The robot's look for the renders: each body's <visual> geometry as one mesh in the body frame (meshes
// loaded with their URDF scale, primitives meshed); empty for a body with no visual, or whose visual
// mesh is missing or does not load (a note says which: the renders draw that body's capsules instead).
std::vector<TriangleMesh> robot_visual_meshes(const RobotModel& model, Diagnostics& diagnostics);

}  // namespace wearplace
