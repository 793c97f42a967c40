#pragma once
// One candidate base pose evaluated along one trajectory: the reach screen, IK along the path on every
// branch, limits, jumps and singularity at every kinematic sample, clearance, inverse dynamics and the
// wear criterion. One function serves `run` and `inspect` (DESIGN.md, Data flow). Model/data split: a
// SearchProblem is built once and shared by threads; each thread owns an EvaluationScratch.

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cell/clearance.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "kinematics/path_kinematics.hpp"
#include "path/timed_path.hpp"
#include "search/grid.hpp"
#include "search/wear.hpp"
#include "study/study.hpp"

namespace wearplace {

// Cubic interpolation between a group's dynamics samples (4 points of one smooth stretch), in time or in s.
struct DynamicsInterpolation {
  std::vector<std::pair<int, int>> stencil;    // per dynamics sample m: the dynamics samples [first, end)
                                               // whose cubic gives the values inside [m, m + 1]
  std::vector<std::array<double, 4>> weights;  // per sample inside an interval: their weights
};

struct PreparedTrajectory {
  std::string name;
  double weight = 1.0;
  double speed = 0.0;
  double length = 0.0;      // m
  double duration = 0.0;    // s
  // cell frame, at the group's shared arc lengths: every dt for the slowest trajectory of its path,
  // closer in time for the faster ones
  std::vector<PathSample> samples;
  PathTiming timing;                // t, s_dot, s_ddot of the samples
  std::size_t group = 0, member = 0;  // its group, and its place in the group's trajectories
  std::vector<Wrench> wrench;       // per sample, in the TCP frame
  bool has_wrench = false;          // some sample has a process wrench
  // its torques between its group's dynamics_samples (the breakpoint layout): the cubic in time up to
  // its breakpoints
  DynamicsInterpolation torques;
};

// The trajectories of one path geometry (speeds of one path): followed together, q(s) computed once
// for all of them at shared arc lengths (DESIGN.md, Numerics).
struct PreparedGroup {
  std::vector<std::size_t> trajectories;
  std::vector<double> s;                              // the shared samples' arc lengths
  std::vector<Pose, Eigen::aligned_allocator<Pose>> X_CT;  // TCP pose, cell frame
  std::vector<Vector6> V_s, A_s;                      // its first and second derivatives by s: [p'; w_s], [p''; w_s']
  std::vector<Vector3> p_CTip;                        // the tip frame's origin, cell frame (the reach screen's point)
  Vector3 centre = Vector3::Zero();                   // of the TCP positions' bounding sphere
  double radius = 0.0;
  // Two layouts of the samples with exact inverse dynamics, ascending, shared by every timing
  // of the path (calc_path_dynamics_terms: tau = a s_ddot + b s_dot^2 + g, the terms functions of s
  // alone, so one call serves every speed). Both hold the first and the last sample, the two either
  // side of each breakpoint they keep (where accelerations, their rates or the process wrench may
  // jump), evenly spread samples at most dynamics_every apart between them (of the slowest
  // trajectory's, every dt), and more where one of a trajectory's smooth stretches would hold fewer
  // than 5 with a gap of 10 or more.
  // - `dynamics_samples` keeps the breakpoints of each trajectory's speed profile as well; between them
  //   each trajectory interpolates its own torques in its own time (PreparedTrajectory::torques).
  // - `smooth_samples` keeps only the geometry's breakpoints (piece joins, orientation windows, turn-
  //   rate ramps), where a, b and g may jump; between them the terms are interpolated in s
  //   (`smooth_terms`), and each trajectory's torques follow from them and its own s_dot and s_ddot.
  //   That needs 43 % fewer calls of the terms on the example paths. But near a pose close to singular, q'
  //   and q'' grow fast where the path slows to a stop and the terms are then poorly interpolated in s
  //   while the torques stay smooth in time. So a branch takes the smooth layout only where its own q''
  //   at the other layout's extra samples (`check_samples`, which the tracker solves too) is matched by
  //   the cubic in s through the smooth samples: the largest miss times s_dot^2 (a joint acceleration)
  //   under kSmoothTolerance of the branch's largest joint acceleration at the smooth samples
  //   (smooth_layout_fits). 90 % of the valid branches at 0.1 m take it.
  std::vector<int> dynamics_samples;
  std::vector<int> smooth_samples;
  DynamicsInterpolation smooth_terms;   // the cubic in s between smooth_samples
  std::vector<char> smooth_needs_a;     // per smooth sample: a = M q' is read (a trajectory accelerates near it)
  std::vector<int> check_samples;       // dynamics_samples that are not smooth_samples
  std::vector<int> check_interval;      // per check sample: the interval of smooth_samples that holds it
  std::vector<double> check_ud2;        // per check sample: the largest s_dot^2 of the group's trajectories
  std::vector<char> at_dynamics_sample;  // per shared sample: q'' solved and kept there (either layout's)
  std::vector<int> kept_ddq;             // per shared sample: its place in SharedBranchResult::ddq, or -1
  std::size_t kept_ddq_count = 0;
  // q'' of branch `b` (tracked with at_dynamics_sample marked) at shared sample d, one of those
  const JointVector& ddq_at(const SharedBranchResult& b, std::size_t d) const { return b.ddq[static_cast<std::size_t>(kept_ddq[d])]; }
};

// The dynamics terms of one branch at its group's dynamics samples, computed as far as some trajectory
// of the group needs them and shared by all of them.
struct BranchDynamicsTerms {
  int layout = -1;                           // -1 not chosen yet, 0 dynamics_samples, 1 smooth_samples
  std::size_t computed = 0;                  // samples of the layout done
  void reset() {  // for another branch
    layout = -1;
    computed = 0;
  }
  std::vector<JointVector> a, b, g;          // per sample of the layout
  std::vector<std::vector<JointVector>> gw;  // per member with a process wrench: g plus its wrench's term
};

struct SearchProblem {
  StudySpec study;
  RobotModel model;
  std::optional<UrGeometry> ur;
  ReachScreen screen;
  Pose X_TipTcp = Pose::Identity();
  std::vector<PreparedTrajectory> trajectories;
  std::vector<PreparedGroup> groups;
  std::vector<std::unique_ptr<DynamicsModel>> dynamics;  // per mounting (gravity in the base frame)
  std::unique_ptr<CollisionWorld> world;                 // null when collisions are off
  KinematicChecks checks;
  VectorX tau_max, omega_max;
  Grid grid;
  Diagnostics diagnostics;  // from loading: units assumed, meshes, paths

