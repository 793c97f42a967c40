#include "problem/problem.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "problem/robot_checks.hpp"

#include "core/text.hpp"
#include "problem/arms.hpp"

namespace wearplace {

namespace {

// Gravity in the base frame for a mounting and yaw: g_B = R_CB^T g_C.
Vector3 base_gravity(const Vector3& g_C, const Mounting& m, double yaw) {
  return base_pose(Vector3::Zero(), m, yaw).linear().transpose() * g_C;
}

// the tool is given in tool0; the chain may end at another tip frame
struct ToolFrames {
  int tool_frame = 0;
  Pose X_TipTool0 = Pose::Identity();
};
ToolFrames tool_frames(const RobotModel& model) {
  ToolFrames f;
  const std::optional<int> tool0 = model.find_frame("tool0");
  f.tool_frame = tool0 ? *tool0 : model.tip_index;
  KinematicsData fk(model);
  calc_forward_kinematics(model, VectorX::Zero(model.dof()), fk);
  f.X_TipTool0 = fk.X_RTip.inverse() * get_frame_pose(model, fk, f.tool_frame);
  return f;
}

// one dynamics model per (mounting, yaw), with the tool's payload in the tip frame
void make_dynamics_models(const StudySpec& study, const Pose& X_TipTool0, PreparedProblem& p) {
  DynamicsOptions& options = p.dynamics_options;
  options.engine = study.simulation.simbody_dynamics ? DynamicsEngine::kSimbody : DynamicsEngine::kNewtonEuler;
  options.torque = study.criterion.torque;
  // a motor's torque without a drive is the gear's: the answer would claim what it does not hold
  if (options.torque == JointTorque::kMotor && !any_drive_given(p.model))
    throw InputError(Problem{study.criterion.where,
                             fmt::format("criterion.torque: motor, but no joint of robot '{}' has a drive (its URDF gives no <dynamics>, the study no robot.drives)",
                                         p.model.name),
                             "give robot.drives: {JOINT: {armature, viscous, coulomb}} (wearplace calibrate fits them from a recording), or leave criterion.torque at gear"});
  options.X_TipTcp = p.X_TipTcp;
  options.payload.mass = study.tool.mass;
  options.payload.p_TipCom = X_TipTool0 * study.tool.com;
  options.payload.I_com = X_TipTool0.linear() * study.tool.inertia * X_TipTool0.linear().transpose();
  options.payload.where = study.tool.where;
  for (const Mounting& m : study.search.mountings)
    for (double yaw : study.search.yaw) {
      options.gravity_R = base_gravity(study.gravity, m, yaw);
      p.dynamics.push_back(std::make_unique<DynamicsModel>(p.model, options));
    }
}

// the checks along the path, and the wear normalisation of every joint: refused without it (every
// joint that lacks it named at once)
void set_limits(const StudySpec& study, PreparedProblem& p) {
  p.checks.position_limits = study.simulation.position_limits;
  p.checks.speed_limits = study.simulation.speed_limits;
  p.checks.singularity = study.simulation.singularity;
  p.checks.singularity_threshold = study.simulation.singularity_threshold;
  const int n = p.model.dof();
  p.tau_max.resize(n);
  p.omega_max.resize(n);
  std::vector<Problem> problems;
  for (int j = 0; j < n; ++j) {
    const Joint& joint = p.model.joints[static_cast<std::size_t>(j)];
    if (!(joint.tau_max > 0) || !(joint.omega_max > 0))
      problems.push_back({p.model.where("joint", joint.name, joint.name + " <limit>"),
                          fmt::format("effort {} and velocity {}: the wear of joint '{}' needs both positive (they normalise it)",
                                      joint.tau_max, joint.omega_max, joint.name),
                          fmt::format("give the vendor's rated values in the study: robot.limits.tau_max.{0} (N m) and omega_max.{0} (rad/s)",
                                      joint.name)});
    p.tau_max[j] = joint.tau_max;
    p.omega_max[j] = joint.omega_max;
  }
  if (!problems.empty()) throw InputError(std::move(problems));
}

// search.branches as a list names branches this robot's solver makes: a misspelt name would leave every
// location unreachable
void check_branch_names(const PreparedProblem& p) {
  const SearchSpec& search = p.study.search;
  if (search.branches != SearchSpec::Branches::kList) return;
  std::vector<Problem> problems;
  for (const std::string& name : search.branch_list)
    if (std::optional<Problem> problem = branch_name_problem(p, name, search.where, "search.branches: ")) problems.push_back(std::move(*problem));
  if (!problems.empty()) throw InputError(std::move(problems));
}

}  // namespace

std::optional<Problem> branch_name_problem(const PreparedProblem& p, const std::string& name, const SourceLocation& where,
                                           const std::string& what) {
  const ArmVariant* arm = nullptr;  // the variant whose prefix the name starts with (the longest)
  for (const ArmVariant& a : p.arms)
    if (name.compare(0, a.prefix.size(), a.prefix) == 0 && (!arm || a.prefix.size() > arm->prefix.size())) arm = &a;
  if (!arm) {
    std::vector<std::string> prefixes;
    for (const ArmVariant& a : p.arms) prefixes.push_back(a.prefix);
    return Problem{where, fmt::format("{}no branch '{}' for this robot: its names start with the held joint's value", what, name),
                   "the prefixes: " + quoted_list(prefixes) + ", e.g. '" + p.arms.front().prefix + "n0'"};
  }
  const std::string own = name.substr(arm->prefix.size());
  const char* letters = arm->ur ? "LRUDFN" : arm->wrist ? "FBUDPN" : nullptr;
  std::vector<std::string> names;
  if (letters)
    for (int i = 0; i < 8; ++i) names.push_back(arm->prefix + std::string{letters[i & 1], letters[2 + ((i >> 1) & 1)], letters[4 + ((i >> 2) & 1)]});
  const bool numeric = !letters && own.size() > 1 && own[0] == 'n' && own.find_first_not_of("0123456789", 1) == std::string::npos;
  if (numeric || std::find(names.begin(), names.end(), name) != names.end()) return std::nullopt;
  return Problem{where, fmt::format("{}no branch '{}' for this robot{}", what, name, did_you_mean(name, names)),
                 letters ? "its branches: " + quoted_list(names) : fmt::format("its numeric solver names branches {0}n0, {0}n1, ...", arm->prefix)};
}

std::unique_ptr<PreparedProblem> prepare_problem(const StudySpec& study, const std::atomic<bool>* stop) {
  const auto check_stop = [stop] {
    if (stop && stop->load()) throw InterruptedError();
  };
  auto problem = std::make_unique<PreparedProblem>();
  PreparedProblem& p = *problem;
  p.study = study;
  p.model = load_robot(study.robot_urdf, study.robot_options, &p.diagnostics);
  check_stop();
  if (p.model.dof() < 1)
    throw InputError(Problem{{study.file, 0, 0, "robot"}, fmt::format("the chain from '{}' to '{}' has no movable joint", p.model.root_link, p.model.tip_frame),
                             "choose a tip past the arm's joints (robot.tip)"});
  // the tool path fixes all 6 degrees of freedom of the TCP: a 7-axis arm is followed with one joint
  // held (robot.redundancy); a chain of another joint count cannot follow it as the search does
  if (p.model.dof() != 6 && p.model.dof() != 7) {
    std::string names;
    for (const Joint& j : p.model.joints) names += (names.empty() ? "'" : ", '") + j.name + "'";
    throw InputError(Problem{{study.file, 0, 0, "robot"},
                             fmt::format("the chain from '{}' to '{}' has {} movable joints ({}); the search follows tool paths with 6, or 7 "
                                         "with one held at a few values (robot.redundancy)",
                                         p.model.root_link, p.model.tip_frame, p.model.dof(), names),
                             p.model.dof() > 7 ? fmt::format("lock the joints beyond 7 with robot.locked_joints (e.g. {}: {{value_deg: 0}})",
                                                             p.model.joints.back().name)
                                               : "a chain of fewer than 6 joints cannot hold every pose of a tool path"});
  }
  // a robot without masses or without limits gives no meaningful wear: refused, with every problem of
  // the robot and its collision shapes at once
  std::vector<Problem> problems = missing_mass_problems(p.model);
  auto gather = [&](const auto& step) {
    try {
      step();
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
    }
  };
  gather([&] { set_limits(study, p); });
  gather([&] {
    p.arms = make_arm_variants(study, p.model, p.diagnostics);
    check_branch_names(p);
  });
  p.screen = make_reach_screen(p.model);
  const ToolFrames tool = tool_frames(p.model);
  p.X_TipTcp = tool.X_TipTool0 * study.tool.X_Tool0Tcp;
  if (study.tool.roll.free) {
    p.rolls.free = true;
    p.rolls.angles.clear();
    for (int k = 0; k < study.tool.roll.samples; ++k) p.rolls.angles.push_back(2.0 * M_PI * k / study.tool.roll.samples);
    p.rolls.tip_on_axis = p.X_TipTcp.inverse().translation().head<2>().norm() < 1e-12;
  }

  check_stop();
  PreparedTrajectories prepared = prepare_trajectories(study, p.X_TipTcp, p.diagnostics);
  check_stop();
  p.trajectories = std::move(prepared.trajectories);
  p.groups = std::move(prepared.groups);
  if (study.simulation.collisions)
    gather([&] {
      Cell cell = build_cell(study.cell, p.diagnostics);
      RobotShapes shapes = make_robot_shapes(p.model, study.tool.capsules, tool.tool_frame, study.cell.collision, p.diagnostics);
      p.world = std::make_unique<CollisionWorld>(p.model, cell, std::move(shapes));
      for (const std::string& what : zero_pose_collisions(p.model, *p.world))
        p.diagnostics.warn({study.file, 0, 0, "robot"},
                           fmt::format("at its zero joint pose (each joint's 0 within its limits) the robot collides with itself: {}. If "
                                       "the real arm stands so, the pair never touches: give the MoveIt SRDF of its description as "
                                       "robot.srdf, or list the pair in cell.allowed_self_collisions",
                                       what));
    });
  if (!problems.empty()) throw InputError(std::move(problems));
  std::vector<std::string> tau_given, omega_given;
  for (const auto& [joint, value] : study.robot_options.tau_max) tau_given.push_back(joint);
  for (const auto& [joint, value] : study.robot_options.omega_max) omega_given.push_back(joint);
  for (RobotDataWarning& w : check_robot_data(p.model, p.world ? &p.world->shapes() : nullptr, tau_given, omega_given)) {
    p.diagnostics.warn(w.where, w.message);
    p.robot_warnings.push_back(std::move(w.message));
  }
  check_stop();
  make_dynamics_models(study, tool.X_TipTool0, p);

  // the default region: every base origin from which the TCP could reach the paths
  const double reach = p.screen.reach + p.X_TipTcp.translation().norm() + p.screen.p_BaseO1.norm();
  p.grid = make_grid(study.search, prepared.tcp_bounds, reach);
  return problem;
}

void check_search_size(const PreparedProblem& p, bool force) {
  const SearchSpec& search = p.study.search;
  const long n = static_cast<long>(p.candidate_count());
  if (n == 0)
    throw InputError(Problem{search.where, "the search region holds no grid point", "widen search.region, or check search.height and keep_out"});
  if (n > search.max_candidates && !force)
    throw InputError(Problem{search.where,
                             fmt::format("{} candidates ({} grid points x {} mountings x {} yaws) is more than the limit of {}", n,
                                         p.grid.points.size(), search.mountings.size(), search.yaw.size(), search.max_candidates),
                             "raise search.spacing, shrink search.region, or pass --force to run"});
}

BaseOrientation::BaseOrientation(const PreparedProblem& problem, const Matrix3& R) : R_CB(R) {
  DynamicsOptions options = problem.dynamics_options;
  options.gravity_R = R.transpose() * problem.study.gravity;
  dynamics = std::make_unique<DynamicsModel>(problem.model, options);
  data = std::make_unique<DynamicsData>(*dynamics);
}

bool yaw_is_q1_offset(const RobotModel& model) {
  if (model.joints.empty() || !model.joints[0].is_revolute()) return false;
  const Joint& j = model.joints[0];
  const Vector3 axis = j.X_PJ.linear() * j.axis_J;
  return axis.head<2>().norm() < 1e-12 && j.X_PJ.translation().head<2>().norm() < 1e-12;
}

Pose rolled_tcp(const PreparedProblem& problem, double angle) {
  if (angle == 0.0) return problem.X_TipTcp;
  Pose X = problem.X_TipTcp;
  X.linear() = X.linear() * Eigen::AngleAxisd(-angle, Vector3::UnitZ()).toRotationMatrix();
  return X;
}

Pose candidate_pose(const PreparedProblem& problem, const Candidate& c) {
  if (c.base) {
    Pose X = Pose::Identity();
    X.translation() = c.p;
    X.linear() = c.base->R_CB;
    return X;
  }
  return base_pose(c.p, problem.study.search.mountings[static_cast<std::size_t>(c.mounting)],
                   problem.study.search.yaw[static_cast<std::size_t>(c.yaw)]);
}

Candidate candidate_at(const PreparedProblem& p, long index) {
  const long yaws = static_cast<long>(p.study.search.yaw.size());
  const long mounts = static_cast<long>(p.study.search.mountings.size());
  Candidate c;
  c.yaw = static_cast<int>(index % yaws);
  c.mounting = static_cast<int>((index / yaws) % mounts);
  c.point = index / (yaws * mounts);
  c.p = p.grid.points[static_cast<std::size_t>(c.point)].p;
  return c;
}

}  // namespace wearplace
