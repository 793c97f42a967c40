#include "path/geometry.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace wearplace {

namespace {

constexpr double kMinLength = 1e-9;  // m: a shorter segment is an error

[[noreturn]] void fail(const SegmentSpec& seg, const std::string& what, const std::string& hint) {
  throw InputError(Problem{seg.where, what, hint});
}

PathPiece make_line(const Vector3& a, const Vector3& b, int segment) {
  PathPiece piece;
  piece.kind = PathPiece::Kind::kLine;
  piece.p0 = a;
  piece.length = (b - a).norm();
  piece.dir = piece.length > 0 ? Vector3((b - a) / piece.length) : Vector3::UnitX();
  piece.segment = segment;
  return piece;
}

// arc from `start` about `center` and unit `axis` through `angle` (> 0 about axis)
PathPiece make_arc(const Vector3& start, const Vector3& center, const Vector3& axis, double angle, int segment) {
  PathPiece piece;
  piece.kind = PathPiece::Kind::kArc;
  piece.center = center;
  const Vector3 k = angle >= 0 ? axis.normalized() : Vector3(-axis.normalized());
  piece.radius = (start - center).norm();
  piece.u = (start - center) / piece.radius;
  piece.v = k.cross(piece.u);
  piece.length = piece.radius * std::abs(angle);
  piece.segment = segment;
  return piece;
}

// the arc from a through b to c; fails on collinear points
PathPiece arc_through(const Vector3& a, const Vector3& b, const Vector3& c, const SegmentSpec& seg, int segment) {
  const Vector3 ab = b - a, ac = c - a;
  const Vector3 n = ab.cross(ac);
  const double scale = std::max(ab.norm(), ac.norm());
  if (n.norm() <= 1e-9 * scale * scale)
    fail(seg, "the arc's start, via and end points are collinear (or two of them coincide)",
         "move the via point off the line, or use a line segment");
  // circumcentre of the triangle a, b, c
  const Vector3 center =
      a + (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2.0 * n.squaredNorm());
  const Vector3 k = n.normalized();  // a -> b -> c turns positively about n
  const Vector3 u = (a - center).normalized();
  const Vector3 w = (c - center).normalized();
  double angle = std::atan2(u.cross(w).dot(k), u.dot(w));
  if (angle <= 0) angle += 2 * M_PI;
  return make_arc(a, center, k, angle, segment);
}

}  // namespace

PathPiece::Point PathPiece::at(double s) const {
  Point pt;
  if (kind == Kind::kLine) {
    pt.p = p0 + s * dir;
    pt.d1 = dir;
    pt.d2.setZero();
    pt.d3.setZero();
    return pt;
  }
  const double phi = s / radius;
  const double c = std::cos(phi), sn = std::sin(phi);
  const Vector3 radial = c * u + sn * v;
  pt.p = center + radius * radial;
  pt.d1 = -sn * u + c * v;
  pt.d2 = -radial / radius;
  pt.d3 = -pt.d1 / (radius * radius);
  return pt;
}

std::size_t PathGeometry::piece_at(double s) const {
  // last piece whose start is <= s, where a start within kJoinSnap (1e-12 m) counts as reached: at a
  // join the next piece decides, whatever rounding put s a hair before it (so that translating a path
  // cannot flip a sample between the one-sided values of a curvature jump)
  std::size_t lo = 0, hi = pieces.size();
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (pieces[mid].s0 <= s + 1e-12) lo = mid; else hi = mid;
  }
  return lo;
}

PathPiece::Point PathGeometry::at(double s) const {
  const PathPiece& piece = pieces[piece_at(s)];
  return piece.at(std::clamp(s - piece.s0, 0.0, piece.length));
}