  // Loads the robot, tool, cell and paths of `study` and makes its grid.
  static std::unique_ptr<SearchProblem> build(const StudySpec& study);
  std::size_t candidate_count() const { return grid.points.size() * study.search.mountings.size() * study.search.yaw.size(); }
};

// CPU seconds spent per stage of the evaluation (summed over the calls of one thread).
struct StageSeconds {
  double screen = 0.0, kinematics = 0.0, clearance = 0.0, dynamics = 0.0;
  StageSeconds& operator+=(const StageSeconds& o) {
    screen += o.screen;
    kinematics += o.kinematics;
    clearance += o.clearance;
    dynamics += o.dynamics;
    return *this;
  }
};

// Valid branches whose dynamics took each layout of the dynamics samples (PreparedGroup), per
// trajectory group: a branch counts once however many of the group's speeds read it.
struct LayoutCounts {
  long smooth = 0, breakpoints = 0;
  LayoutCounts& operator+=(const LayoutCounts& o) {
    smooth += o.smooth;
    breakpoints += o.breakpoints;
    return *this;
  }
};

struct EvaluationScratch {
  std::vector<std::unique_ptr<DynamicsData>> dynamics;  // per mounting
  std::unique_ptr<ClearanceData> clearance;
  std::vector<std::vector<PathPoint>> points;  // per group: its samples in the candidate's base frame
  std::vector<SharedBranchResult> tracked;
  std::vector<ClearanceTrack> tracks;  // per tracked branch
  std::vector<const SharedBranchResult*> kept;
  std::vector<JointVector> taus;              // one trajectory's torques at the dynamics samples of one branch
  std::vector<BranchDynamicsTerms> terms;     // per tracked branch (this call)
  BranchDynamicsTerms own_terms;              // for a branch evaluated alone
  unsigned long clearance_calls = 0;          // clearance checks so far (every 16th is timed)
  std::vector<std::string> lead;       // per trajectory: the policy branch of this thread's last valid evaluation,
                                       // whose dynamics go first (its ff bounds the others'; any order gives the same result)
  StageSeconds seconds;
  LayoutCounts layouts;
  explicit EvaluationScratch(const SearchProblem& problem);
};

// A candidate: a grid point (or any point, for the reference), a mounting and a yaw.
struct Candidate {
  long point = -1;  // grid index, -1 for an off-grid location
  Vector3 p = Vector3::Zero();
  int mounting = 0;
  int yaw = 0;      // index into study.search.yaw
};

// Time series of one branch at one location (for inspect and the report's time series).
struct Series {
  std::vector<double> t;
  std::vector<VectorX> q, qd, qdd, tau;
};

struct BranchOutcome {
  std::string name;
  Rejection status = Rejection::kValid;
  int failed_sample = -1;
  double failed_time = 0.0;
  int samples_done = 0;
  std::string detail;
  WearMetrics wear;               // valid branches
  bool outranked = false;         // valid, but its dynamics stopped once its ff could only exceed the policy branch's
                                  // (policy best; wear then holds nothing)
  double min_clearance = 0.0;     // m, +inf: beyond the horizon (valid branches, collisions on)
  double min_singularity = 0.0;   // smallest singularity measure along the path
};

struct Outcome {
  Rejection status = Rejection::kValid;  // of the policy branch, or the furthest failing one
  int branch = -1;                       // index into branches of the policy branch (valid) or the furthest
  int failed_sample = -1;
  double failed_time = 0.0;
  bool screened = false;                 // rejected by the reach screen (no IK tried)
  std::vector<BranchOutcome> branches;
  const BranchOutcome* chosen() const { return branch >= 0 ? &branches[static_cast<std::size_t>(branch)] : nullptr; }
};

// Evaluates `candidate` along trajectory `trajectory`. With `series`, the time series of the policy
// branch (or of `branch_name` when given) is filled in, with dynamics at every kinematic sample.
Outcome evaluate_candidate(const SearchProblem& problem, const Candidate& candidate, std::size_t trajectory,
                           EvaluationScratch& scratch, Series* series = nullptr, const std::string& branch_name = {});
// Evaluates `candidate` along every trajectory of group `group` in one pass (kinematics and clearance
// shared); out[m] is the outcome of the group's m-th trajectory, the same as evaluate_candidate's.
void evaluate_group(const SearchProblem& problem, const Candidate& candidate, std::size_t group, EvaluationScratch& scratch,
                    std::vector<Outcome>& out);

// The dynamics of one valid branch along `traj` as the search does them: the path's dynamics terms
// (calc_path_dynamics_terms) at its group's dynamics_samples, this trajectory's torques there from the
// terms and its own s_dot and s_ddot, interpolated between them (cubic in time), the wear integral over every kinematic
// sample with the exact joint speeds; into o.wear. `terms` holds what the group's other
// trajectories computed of this branch already (null: computed here alone). `b` was tracked with the
// group's dynamics samples marked (its q'' at those only, SharedBranchResult::ddq). With `series` (b
// tracked with q'' at every sample), exact dynamics (calc_inverse_dynamics) at every sample, written to
// it. Stops early (o.outranked) once the ff so far exceeds `bound`; with torque limits checked, a torque
// over its limit at a dynamics sample rejects the branch.
void evaluate_branch_dynamics(const SearchProblem& problem, const PreparedTrajectory& traj, const Candidate& candidate,
                              const SharedBranchResult& b, BranchOutcome& o, EvaluationScratch& scratch, Series* series = nullptr,
                              double bound = INFINITY, BranchDynamicsTerms* terms = nullptr);

// The base pose of a candidate.
Pose candidate_pose(const SearchProblem& problem, const Candidate& candidate);
// Candidate number `index` of the problem's grid: (point x mountings + mounting) x yaws + yaw.
Candidate candidate_at(const SearchProblem& problem, long index);

}  // namespace wearplace
