#include "problem/dynamics_layout.hpp"

#include <algorithm>

namespace wearplace {

void interpolation_weights(const std::vector<double>& x, const std::vector<int>& D, const std::vector<double>& breaks,
                           DynamicsInterpolation& out) {
  const std::size_t M = D.size();
  auto at = [&](std::size_t m) { return x[static_cast<std::size_t>(D[m])]; };
  std::vector<char> broken(M, 0);  // a breakpoint inside [m, m + 1]
  for (const double b : breaks)
    for (std::size_t m = 0; m + 1 < M; ++m)
      if (b > at(m) - 1e-9 && b < at(m + 1) + 1e-9) broken[m] = 1;
  constexpr std::size_t P = 4;  // the cubic's points
  out.stencil.assign(M, {0, 0});
  out.weights.assign(x.size(), {0.0, 0.0, 0.0, 0.0});
  std::size_t lo = 0;  // the first dynamics sample of the smooth stretch that holds [m, m + 1]
  for (std::size_t m = 0; m + 1 < M; ++m) {
    if (m > 0 && broken[m - 1]) lo = m;
    std::size_t first = m, end = m + 2;
    if (!broken[m]) {
      std::size_t hi = m + 1;  // the stretch's last
      while (hi + 1 < M && !broken[hi]) ++hi;
      const std::size_t count = std::min(P, hi - lo + 1);
      // P points centred on the interval, shifted to stay inside the stretch
      const std::size_t want = m + 1 >= P / 2 ? m + 1 - P / 2 : 0;
      first = std::max(lo, std::min(want, hi + 1 - count));
      end = first + count;
    }
    out.stencil[m] = {static_cast<int>(first), static_cast<int>(end)};
    for (std::size_t k = static_cast<std::size_t>(D[m]) + 1; k < static_cast<std::size_t>(D[m + 1]); ++k)
      for (std::size_t a = first; a < end; ++a) {
        double w = 1.0;
        for (std::size_t c = first; c < end; ++c)
          if (c != a) w *= (x[k] - at(c)) / (at(a) - at(c));
        out.weights[k][a - first] = w;
      }
  }
}

std::vector<int> dynamics_samples(std::size_t N, const std::vector<const std::vector<double>*>& t,
                                  const std::vector<std::vector<double>>& breaks, int every) {
  constexpr std::size_t min_points = 5, min_gap = 10;
  std::vector<char> exact(N, 0);
  exact[0] = 1;
  exact[N - 1] = 1;
  // per trajectory, its stretches as [first, last] sample
  std::vector<std::pair<std::size_t, std::size_t>> stretches;
  for (std::size_t m = 0; m < t.size(); ++m) {
    const std::vector<double>& times = *t[m];
    std::size_t from = 0;
    for (const double tb : breaks[m]) {
      const std::size_t k = static_cast<std::size_t>(std::lower_bound(times.begin(), times.end(), tb - 1e-12) - times.begin());
      if (k < N) exact[k] = 1;
      if (k > 0) exact[k - 1] = 1;
      // a sample on the breakpoint itself may carry either side's accelerations: both neighbours exact
      const bool on = k + 1 < N && times[k] - tb < 1e-9;
      if (on) exact[k + 1] = 1;
      if (k > from) stretches.push_back({from, k - 1});
      from = on ? k + 1 : k;
    }
    if (from < N) stretches.push_back({from, N - 1});
  }
  // evenly spread in every gap between those
  std::vector<std::size_t> edges;
  for (std::size_t k = 0; k < N; ++k)
    if (exact[k]) edges.push_back(k);
  const std::size_t E = static_cast<std::size_t>(every);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const std::size_t a = edges[i], L = edges[i + 1] - a;
    const std::size_t intervals = (L + E - 1) / E;
    for (std::size_t j = 1; j < intervals; ++j) exact[a + (j * L + intervals / 2) / intervals] = 1;
  }
  for (const auto& [first, last] : stretches) {
    for (;;) {
      std::size_t count = 0, gap = 0, gap_at = 0, prev = first;
      for (std::size_t k = first; k <= last; ++k) {
        if (!exact[k]) continue;
        ++count;
        if (k - prev > gap) gap = k - prev, gap_at = prev;
        prev = k;
      }
      if (count >= min_points || gap < min_gap) break;
      exact[gap_at + gap / 2] = 1;
    }
  }
  std::vector<int> D;
  for (std::size_t k = 0; k < N; ++k)
    if (exact[k]) D.push_back(static_cast<int>(k));
  return D;
}

