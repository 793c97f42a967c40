#pragma once
// One candidate base pose evaluated along one trajectory: the reach screen, IK along the path on every
// branch, limits, jumps and singularity at every kinematic sample, clearance, inverse dynamics and the
// wear criterion. One function serves `run` and `inspect` (docs/architecture.md, The data flow). Model/data split: a
// PreparedProblem is built once and shared by threads; each thread owns an EvaluationScratch.

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "problem/problem.hpp"
#include "search/wear.hpp"

namespace wearplace {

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
  TrackerData tracker;
  std::vector<std::vector<PathPoint>> points;  // per group: its samples in the candidate's base frame
  std::vector<SharedBranchResult> tracked;      // every arm variant's branches, as the whole arm's
  std::vector<SharedBranchResult> arm_tracked;  // one held arm variant's, before they join `tracked`
  JointVector arm_q;                            // the whole arm's q of a held variant's sample (its clearance)
  std::optional<KinematicsData> arm_fk;         // and its forward kinematics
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
  explicit EvaluationScratch(const PreparedProblem& problem);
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
  double roll = 0.0;                     // the tool's roll (rad) of this outcome: the best of a free roll's samples
  std::vector<BranchOutcome> branches;
  const BranchOutcome* chosen() const { return branch >= 0 ? &branches[static_cast<std::size_t>(branch)] : nullptr; }
};

// Evaluates `candidate` along trajectory `trajectory`. With `series`, the time series of the policy
// branch (or of `branch_name` when given) is filled in, with dynamics at every kinematic sample.
Outcome evaluate_candidate(const PreparedProblem& problem, const Candidate& candidate, std::size_t trajectory,
                           EvaluationScratch& scratch, Series* series = nullptr, const std::string& branch_name = {});
// Evaluates `candidate` along every trajectory of group `group` in one pass (kinematics and clearance
// shared); out[m] is the outcome of the group's m-th trajectory, the same as evaluate_candidate's.
void evaluate_group(const PreparedProblem& problem, const Candidate& candidate, std::size_t group, EvaluationScratch& scratch,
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
void evaluate_branch_dynamics(const PreparedProblem& problem, const PreparedTrajectory& traj, const Candidate& candidate,
                              const SharedBranchResult& b, BranchOutcome& o, EvaluationScratch& scratch, Series* series = nullptr,
                              double bound = INFINITY, BranchDynamicsTerms* terms = nullptr);

}  // namespace wearplace
