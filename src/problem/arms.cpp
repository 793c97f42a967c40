#include "problem/arms.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/text.hpp"

namespace wearplace {

void ArmVariant::expand(const JointVector& q6, double fill, JointVector& q) const {
  if (held < 0) {
    q = q6;
    return;
  }
  const int n = static_cast<int>(q6.size()) + 1;
  q.resize(n);
  for (int j = 0, k = 0; j < n; ++j) q[j] = j == held ? fill : q6[k++];
}

std::vector<double> free_joint_samples(const Joint& joint, int samples) {
  double lo = joint.q_min, hi = joint.q_max;
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = -M_PI;
    hi = M_PI;
  }
  const double unit = joint.is_revolute() ? M_PI / 180 : 1e-3;
  const double step = (hi - lo) / samples, centre = 0.5 * (lo + hi);
  std::vector<double> values;
  for (int i = 0; i < samples; ++i) {
    double v = std::round((centre + (i - 0.5 * (samples - 1)) * step) / unit) * unit;
    v = std::clamp(v, lo, hi);
    if (values.empty() || v > values.back()) values.push_back(v);
  }
  return values;
}

std::string held_value(const Joint& joint, double value) {
  // (rounded to what the name can show: -0 and 1e-15 read 0)
  const double shown = std::round((joint.is_revolute() ? value * 180 / M_PI : value) * 1e6) / 1e6;
  return (shown == 0 ? std::string("0") : fmt::format("{:+g}", shown)) + (joint.is_revolute() ? "" : "m");
}

std::string held_prefix(int index, const Joint& joint, double value) { return fmt::format("j{}={}/", index + 1, held_value(joint, value)); }

namespace {

// the free joint's index in the chain: robot.redundancy.free_joint, else the default
int free_joint_index(const RedundancySpec& r, const RobotModel& model) {
  if (r.free_joint.empty()) return kDefaultFreeJoint;
  std::vector<std::string> names;
  for (const Joint& j : model.joints) names.push_back(j.name);
  const auto it = std::find(names.begin(), names.end(), r.free_joint);
  if (it != names.end()) return static_cast<int>(it - names.begin());
  for (const auto& [name, value] : model.locked)
    if (name == r.free_joint)
      throw InputError(Problem{r.where, fmt::format("free_joint '{}' is locked (robot.locked_joints)", name),
                               "a joint is either held at one value (locked_joints) or free (redundancy): remove it from one"});
  throw InputError(Problem{r.where, fmt::format("free_joint: no joint '{}' on the chain{}", r.free_joint, did_you_mean(r.free_joint, names)),
                           "the chain's joints: " + quoted_list(names)});
}

// the values to hold the free joint at: as given (checked against its limits and unit), else sampled
std::vector<double> free_joint_values(const RedundancySpec& r, const Joint& joint) {
  if (r.values.empty()) return free_joint_samples(joint, r.samples);
  if (r.degrees != joint.is_revolute())
    throw InputError(Problem{r.where, fmt::format("values_{} for the {} joint '{}'", r.degrees ? "deg" : "m", to_string(joint.type), joint.name),
                             joint.is_revolute() ? "give a revolute joint's values in degrees (values_deg)" : "give a prismatic joint's values in metres (values_m)"});
  const double scale = r.degrees ? 180 / M_PI : 1.0;
  const char* unit = r.degrees ? "deg" : "m";
  std::vector<Problem> problems;
  for (const double v : r.values)
    if (v < joint.q_min - 1e-12 || v > joint.q_max + 1e-12)
      problems.push_back({r.where, fmt::format("{:.6g} {} is outside the limits of '{}' [{:.6g}, {:.6g}] {}", v * scale, unit, joint.name,
                                               joint.q_min * scale, joint.q_max * scale, unit),
                          "hold the free joint at values inside its limits"});
  if (!problems.empty()) throw InputError(std::move(problems));
  return r.values;
}

ArmVariant make_variant(const RobotModel& model, std::string prefix, int held, double value) {
  ArmVariant v;
  v.prefix = std::move(prefix);
  v.held = held;
  v.value = value;
  v.model = model;
  v.ur = detect_ur_geometry(v.model);
  if (!v.ur) v.wrist = detect_wrist_geometry(v.model);
  return v;
}

}  // namespace

std::vector<ArmVariant> make_arm_variants(const StudySpec& study, const RobotModel& model, Diagnostics& diagnostics) {
  const RedundancySpec& r = study.redundancy;
  if (r.given && !r.free_joint.empty()) free_joint_index(r, model);  // (a locked free joint: said before the joint count)
  if (model.dof() == 6) {
    if (r.given)
      throw InputError(Problem{r.where, fmt::format("the chain from '{}' to '{}' has 6 movable joints, none of them redundant",
                                                    model.root_link, model.tip_frame),
                               "remove robot.redundancy (it is for 7-axis arms)"});
    std::vector<ArmVariant> arms;
    arms.push_back(make_variant(model, "", -1, 0.0));
    return arms;
  }
  const int held = free_joint_index(r, model);
  const Joint& joint = model.joints[static_cast<std::size_t>(held)];
  const std::vector<double> values = free_joint_values(r, joint);
  if (!r.given) {
    std::string shown;
    for (const double v : values) shown += (shown.empty() ? "" : ", ") + held_value(joint, v);
    diagnostics.note({study.file, 0, 0, "robot.redundancy"},
                     fmt::format("the 7-axis arm's joint {} '{}' is held at {} values over its range ({}); robot.redundancy chooses them", held + 1,
                                 joint.name, values.size(), shown + (joint.is_revolute() ? " deg" : "")));
  }
  std::vector<ArmVariant> arms;
  for (const double value : values) {
    RobotLoadOptions options = study.robot_options;
    options.locked_joints[joint.name] = {value, joint.is_revolute()};
    // (the whole arm has the held joint's limits; the held chain has no such joint)
    options.tau_max.erase(joint.name);
    options.omega_max.erase(joint.name);
    options.position.erase(joint.name);
    arms.push_back(make_variant(load_robot(study.robot_urdf, options), held_prefix(held, joint, value), held, value));
  }
  return arms;
}

}  // namespace wearplace
