#pragma once
// Where along a group's shared samples the dynamics are computed exactly, and the cubic weights of the
// samples in between (PreparedGroup's two layouts).

#include <vector>

#include "path/timed_path.hpp"
#include "problem/trajectories.hpp"

namespace wearplace {

// The samples of N either side of every breakpoint (`breaks[m]`, in the times `t[m]` of the group's m-th
// trajectory), the first and the last, evenly spread ones at most `every` apart between them, and more
// where a smooth stretch would hold fewer than 5 with a gap of 10 samples or more.
std::vector<int> dynamics_samples(std::size_t N, const std::vector<const std::vector<double>*>& t,
                                  const std::vector<std::vector<double>>& breaks, int every);

// The cubic (Lagrange) weights, in the coordinate x of the samples (arc length or time), of the samples
// between the dynamics samples D, each through the 4 nearest of its smooth stretch (between two `breaks`).
void interpolation_weights(const std::vector<double>& x, const std::vector<int>& D, const std::vector<double>& breaks,
                           DynamicsInterpolation& out);

// Where a group's accelerations (or their rates) jump: per member in its own time, and those of the
// geometry alone in s and in each member's time.
struct GroupBreakpoints {
  std::vector<std::vector<double>> times;            // per member
  std::vector<double> geometric;                     // in s
  std::vector<std::vector<double>> geometric_times;  // per member: `geometric` in its time
};
// A group's breakpoints from its members' timed paths.
GroupBreakpoints group_breakpoints(const PreparedGroup& group, const std::vector<const TimedPath*>& paths);

// Both layouts of `group` (its trajectories in `trajectories`), and each trajectory's torque weights.
void lay_out_dynamics_samples(PreparedGroup& group, std::vector<PreparedTrajectory>& trajectories, const GroupBreakpoints& breaks, int every);

}  // namespace wearplace
