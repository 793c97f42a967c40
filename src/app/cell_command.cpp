#include "app/cell_command.hpp"

#include <cmath>
#include <ostream>

#include <fmt/format.h>

#include "cell/clearance.hpp"
#include "robot/urdf_loader.hpp"

namespace wearplace::app {

namespace {

std::string clearance_text(double d, double horizon) {
  if (d == -INFINITY) return "inside a solid";
  if (d == INFINITY) return fmt::format("more than {:.3g} m", horizon);
  return fmt::format("{:.4f} m", d);
}

}  // namespace

bool run_cell(const CellRequest& request, std::ostream& out, Diagnostics& diagnostics) {
  const CellSpec spec = load_cell_file(request.file);
  Diagnostics load_notes;
  const Cell cell = build_cell(spec, load_notes);
  for (const Diagnostic& d : load_notes.items())
    if (d.severity == Severity::kWarning) diagnostics.warn(d.where, d.message);

  out << fmt::format("cell {}: {} objects, {} triangles; margin {} m, self margin {} m, horizon {} m\n", request.file,
                     cell.objects.size(), cell.triangle_count(), spec.collision.margin, spec.collision.self_margin,
                     spec.collision.horizon);
  out << fmt::format("  {:<16} {:<10} {:<9} {:>9} {:<28} {:<8} {}\n", "object", "role", "shape", "triangles", "scale",
                     "closed", "bounds min .. max (m)");
  for (const CellObject& o : cell.objects) {
    const std::string frame = o.spec.follows_base ? " (base frame, follows the base)" : "";
    const std::string bounds =
        o.spec.shape == ShapeKind::kPlane
            ? fmt::format("plane through ({:.4g}, {:.4g}, {:.4g}), normal ({:.3g}, {:.3g}, {:.3g})", o.center.x(), o.center.y(),
                          o.center.z(), o.normal.x(), o.normal.y(), o.normal.z())
            : fmt::format("({:.4g}, {:.4g}, {:.4g}) .. ({:.4g}, {:.4g}, {:.4g})", o.bounds.min().x(), o.bounds.min().y(),
                          o.bounds.min().z(), o.bounds.max().x(), o.bounds.max().y(), o.bounds.max().z());
    out << fmt::format("  {:<16} {:<10} {:<9} {:>9} {:<28} {:<8} {}{}\n", o.spec.name, to_string(o.spec.role), o.info.format,
                       o.info.triangles, o.info.scale_source.empty() ? "-" : o.info.scale_source, o.info.watertight ? "yes" : "no",
                       bounds, frame);
  }

  RobotLoadOptions options;
  options.tip = request.tip;
  options.package_paths = request.package_paths;
  options.xacro_args = request.xacro_args;
  options.srdf = request.srdf;
  const RobotModel model = load_robot(request.robot, options);
  RobotShapes shapes = make_robot_shapes(model, {}, model.tip_index, spec.collision, diagnostics);
  out << fmt::format("robot {}: {} capsules\n", model.name, shapes.capsules.size());
  for (const Capsule& c : shapes.capsules)
    out << fmt::format("  {:<20} radius {:.4f} m, axis length {:.4f} m\n", c.link, c.radius, (c.b - c.a).norm());
  if (spec.collision.self_collision) {
    out << fmt::format("self-collision: {} capsule pairs checked; {} link pairs never checked:\n", shapes.checked.size(), shapes.unchecked.size());
    for (const UncheckedPair& p : shapes.unchecked)
      out << fmt::format("  {}/{}: {}{}\n", p.first, p.second, to_string(p.why), p.detail.empty() ? "" : " (" + p.detail + ")");
  } else {
    out << "self-collision: off\n";
  }
  if (request.q.empty()) return true;

  if (static_cast<int>(request.q.size()) != model.dof())
    throw InputError(Problem{{"", 0, 0, "--q"}, fmt::format("{} joint angles given, the robot has {} joints", request.q.size(), model.dof()),
                             "give one angle per joint in radians, e.g. --q 0,-1.57,0,-1.57,0,0"});
  const CollisionWorld world(model, cell, std::move(shapes));
  const std::unique_ptr<ClearanceData> data = world.make_data();
  KinematicsData fk(model);
  VectorX q(model.dof());
  for (int j = 0; j < model.dof(); ++j) q[j] = request.q[static_cast<std::size_t>(j)];
  calc_forward_kinematics(model, q, fk);
  const Pose X_CB = make_pose(request.base_xyz, request.base_rpy);
  const PoseClearance pc = world.check_pose(fk, X_CB, *data);
  out << fmt::format("pose: {}\n", pc.collision ? "COLLISION: " + pc.what : "clear");
  for (std::size_t g = 0; g < pc.group_clearance.size(); ++g) {
    bool has = false;
    for (int gg : world.shapes().group_of) has = has || gg == static_cast<int>(g);
    if (has) out << fmt::format("  {:<20} clearance {}\n", world.shapes().group_names[g], clearance_text(pc.group_clearance[g], spec.collision.horizon));
  }
  if (spec.collision.self_collision)
    out << fmt::format("  self-collision clearance {}\n", clearance_text(pc.min_self_clearance, INFINITY));
  return !pc.collision;
}

}  // namespace wearplace::app
