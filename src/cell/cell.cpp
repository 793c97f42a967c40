#include "cell/cell.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include "core/text.hpp"
#include "io/pose_keys.hpp"

namespace wearplace {

const char* to_string(ObjectRole role) {
  switch (role) {
    case ObjectRole::kObstacle: return "obstacle";
    case ObjectRole::kWorkpiece: return "workpiece";
    case ObjectRole::kMount: return "mount";
  }
  return "?";
}

const char* to_string(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::kMesh: return "mesh";
    case ShapeKind::kBox: return "box";
    case ShapeKind::kCylinder: return "cylinder";
    case ShapeKind::kSphere: return "sphere";
    case ShapeKind::kPlane: return "plane";
  }
  return "?";
}

std::size_t Cell::triangle_count() const {
  std::size_t n = 0;
  for (const CellObject& o : objects) n += o.mesh.size();
  return n;
}

namespace {

double positive_length(const io::YamlNode& node) {
  const double v = node.as_double();
  if (!(v > 0.0) || !std::isfinite(v)) node.fail(fmt::format("must be a positive length in metres, got {}", node.as_string()));
  return v;
}

double non_negative_length(const io::YamlNode& node) {
  const double v = node.as_double();
  if (!(v >= 0.0) || !std::isfinite(v)) node.fail(fmt::format("must be a length >= 0 in metres, got {}", node.as_string()));
  return v;
}

CellObjectSpec read_object(const io::YamlNode& item, const std::string& base_dir, std::size_t index) {
  const std::vector<std::string> shapes = {"mesh", "box", "cylinder", "sphere", "plane"};
  item.check_keys({"name", "role", "follows_base", "touch_links", "mesh", "box", "cylinder", "sphere", "plane", "units", "scale",
                   "up_axis", "tessellation_mm", "split", "xyz", "rpy_deg", "quaternion"});
  CellObjectSpec o;
  o.where = item.location();
  o.name = item.get_string("name", fmt::format("object{}", index + 1));
  const std::string role = item.get_string("role", "obstacle");
  const std::vector<std::string> roles = {"obstacle", "workpiece", "mount"};
  if (role == "obstacle") o.role = ObjectRole::kObstacle;
  else if (role == "workpiece") o.role = ObjectRole::kWorkpiece;
  else if (role == "mount") o.role = ObjectRole::kMount;
  else item.at("role").fail(fmt::format("unknown role '{}'{}", role, did_you_mean(role, roles)), "use obstacle, workpiece or mount");
  o.follows_base = item.get_bool("follows_base", false);
  if (o.follows_base && o.role != ObjectRole::kMount)
    item.at("follows_base").fail("only a mount can follow the base", "set `role: mount` or remove follows_base");
  o.X_PO = io::read_pose(item);
  if (const auto touch = item.find("touch_links")) {
    if (o.role != ObjectRole::kMount) touch->fail("only a mount has links that may touch it", "set `role: mount` or remove touch_links");
    if (!touch->is_sequence()) touch->fail("a list of link names", "e.g. touch_links: [base_link, shoulder_link]");
    std::vector<std::string> links;
    for (std::size_t i = 0; i < touch->size(); ++i) links.push_back(touch->at(i).as_string());
    o.touch_links = links;
  }

  std::vector<std::string> given;
  for (const std::string& s : shapes)
    if (item.has(s)) given.push_back(s);
  if (given.size() != 1)
    item.fail(given.empty() ? "an object needs a shape" : fmt::format("an object has one shape, this one has {}", quoted_list(given)),
              "give one of mesh: FILE, box: [x, y, z], cylinder: {radius, length}, sphere: {radius}, plane: true");
  const std::string shape = given.front();
  const io::YamlNode s = item.at(shape);
  auto no_mesh_keys = [&]() {
    for (const char* k : {"units", "scale", "up_axis", "tessellation_mm", "split"})
      if (item.has(k)) item.at(k).fail(fmt::format("'{}' applies to a mesh, not to a {}", k, shape));
  };
  if (shape == "mesh") {
    o.shape = ShapeKind::kMesh;
    const std::filesystem::path file = s.as_string();
    o.mesh.file = (file.is_relative() ? std::filesystem::path(base_dir) / file : file).lexically_normal().string();
    o.mesh.where = s.location();
    if (const auto u = item.find("units")) {
      const std::string unit = u->as_string();
      o.mesh.units = parse_length_unit(unit);
      if (!o.mesh.units)
        u->fail(fmt::format("unknown unit '{}'{}", unit, did_you_mean(unit, {"m", "mm", "cm", "in"})), "use m, mm, cm or in");
    }
    if (const auto sc = item.find("scale")) {
      if (item.has("units")) sc->fail("give units or scale, not both");
      if (sc->is_sequence()) o.mesh.scale = sc->as_vector3();
      else o.mesh.scale = Vector3::Constant(sc->as_double());
      if (!(o.mesh.scale->minCoeff() > 0.0) || !o.mesh.scale->allFinite()) sc->fail("scale factors must be positive");
    }
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const bool cad = ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs";
    for (const char* k : {"tessellation_mm", "split"})
      if (item.has(k) && !cad) item.at(k).fail(fmt::format("'{}' applies to a STEP or IGES file, not to a {} mesh", k, ext.empty() ? "" : ext.substr(1)));
    if (const auto t = item.find("tessellation_mm")) {
      const double mm = t->as_double();
      if (!(mm >= 0.01 && mm <= 50.0)) t->fail(fmt::format("tessellation_mm {} is outside 0.01 to 50 mm", t->as_string()), "the default is 0.5 mm");
      o.mesh.tessellation = mm * 1e-3;
    }
    o.split = item.get_bool("split", false);
    if (const auto up = item.find("up_axis")) {
      const std::string axis = up->as_string();
      if (axis == "z") o.mesh.up_axis = UpAxis::kZ;
      else if (axis == "y") o.mesh.up_axis = UpAxis::kY;
      else up->fail(fmt::format("up_axis '{}' is neither z nor y", axis), "use z (CAD, STL) or y (glTF, many DCC tools)");
    }
  } else if (shape == "box") {
    no_mesh_keys();
    o.shape = ShapeKind::kBox;
    o.size = s.as_vector3();
    if (!(o.size.minCoeff() > 0.0) || !o.size.allFinite()) s.fail("box sizes [x, y, z] must be positive lengths in metres");
  } else if (shape == "cylinder") {
    no_mesh_keys();
    o.shape = ShapeKind::kCylinder;
    s.check_keys({"radius", "length"});
    o.radius = positive_length(s.at("radius"));
    o.length = positive_length(s.at("length"));
  } else if (shape == "sphere") {
    no_mesh_keys();
    o.shape = ShapeKind::kSphere;
    if (s.is_map()) {
      s.check_keys({"radius"});
      o.radius = positive_length(s.at("radius"));
    } else {
      o.radius = positive_length(s);
    }
  } else {
    no_mesh_keys();
    o.shape = ShapeKind::kPlane;
    if (!s.as_bool()) s.fail("write `plane: true` (the plane z = 0 of the object frame, solid below)");
  }
  return o;
}

}  // namespace

