#pragma once
// Helpers for the path tests: paths from inline YAML, example paths, finite differences of poses.

#include <string>

#include "io/yaml.hpp"
#include "path/path_file.hpp"
#include "path/timed_path.hpp"
#include "test_support.hpp"

namespace wearplace::testing {

inline PathSpec path_from_yaml(const std::string& yaml, const std::string& name = "path.yaml") {
  const io::YamlDocument doc = io::YamlDocument::parse(yaml, name);
  PathSpec spec = read_path(doc.root());
  doc.finish();
  return spec;
}

inline TimedPath example_path(const std::string& letter, double speed) {
  PathSpec spec = load_path_file(source_path("examples/paths/" + letter + ".yaml"));
  spec.timing.speed = speed;
  return TimedPath::build(spec);
}

// angular velocity that turns R0 into R1 over dt (world frame)
inline Vector3 angular_rate(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1, double dt) {
  const Eigen::AngleAxisd aa(q1.toRotationMatrix() * q0.toRotationMatrix().transpose());
  return aa.axis() * aa.angle() / dt;
}

// distance of t to the closest breakpoint
inline double distance_to_breakpoint(const std::vector<double>& breakpoints, double t) {
  double d = 1e300;
  for (double b : breakpoints) d = std::min(d, std::abs(t - b));
  return d;
}

}  // namespace wearplace::testing
