#pragma once
// The prepared problem: what a study asks for, loaded and made ready for the search. The robot and its
// tool, the sampled trajectories, the dynamics model per mounting, the cell's collision world, the
// limits and the grid of candidates. Built once, then read by every thread (the model of the model/data
// split; each thread's data is the search's EvaluationScratch).

#include <atomic>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "cell/clearance.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "kinematics/path_kinematics.hpp"
#include "problem/grid.hpp"
#include "problem/trajectories.hpp"
#include "study/study.hpp"

namespace wearplace {

// The arm as inverse kinematics follows it: a 6-axis arm's whole chain, or a 7-axis arm with its free
// joint held at one value (robot.redundancy), a 6-joint chain of its own. Its branches are named with
// `prefix` ("j3=+30/") before its solver's names ("n2", "FUP"); the held joint's speed is 0.
struct ArmVariant {
  std::string prefix;
  int held = -1;        // the held joint's index in PreparedProblem::model; -1: none
  double value = 0.0;   // the held joint's value (rad or m)
  RobotModel model;     // the 6-joint chain the solver follows
  std::optional<UrGeometry> ur;
  std::optional<WristGeometry> wrist;  // the spherical wrist's closed form, for an arm without the UR's
  const WristGeometry* wrist_form() const { return wrist ? &*wrist : nullptr; }
  // q of the 6-joint chain as the whole arm's: `fill` (the held value, or 0 for its derivatives) at `held`
  void expand(const JointVector& q6, double fill, JointVector& q) const;
};

// A round tool's free roll (robot.tool.roll): the sampled angles, each a tool offset of its own,
// X_TipTcp Rz(-angle) (its TCP frame turned by the angle about the path's z axis). The path's samples
// are every roll's; so is the reach screen when the tip lies on the TCP's z axis. A process wrench stays
// in the path's frame: it does not turn with the tool.
struct ToolRolls {
  std::vector<double> angles{0.0};  // rad, from 0 over a turn; {0} when the roll is not free
  bool free = false;
  bool tip_on_axis = true;
};

struct PreparedProblem {
  StudySpec study;
  RobotModel model;              // the whole arm: dynamics, limits, collisions and results have all its joints
  std::vector<ArmVariant> arms;  // one per free value of a 7-axis arm; one for a 6-axis arm
  ReachScreen screen;            // of the whole arm: it holds for every variant
  Pose X_TipTcp = Pose::Identity();
  ToolRolls rolls;
  std::vector<PreparedTrajectory> trajectories;
  std::vector<PreparedGroup> groups;
  std::vector<std::unique_ptr<DynamicsModel>> dynamics;  // per (mounting, yaw): gravity in the base frame
  DynamicsOptions dynamics_options;                      // theirs, but for gravity
  std::unique_ptr<CollisionWorld> world;                 // null when collisions are off
  KinematicChecks checks;
  VectorX tau_max, omega_max;
  Grid grid;
  Diagnostics diagnostics;  // from loading: units assumed, meshes, paths
  std::vector<std::string> robot_warnings;  // robot data that cannot be true (problem/robot_checks.hpp), for results.json

  std::size_t candidate_count() const { return grid.points.size() * study.search.mountings.size() * study.search.yaw.size(); }
  std::size_t dynamics_slot(int mounting, int yaw) const {
    return static_cast<std::size_t>(mounting) * study.search.yaw.size() + static_cast<std::size_t>(yaw);
  }
};

// Loads the robot, tool, cell and paths of `study` and makes its grid (InputError on bad input).
// `stop` set (Ctrl-C) between two of its steps: InterruptedError.
std::unique_ptr<PreparedProblem> prepare_problem(const StudySpec& study, const std::atomic<bool>* stop = nullptr);

// Why `name` is no branch of this robot's solver (a closed form's eight, n0, n1, ... of the numeric one; a
// 7-axis arm's with a held value in front), or nothing when it is one; `what` starts the message.
std::optional<Problem> branch_name_problem(const PreparedProblem& problem, const std::string& name, const SourceLocation& where,
                                           const std::string& what = {});

// Refuses (InputError) a grid without candidates, and more than study.search.max_candidates unless `force`.
void check_search_size(const PreparedProblem& problem, bool force);

// A candidate: a grid point (or any point, for the reference), a mounting and a yaw.
// A base orientation off the study's mountings and yaws (the refinement's tilt and yaw): X_CB's rotation,
// and the dynamics under the gravity it gives. Made and owned by its user, for one thread.
struct BaseOrientation {
  BaseOrientation(const PreparedProblem& problem, const Matrix3& R_CB);
  Matrix3 R_CB;
  std::unique_ptr<DynamicsModel> dynamics;
  std::unique_ptr<DynamicsData> data;
};

// Whether a base yaw is an offset of joint 1 for this arm: its first joint turns about the base's z
// axis through the base origin (docs/conventions.md, Frames and poses).
bool yaw_is_q1_offset(const RobotModel& model);

struct Candidate {
  long point = -1;  // grid index, -1 for an off-grid location
  Vector3 p = Vector3::Zero();
  int mounting = 0;
  int yaw = 0;      // index into study.search.yaw
  double roll = NAN;  // a free roll's angle (rad); NaN: every sampled angle, the best kept (ignored without a free roll)
  const BaseOrientation* base = nullptr;  // an orientation of its own, replacing mounting and yaw's (not owned)
};

// The roll of a candidate's evaluation at one angle: 0 without a free roll.
inline double roll_angle(const PreparedProblem& problem, const Candidate& c) {
  return problem.rolls.free && std::isfinite(c.roll) ? c.roll : 0.0;
}
// The tool offset at a roll angle: X_TipTcp Rz(-angle).
Pose rolled_tcp(const PreparedProblem& problem, double angle);

// The base pose of a candidate.
Pose candidate_pose(const PreparedProblem& problem, const Candidate& candidate);
// Candidate number `index` of the problem's grid: (point x mountings + mounting) x yaws + yaw.
Candidate candidate_at(const PreparedProblem& problem, long index);

}  // namespace wearplace