CellSpec read_cell(const io::YamlNode& node, const std::string& base_dir) {
  node.check_keys({"objects", "margin", "self_margin", "horizon", "self_collision", "allowed_self_collisions",
                   "self_collision_samples", "skip_by_displacement"});
  CellSpec cell;
  CollisionSettings& c = cell.collision;
  if (const auto m = node.find("margin")) c.margin = non_negative_length(*m);
  if (const auto m = node.find("self_margin")) c.self_margin = non_negative_length(*m);
  if (const auto h = node.find("horizon")) c.horizon = positive_length(*h);
  if (c.horizon <= c.margin)
    node.fail(fmt::format("horizon {} m must be larger than the margin {} m", c.horizon, c.margin));
  c.self_collision = node.get_bool("self_collision", true);
  c.skip_by_displacement = node.get_bool("skip_by_displacement", true);
  if (const auto n = node.find("self_collision_samples")) {
    c.allowed_samples = static_cast<int>(n->as_int());
    if (c.allowed_samples < 100 || c.allowed_samples > 10000000) n->fail("self_collision_samples must be between 100 and 10000000");
  }
  if (const auto pairs = node.find("allowed_self_collisions")) {
    for (std::size_t i = 0; i < pairs->size(); ++i) {
      const io::YamlNode p = pairs->at(i);
      if (!p.is_sequence() || p.size() != 2) p.fail("each allowed pair is [link_a, link_b]");
      c.allowed_pairs.emplace_back(p.at(std::size_t{0}).as_string(), p.at(std::size_t{1}).as_string());
      c.allowed_pairs_where.push_back(p.location());
    }
  }
  if (const auto objects = node.find("objects")) {
    if (!objects->is_sequence()) objects->fail("objects is a list", "write '- name: table' items under objects:");
    std::set<std::string> names;
    for (std::size_t i = 0; i < objects->size(); ++i) {
      CellObjectSpec o = read_object(objects->at(i), base_dir, i);
      if (!names.insert(o.name).second)
        objects->at(i).at("name").fail(fmt::format("object name '{}' is used twice", o.name), "give every object its own name");
      cell.objects.push_back(std::move(o));
    }
  }
  return cell;
}

