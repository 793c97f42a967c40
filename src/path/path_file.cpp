#include "path/path_file.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/text.hpp"
#include "io/pose_keys.hpp"

namespace wearplace {

namespace {

using io::read_rotation;

double positive(const io::YamlNode& node, const std::string& key, double fallback, const std::string& unit) {
  const auto child = node.find(key);
  if (!child) return fallback;
  const double v = child->as_double();
  if (!(v > 0) || !std::isfinite(v)) child->fail(fmt::format("must be a positive number of {}, got {}", unit, child->as_string()));
  return v;
}

SegmentSpec read_segment(const io::YamlNode& item) {
  const std::vector<std::string> known = {"line", "arc", "circle"};
  if (!item.is_map()) item.fail("a segment is a mapping", "write e.g. '- line: [0.3, 0.1, 0.2]'");
  const std::vector<std::string> kinds = item.keys();
  if (kinds.size() != 1)
    item.fail(fmt::format("a segment is one of line, arc or circle; this one has {} keys", kinds.size()),
              "write e.g. '- line: [0.3, 0.1, 0.2]' or '- arc: {via: [...], to: [...]}'");
  const std::string kind = kinds.front();
  if (std::find(known.begin(), known.end(), kind) == known.end())
    item.at(kind).fail(fmt::format("unknown segment type '{}'{}", kind, did_you_mean(kind, known)),
                       "a segment is a line, an arc or a circle");
  const io::YamlNode body = item.at(kind);
  SegmentSpec seg;
  seg.where = body.location();
  const std::vector<std::string> common = {"blend_radius", "blend_distance", "speed_fraction", "rpy_deg", "quaternion"};
  auto with_common = [&](std::vector<std::string> keys) {
    keys.insert(keys.end(), common.begin(), common.end());
    return keys;
  };
  if (kind == "line") {
    seg.kind = SegmentSpec::Kind::kLine;
    if (body.is_sequence()) {
      seg.to = body.as_vector3();
      return seg;
    }
    body.check_keys(with_common({"to"}));
    seg.to = body.at("to").as_vector3();
  } else if (kind == "arc") {
    body.check_keys(with_common({"via", "to", "center", "axis", "angle_deg"}));
    if (body.has("via")) {
      seg.kind = SegmentSpec::Kind::kArcVia;
      seg.via = body.at("via").as_vector3();
      seg.to = body.at("to").as_vector3();
      for (const char* k : {"center", "axis", "angle_deg"})
        if (body.has(k)) body.at(k).fail("an arc is given by via and to, or by center, axis and angle_deg, not both");
    } else {
      seg.kind = SegmentSpec::Kind::kArcCenter;
      seg.center = body.at("center").as_vector3();
      seg.axis = body.get_vector3("axis", Vector3::UnitZ());
      seg.angle = body.at("angle_deg").as_double();
      if (body.has("to")) body.at("to").fail("an arc by centre ends where its angle takes it: remove 'to'");
      if (!(std::abs(seg.angle) > 1e-12)) body.at("angle_deg").fail("the angle is zero", "give a non-zero angle in degrees");
    }
  } else {
    seg.kind = SegmentSpec::Kind::kCircle;
    body.check_keys(with_common({"center", "axis"}));
    seg.center = body.at("center").as_vector3();
    seg.axis = body.get_vector3("axis", Vector3::UnitZ());
  }
  if (const auto r = body.find("blend_radius")) {
    seg.blend_radius = r->as_double();
    if (!(seg.blend_radius >= 0)) r->fail("a blend radius is >= 0 (m)");
  }
  if (const auto d = body.find("blend_distance")) {
    seg.blend_distance = d->as_double();
    if (!(seg.blend_distance >= 0)) d->fail("a blend distance is >= 0 (m)");
    if (seg.blend_radius > 0) d->fail("give blend_radius or blend_distance, not both");
  }
  if (const auto f = body.find("speed_fraction")) {
    seg.speed_fraction = f->as_double();
    if (!(seg.speed_fraction > 0 && seg.speed_fraction <= 1))
      f->fail(fmt::format("speed_fraction must be in (0, 1], got {}", f->as_string()),
              "it scales the nominal speed; to go faster raise timing.speed");
  }
  seg.R_end = read_rotation(body);
  return seg;
}

}  // namespace

PathSpec read_path(const io::YamlNode& node) {
  node.check_keys({"name", "closed", "start", "orientation", "timing", "segments"});
  PathSpec spec;
  spec.where = node.location();
  spec.file = spec.where.file;
  spec.name = node.get_string("name", "");
  if (const auto closed = node.find("closed")) {
    spec.closed = closed->as_bool();
    spec.closed_where = closed->location();
  }
  spec.start = node.at("start").as_vector3();

  if (const auto o = node.find("orientation")) {
    o->check_keys({"rpy_deg", "quaternion", "follow_tangent", "down", "tangent_ramp"});
    const bool tangent = o->get_bool("follow_tangent", false);
    const std::optional<Matrix3> R = read_rotation(*o);
    if (tangent && R) o->fail("follow_tangent and a fixed orientation exclude each other", "keep one");
    if (tangent) {
      spec.orientation.kind = OrientationSpec::Kind::kFollowTangent;
      spec.orientation.down_C = o->get_vector3("down", Vector3(0, 0, -1));
      if (!(spec.orientation.down_C.norm() > 0)) o->at("down").fail("the direction is zero");
      spec.orientation.down_C.normalize();
      spec.orientation.tangent_ramp = positive(*o, "tangent_ramp", spec.orientation.tangent_ramp, "m");
    } else if (R) {
      spec.orientation.kind = OrientationSpec::Kind::kFixed;
      spec.orientation.R_CT = *R;
    } else {
      o->fail("give rpy_deg, quaternion or follow_tangent: true");
    }
  }

  if (const auto t = node.find("timing")) {
    t->check_keys({"speed", "accel", "angular_speed_deg", "angular_accel_deg", "centripetal_warning"});
    TimingSpec& tm = spec.timing;
    tm.speed = positive(*t, "speed", tm.speed, "m/s");
    tm.accel = positive(*t, "accel", tm.accel, "m/s^2");
    tm.angular_speed = positive(*t, "angular_speed_deg", tm.angular_speed, "deg/s");
    tm.angular_accel = positive(*t, "angular_accel_deg", tm.angular_accel, "deg/s^2");
    tm.centripetal_warning = positive(*t, "centripetal_warning", tm.centripetal_warning, "m/s^2");
  }

  const io::YamlNode segments = node.at("segments");
  const std::size_t n = segments.size();
  if (n == 0) segments.fail("the path has no segments", "add at least one line or arc");
  for (std::size_t i = 0; i < n; ++i) spec.segments.push_back(read_segment(segments.at(i)));
  return spec;
}

PathSpec load_path_file(const std::string& file) {
  const io::YamlDocument doc = io::YamlDocument::load_file(file);
  if (!doc.root().is_map()) doc.root().fail("a path file is a mapping with start, orientation, timing and segments");
  PathSpec spec = read_path(doc.root());
  doc.finish();
  return spec;
}

}  // namespace wearplace
