#pragma once
// The `robot:` sections of studies of the real robots in tests/data/robots (SOURCES.md), with the masses
// and torque ratings their files lack: illustrative values of the vendors' order, not their data.

#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "test_support.hpp"

namespace wearplace::testing {

inline std::string real_robot(const std::string& file) { return source_path("tests/data/robots/" + file); }

// The KUKA LBR iiwa 14 R820 (ROS-Industrial: no masses, effort="0"); `more` adds lines to the section
// (robot.redundancy, say), each indented by two spaces; `locked`, a joint locked there (without limits).
inline std::string iiwa14_robot(const std::string& more = "", const std::string& locked = "") {
  const std::vector<std::pair<std::string, int>> rated = {{"joint_a1", 320}, {"joint_a2", 320}, {"joint_a3", 176}, {"joint_a4", 176},
                                                          {"joint_a5", 110}, {"joint_a6", 40},  {"joint_a7", 40}};
  std::string tau_max;
  for (const auto& [joint, value] : rated)
    if (joint != locked) tau_max += fmt::format("{}{}: {}", tau_max.empty() ? "" : ", ", joint, value);
  return fmt::format(R"(robot:
  urdf: {}
  package_paths: [{}]
  limits: {{tau_max: {{{}}}}}
  links:
    link_1: {{mass: 4, com: [0, -0.03, 0.12], inertia: [0.1, 0.09, 0.02, 0, 0, 0]}}
    link_2: {{mass: 4, com: [0.0003, 0.059, 0.042], inertia: [0.05, 0.018, 0.044, 0, 0, 0]}}
    link_3: {{mass: 3, com: [0, 0.03, 0.13], inertia: [0.08, 0.075, 0.01, 0, 0, 0]}}
    link_4: {{mass: 2.7, com: [0, 0.067, 0.034], inertia: [0.03, 0.01, 0.029, 0, 0, 0]}}
    link_5: {{mass: 1.7, com: [0.0001, 0.021, 0.076], inertia: [0.02, 0.018, 0.005, 0, 0, 0]}}
    link_6: {{mass: 1.8, com: [0, 0.0006, 0.0004], inertia: [0.005, 0.0036, 0.0047, 0, 0, 0]}}
    link_7: {{mass: 0.3, com: [0, 0, 0.02], inertia: [0.001, 0.001, 0.001, 0, 0, 0]}}
{})",
                     real_robot("kuka_lbr_iiwa_support/urdf/lbr_iiwa_14_r820.urdf"), real_robot(""), tau_max, more);
}

// The Franka Panda (example-robot-data: masses and limits in the file), fingers locked; `more` as above.
inline std::string panda_robot(const std::string& more = "") {
  return fmt::format(R"(robot:
  urdf: {}
  tip: panda_hand_tcp
  package_paths: [{}]
  locked_joints: {{panda_finger_joint1: {{value_m: 0.02}}, panda_finger_joint2: {{value_m: 0.02}}}}
{})",
                     real_robot("example-robot-data/robots/panda_description/urdf/panda.urdf"), real_robot(""), more);
}

}  // namespace wearplace::testing