GroupBreakpoints group_breakpoints(const PreparedGroup& group, const std::vector<const TimedPath*>& paths) {
  GroupBreakpoints b;
  b.geometric = paths[group.trajectories[0]]->geometric_breakpoints();
  for (const std::size_t i : group.trajectories) {
    b.times.push_back(paths[i]->breakpoints());
    std::vector<double> at;
    for (const double s_b : b.geometric) at.push_back(paths[i]->profile().time_at(s_b));
    b.geometric_times.push_back(std::move(at));
  }
  return b;
}

void lay_out_dynamics_samples(PreparedGroup& group, std::vector<PreparedTrajectory>& trajectories, const GroupBreakpoints& breaks, int every) {
  std::vector<const std::vector<double>*> times;
  for (const std::size_t i : group.trajectories) times.push_back(&trajectories[i].timing.t);
  const std::size_t N = group.s.size();
  group.dynamics_samples = dynamics_samples(N, times, breaks.times, every);
  for (std::size_t m = 0; m < group.trajectories.size(); ++m)
    interpolation_weights(*times[m], group.dynamics_samples, breaks.times[m], trajectories[group.trajectories[m]].torques);
  // the smooth layout: the geometry's breakpoints only (the same for every trajectory of the path),
  // each in every trajectory's time for the layout's rules, the cubic in s
  group.smooth_samples = dynamics_samples(N, times, breaks.geometric_times, every);
  interpolation_weights(group.s, group.smooth_samples, breaks.geometric, group.smooth_terms);
  const std::vector<int>& G = group.smooth_samples;
  // a = M q' where a trajectory's s_ddot is not 0 in an interval that reads the sample
  group.smooth_needs_a.assign(G.size(), 0);
  for (std::size_t m = 0; m + 1 < G.size(); ++m) {
    bool accelerating = false;
    for (int k = G[m]; k <= G[m + 1] && !accelerating; ++k)
      for (const std::size_t i : group.trajectories) accelerating = accelerating || trajectories[i].timing.udd[static_cast<std::size_t>(k)] != 0.0;
    if (!accelerating) continue;
    const auto [first, end] = group.smooth_terms.stencil[m];
    for (int c = first; c < end; ++c) group.smooth_needs_a[static_cast<std::size_t>(c)] = 1;
  }
  for (const int d : group.dynamics_samples) {
    const auto at = std::lower_bound(G.begin(), G.end(), d);
    if (at != G.end() && *at == d) continue;
    group.check_samples.push_back(d);
    group.check_interval.push_back(static_cast<int>(at - G.begin()) - 1);
    double ud2 = 0.0;
    for (const std::size_t i : group.trajectories) {
      const double ud = trajectories[i].timing.ud[static_cast<std::size_t>(d)];
      ud2 = std::max(ud2, ud * ud);
    }
    group.check_ud2.push_back(ud2);
  }
  // q'' is solved and kept at the samples of both layouts
  group.at_dynamics_sample.assign(N, 0);
  for (const int d : group.dynamics_samples) group.at_dynamics_sample[static_cast<std::size_t>(d)] = 1;
  for (const int d : G) group.at_dynamics_sample[static_cast<std::size_t>(d)] = 1;
  group.kept_ddq.assign(N, -1);
  group.kept_ddq_count = 0;
  for (std::size_t k = 0; k < N; ++k)
    if (group.at_dynamics_sample[k]) group.kept_ddq[k] = static_cast<int>(group.kept_ddq_count++);
}

}  // namespace wearplace
