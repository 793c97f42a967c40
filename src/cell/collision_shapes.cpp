#include "cell/collision_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>

#include <fmt/format.h>

#include "cell/distance.hpp"
#include "core/text.hpp"
#include "kinematics/forward_kinematics.hpp"

namespace wearplace {

Capsule fit_cylinder_capsule(const Pose& X_BG, double radius, double length) {
  const double t = 0.5 * std::min(radius, length);
  const double half = std::max(0.0, 0.5 * length - t);
  Capsule c;
  c.a = X_BG * Vector3(0.0, 0.0, -half);
  c.b = X_BG * Vector3(0.0, 0.0, half);
  c.radius = std::hypot(radius, t);
  return c;
}

namespace {

// a box of `size` centred at X_BG: about its longest axis
Capsule fit_box_capsule(const Pose& X_BG, const Vector3& size) {
  int axis = 0;
  size.maxCoeff(&axis);
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  Pose X = X_BG;
  // a frame whose z is the box's longest axis
  Matrix3 R;
  R.col(0) = X_BG.linear().col(u);
  R.col(1) = X_BG.linear().col(v);
  R.col(2) = X_BG.linear().col(axis);
  X.linear() = R;
  return fit_cylinder_capsule(X, 0.5 * std::hypot(size[u], size[v]), size[axis]);
}

Capsule capsule_of(const Geometry& g, const std::string& link, const SourceLocation& where, Diagnostics& diagnostics) {
  switch (g.kind) {
    case Geometry::Kind::kSphere: {
      Capsule c;
      c.a = c.b = g.X_BG.translation();
      c.radius = g.radius;
      return c;
    }
    case Geometry::Kind::kCylinder: return fit_cylinder_capsule(g.X_BG, g.radius, g.length);
    case Geometry::Kind::kBox: return fit_box_capsule(g.X_BG, g.box_size);
    case Geometry::Kind::kMesh: {
      if (g.mesh_path.empty())
        throw InputError(Problem{where, fmt::format("link '{}': collision mesh '{}' could not be found", link, g.mesh_uri),
                                 "give robot.package_paths (the folder that holds the package), or replace the mesh by "
                                 "a primitive in the URDF"});
      MeshImport import;
      import.file = g.mesh_path;
      import.scale = g.mesh_scale;  // URDF meshes are in metres times their scale
      import.where.key = fmt::format("robot link '{}' collision", link);
      MeshInfo info;
      Diagnostics ignored;
      TriangleMesh mesh = load_mesh(import, info, ignored);
      const Eigen::AlignedBox3d box = mesh.bounds();
      Pose X = g.X_BG;
      X.translation() = g.X_BG * box.center();
      diagnostics.note(import.where, fmt::format("link '{}': mesh '{}' ({} triangles) enclosed by the capsule of its bounding box",
                                                 link, g.mesh_uri, info.triangles));
      return fit_box_capsule(X, box.sizes().cwiseMax(1e-6));
    }
  }
  return {};
}

// world segment ends of every capsule at joint angles q
void place_capsules(const RobotModel& model, const std::vector<Capsule>& capsules, const VectorX& q, KinematicsData& data,
                    std::vector<Vector3>& a, std::vector<Vector3>& b) {
  calc_forward_kinematics(model, q, data);
  for (std::size_t i = 0; i < capsules.size(); ++i) {
    const Pose& X = data.X_RB[static_cast<std::size_t>(capsules[i].body)];
    a[i] = X * capsules[i].a;
    b[i] = X * capsules[i].b;
  }
}

// pairs that never touch in the samples are left out only if they never came nearer than this (m)
constexpr double kNearMiss = 0.05;

double unit_random(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

RobotShapes make_robot_shapes(const RobotModel& model, const std::vector<Capsule>& tool_capsules_in_tool0, int tool_frame,
                              const CollisionSettings& settings, Diagnostics& diagnostics) {
  RobotShapes shapes;
  const int n = model.dof();
  for (int i = 0; i <= n; ++i) shapes.group_names.push_back(model.bodies[static_cast<std::size_t>(i)].name);
  shapes.group_names.push_back("tool");
  std::vector<Problem> missing;
  for (int i = 0; i <= n; ++i) {
    const Body& body = model.bodies[static_cast<std::size_t>(i)];
    for (const Geometry& g : body.collisions) {
      Capsule c;
      try {
        c = capsule_of(g, g.link, model.where("link", g.link, g.link + " <collision>"), diagnostics);
      } catch (const InputError& e) {  // every missing mesh named at once
        missing.insert(missing.end(), e.problems().begin(), e.problems().end());
        continue;
      }
      c.body = i;
      c.link = g.link;
      shapes.capsules.push_back(c);
      shapes.group_of.push_back(i);
    }
  }
  if (!missing.empty()) throw InputError(std::move(missing));
  const Frame& tool0 = model.frames[static_cast<std::size_t>(tool_frame)];
  for (const Capsule& t : tool_capsules_in_tool0) {
    Capsule c = t;
    c.body = tool0.body;
    c.tool = true;
    c.link = "tool";
    c.a = tool0.X_BF * t.a;
    c.b = tool0.X_BF * t.b;
    shapes.capsules.push_back(c);
    shapes.group_of.push_back(n + 1);
  }
  if (!settings.self_collision) return shapes;

  // group pairs: adjacent ones (bodies i and i + 1, the tool and the body it is on) never
  const int groups = n + 2;
  auto adjacent = [&](int g, int h) {
    if (g > h) std::swap(g, h);
    if (h == n + 1) return g == tool0.body;
    return h == g + 1;
  };
  std::set<std::pair<int, int>> allowed;
  for (int g = 0; g < groups; ++g)
    for (int h = g + 1; h < groups; ++h)
      if (adjacent(g, h)) allowed.insert({g, h});
  if (settings.allowed_pairs) {
    std::map<std::string, int> index;
    for (int g = 0; g < groups; ++g) index[shapes.group_names[static_cast<std::size_t>(g)]] = g;
    // links merged into a body name that body too
    for (int i = 0; i <= n; ++i)
      for (const std::string& l : model.bodies[static_cast<std::size_t>(i)].links) index.emplace(l, i);
    std::vector<std::string> names;
    for (const auto& [name, g] : index) names.push_back(name);
    for (std::size_t k = 0; k < settings.allowed_pairs->size(); ++k) {
      const auto& [x, y] = (*settings.allowed_pairs)[k];
      const SourceLocation where =
          k < settings.allowed_pairs_where.size() ? settings.allowed_pairs_where[k] : SourceLocation{"", 0, 0, "cell.allowed_self_collisions"};
      for (const std::string& name : {x, y})
        if (!index.count(name))
          throw InputError(Problem{where,
                                   fmt::format("unknown link '{}'{}", name, did_you_mean(name, names)),
                                   fmt::format("links: {}", quoted_list(names))});
      const int g = index[x], h = index[y];
      allowed.insert({std::min(g, h), std::max(g, h)});
    }
  } else {
    // sampled: pairs that touch in every sample (overlapping by design) or in none are not checked
    std::vector<std::vector<int>> touches(static_cast<std::size_t>(groups), std::vector<int>(static_cast<std::size_t>(groups), 0));
    std::vector<std::vector<double>> closest(static_cast<std::size_t>(groups),
                                             std::vector<double>(static_cast<std::size_t>(groups), std::numeric_limits<double>::infinity()));
    std::mt19937_64 rng(20211);
    KinematicsData data(model);
    std::vector<Vector3> a(shapes.capsules.size()), b(shapes.capsules.size());
    VectorX q(n);
    for (int s = 0; s < settings.allowed_samples; ++s) {
      for (int j = 0; j < n; ++j) {
        const Joint& joint = model.joints[static_cast<std::size_t>(j)];
        const double lo = std::isfinite(joint.q_min) ? std::max(joint.q_min, -M_PI) : -M_PI;
        const double hi = std::isfinite(joint.q_max) ? std::min(joint.q_max, M_PI) : M_PI;
        q[j] = lo + (hi - lo) * unit_random(rng);
      }
      place_capsules(model, shapes.capsules, q, data, a, b);
      std::vector<std::vector<char>> hit(static_cast<std::size_t>(groups), std::vector<char>(static_cast<std::size_t>(groups), 0));
      for (std::size_t i = 0; i < shapes.capsules.size(); ++i)
        for (std::size_t k = i + 1; k < shapes.capsules.size(); ++k) {
          const int g = std::min(shapes.group_of[i], shapes.group_of[k]), h = std::max(shapes.group_of[i], shapes.group_of[k]);
          if (g == h) continue;
          const double d = segment_segment_distance(a[i], b[i], a[k], b[k]) - shapes.capsules[i].radius - shapes.capsules[k].radius;
          double& c = closest[static_cast<std::size_t>(g)][static_cast<std::size_t>(h)];
          c = std::min(c, d);
          if (d < settings.self_margin) hit[static_cast<std::size_t>(g)][static_cast<std::size_t>(h)] = 1;
        }
      for (int g = 0; g < groups; ++g)
        for (int h = g + 1; h < groups; ++h) touches[static_cast<std::size_t>(g)][static_cast<std::size_t>(h)] += hit[static_cast<std::size_t>(g)][static_cast<std::size_t>(h)];
    }
    for (int g = 0; g < groups; ++g)
      for (int h = g + 1; h < groups; ++h) {
        // a pair that never touched but came near may touch in a pose the samples missed: keep it
        const int t = touches[static_cast<std::size_t>(g)][static_cast<std::size_t>(h)];
        const bool never = t == 0 && closest[static_cast<std::size_t>(g)][static_cast<std::size_t>(h)] > kNearMiss;
        if (never || t == settings.allowed_samples) allowed.insert({g, h});
      }
  }
  std::vector<char> has_capsules(static_cast<std::size_t>(groups), 0);
  for (int g : shapes.group_of) has_capsules[static_cast<std::size_t>(g)] = 1;
  for (const auto& [g, h] : allowed)
    if (has_capsules[static_cast<std::size_t>(g)] && has_capsules[static_cast<std::size_t>(h)]) shapes.allowed.emplace_back(shapes.group_names[static_cast<std::size_t>(g)], shapes.group_names[static_cast<std::size_t>(h)]);
  for (std::size_t i = 0; i < shapes.capsules.size(); ++i)
    for (std::size_t k = i + 1; k < shapes.capsules.size(); ++k) {
      const int g = std::min(shapes.group_of[i], shapes.group_of[k]), h = std::max(shapes.group_of[i], shapes.group_of[k]);
      if (g != h && !allowed.count({g, h})) shapes.checked.emplace_back(static_cast<int>(i), static_cast<int>(k));
    }
  return shapes;
}

std::vector<TriangleMesh> robot_visual_meshes(const RobotModel& model, Diagnostics& diagnostics) {
  std::vector<TriangleMesh> out(model.bodies.size());
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    TriangleMesh mesh;
    bool complete = !body.visuals.empty();
    for (const Geometry& g : body.visuals) {
      TriangleMesh part;
      switch (g.kind) {
        case Geometry::Kind::kBox: part = make_box_mesh(g.box_size); break;
        case Geometry::Kind::kCylinder: part = make_cylinder_mesh(g.radius, g.length, 32); break;
        case Geometry::Kind::kSphere: part = make_sphere_mesh(g.radius); break;
        case Geometry::Kind::kMesh: {
          if (g.mesh_path.empty()) {
            diagnostics.note({}, fmt::format("link '{}': visual mesh '{}' not found: the renders draw its collision capsules", g.link, g.mesh_uri));
            complete = false;
            break;
          }
          MeshImport import;
          import.file = g.mesh_path;
          import.scale = g.mesh_scale;  // URDF meshes are in metres times their scale
          import.where.key = fmt::format("robot link '{}' visual", g.link);
          MeshInfo info;
          Diagnostics ignored;
          try {
            part = load_mesh(import, info, ignored);
          } catch (const InputError& e) {
            diagnostics.note({}, fmt::format("link '{}': visual mesh '{}' not drawn ({}): the renders draw its collision capsules", g.link,
                                             g.mesh_uri, e.problems().front().what));
            complete = false;
          }
          break;
        }
      }
      part.transform(g.X_BG);
      mesh.append(part);
    }
    if (complete) out[b] = std::move(mesh);
  }
  return out;
}

}  // namespace wearplace
