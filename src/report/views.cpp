#include "report/views.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "io/base64.hpp"
#include "report/charts.hpp"
#include "report/render.hpp"
#include "report/svg.hpp"

namespace wearplace::report {

namespace {

Rgba rgba(const Rgb& c, std::uint8_t a = 255) { return {c.r, c.g, c.b, a}; }


struct RobotPose {
  Pose X_CB = Pose::Identity();
  std::vector<std::pair<std::pair<Vector3, Vector3>, std::pair<double, bool>>> capsules;  // (a, b), (radius, tool)
  std::vector<char> capsule_has_visual;  // per capsule: its body is drawn by its visual mesh instead
  std::vector<Pose, Eigen::aligned_allocator<Pose>> bodies;  // each body's pose (cell frame)
  bool present = false;
};

Pose pose_of(const Json& j) {
  Pose X = Pose::Identity();
  X.translation() = vec3(j["position_m"]);
  const std::vector<double> R = j["rotation"].numbers();
  if (R.size() == 9) X.linear() << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
  return X;
}

RobotPose robot_pose(const Folder& f, const std::string& label) {
  RobotPose r;
  if (!f.has_scene) return r;
  for (const Json& robot : f.scene["robots"].elements()) {
    if (robot["label"].str() != label) continue;
    r.present = true;
    r.X_CB = pose_of(robot);
    for (const Json& c : robot["capsules"].elements()) {
      r.capsules.push_back({{vec3(c["a_m"]), vec3(c["b_m"])}, {c["radius_m"].number(), c["tool"].boolean()}});
      const Json* visual = c.find("has_visual");
      r.capsule_has_visual.push_back(visual && visual->boolean() ? 1 : 0);
    }
    if (const Json* bodies = robot.find("body_poses"))
      for (const Json& b : bodies->elements()) r.bodies.push_back(pose_of(b));
  }
  return r;
}

// the cell, the paths and the robot at `base` (mounts that follow the base go with it)
void add_cell(const Folder& f, const RobotPose& robot, const Eigen::AlignedBox3d& grid_box, Scene3d& scene) {
  if (!f.has_scene) return;
  for (const Json& o : f.scene["objects"].elements()) {
    const std::string role = o["role"].str();
    const bool follows = o["follows_base"].boolean();
    if (follows && !robot.present) continue;
    const Pose X = follows ? robot.X_CB : Pose::Identity();
    Rgba colour = role == "workpiece" ? Rgba{205, 170, 110, 255} : role == "mount" ? Rgba{150, 150, 160, 255} : Rgba{120, 130, 150, 70};
    // a part keeps the colour its CAD file gives it (obstacles stay translucent, so that the grid shows)
    if (const Json* c = o.find("colour")) {
      const std::vector<double> rgb = c->numbers();
      if (rgb.size() == 3)
        colour = Rgba{static_cast<unsigned char>(std::lround(255 * std::clamp(rgb[0], 0.0, 1.0))),
                      static_cast<unsigned char>(std::lround(255 * std::clamp(rgb[1], 0.0, 1.0))),
                      static_cast<unsigned char>(std::lround(255 * std::clamp(rgb[2], 0.0, 1.0))), colour.a};
    }
    TriangleBatch& batch = role == "obstacle" ? scene.translucent : scene.opaque;
    if (const Json* mesh = o.find("mesh")) {
      const std::vector<Vector3>& corners = f.meshes.at(mesh->str());
      for (std::size_t i = 0; i + 2 < corners.size(); i += 3) batch.add(X * corners[i], X * corners[i + 1], X * corners[i + 2], colour);
    } else if (const Json* centre = o.find("centre_m")) {
      batch.add_sphere(X * vec3(*centre), o["radius_m"].number(), colour, 12);
    } else if (const Json* point = o.find("point_m")) {
      // a plane: a 0.5 m square under a base that carries it, else a translucent sheet under the grid
      const Vector3 n = (X.linear() * vec3(o["normal"])).normalized();
      const Vector3 c = X * vec3(*point);
      Pose P = Pose::Identity();
      P.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3::UnitZ(), n).toRotationMatrix();
      P.translation() = c - 0.002 * n;
      const double half = follows ? 0.25 : std::max(0.5, 0.6 * grid_box.sizes().head<2>().maxCoeff());
      scene.translucent.add_box(P, Vector3(half, half, follows ? 0.002 : 0.001), Rgba{150, 150, 160, static_cast<std::uint8_t>(follows ? 110 : 60)});
    }
  }
}

void add_paths(const Folder& f, Scene3d& scene) {
  if (!f.has_scene) return;
  std::set<std::vector<double>> drawn;
  for (const Json& p : f.scene["paths"].elements()) {
    Polyline line;
    std::vector<double> key;
    for (const Json& pt : p["points_m"].elements()) {
      line.points.push_back(vec3(pt));
      key.push_back(line.points.back().x());
    }
    if (!drawn.insert(key).second) continue;  // the same path at another speed
    line.colour = {8, 48, 107, 255};
    line.width = 2.5f;
    scene.lines.push_back(std::move(line));
  }
}

// the robot as its URDF draws it (its visual meshes at each body's pose), with the collision capsules of
// the bodies that have no visual and of the tool
void add_robot(const Folder& f, const RobotPose& robot, Scene3d& scene) {
  const Rgba grey{175, 178, 190, 255};
  if (f.has_scene)
    if (const Json* visuals = f.scene.find("robot_visuals"))
      for (const Json& v : visuals->elements()) {
        const std::size_t b = static_cast<std::size_t>(v["body"].integer());
        if (b >= robot.bodies.size()) continue;
        const Pose& X = robot.bodies[b];
        const std::vector<Vector3>& corners = f.meshes.at(v["mesh"].str());
        for (std::size_t i = 0; i + 2 < corners.size(); i += 3) scene.opaque.add(X * corners[i], X * corners[i + 1], X * corners[i + 2], grey);
      }
  for (std::size_t c = 0; c < robot.capsules.size(); ++c) {
    const auto& [ends, rt] = robot.capsules[c];
    if (c < robot.capsule_has_visual.size() && robot.capsule_has_visual[c] && !robot.bodies.empty()) continue;
    scene.opaque.add_capsule(ends.first, ends.second, rt.first, rt.second ? Rgba{230, 120, 20, 255} : grey);
  }
}

struct ViewSpec {
  std::string name;
  Vector3 direction, up;
};

const ViewSpec kIsometric{"isometric", Vector3(-1, 1, -0.75), Vector3::UnitZ()};
const ViewSpec kTop{"top", Vector3(0, 0, -1), Vector3::UnitY()};
const ViewSpec kFront{"front", Vector3(0, 1, 0), Vector3::UnitZ()};

Data view_data(const Scene3d& scene, const ViewSpec& v, const Eigen::AlignedBox3d& fit, const ReportOptions& o, const std::string& caption) {
  Camera cam;
  cam.view_direction = v.direction;
  cam.up = v.up;
  cam.fit = fit;
  const Image img = render_scene(scene, cam, o.image_width, o.image_height);
  Data d;
  d.set("png", io::base64(encode_png(img)));
  d.set("width", std::to_string(img.width));
  d.set("height", std::to_string(img.height));
  d.set("alt", caption);
  d.set("caption", caption);
  return d;
}

// cubes of the valid locations coloured by ff, B and W marked, and B refined past the grid (R)
Eigen::AlignedBox3d add_grid(const std::vector<Location>& locations, const ColourScale& scale, double spacing, const std::optional<Vector3>& best,
                             const std::optional<Vector3>& worst, const std::optional<Vector3>& refined, Scene3d& scene) {
  Eigen::AlignedBox3d box;
  // the lowest ff per point when several mountings or yaws share it
  std::map<std::array<double, 3>, double> best_per_point;
  for (const Location& l : locations) {
    const std::array<double, 3> k{l.p.x(), l.p.y(), l.p.z()};
    const auto it = best_per_point.find(k);
    if (it == best_per_point.end() || l.ff < it->second) best_per_point[k] = l.ff;
  }
  for (const auto& [k, ff] : best_per_point) {
    const Vector3 p(k[0], k[1], k[2]);
    scene.opaque.add_box(p, Vector3::Constant(0.28 * spacing), rgba(ff_colour(scale.t(ff))));
    box.extend(p);
  }
  // B and W as outlines seen through the robot and the cell
  if (best) add_box_outline(scene, *best, 0.5 * spacing, Rgba{33, 102, 172, 255}, 3.0f);
  if (worst) add_box_outline(scene, *worst, 0.5 * spacing, Rgba{30, 30, 30, 255}, 3.0f);
  if (refined) add_box_outline(scene, *refined, 0.4 * spacing, Rgba{230, 97, 1, 255}, 4.0f);
  return box;
}

// the task's grid from three sides, the robot at B, the paths and the cell
void add_task_views(const Folder& f, const TaskGrid& grid, const ReportOptions& o, RenderedViews& out) {
  const double spacing = f.results["grid"]["spacing_m"].number();
  const RobotPose task_robot = robot_pose(f, "task best");
  Scene3d scene;
  const Eigen::AlignedBox3d grid_box = add_grid(grid.locations, grid.scale, spacing, grid.best, grid.worst, grid.refined, scene);
  add_cell(f, task_robot, grid_box, scene);
  add_paths(f, scene);
  add_robot(f, task_robot, scene);
  Eigen::AlignedBox3d fit = grid_box;
  for (const Polyline& l : scene.lines)
    for (const Vector3& p : l.points) fit.extend(p);
  for (const auto& [ends, rt] : task_robot.capsules) {
    fit.extend(ends.first);
    fit.extend(ends.second);
  }
  fit.extend(fit.min() - Vector3::Constant(spacing));
  fit.extend(fit.max() + Vector3::Constant(spacing));
  if (grid.locations.empty()) return;
  out.task.push_back(view_data(scene, kIsometric, fit, o, grid.refined ? "Isometric view: valid locations by task ff, the robot at B, B refined past the grid (R) in orange, the paths in dark blue."
                                                                    : "Isometric view: valid locations by task ff, the robot at B, the paths in dark blue."));
  out.task.push_back(view_data(scene, kTop, fit, o, "Top view (x to the right, y up)."));
  out.task.push_back(view_data(scene, kFront, fit, o, "Front view (from -y: x to the right, z up)."));
}

// rejected locations by reason, the half nearer the viewer (y below B's) cut away so that the reasons
// inside the volume show
void add_rejection_view(const Folder& f, const TaskGrid& grid, const ReportOptions& o, RenderedViews& out) {
  const double spacing = f.results["grid"]["spacing_m"].number();
  std::vector<std::string> names;
  for (const Json& t : f.results["trajectories"].elements()) names.push_back(t["name"].str());
  std::map<std::string, long> counts;
  long screened = 0;
  const std::vector<RejectedPoint> rejected = task_rejections(f, names, counts, screened);
  Scene3d rscene;
  Eigen::AlignedBox3d rbox;
  const double cut_y = grid.best ? grid.best->y() - 1e-9 : -INFINITY;
  for (const RejectedPoint& r : rejected) {
    if (r.p.y() < cut_y) continue;
    // out of reach: small and faint, so that the reasons near the path stay visible
    if (r.reason == "unreachable")
      rscene.translucent.add_box(r.p, Vector3::Constant(0.12 * spacing), rgba(reason_colour(r.reason), 50));
    else
      rscene.opaque.add_box(r.p, Vector3::Constant(0.22 * spacing), rgba(reason_colour(r.reason)));
    rbox.extend(r.p);
  }
  add_cell(f, RobotPose{}, rbox, rscene);  // no robot: no mount that follows one
  add_paths(f, rscene);
  if (rbox.isEmpty()) return;
  Data v = view_data(rscene, kIsometric, rbox, o,
                     fmt::format("Locations by the reason that rejects them for the task (the first trajectory that fails there){}; {} "
                                 "candidates that the reach screen rejected for every trajectory are not drawn.",
                                 grid.best ? fmt::format(", cut away in front of the plane y = {} m through B", fpos(grid.best->y())) : std::string(),
                                 screened));
  std::vector<LegendItem> items;
  for (const char* reason : {"valid", "unreachable", "position limit", "jump", "speed limit", "singularity", "collision", "torque limit"})
    if (counts.count(reason)) items.push_back({reason, reason_colour(reason).hex(), counts[reason]});
  v.set("reason_legend", category_legend_svg(items, "reason (locations)"));
  out.task.push_back(v);
}

// each trajectory's valid locations by its own ff, the robot at its B
void add_trajectory_views(const Folder& f, const ReportOptions& o, RenderedViews& out) {
  const double spacing = f.results["grid"]["spacing_m"].number();
  for (const Json& t : f.results["trajectories"].elements()) {
    if (t["best"].is_null()) continue;
    const std::vector<Location> locs = valid_locations(f, t["name"].str());
    std::vector<double> ff;
    for (const Location& l : locs) ff.push_back(l.ff);
    const RobotPose rp = robot_pose(f, "best of " + t["name"].str());
    Scene3d ts;
    const Json& b = t["best"];
    const std::optional<Vector3> refined = b.has("refined") ? std::optional<Vector3>(vec3(b["refined"]["position_m"])) : std::nullopt;
    const Eigen::AlignedBox3d box = add_grid(locs, colour_scale(ff), spacing, vec3(b["position_m"]), vec3(t["worst"]["position_m"]), refined, ts);
    add_cell(f, rp, box, ts);
    add_paths(f, ts);
    add_robot(f, rp, ts);
    const ColourScale cs = colour_scale(ff);
    out.per_trajectory.push_back(view_data(ts, kIsometric, box, o,
                                           fmt::format("{}: {} valid locations coloured by its own ff from {} (green) to {} s (red); the robot at its B.",
                                                       t["name"].str(), locs.size(), fnum(cs.lo), fnum(cs.hi))));
  }
}

}  // namespace

ColourScale colour_scale(std::vector<double> ff) {
  ColourScale s;
  if (ff.empty()) return s;
  std::sort(ff.begin(), ff.end());
  s.lo = ff.front();
  // the 95th percentile tops the scale, so that a few extreme locations do not wash the rest out
  const double p95 = ff[static_cast<std::size_t>(std::floor(0.95 * static_cast<double>(ff.size() - 1)))];
  s.hi = ff.size() >= 20 ? p95 : ff.back();
  s.top_open = s.hi < ff.back();
  if (!(s.hi > s.lo)) s.hi = s.lo + 1e-12;
  return s;
}

RenderedViews render_views(const Folder& f, const TaskGrid& grid, const ReportOptions& o) {
  RenderedViews out;
  if (!f.has_scene) return out;
  add_task_views(f, grid, o, out);
  add_rejection_view(f, grid, o, out);
  if (o.per_trajectory_views) add_trajectory_views(f, o, out);
  return out;
}

}  // namespace wearplace::report
