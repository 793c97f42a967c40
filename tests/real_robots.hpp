#pragma once
// The `robot:` sections of studies of the real robots in tests/data/robots (SOURCES.md), with the masses
// and torque ratings their files lack: illustrative values of the vendors' order, not their data.

#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "robot/urdf_loader.hpp"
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

// The arms of tests/data/robots (SOURCES.md) as description packages ship them: 13 arms of 7 makers, with
// the tip and locked joints they need to load, and the SRDF of their MoveIt configuration where one is kept.
struct RealArm {
  std::string name;
  std::string urdf;  // under tests/data/robots
  std::string tip = "tool0";
  std::vector<std::string> locked = {};  // joints locked at 0
  std::string srdf = "";  // under tests/data/robots, or ""
};

inline std::vector<RealArm> real_arms() {
  return {
      {"UR3e", "ur_description/urdf/ur3e.urdf", "tool0", {}, "ur3e_moveit_config/config/ur3e.srdf"},
      {"UR5", "example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"},
      {"Franka Panda", "example-robot-data/robots/panda_description/urdf/panda.urdf", "panda_hand_tcp",
       {"panda_finger_joint1", "panda_finger_joint2"}},
      {"KUKA LBR iiwa 14", "kuka_lbr_iiwa_support/urdf/lbr_iiwa_14_r820.urdf"},
      {"KUKA KR 16-2", "kuka_kr16_support/urdf/kr16_2.urdf"},
      {"KUKA KR 120 R2500 pro", "kuka_kr120_support/urdf/kr120r2500pro.urdf"},
      {"ABB IRB 120", "abb_irb120_support/urdf/irb120.urdf"},
      {"ABB IRB 2400", "abb_irb2400_support/urdf/irb2400.urdf"},
      {"Fanuc LR Mate 200iD", "fanuc_lrmate200id_support/urdf/lrmate200id.urdf", "tool0", {},
       "fanuc_lrmate200id_moveit_config/config/fanuc_lrmate200id.srdf"},
      {"Fanuc M-20iA", "fanuc_m20ia_support/urdf/m20ia.urdf"},
      {"Motoman MH5", "motoman_mh5_support/urdf/mh5.urdf", "link_t"},
      {"Motoman SIA10D", "motoman_sia10d_support/urdf/sia10d.urdf", "link_t"},
      {"Staubli TX90", "staubli_tx90_support/urdf/tx90.urdf"},
  };
}

inline RobotLoadOptions real_arm_options(const RealArm& arm) {
  RobotLoadOptions o;
  o.tip = arm.tip;
  o.package_paths = {real_robot("")};
  o.use_ros_package_path = false;
  for (const std::string& j : arm.locked) o.locked_joints[j] = {};
  if (!arm.srdf.empty()) o.srdf = real_robot(arm.srdf);
  return o;
}

}  // namespace wearplace::testing
