#pragma once
// The geometry of a path as pieces parameterised by arc length: lines and circular arcs, including the
// tangent arcs that blend corners. Everything is analytic: position p(s), unit tangent p'(s), curvature
// vector p''(s) and p'''(s).

#include <vector>

#include "core/diagnostics.hpp"
#include "path/path_spec.hpp"

namespace wearplace {

struct PathPiece {
  enum class Kind { kLine, kArc };
  Kind kind = Kind::kLine;
  double s0 = 0.0;      // arc length at the start of the piece (m)
  double length = 0.0;  // m
  int segment = 0;      // index of the SegmentSpec it comes from
  bool is_blend = false;
  // line: p = p0 + s dir
  Vector3 p0 = Vector3::Zero();
  Vector3 dir = Vector3::UnitX();
  // arc: p = c + r (cos(s/r) u + sin(s/r) v)
  Vector3 center = Vector3::Zero();
  Vector3 u = Vector3::UnitX(), v = Vector3::UnitY();
  double radius = 0.0;

  struct Point {
    Vector3 p, d1, d2, d3;  // p, dp/ds, d2p/ds2, d3p/ds3
  };
  Point at(double s_local) const;
  Vector3 start() const { return at(0.0).p; }
  Vector3 end() const { return at(length).p; }
};

struct PathGeometry {
  std::vector<PathPiece> pieces;
  // piece k and k + 1 join with a continuous tangent (the TCP does not stop there)
  std::vector<bool> smooth_join;  // size pieces - 1
  // arc length at each user waypoint (start, segment ends) and, with blends, at the middle of each blend
  std::vector<double> waypoint_s;
  double length = 0.0;

  // the piece that holds arc length s (clamped to the path)
  std::size_t piece_at(double s) const;
  PathPiece::Point at(double s) const;
};

// Builds the pieces; throws InputError (with the segment's file, line and key) for a zero-length
// segment, collinear arc points, a start point off an arc's plane, a blend the segments cannot hold,
// or a path marked closed that is not.
PathGeometry build_geometry(const PathSpec& spec);

}  // namespace wearplace
