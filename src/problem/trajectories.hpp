#pragma once
// The study's trajectories as the search follows them: grouped by path geometry (the speeds of one path
// share their samples' arc lengths, so q(s) is solved once for all of them; docs/conventions.md, Numerics), each
// sampled every dt in the cell frame, with the samples where the dynamics are computed exactly.

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "kinematics/path_kinematics.hpp"
#include "path/timed_path.hpp"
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
  std::vector<PathSample> samples;    // cell frame, at the group's shared arc lengths
  PathTiming timing;                  // t, s_dot, s_ddot of the samples
  std::size_t group = 0, member = 0;  // its group, and its place in the group's trajectories
  std::vector<Wrench> wrench;         // per sample, in the TCP frame
  bool has_wrench = false;            // some sample has a process wrench
  DynamicsInterpolation torques;      // its torques between the group's dynamics_samples, cubic in its time
};

// The trajectories of one path geometry, followed together at shared arc lengths.
struct PreparedGroup {
  std::vector<std::size_t> trajectories;
  std::vector<double> s;                              // the shared samples' arc lengths
  std::vector<Pose, Eigen::aligned_allocator<Pose>> X_CT;  // TCP pose, cell frame
  std::vector<Vector6> V_s, A_s;                      // its first and second derivatives by s: [p'; w_s], [p''; w_s']
  std::vector<Vector3> p_CTip;                        // the tip frame's origin, cell frame (the reach screen's point)
  Vector3 centre = Vector3::Zero();                   // of the TCP positions' bounding sphere
  double radius = 0.0;

  // Two layouts of the samples with exact dynamics terms (tau = a s_ddot + b s_dot^2 + g, functions of s,
  // so one call serves every speed); docs/architecture.md tells how they are chosen.
  // - dynamics_samples: around every breakpoint of each trajectory's speed profile and of the geometry;
  //   each trajectory interpolates its torques in its own time between them (PreparedTrajectory::torques).
  // - smooth_samples: around the geometry's breakpoints only; the terms are interpolated in s between
  //   them (smooth_terms). A branch takes it only where its q'' at check_samples fits the cubic in s.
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

struct PreparedTrajectories {
  std::vector<PreparedTrajectory> trajectories;
  std::vector<PreparedGroup> groups;
  Eigen::AlignedBox3d tcp_bounds;  // every TCP sample of every trajectory, cell frame
};

// Samples every trajectory of `study` (its tool's TCP X_TipTcp in the tip frame) and lays out the
// dynamics samples of each group. Notes of loading go to `diagnostics`.
PreparedTrajectories prepare_trajectories(const StudySpec& study, const Pose& X_TipTcp, Diagnostics& diagnostics);

}  // namespace wearplace