CellSpec load_cell_file(const std::string& file) {
  const io::YamlDocument doc = io::YamlDocument::load_file(file);
  CellSpec cell = read_cell(doc.root(), std::filesystem::path(file).parent_path().string());
  doc.finish();
  return cell;
}


namespace {

// A mesh whose size or place in the cell makes no sense in the units it was read with: a cell part is
// at most 50 m across and within 20 m of the cell origin. A warning that names the likely unit (sizes
// under 1 cm or over 100 m are refused by load_mesh).
void warn_unlikely_units(const CellObject& o, Diagnostics& diagnostics) {
  const CellObjectSpec& s = o.spec;
  const double diagonal = o.bounds.diagonal().norm();
  const double far = std::max(o.bounds.min().cwiseAbs().maxCoeff(), o.bounds.max().cwiseAbs().maxCoeff());
  const std::string read = o.info.scale_source.empty() ? std::string("as given") : o.info.scale_source;
  if (diagonal > 50.0)
    diagnostics.warn(s.where, fmt::format("object '{}': {:.4g} m across ({}), more than a cell holds: is the file in millimetres? "
                                          "(`units: mm`)", s.name, diagonal, read));
  if (far > 20.0)
    diagnostics.warn(s.where, fmt::format("object '{}' reaches {:.4g} m from the cell origin ({}): is the file in millimetres (`units: mm`), "
                                          "or is its placement (`xyz`) in millimetres?", s.name, far, read));
}

// The parts of a STEP or IGES assembly as objects of their own, named "<object>/<part>" (numbered where
// the file names none, or names two alike), each with its colour.
std::vector<CellObject> split_parts(const CellObject& whole) {
  std::vector<CellObject> out;
  std::map<std::string, int> seen;
  for (std::size_t k = 0; k < whole.info.parts.size(); ++k) {
    const MeshPart& part = whole.info.parts[k];
    CellObject o;
    o.spec = whole.spec;
    std::string name = part.name.empty() ? fmt::format("part{}", k + 1) : part.name;
    if (const int n = ++seen[name]; n > 1) name += fmt::format("#{}", n);
    o.spec.name = whole.spec.name + "/" + name;
    o.info = whole.info;
    o.info.parts = {part};
    o.info.parts.front().first = 0;
    o.colour = part.colour;
    std::map<int, int> index;
    for (std::size_t t = part.first; t < part.first + part.count; ++t) {
      std::array<int, 3> tri{};
      for (int c = 0; c < 3; ++c) {
        const int v = whole.mesh.triangles[t][static_cast<std::size_t>(c)];
        const auto [it, added] = index.emplace(v, static_cast<int>(o.mesh.vertices.size()));
        if (added) o.mesh.vertices.push_back(whole.mesh.vertices[static_cast<std::size_t>(v)]);
        tri[static_cast<std::size_t>(c)] = it->second;
      }
      o.mesh.triangles.push_back(tri);
    }
    o.info.triangles = o.mesh.size();
    o.info.watertight = is_watertight(o.mesh);
    out.push_back(std::move(o));
  }
  return out;
}

// the colour of a whole assembly: its parts' when they all have the same one
std::optional<std::array<float, 3>> common_colour(const std::vector<MeshPart>& parts) {
  if (parts.empty() || !parts.front().colour) return std::nullopt;
  for (const MeshPart& p : parts)
    if (p.colour != parts.front().colour) return std::nullopt;
  return parts.front().colour;
}

// An object made ready: its primitive meshed, placed in its frame, bounded, and said so
void add_object(CellObject o, Cell& cell, Diagnostics& diagnostics) {
  const CellObjectSpec& s = o.spec;
  switch (s.shape) {
    case ShapeKind::kMesh: break;
    case ShapeKind::kBox:
      o.mesh = make_box_mesh(s.size);
      o.info.watertight = true;
      break;
    case ShapeKind::kCylinder:
      o.mesh = make_cylinder_mesh(s.radius, s.length);
      o.info.watertight = true;
      break;
    case ShapeKind::kSphere:
    case ShapeKind::kPlane: o.info.watertight = true; break;
  }
  o.info.format = s.shape == ShapeKind::kMesh ? o.info.format : to_string(s.shape);
  o.mesh.transform(s.X_PO);
  o.info.triangles = o.mesh.size();
  o.bounds = o.mesh.bounds();
  o.center = s.X_PO.translation();
  o.normal = s.X_PO.linear().col(2);
  if (s.shape == ShapeKind::kSphere) o.bounds = Eigen::AlignedBox3d(o.center.array() - s.radius, o.center.array() + s.radius);
  const char* frame = s.follows_base ? "base frame, follows the base" : "cell frame";
  if (s.shape == ShapeKind::kPlane) {
    diagnostics.note(s.where, fmt::format("object '{}' ({}, plane): normal ({:.3g}, {:.3g}, {:.3g}) through ({:.4g}, {:.4g}, {:.4g}) m, {}",
                                          s.name, to_string(s.role), o.normal.x(), o.normal.y(), o.normal.z(), o.center.x(),
                                          o.center.y(), o.center.z(), frame));
  } else {
    diagnostics.note(s.where, fmt::format("object '{}' ({}, {}): {} triangles, scale {}, bounds [{:.4g}, {:.4g}, {:.4g}] to "
                                          "[{:.4g}, {:.4g}, {:.4g}] m, {}",
                                          s.name, to_string(s.role), o.info.format, o.info.triangles,
                                          o.info.scale_source.empty() ? "1" : o.info.scale_source, o.bounds.min().x(),
                                          o.bounds.min().y(), o.bounds.min().z(), o.bounds.max().x(), o.bounds.max().y(),
                                          o.bounds.max().z(), frame));
  }
  if (!o.info.watertight)
    diagnostics.warn(s.where, fmt::format("object '{}': the mesh is not closed (watertight), so a link entirely inside it reads "
                                          "as clear; only its surface is an obstacle", s.name));
  if (s.shape == ShapeKind::kMesh) warn_unlikely_units(o, diagnostics);
  cell.objects.push_back(std::move(o));
}

}  // namespace

Cell build_cell(const CellSpec& spec, Diagnostics& diagnostics) {
  Cell cell;
  cell.collision = spec.collision;
  for (const CellObjectSpec& spec_object : spec.objects) {
    CellObject loaded;
    loaded.spec = spec_object;
    std::vector<CellObject> objects;
    if (spec_object.shape == ShapeKind::kMesh) {
      loaded.mesh = load_mesh(spec_object.mesh, loaded.info, diagnostics);
      loaded.inflate = loaded.info.tessellation;
      loaded.colour = common_colour(loaded.info.parts);
    }
    if (spec_object.split) {
      objects = split_parts(loaded);
      for (CellObject& part : objects) part.inflate = loaded.inflate;
      diagnostics.note(spec_object.where, fmt::format("object '{}': {} of the assembly, each an object of its own", spec_object.name,
                                                      count_of(static_cast<long>(objects.size()), "part")));
    } else {
      objects.push_back(std::move(loaded));
    }
    for (CellObject& o : objects) add_object(std::move(o), cell, diagnostics);
  }
  return cell;
}

}  // namespace wearplace
