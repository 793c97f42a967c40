#include "robot/robot_model.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace wearplace {

const char* to_string(JointType type) {
  switch (type) {
    case JointType::kRevolute: return "revolute";
    case JointType::kContinuous: return "continuous";
    case JointType::kPrismatic: return "prismatic";
  }
  return "?";
}

std::optional<int> RobotModel::find_frame(const std::string& link) const {
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == link) return static_cast<int>(i);
  return std::nullopt;
}

std::vector<std::string> RobotModel::frame_names() const {
  std::vector<std::string> out;
  out.reserve(frames.size());
  for (const Frame& f : frames) out.push_back(f.name);
  return out;
}

SourceLocation RobotModel::where(const std::string& element, const std::string& element_name, const std::string& key) const {
  const auto it = source_lines.find(element + " " + element_name);
  return {source, it == source_lines.end() ? 0 : it->second, 0, key};
}

double RobotModel::moving_mass() const {
  double m = 0.0;
  for (std::size_t i = 1; i < bodies.size(); ++i) m += bodies[i].mass_properties.mass;
  return m;
}

std::vector<Problem> missing_mass_problems(const RobotModel& model) {
  std::vector<Problem> problems;
  if (model.moving_mass() > 0.0) return problems;
  for (std::size_t i = 1; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    std::string links;
    for (const std::string& l : b.links) links += (links.empty() ? "'" : ", '") + l + "'";
    problems.push_back({model.where("link", b.name, b.name),
                        fmt::format("the moving link{} {} carr{} no mass (no <inertial>): no joint torques, so no wear, can be computed",
                                    b.links.size() > 1 ? "s" : "", links, b.links.size() > 1 ? "y" : "ies"),
                        fmt::format("give its mass properties in the study: robot.links.{}: {{mass, com, inertia}} (docs/robot-model.md)", b.name)});
  }
  return problems;
}

bool any_drive_given(const RobotModel& model) {
  return std::any_of(model.joints.begin(), model.joints.end(), [](const Joint& j) { return j.drive.given(); });
}

double friction_force(const Drive& drive, double qd) {
  double f = drive.offset;
  if (drive.viscous != 0.0) f += drive.viscous * qd;
  if (drive.coulomb != 0.0) f += drive.coulomb * std::tanh(qd / kCoulombSmoothingSpeed);
  return f;
}

}  // namespace wearplace