PathGeometry build_geometry(const PathSpec& spec) {
  if (spec.segments.empty())
    throw InputError(Problem{spec.where, "the path has no segments", "add a list 'segments' with at least one line or arc"});

  // 1. one raw piece per segment, each starting where the previous one ends
  std::vector<PathPiece> raw;
  Vector3 here = spec.start;
  for (std::size_t i = 0; i < spec.segments.size(); ++i) {
    const SegmentSpec& seg = spec.segments[i];
    const int index = static_cast<int>(i);
    PathPiece piece;
    switch (seg.kind) {
      case SegmentSpec::Kind::kLine:
        piece = make_line(here, seg.to, index);
        break;
      case SegmentSpec::Kind::kArcVia:
        piece = arc_through(here, seg.via, seg.to, seg, index);
        break;
      case SegmentSpec::Kind::kArcCenter:
      case SegmentSpec::Kind::kCircle: {
        if (!(seg.axis.norm() > 0)) fail(seg, "the axis is zero", "give the arc's axis, e.g. [0, 0, 1]");
        const Vector3 k = seg.axis.normalized();
        const double off_plane = (here - seg.center).dot(k);
        if (std::abs(off_plane) > 1e-9)
          fail(seg, fmt::format("the start point is {:.3g} m off the plane through the centre normal to the axis", off_plane),
               "the arc starts where the previous segment ends: move the centre or fix the axis");
        if ((here - seg.center).norm() < kMinLength)
          fail(seg, "the start point is the centre: the radius is zero", "move the centre");
        const double angle = seg.kind == SegmentSpec::Kind::kCircle ? 2 * M_PI : seg.angle;
        piece = make_arc(here, seg.center, k, angle, index);
        break;
      }
    }
    if (piece.length < kMinLength)
      fail(seg, fmt::format("zero-length segment (it ends where it starts, at [{:.6g}, {:.6g}, {:.6g}])", here.x(),
                            here.y(), here.z()),
           "remove it or give it a different end point");
    here = piece.end();
    raw.push_back(piece);
  }
  if (spec.closed && (here - spec.start).norm() > 1e-9)
    throw InputError(Problem{spec.closed_where.file.empty() ? spec.where : spec.closed_where,
                             fmt::format("the path is marked closed but ends {:.6g} m from its start", (here - spec.start).norm()),
                             "make the last segment end at the start point, or set closed: false"});

  // 2. corner blends: a tangent arc between two lines, shortening both by d = r tan(turn / 2)
  std::vector<double> trim_start(raw.size(), 0.0), trim_end(raw.size(), 0.0);
  std::vector<std::optional<PathPiece>> blend_after(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const SegmentSpec& seg = spec.segments[i];
    if (seg.blend_radius <= 0 && seg.blend_distance <= 0) continue;
    if (i + 1 == raw.size())
      fail(seg, "a blend at the end of the path", "the TCP stops at the end: remove the blend of the last segment");
    if (raw[i].kind != PathPiece::Kind::kLine || raw[i + 1].kind != PathPiece::Kind::kLine)
      fail(seg, "blends join two line segments", "this segment or the next is an arc: remove the blend");
    const Vector3 a = raw[i].dir, b = raw[i + 1].dir;
    const double turn = std::atan2(a.cross(b).norm(), a.dot(b));
    if (turn < 1e-9) continue;  // straight on: nothing to blend
    if (turn > M_PI - 1e-6)
      fail(seg, "the path reverses at this waypoint: no arc can blend it", "remove the blend; the TCP stops and turns back");
    const double t = std::tan(turn / 2);
    const double radius = seg.blend_radius > 0 ? seg.blend_radius : seg.blend_distance / t;
    const double d = radius * t;
    trim_end[i] = d;
    trim_start[i + 1] = d;
    const double room_here = raw[i].length - trim_start[i];
    const double room_next = raw[i + 1].length;  // a blend at its far end is checked below
    if (d > room_here + 1e-12 || d > room_next + 1e-12)
      fail(seg, fmt::format("the blend needs {:.4g} m of each adjacent line (radius {:.4g} m, turn {:.1f} deg) but only "
                            "{:.4g} m and {:.4g} m are free",
                            d, radius, turn * 180 / M_PI, room_here, room_next),
           "use a smaller blend_radius / blend_distance or longer segments");
    const Vector3 corner = raw[i].end();
    const Vector3 start = corner - d * a;
    const Vector3 normal_in_plane = (b - a.dot(b) * a).normalized();  // towards the inside of the turn
    PathPiece arc = make_arc(start, start + radius * normal_in_plane, a.cross(b).normalized(), turn, static_cast<int>(i));
    arc.is_blend = true;
    blend_after[i] = arc;
  }
  // the two blends at either end of one line must not overlap
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (trim_start[i] + trim_end[i] > raw[i].length + 1e-12)
      fail(spec.segments[i],
           fmt::format("the blends at both ends of this {:.4g} m line need {:.4g} m and {:.4g} m", raw[i].length,
                       trim_start[i], trim_end[i]),
           "use smaller blends or a longer segment");

  // 3. the final pieces with their arc lengths, the joins, the waypoint positions in s
  PathGeometry g;
  g.waypoint_s.push_back(0.0);
  double s = 0.0;
  auto push = [&](PathPiece piece) {
    piece.s0 = s;
    s += piece.length;
    g.pieces.push_back(piece);
  };
  for (std::size_t i = 0; i < raw.size(); ++i) {
    PathPiece line = raw[i];
    if (line.kind == PathPiece::Kind::kLine && (trim_start[i] > 0 || trim_end[i] > 0)) {
      line = make_line(raw[i].start() + trim_start[i] * raw[i].dir, raw[i].end() - trim_end[i] * raw[i].dir,
                       static_cast<int>(i));
    }
    if (line.length > 1e-12) push(line);
    if (blend_after[i]) {
      push(*blend_after[i]);
      g.waypoint_s.push_back(s - blend_after[i]->length / 2);
    } else {
      g.waypoint_s.push_back(s);
    }
  }
  g.length = s;
  for (std::size_t k = 0; k + 1 < g.pieces.size(); ++k) {
    const Vector3 t_end = g.pieces[k].at(g.pieces[k].length).d1;
    const Vector3 t_start = g.pieces[k + 1].at(0.0).d1;
    g.smooth_join.push_back((t_end - t_start).norm() < 1e-9);
  }
  return g;
}

}  // namespace wearplace
