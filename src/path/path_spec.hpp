#pragma once
// A tool path as the user wrote it (docs/path-format.md): waypoints and segments in the cell frame C,
// the TCP orientation, and the timing. Plain data; src/path/path_file.cpp reads it from YAML and
// src/path/timed_path.hpp turns it into a timed, sampled path.

#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/spatial.hpp"

namespace wearplace {

struct OrientationSpec {
  enum class Kind { kNone, kFixed, kFollowTangent };
  Kind kind = Kind::kNone;
  Matrix3 R_CT = Matrix3::Identity();           // kFixed: the tool (TCP) axes in the cell frame
  Vector3 down_C = Vector3(0.0, 0.0, -1.0);     // kFollowTangent: tool z as close to this as possible
  // kFollowTangent: on arcs, the turn rate of the tool ramps up and down over this length at both ends
  // (at most a third of the arc), so that angular velocity is continuous where curvature jumps; the tool
  // x axis is exact elsewhere and lags the tangent by at most 0.2 ramp / radius inside a ramp (m)
  double tangent_ramp = 0.01;
};

struct SegmentSpec {
  enum class Kind { kLine, kArcVia, kArcCenter, kCircle };
  Kind kind = Kind::kLine;
  Vector3 to = Vector3::Zero();      // line, arc by via: the end point (m)
  Vector3 via = Vector3::Zero();     // arc by via: a point on the arc between start and end
  Vector3 center = Vector3::Zero();  // arc by centre, circle
  Vector3 axis = Vector3::UnitZ();   // arc by centre, circle: rotation axis (right-hand rule)
  double angle = 0.0;                // arc by centre: swept angle (rad, signed about axis)
  // corner blend at the end waypoint of this segment (a tangent arc into the next line segment):
  // give the arc radius, or the UR-style distance from the waypoint at which blending starts
  double blend_radius = 0.0;    // m, 0 = none
  double blend_distance = 0.0;  // m, 0 = none
  double speed_fraction = 1.0;  // of the nominal speed, (0, 1]
  std::optional<Matrix3> R_end;  // tool orientation reached at the end waypoint (else: unchanged)
  SourceLocation where;          // for messages
};

struct TimingSpec {
  double speed = 0.1;                        // nominal TCP speed (m/s)
  double accel = 1.0;                        // tangential acceleration limit (m/s^2)
  double angular_speed = M_PI / 2;           // reorientation speed limit (rad/s)
  double angular_accel = 2 * M_PI;           // reorientation acceleration limit (rad/s^2)
  double centripetal_warning = 1.0;          // warn when v^2/r exceeds this (m/s^2)
};

struct PathSpec {
  std::string name;
  std::string file;  // where it came from ("" for inline)
  Vector3 start = Vector3::Zero();
  OrientationSpec orientation;
  std::vector<SegmentSpec> segments;
  bool closed = false;  // start == end within 1e-9 m, checked
  SourceLocation closed_where;  // the 'closed' key, for messages
  TimingSpec timing;
  SourceLocation where;
};

}  // namespace wearplace
