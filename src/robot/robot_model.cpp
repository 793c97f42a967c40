#include "robot/robot_model.hpp"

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

double RobotModel::moving_mass() const {
  double m = 0.0;
  for (std::size_t i = 1; i < bodies.size(); ++i) m += bodies[i].mass_properties.mass;
  return m;
}

}  // namespace wearplace
