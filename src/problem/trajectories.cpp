#include "problem/trajectories.hpp"

#include <algorithm>
#include <optional>

#include <fmt/format.h>

#include "problem/dynamics_layout.hpp"

namespace wearplace {

namespace {

// trajectories of one path geometry form a group, followed together at shared arc lengths; a recorded
// path is a group of its own
void group_by_geometry(const StudySpec& study, PreparedTrajectories& p) {
  p.trajectories.resize(study.trajectories.size());
  const auto same = [&](std::size_t a, std::size_t b) {
    const TrajectorySpec &x = study.trajectories[a], &y = study.trajectories[b];
    return !x.recorded && !y.recorded && same_geometry(x.path, y.path);
  };
  for (std::size_t i = 0; i < study.trajectories.size(); ++i) {
    std::size_t g = 0;
    while (g < p.groups.size() && !same(p.groups[g].trajectories[0], i)) ++g;
    if (g == p.groups.size()) p.groups.emplace_back();
    p.trajectories[i].group = g;
    p.trajectories[i].member = p.groups[g].trajectories.size();
    p.groups[g].trajectories.push_back(i);
  }
}

// The shared samples of a group: the arc lengths of its slowest trajectory's samples (every dt), plus,
// where another trajectory would step more than dt between them, that one's own samples. Each member's
// samples and timing at those arc lengths, and the group's geometry there.
// one shared sample of a group at parameter u: the TCP pose and its first and second derivatives by u
void add_shared_sample(PreparedGroup& group, double u, const Matrix3& R, const Vector3& p, const Vector3& dp, const Vector3& w, const Vector3& ddp,
                       const Vector3& dw) {
  group.s.push_back(u);
  Pose X = Pose::Identity();
  X.linear() = R;
  X.translation() = p;
  group.X_CT.push_back(X);
  Vector6 V, A;
  V << dp, w;
  A << ddp, dw;
  group.V_s.push_back(V);
  group.A_s.push_back(A);
}

// the group's tip positions (the reach screen's points), its bounding sphere, and the TCP's bounds
void bound_group(const Pose& X_TipTcp, PreparedGroup& group, PreparedTrajectories& p) {
  const Vector3 p_TcpTip = X_TipTcp.inverse().translation();
  for (const Pose& X : group.X_CT) group.p_CTip.push_back(X * p_TcpTip);
  Eigen::AlignedBox3d box;
  for (const Pose& X : group.X_CT) box.extend(X.translation());
  p.tcp_bounds.extend(box);
  group.centre = box.center();
  for (const Pose& X : group.X_CT) group.radius = std::max(group.radius, (X.translation() - group.centre).norm());
}

// A recorded path's group: its own samples, parameterised by time (u = t, u' = 1, u'' = 0), so that its
// "s" derivatives are the file's velocities and accelerations; its only breakpoints are its ends.
GroupBreakpoints sample_recorded_group(const StudySpec& study, const Pose& X_TipTcp, PreparedGroup& group, PreparedTrajectories& p) {
  const std::size_t i = group.trajectories.front();
  const TrajectorySpec& t = study.trajectories[i];
  PreparedTrajectory& pt = p.trajectories[i];
  pt.name = t.name;
  pt.weight = t.weight;
  pt.speed = t.speed;
  pt.samples = t.recorded->samples;
  pt.length = pt.samples.back().s;
  pt.duration = pt.samples.back().t;
  for (const PathSample& smp : pt.samples) {
    add_shared_sample(group, smp.t, smp.q.toRotationMatrix(), smp.p, smp.v, smp.w, smp.a, smp.alpha);
    pt.timing.t.push_back(smp.t);
    pt.timing.ud.push_back(1.0);
    pt.timing.udd.push_back(0.0);
  }
  bound_group(X_TipTcp, group, p);
  const std::vector<double> ends{0.0, pt.duration};
  return GroupBreakpoints{{ends}, ends, {ends}};
}

void sample_group(const StudySpec& study, const std::vector<const TimedPath*>& paths, const Pose& X_TipTcp, PreparedGroup& group,
                  PreparedTrajectories& p) {
  const double dt = study.simulation.dt;
  std::vector<std::vector<PathSample>> own;
  std::size_t slowest = 0;
  for (std::size_t m = 0; m < group.trajectories.size(); ++m) {
    try {
      own.push_back(paths[group.trajectories[m]]->sample(dt));
    } catch (const InputError& e) {  // (the sample count's limit): where the trajectory is written
      Problem problem = e.problems().front();
      problem.where = study.trajectories[group.trajectories[m]].where;
      problem.what = fmt::format("trajectory '{}': {}", study.trajectories[group.trajectories[m]].name, problem.what);
      throw InputError(problem);
    }
    if (paths[group.trajectories[m]]->duration() > paths[group.trajectories[slowest]]->duration()) slowest = m;
  }
  std::vector<std::pair<double, std::pair<std::size_t, std::size_t>>> at;  // s, (member, own index)
  for (std::size_t k = 0; k < own[slowest].size(); ++k) at.push_back({own[slowest][k].s, {slowest, k}});
  for (std::size_t m = 0; m < group.trajectories.size(); ++m) {
    if (m == slowest) continue;
    const TimedPath& path = *paths[group.trajectories[m]];
    std::vector<std::pair<double, std::pair<std::size_t, std::size_t>>> extra;
    for (std::size_t k = 1; k < at.size(); ++k) {
      const double t0 = path.profile().time_at(at[k - 1].first), t1 = path.profile().time_at(at[k].first);
      if (t1 - t0 <= dt * (1.0 + 1e-9)) continue;
      for (std::size_t j = 0; j < own[m].size(); ++j)
        if (own[m][j].s > at[k - 1].first && own[m][j].s < at[k].first) extra.push_back({own[m][j].s, {m, j}});
    }
    at.insert(at.end(), extra.begin(), extra.end());
    std::sort(at.begin(), at.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  }
  const TimedPath& base = *paths[group.trajectories[slowest]];
  for (const auto& [s_k, origin] : at) {
    const GeometricPoint g = base.at_s(s_k);
    add_shared_sample(group, s_k, g.R, g.p, g.dp, g.w_s, g.ddp, g.dw_s);
  }
  for (std::size_t m = 0; m < group.trajectories.size(); ++m) {
    const std::size_t i = group.trajectories[m];
    const TrajectorySpec& t = study.trajectories[i];
    const TimedPath& path = *paths[i];
    PreparedTrajectory& pt = p.trajectories[i];
    pt.name = t.name;
    pt.weight = t.weight;
    pt.speed = t.speed;
    pt.length = path.length();
    pt.duration = path.duration();
    for (const auto& [s_k, origin] : at) pt.samples.push_back(origin.first == m ? own[m][origin.second] : path.at_arc_length(s_k));
    for (const PathSample& smp : pt.samples) {
      pt.timing.t.push_back(smp.t);
      pt.timing.ud.push_back(smp.sd);
      pt.timing.udd.push_back(smp.sdd);
    }
  }
  bound_group(X_TipTcp, group, p);
}

// the process wrench at each sample: the sum of those given for its segment (a recorded path has none:
// its wrenches act along the whole path)
void sum_wrenches(const TrajectorySpec& t, const TimedPath* path, PreparedTrajectory& pt) {
  for (const PathSample& smp : pt.samples) {
    Wrench w;
    const int segment = path ? path->geometry().pieces[path->geometry().piece_at(smp.s)].segment : -1;
    for (const ProcessWrench& pw : t.wrenches)
      if (pw.segments.empty() || std::find(pw.segments.begin(), pw.segments.end(), segment) != pw.segments.end()) {
        w.force += pw.W_Tcp.force;
        w.torque += pw.W_Tcp.torque;
      }
    pt.wrench.push_back(w);
  }
  pt.has_wrench = std::any_of(pt.wrench.begin(), pt.wrench.end(), [](const Wrench& w) { return !w.is_zero(); });
}

}  // namespace

PreparedTrajectories prepare_trajectories(const StudySpec& study, const Pose& X_TipTcp, Diagnostics& diagnostics) {
  PreparedTrajectories p;
  std::vector<std::optional<TimedPath>> built;
  std::vector<const TimedPath*> paths;  // null for a recorded path
  for (const TrajectorySpec& t : study.trajectories)
    built.push_back(t.recorded ? std::nullopt : std::optional<TimedPath>(TimedPath::build(t.path, &diagnostics)));
  for (const std::optional<TimedPath>& b : built) paths.push_back(b ? &*b : nullptr);
  group_by_geometry(study, p);
  for (PreparedGroup& group : p.groups) {
    GroupBreakpoints breaks;
    if (study.trajectories[group.trajectories.front()].recorded) {
      breaks = sample_recorded_group(study, X_TipTcp, group, p);
    } else {
      sample_group(study, paths, X_TipTcp, group, p);
      breaks = group_breakpoints(group, paths);
    }
    lay_out_dynamics_samples(group, p.trajectories, breaks, study.simulation.dynamics_every);
  }
  for (std::size_t i = 0; i < study.trajectories.size(); ++i) sum_wrenches(study.trajectories[i], paths[i], p.trajectories[i]);
  return p;
}

}  // namespace wearplace
