#include "app/robot_command.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "robot/urdf_loader.hpp"

namespace wearplace::app {

namespace {

std::string limit_text(double v, const char* unit) { return std::isfinite(v) ? fmt::format("{:.6g} {}", v, unit) : "none"; }

std::string geometry_text(const Geometry& g) {
  switch (g.kind) {
    case Geometry::Kind::kBox: return fmt::format("box {:.4g} x {:.4g} x {:.4g} m", g.box_size.x(), g.box_size.y(), g.box_size.z());
    case Geometry::Kind::kCylinder: return fmt::format("cylinder r {:.4g} m, length {:.4g} m", g.radius, g.length);
    case Geometry::Kind::kSphere: return fmt::format("sphere r {:.4g} m", g.radius);
    case Geometry::Kind::kMesh: return fmt::format("mesh {}{}", g.mesh_uri, g.mesh_path.empty() ? " (not found)" : "");
  }
  return {};
}

}  // namespace

std::map<std::string, std::string> parse_xacro_args(const std::vector<std::string>& given) {
  std::map<std::string, std::string> out;
  for (const std::string& a : given) {
    const std::size_t at = a.find(":=");
    if (at == std::string::npos || at == 0) {
      SourceLocation where;
      where.key = "--xacro-arg";
      throw InputError(Problem{where, fmt::format("'{}' is not NAME:=VALUE", a), "write it as ROS's xacro takes it, e.g. --xacro-arg ur_type:=ur5e"});
    }
    out[a.substr(0, at)] = a.substr(at + 2);
  }
  return out;
}

void run_robot(const RobotRequest& request, std::ostream& out) {
  RobotLoadOptions options;
  options.tip = request.tip;
  options.package_paths = request.package_paths;
  options.xacro_args = request.xacro_args;
  if (!request.urdf_out.empty()) {
    const std::string urdf = robot_description_text(request.robot, options);
    io::write_file_atomically(request.urdf_out, urdf);
  }
  Diagnostics notes;
  const RobotModel model = load_robot(request.robot, options, &notes);
  out << fmt::format("robot '{}' from {}: {} joints from '{}' to '{}', {:.4g} kg moving\n", model.name, model.source, model.dof(), model.root_link,
                     model.tip_frame, model.moving_mass());
  for (int j = 0; j < model.dof(); ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    const bool revolute = joint.is_revolute();
    const Vector3 axis = joint.X_PJ.linear() * joint.axis_J;
    out << fmt::format("  joint {} '{}': {}, axis ({:.4g}, {:.4g}, {:.4g}) in '{}' at ({:.4g}, {:.4g}, {:.4g}) m, limits {} to {}, "
                       "effort {}, velocity {}\n",
                       j + 1, joint.name, to_string(joint.type), axis.x(), axis.y(), axis.z(), model.bodies[static_cast<std::size_t>(j)].name,
                       joint.X_PJ.translation().x(), joint.X_PJ.translation().y(), joint.X_PJ.translation().z(),
                       limit_text(joint.q_min, revolute ? "rad" : "m"), limit_text(joint.q_max, revolute ? "rad" : "m"),
                       limit_text(joint.effort_limit, revolute ? "N m" : "N"), limit_text(joint.velocity_limit, revolute ? "rad/s" : "m/s"));
  }
  for (const Body& body : model.bodies) {
    const MassProperties& m = body.mass_properties;
    out << fmt::format("  body '{}'{}: {:.6g} kg, centre of mass ({:.4g}, {:.4g}, {:.4g}) m\n", body.name,
                       body.links.size() > 1 ? fmt::format(" (with {} fixed links)", body.links.size() - 1) : std::string(), m.mass, m.p_BoBcm.x(), m.p_BoBcm.y(),
                       m.p_BoBcm.z());
    if (body.collisions.empty()) out << "    no collision geometry\n";
    for (const Geometry& g : body.collisions) out << fmt::format("    collision of '{}': {}\n", g.link, geometry_text(g));
  }
  for (const auto& [name, value] : model.locked) out << fmt::format("  locked joint '{}' at {:.6g}\n", name, value);
  for (const Diagnostic& d : notes.items())
    if (d.severity == Severity::kWarning) out << "  " << d.to_string() << "\n";
  if (!request.urdf_out.empty()) out << fmt::format("URDF written to {}\n", request.urdf_out);
}

}  // namespace wearplace::app
