#include "problem/robot_checks.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "cell/mesh.hpp"

namespace wearplace {

namespace {

bool given(const std::vector<std::string>& names, const std::string& joint) {
  return std::find(names.begin(), names.end(), joint) != names.end();
}

// the enclosed volume of a closed mesh (divergence theorem), 0 for one that is not closed
double closed_volume(const TriangleMesh& mesh) {
  if (mesh.triangles.empty() || !is_watertight(mesh)) return 0.0;
  double six_v = 0.0;
  for (const auto& t : mesh.triangles)
    six_v += mesh.vertices[static_cast<std::size_t>(t[0])].dot(
        mesh.vertices[static_cast<std::size_t>(t[1])].cross(mesh.vertices[static_cast<std::size_t>(t[2])]));
  return std::abs(six_v) / 6.0;
}

// A limit that is the same on every joint, or a round placeholder (1, 10, 30, 100, 1000) on most.
void check_limits(const RobotModel& model, bool effort, const std::vector<std::string>& given_names,
                  std::vector<RobotDataWarning>& out) {
  std::vector<const Joint*> from_urdf;
  for (const Joint& j : model.joints)
    if (!given(given_names, j.name)) from_urdf.push_back(&j);
  if (from_urdf.size() < 3) return;
  const auto value = [effort](const Joint* j) { return effort ? j->effort_limit : j->velocity_limit; };
  const char* what = effort ? "effort" : "velocity";
  const char* unit = effort ? "N m" : "rad/s";
  const char* key = effort ? "robot.limits.tau_max" : "robot.limits.omega_max";
  const bool all_equal = std::all_of(from_urdf.begin(), from_urdf.end(), [&](const Joint* j) { return value(j) == value(from_urdf[0]); });
  int round = 0;
  for (const Joint* j : from_urdf)
    for (const double r : {1.0, 10.0, 30.0, 100.0, 1000.0}) round += value(j) == r;
  if (all_equal || 2 * round > static_cast<int>(from_urdf.size())) {
    const std::string values = all_equal ? fmt::format("every joint's {} is {:g} {}", what, value(from_urdf[0]), unit)
                                         : fmt::format("{} of {} joints have a round {} (1, 10, 30, 100 or 1000 {})", round,
                                                       from_urdf.size(), what, unit);
    out.push_back({model.where("joint", from_urdf[0]->name, from_urdf[0]->name + " <limit>"),
                   fmt::format("{}: a placeholder, not the drives' rating, and the wear is normalised by it; give each joint's "
                               "rated value from the datasheet as {} (by joint name)",
                               values, key)});
  }
}

}  // namespace

std::vector<RobotDataWarning> check_robot_data(const RobotModel& model, const RobotShapes* shapes, const std::vector<std::string>& tau_given,
                                               const std::vector<std::string>& omega_given) {
  std::vector<RobotDataWarning> out;
  // links the collision check never sees, and visual meshes that do not resolve (one warning for all)
  std::vector<std::string> unresolved;
  SourceLocation first_unresolved;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (shapes && body.collisions.empty() && (b > 0 || !body.visuals.empty()))
      out.push_back({model.where("link", body.name, body.name),
                     fmt::format("link '{}' has no <collision>: it is never checked against the cell or the other links; add the "
                                 "collision mesh its description package ships (meshes/collision/), or a primitive",
                                 body.name)});
    for (const Geometry& g : body.visuals)
      if (g.kind == Geometry::Kind::kMesh && g.mesh_path.empty()) {
        if (unresolved.empty()) first_unresolved = model.where("link", g.link, g.link + " <visual>");
        unresolved.push_back(g.mesh_uri);
      }
  }
  if (!unresolved.empty())
    out.push_back({first_unresolved, fmt::format("{} visual mesh{} not found ({}{}): the report draws those links' capsules instead; "
                                                 "give robot.package_paths (the folder that holds the package)",
                                                 unresolved.size(), unresolved.size() == 1 ? "" : "es", unresolved.front(),
                                                 unresolved.size() > 1 ? ", ..." : "")});
  check_limits(model, true, tau_given, out);
  check_limits(model, false, omega_given, out);

  // mass properties: the same on every moving link, or far from a solid of the link's mass and size
  const std::size_t n = model.bodies.size();
  if (n >= 4) {
    const MassProperties& first = model.bodies[1].mass_properties;
    bool same = first.mass > 0.0;
    for (std::size_t b = 2; b < n && same; ++b) {
      const MassProperties& m = model.bodies[b].mass_properties;
      same = m.mass == first.mass && (m.I_Bcm - first.I_Bcm).norm() <= 1e-12 * std::max(1.0, first.I_Bcm.norm());
    }
    if (same)
      out.push_back({model.where("link", model.bodies[1].name, model.bodies[1].name + " <inertial>"),
                     fmt::format("every moving link has mass {:g} kg and the same inertia: placeholders, and the torques and the wear "
                                 "follow from them; give the vendor's mass properties as robot.links (mass, com, inertia per link)",
                                 first.mass)});
  }
  if (!shapes) return out;
  double mass = 0.0, volume = 0.0;
  for (std::size_t b = 1; b < n && b < shapes->body_meshes.size(); ++b) {
    const Body& body = model.bodies[b];
    const TriangleMesh& mesh = shapes->body_meshes[b];
    const MassProperties& m = body.mass_properties;
    if (mesh.triangles.empty() || m.mass <= 0.0) continue;
    // against a solid box of the link's mass and its mesh's size (trace m d^2 / 6, d the box's diagonal):
    // no body of that mass within the box has a trace above 2 m d^2 (12 times the solid's: all of it on
    // the corners), and a trace below a fiftieth of the solid's is a point mass
    const Vector3 size = mesh.bounds().sizes();
    const double solid = m.mass * size.squaredNorm() / 6.0;
    const double trace = m.I_Bcm.trace();
    if (solid > 0.0 && (trace > 12.0 * solid || trace < 0.02 * solid))
      out.push_back({model.where("link", body.name, body.name + " <inertial>"),
                     fmt::format("link '{}': its inertia (trace {:.3g} kg m^2) is {:.2g} times that of a solid box of its mass ({:g} kg) "
                                 "and its mesh's size ({:.3g} x {:.3g} x {:.3g} m), {}: check the <inertia> (its unit, or a "
                                 "placeholder), or give robot.links",
                                 body.name, trace, trace / solid, m.mass, size.x(), size.y(), size.z(),
                                 trace > solid ? "more than any body of that mass and size can have" : "as if its mass were a point")});
    const double v = closed_volume(mesh);
    if (v > 0.0) mass += m.mass, volume += v;
  }
  // the moving links' mass against their closed meshes' volume: denser than steel, or lighter than foam
  if (volume > 0.0) {
    const double density = mass / volume;
    if (density > 8000.0 || density < 200.0)
      out.push_back({model.where("link", model.bodies[1].name, model.bodies[1].name + " <inertial>"),
                     fmt::format("the moving links weigh {:.3g} kg in {:.3g} l of closed collision meshes: {:.0f} kg/m^3, {}; check the "
                                 "masses against the catalogue, or give robot.links",
                                 mass, 1000.0 * volume, density, density > 8000.0 ? "denser than steel" : "lighter than any arm is built")});
  }
  return out;
}

}  // namespace wearplace
