#include "cell/collision_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>

#include <fmt/format.h>

#include "cell/capsule_fit.hpp"
#include "cell/distance.hpp"
#include "cell/mesh_tree.hpp"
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

// a primitive as a closed mesh in the body frame (the cylinder's polygon circumscribes it)
TriangleMesh primitive_mesh(const Geometry& g) {
  TriangleMesh m;
  switch (g.kind) {
    case Geometry::Kind::kBox: m = make_box_mesh(g.box_size); break;
    case Geometry::Kind::kCylinder: m = make_cylinder_mesh(g.radius, g.length, 32); break;
    // the bands inscribe their sphere: grown so that every face lies outside the ball
    case Geometry::Kind::kSphere: m = make_sphere_mesh(g.radius / std::pow(std::cos(M_PI / 12), 2), 12); break;
    case Geometry::Kind::kMesh: break;
  }
  m.transform(g.X_BG);
  return m;
}

// the capsules of one collision element: a primitive's one, a mesh's fitted to its points (the mesh, in
// the body frame, appended to `mesh`)
std::vector<Capsule> capsules_of(const Geometry& g, const std::string& link, const SourceLocation& where, TriangleMesh& body_mesh,
                                 Diagnostics& diagnostics) {
  switch (g.kind) {
    case Geometry::Kind::kSphere: {
      Capsule c;
      c.a = c.b = g.X_BG.translation();
      c.radius = g.radius;
      return {c};
    }
    case Geometry::Kind::kCylinder: return {fit_cylinder_capsule(g.X_BG, g.radius, g.length)};
    case Geometry::Kind::kBox: return {fit_box_capsule(g.X_BG, g.box_size)};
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
      std::vector<Capsule> out;
      for (const FittedCapsule& f : fit_mesh_capsules(mesh)) {
        Capsule c;
        c.a = g.X_BG * f.a;
        c.b = g.X_BG * f.b;
        c.radius = f.radius;
        out.push_back(c);
      }
      diagnostics.note(import.where, fmt::format("link '{}': mesh '{}' ({} triangles) enclosed by {} capsule{} fitted to its points", link,
                                                 g.mesh_uri, info.triangles, out.size(), out.size() == 1 ? "" : "s"));
      mesh.transform(g.X_BG);
      body_mesh.append(mesh);
      return out;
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

// The capsules of every body's collision elements and of the tool.
void add_capsules(const RobotModel& model, const std::vector<Capsule>& tool_capsules_in_tool0, int tool_frame, RobotShapes& shapes,
                  Diagnostics& diagnostics) {
  const int n = model.dof();
  std::vector<Problem> missing;
  shapes.body_meshes.assign(static_cast<std::size_t>(n + 1), TriangleMesh{});
  for (int i = 0; i <= n; ++i) {
    const Body& body = model.bodies[static_cast<std::size_t>(i)];
    TriangleMesh& body_mesh = shapes.body_meshes[static_cast<std::size_t>(i)];
    const bool has_mesh = std::any_of(body.collisions.begin(), body.collisions.end(), [](const Geometry& g) { return g.kind == Geometry::Kind::kMesh; });
    for (const Geometry& g : body.collisions) {
      if (has_mesh && g.kind != Geometry::Kind::kMesh) body_mesh.append(primitive_mesh(g));
      std::vector<Capsule> fitted;
      try {
        fitted = capsules_of(g, g.link, model.where("link", g.link, g.link + " <collision>"), body_mesh, diagnostics);
      } catch (const InputError& e) {  // every missing mesh named at once
        missing.insert(missing.end(), e.problems().begin(), e.problems().end());
        continue;
      }
      for (Capsule& c : fitted) {
        c.body = i;
        c.link = g.link;
        shapes.capsules.push_back(c);
        shapes.group_of.push_back(i);
      }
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
    shapes.group_of.push_back(model.dof() + 1);
  }
}

// The group pairs left out of the self-collision check, each with the first reason found: adjacent,
// then the SRDF's, then the study's, then the samples'.
class UncheckedPairs {
 public:
  UncheckedPairs(const RobotModel& model, const RobotShapes& shapes, int tool_body)
      : model_(model), shapes_(shapes), groups_(model.dof() + 2), tool_body_(tool_body) {
    for (int g = 0; g < groups_; ++g) index_[shapes.group_names[static_cast<std::size_t>(g)]] = g;
    // links merged into a body name that body too
    for (int i = 0; i <= model.dof(); ++i)
      for (const std::string& l : model.bodies[static_cast<std::size_t>(i)].links) index_.emplace(l, i);
  }

  // bodies i and i + 1, and the tool and the body it is on
  void add_adjacent() {
    for (int g = 0; g + 1 < groups_ - 1; ++g) add(g, g + 1, UncheckedReason::kAdjacent, "");
    add(tool_body_, groups_ - 1, UncheckedReason::kAdjacent, "");
  }

  // the SRDF's <disable_collisions>: a link the model does not have is a warning (an SRDF of another
  // version of the description), not an error
  void add_srdf(const std::vector<DisabledCollision>& pairs, Diagnostics& diagnostics) {
    std::set<std::string> unknown;
    SourceLocation first_unknown;
    for (const DisabledCollision& d : pairs) {
      const auto g = index_.find(d.link1), h = index_.find(d.link2);
      if (g == index_.end() || h == index_.end()) {
        if (unknown.empty()) first_unknown = d.where;
        unknown.insert(g == index_.end() ? d.link1 : d.link2);
        continue;
      }
      add(g->second, h->second, UncheckedReason::kSrdf, d.reason);
    }
    if (!unknown.empty())
      diagnostics.warn(first_unknown, fmt::format("the SRDF names link{} {} that the robot does not have: those pairs are checked "
                                                  "(use the SRDF of the same description and version as the URDF)",
                                                  unknown.size() == 1 ? "" : "s", quoted_list({unknown.begin(), unknown.end()})));
  }

  // the study's cell.allowed_self_collisions: an unknown link is an error
  void add_study(const CollisionSettings& settings) {
    std::vector<std::string> names;
    for (const auto& [name, g] : index_) names.push_back(name);
    for (std::size_t k = 0; k < settings.allowed_pairs.size(); ++k) {
      const auto& [x, y] = settings.allowed_pairs[k];
      const SourceLocation where =
          k < settings.allowed_pairs_where.size() ? settings.allowed_pairs_where[k] : SourceLocation{"", 0, 0, "cell.allowed_self_collisions"};
      for (const std::string& name : {x, y})
        if (!index_.count(name))
          throw InputError(Problem{where, fmt::format("unknown link '{}'{}", name, did_you_mean(name, names)),
                                   fmt::format("links: {}", quoted_list(names))});
      add(index_[x], index_[y], UncheckedReason::kStudy, "");
    }
  }

  // pairs that touch in every one of the seeded random poses (overlapping by design), or in none while
  // never coming near
  void add_sampled(const CollisionSettings& settings) {
    const std::size_t groups = static_cast<std::size_t>(groups_);
    std::vector<std::vector<int>> touches(groups, std::vector<int>(groups, 0));
    std::vector<std::vector<double>> closest(groups, std::vector<double>(groups, std::numeric_limits<double>::infinity()));
    std::mt19937_64 rng(20211);
    KinematicsData data(model_);
    const std::vector<Capsule>& caps = shapes_.capsules;
    std::vector<Vector3> a(caps.size()), b(caps.size());
    VectorX q(model_.dof());
    for (int s = 0; s < settings.allowed_samples; ++s) {
      random_pose(rng, q);
      place_capsules(model_, caps, q, data, a, b);
      std::vector<std::vector<char>> hit(groups, std::vector<char>(groups, 0));
      for (std::size_t i = 0; i < caps.size(); ++i)
        for (std::size_t k = i + 1; k < caps.size(); ++k) {
          const auto g = static_cast<std::size_t>(std::min(shapes_.group_of[i], shapes_.group_of[k]));
          const auto h = static_cast<std::size_t>(std::max(shapes_.group_of[i], shapes_.group_of[k]));
          if (g == h) continue;
          const double d = segment_segment_distance(a[i], b[i], a[k], b[k]) - caps[i].radius - caps[k].radius;
          closest[g][h] = std::min(closest[g][h], d);
          if (d < settings.self_margin) hit[g][h] = 1;
        }
      for (std::size_t g = 0; g < groups; ++g)
        for (std::size_t h = g + 1; h < groups; ++h) touches[g][h] += hit[g][h];
    }
    for (std::size_t g = 0; g < groups; ++g)
      for (std::size_t h = g + 1; h < groups; ++h) {
        // a pair that never touched but came near may touch in a pose the samples missed: keep it
        if (touches[g][h] == settings.allowed_samples && meshes_always_touch(static_cast<int>(g), static_cast<int>(h), settings))
          add(static_cast<int>(g), static_cast<int>(h), UncheckedReason::kSampledAlwaysTouching, "");
        else if (touches[g][h] == 0 && closest[g][h] > kNearMiss)
          add(static_cast<int>(g), static_cast<int>(h), UncheckedReason::kSampledNeverNear, "");
      }
  }

  // whether two bodies whose capsules touched in every sample touch by their meshes too, in the first
  // kMeshSamples of the same poses (bodies without a mesh, and the tool, by their capsules alone)
  bool meshes_always_touch(int g, int h, const CollisionSettings& settings) const {
    const auto& meshes = shapes_.body_meshes;
    const auto has_mesh = [&](int b) { return b < static_cast<int>(meshes.size()) && !meshes[static_cast<std::size_t>(b)].triangles.empty(); };
    if (!has_mesh(g) || !has_mesh(h)) return true;
    const MeshTree tg(meshes[static_cast<std::size_t>(g)]), th(meshes[static_cast<std::size_t>(h)]);
    std::mt19937_64 rng(20211);
    KinematicsData data(model_);
    VectorX q(model_.dof());
    for (int s = 0; s < std::min(kMeshSamples, settings.allowed_samples); ++s) {
      random_pose(rng, q);
      calc_forward_kinematics(model_, q, data);
      const double d = tg.distance(data.X_RB[static_cast<std::size_t>(g)], th, data.X_RB[static_cast<std::size_t>(h)], settings.self_margin + 1.0);
      if (d > 0.0 && d >= settings.self_margin) return false;
    }
    return true;
  }

  // seeded random joint values within the limits (within +-pi where a joint turns further)
  void random_pose(std::mt19937_64& rng, VectorX& q) const {
    for (int j = 0; j < model_.dof(); ++j) {
      const Joint& joint = model_.joints[static_cast<std::size_t>(j)];
      const double lo = std::isfinite(joint.q_min) ? std::max(joint.q_min, -M_PI) : -M_PI;
      const double hi = std::isfinite(joint.q_max) ? std::min(joint.q_max, M_PI) : M_PI;
      q[j] = lo + (hi - lo) * unit_random(rng);
    }
  }

  static constexpr int kMeshSamples = 200;

  // the unchecked pairs of groups that have capsules, and the capsule pairs left to check
  void write(RobotShapes& shapes) const {
    std::vector<char> has_capsules(static_cast<std::size_t>(groups_), 0);
    for (int g : shapes.group_of) has_capsules[static_cast<std::size_t>(g)] = 1;
    for (const auto& [gh, why] : pairs_)
      if (has_capsules[static_cast<std::size_t>(gh.first)] && has_capsules[static_cast<std::size_t>(gh.second)])
        shapes.unchecked.push_back({shapes.group_names[static_cast<std::size_t>(gh.first)],
                                    shapes.group_names[static_cast<std::size_t>(gh.second)], why.first, why.second});
    for (std::size_t i = 0; i < shapes.capsules.size(); ++i)
      for (std::size_t k = i + 1; k < shapes.capsules.size(); ++k) {
        const int g = std::min(shapes.group_of[i], shapes.group_of[k]), h = std::max(shapes.group_of[i], shapes.group_of[k]);
        if (g != h && !pairs_.count({g, h})) shapes.checked.emplace_back(static_cast<int>(i), static_cast<int>(k));
      }
  }

 private:
  void add(int g, int h, UncheckedReason why, const std::string& detail) {
    if (g == h) return;
    pairs_.emplace(std::make_pair(std::min(g, h), std::max(g, h)), std::make_pair(why, detail));  // the first reason stays
  }

  const RobotModel& model_;
  const RobotShapes& shapes_;
  int groups_;
  int tool_body_;
  std::map<std::string, int> index_;
  std::map<std::pair<int, int>, std::pair<UncheckedReason, std::string>> pairs_;
};

}  // namespace

const char* to_string(UncheckedReason why) {
  switch (why) {
    case UncheckedReason::kAdjacent: return "adjacent";
    case UncheckedReason::kSrdf: return "SRDF";
    case UncheckedReason::kStudy: return "study";
    case UncheckedReason::kSampledAlwaysTouching: return "sampled: always touching";
    case UncheckedReason::kSampledNeverNear: return "sampled: never near";
  }
  return "";
}

RobotShapes make_robot_shapes(const RobotModel& model, const std::vector<Capsule>& tool_capsules_in_tool0, int tool_frame,
                              const CollisionSettings& settings, Diagnostics& diagnostics) {
  RobotShapes shapes;
  for (const Body& body : model.bodies) shapes.group_names.push_back(body.name);
  shapes.group_names.push_back("tool");
  add_capsules(model, tool_capsules_in_tool0, tool_frame, shapes, diagnostics);
  if (!settings.self_collision) return shapes;
  UncheckedPairs unchecked(model, shapes, model.frames[static_cast<std::size_t>(tool_frame)].body);
  unchecked.add_adjacent();
  unchecked.add_srdf(model.disabled_collisions, diagnostics);
  unchecked.add_study(settings);
  unchecked.add_sampled(settings);
  unchecked.write(shapes);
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
