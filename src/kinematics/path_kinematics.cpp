#include "kinematics/path_kinematics.hpp"

#include <cmath>
#include <cstdint>
#include <type_traits>

#include <Eigen/LU>

#include <fmt/format.h>

#include "kinematics/arm_lanes.hpp"

namespace wearplace {

const char* to_string(Rejection reason) {
  switch (reason) {
    case Rejection::kValid: return "valid";
    case Rejection::kUnreachable: return "unreachable";
    case Rejection::kPositionLimit: return "position limit";
    case Rejection::kJump: return "jump";
    case Rejection::kSpeedLimit: return "speed limit";
    case Rejection::kSingularity: return "singularity";
    case Rejection::kCollision: return "collision";
    case Rejection::kTorqueLimit: return "torque limit";
  }
  return "?";
}

double arm_reach(const RobotModel& model) {
  KinematicsData data(model);
  calc_forward_kinematics(model, VectorX::Zero(model.dof()), data);
  double reach = 0.0;
  for (int i = 1; i < model.dof(); ++i) {
    reach += (data.X_RB[static_cast<std::size_t>(i) + 1].translation() - data.X_RB[static_cast<std::size_t>(i)].translation()).norm();
    const Joint& joint = model.joints[static_cast<std::size_t>(i)];
    if (!joint.is_revolute()) reach += std::max(std::abs(joint.q_min), std::abs(joint.q_max));
  }
  return reach + (data.X_RTip.translation() - data.X_RB[static_cast<std::size_t>(model.dof())].translation()).norm();
}

ReachScreen make_reach_screen(const RobotModel& model) {
  KinematicsData data(model);
  calc_forward_kinematics(model, VectorX::Zero(model.dof()), data);
  return {data.X_RB[1].translation(), arm_reach(model)};
}

std::vector<BranchResult> track_branches(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X_TipTcp,
                                         const std::vector<TcpSample>& samples, const KinematicChecks& checks) {
  std::vector<BranchResult> out;
  TrackerData data;
  track_branches(model, ur, X_TipTcp, samples, checks, out, data);
  return out;
}

}  // namespace wearplace
