#include "search/evaluate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <type_traits>

#include <fmt/format.h>

namespace wearplace {

namespace {

// adds the time since construction to a stage's seconds when it goes out of scope
double seconds_now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

class StageTimer {
 public:
  explicit StageTimer(double& total) : total_(total), t0_(std::chrono::steady_clock::now()) {}
  ~StageTimer() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point t0_;
};

// Whether a branch's dynamics may take the smooth layout (PreparedGroup): its q'' at the check samples
// against the cubic in s through its q'' at the smooth samples, the largest miss times the largest
// s_dot^2 of the group there (a joint acceleration, rad/s^2 or m/s^2), within kSmoothTolerance of its
// largest joint acceleration at the smooth samples (any trajectory of the group). Interpolated terms
// are good where q'' is (a, b and g are smooth functions of q, q' and q''), and the check samples are
// where the profiles' breakpoints would have put exact samples.
constexpr double kSmoothTolerance = 0.1;

bool smooth_layout_fits(const PreparedProblem& problem, const PreparedGroup& group, const SharedBranchResult& b) {
  auto ddq_at = [&](int d) -> const JointVector& { return group.ddq_at(b, static_cast<std::size_t>(d)); };
  const std::vector<int>& G = group.smooth_samples;
  const int n = problem.model.dof();
  double scale = 0.0;  // the largest joint acceleration at the smooth samples
  for (const int d : G)
    for (const std::size_t i : group.trajectories) {
      const PathTiming& t = problem.trajectories[i].timing;
      const std::size_t k = static_cast<std::size_t>(d);
      const double ud2 = t.ud[k] * t.ud[k];
      for (int j = 0; j < n; ++j) scale = std::max(scale, std::abs(b.dq[k][j] * t.udd[k] + ddq_at(d)[j] * ud2));
    }
  for (std::size_t e = 0; e < group.check_samples.size(); ++e) {
    const int k = group.check_samples[e];
    const auto [first, end] = group.smooth_terms.stencil[static_cast<std::size_t>(group.check_interval[e])];
    const std::array<double, 4>& wk = group.smooth_terms.weights[static_cast<std::size_t>(k)];
    const JointVector& exact = ddq_at(k);
    for (int j = 0; j < n; ++j) {
      double cubic = 0.0;
      for (int i = first; i < end; ++i) cubic += wk[static_cast<std::size_t>(i - first)] * ddq_at(G[static_cast<std::size_t>(i)])[j];
      if (!(std::abs(cubic - exact[j]) * group.check_ud2[e] <= kSmoothTolerance * scale)) return false;
    }
  }
  return true;
}

}  // namespace

EvaluationScratch::EvaluationScratch(const PreparedProblem& problem) {
  for (const auto& d : problem.dynamics) dynamics.push_back(std::make_unique<DynamicsData>(*d));
  if (problem.world) clearance = problem.world->make_data();
  arm_fk.emplace(problem.model);
  lead.resize(problem.trajectories.size());
  points.resize(problem.groups.size());
  for (std::size_t g = 0; g < problem.groups.size(); ++g) points[g].resize(problem.groups[g].s.size());
}

void evaluate_branch_dynamics(const PreparedProblem& problem, const PreparedTrajectory& traj, const Candidate& candidate,
                              const SharedBranchResult& b, BranchOutcome& o, EvaluationScratch& scratch, Series* series, double bound,
                              BranchDynamicsTerms* shared) {
  StageTimer timer(scratch.seconds.dynamics);
  const std::size_t slot = problem.dynamics_slot(candidate.mounting, candidate.yaw);
  const DynamicsModel& model = candidate.base ? *candidate.base->dynamics : *problem.dynamics[slot];
  DynamicsData& data = candidate.base ? *candidate.base->data : *scratch.dynamics[slot];
  const int n = problem.model.dof();
  const bool check_torque = problem.study.simulation.torque_limits;
  const PathTiming& timing = traj.timing;
  WearIntegrator integ(problem.tau_max, problem.omega_max);
  // false (and the branch rejected) when a torque at sample d is over its limit (checked)
  auto within_limits = [&](const auto& tau, std::size_t d) {
    if (!check_torque) return true;
    int over = -1;
    for (int j = 0; j < n && over < 0; ++j)
      if (std::abs(tau[j]) > problem.tau_max[j]) over = j;
    if (over < 0) return true;
    o.status = Rejection::kTorqueLimit;
    o.failed_sample = static_cast<int>(d);
    o.failed_time = timing.t[d];
    o.samples_done = static_cast<int>(d);
    o.detail = fmt::format("joint {} torque {:.4g} N m > {:.4g}", over + 1, std::abs(tau[over]), problem.tau_max[over]);
    return false;
  };

  // a process wrench stays in the path's frame: in the rolled tool's TCP frame it turns by -roll
  const double roll = roll_angle(problem, candidate);
  const Matrix3 R_roll = roll == 0.0 ? Matrix3::Identity() : Matrix3(Eigen::AngleAxisd(-roll, Vector3::UnitZ()).toRotationMatrix());
  auto wrench_at = [&](const Wrench& w) { return roll == 0.0 ? w : Wrench{R_roll * w.force, R_roll * w.torque}; };

  if (series) {
    // exact dynamics at every sample
    VectorX tau(n);
    for (std::size_t d = 0; d < b.q.size(); ++d) {
      const JointVector qd = b.qd(d, timing), qdd = b.qdd(d, timing);
      calc_inverse_dynamics(model, data, b.q[d], qd, qdd, tau, wrench_at(traj.wrench[d]));
      if (!within_limits(tau, d)) return;
      series->t.push_back(timing.t[d]);
      series->q.push_back(b.q[d]);
      series->qd.push_back(qd);
      series->qdd.push_back(qdd);
      series->tau.push_back(tau);
      integ.add(timing.t[d], tau, qd);
    }
    o.wear = integ.finish();
    return;
  }

  const PreparedGroup& group = problem.groups[traj.group];
  // a valid branch tracked with the group's samples marked holds q'' at each of them, and only there
  if (b.ddq.size() != group.kept_ddq_count)
    throw Error(ExitCode::kUnexpected, fmt::format("branch {} holds q'' at {} samples, not at its group's {}", b.name, b.ddq.size(),
                                                   group.kept_ddq_count));
  BranchDynamicsTerms& terms = shared ? *shared : scratch.own_terms;
  if (!shared) terms.reset();
  // the layout, once per branch for every trajectory of the group; with torque limits checked (at the
  // exact samples), the breakpoint layout, whose exact samples include the speed profiles' phase
  // changes, where the torques jump and peak
  if (terms.layout < 0) {
    terms.layout = !check_torque && smooth_layout_fits(problem, group, b) ? 1 : 0;
    ++(terms.layout == 1 ? scratch.layouts.smooth : scratch.layouts.breakpoints);
  }
  const bool smooth = terms.layout == 1;
  const std::vector<int>& D = smooth ? group.smooth_samples : group.dynamics_samples;
  const std::size_t M = D.size();
  if (terms.a.size() < M) {
    terms.a.resize(M, JointVector::Zero(n));
    terms.b.resize(M, JointVector::Zero(n));
    terms.g.resize(M, JointVector::Zero(n));
  }
  if (terms.gw.size() < group.trajectories.size()) terms.gw.resize(group.trajectories.size());
  const std::vector<JointVector>& g = traj.has_wrench ? terms.gw[traj.member] : terms.g;
  std::vector<JointVector>& taus = scratch.taus;  // this trajectory's, at the dynamics samples
  if (taus.size() < M) taus.resize(M, JointVector::Zero(n));
  std::size_t done = 0;  // dynamics samples with this trajectory's torques
  VectorX w(n);
  // a motor's torque adds its drive's friction, exact at every sample (it is not quadratic in s_dot, so
  // not in the terms; the armature is): the torques below stay the links' and armature's
  const bool motor = model.options().torque == JointTorque::kMotor;
  JointVector qd_k(n), friction_k(n), motor_k(n);
  auto with_friction = [&](std::size_t k, const JointVector& tau) -> const JointVector& {
    for (int j = 0; j < n; ++j) qd_k[j] = b.dq[k][j] * timing.ud[k];
    calc_drive_friction(model, qd_k, friction_k);
    motor_k = tau + friction_k;
    return motor_k;
  };
  // the terms (shared by the group) and this trajectory's torques at dynamics samples 0..m
  auto compute_through = [&](std::size_t m) {
    for (; terms.computed <= m && terms.computed < M; ++terms.computed) {
      const std::size_t c = terms.computed, d = static_cast<std::size_t>(D[c]);
      // a = M q' only where some trajectory of the group speeds up or slows down (s_ddot != 0): at the
      // sample itself, or (smooth layout, whose terms are interpolated) in an interval that reads it
      bool accelerating = smooth && group.smooth_needs_a[c];
      for (const std::size_t i : group.trajectories) accelerating = accelerating || problem.trajectories[i].timing.udd[d] != 0.0;
      calc_path_dynamics_terms(model, data, b.q[d], b.dq[d], group.ddq_at(b, d), terms.a[c], terms.b[c], terms.g[c], accelerating);
      for (std::size_t member = 0; member < group.trajectories.size(); ++member) {
        const PreparedTrajectory& other = problem.trajectories[group.trajectories[member]];
        if (!other.has_wrench) continue;
        std::vector<JointVector>& gw = terms.gw[member];
        if (gw.size() < M) gw.resize(M, JointVector::Zero(n));
        gw[c] = terms.g[c];
        if (!other.wrench[d].is_zero()) {
          calc_wrench_term(model, data, wrench_at(other.wrench[d]), w);
          gw[c] += w;
        }
      }
    }
    for (; done <= m && done < M; ++done) {
      const std::size_t d = static_cast<std::size_t>(D[done]);
      const double sdd = timing.udd[d], sd2 = timing.ud[d] * timing.ud[d];
      JointVector& tau = taus[done];
      for (int j = 0; j < n; ++j) tau[j] = terms.a[done][j] * sdd + terms.b[done][j] * sd2 + g[done][j];
      if (!within_limits(motor ? with_friction(d, tau) : tau, d)) return false;
    }
    return true;
  };
  if (!compute_through(0)) return;
  // (omega = q' s_dot, as SharedBranchResult::qd makes it)
  auto add = [&](std::size_t k, const JointVector& tau) {
    integ.add_path(timing.t[k], motor ? with_friction(k, tau).data() : tau.data(), b.dq[k].data(), timing.ud[k]);
  };
  add(static_cast<std::size_t>(D[0]), taus[0]);
  JointVector tau_k(n);
  for (std::size_t m = 0; m + 1 < M; ++m) {
    const std::size_t d0 = static_cast<std::size_t>(D[m]), d1 = static_cast<std::size_t>(D[m + 1]);
    // (named, not bound: a structured binding cannot be captured by the lambda below in C++17)
    const std::pair<int, int> stencil = smooth ? group.smooth_terms.stencil[m] : traj.torques.stencil[m];
    const int first = stencil.first, end = stencil.second;
    if (!compute_through(static_cast<std::size_t>(end) - 1)) return;
    // the samples between: N, the joint count where it is known when compiling (6: the joint loops
    // unrolled), else 0; the stencil's nodes are the same for the whole interval
    auto between = [&](auto joints) {
      constexpr int N = decltype(joints)::value;
      const int nj = N > 0 ? N : n;
      for (std::size_t k = d0 + 1; k < d1; ++k) {
        if (smooth) {
          // the terms' cubic in s, then this trajectory's torques from its own s_dot and s_ddot
          // (a only where this trajectory accelerates: elsewhere its terms may not have been made)
          const std::array<double, 4>& wk = group.smooth_terms.weights[k];
          const double sdd = timing.udd[k], sd2 = timing.ud[k] * timing.ud[k];
          // (node by node over the joints, each joint's sums in the stencil's order; b and g in one pass)
          double a[kMaxJointVector] = {}, bb[kMaxJointVector] = {}, gg[kMaxJointVector] = {};
          for (int i = first; i < end; ++i) {
            const double wi = wk[static_cast<std::size_t>(i - first)];
            const double* b_i = terms.b[static_cast<std::size_t>(i)].data();
            const double* g_i = g[static_cast<std::size_t>(i)].data();
            for (int j = 0; j < nj; ++j) {
              bb[j] += wi * b_i[j];
              gg[j] += wi * g_i[j];
            }
          }
          if (sdd != 0.0)
            for (int i = first; i < end; ++i) {
              const double wi = wk[static_cast<std::size_t>(i - first)];
              const double* a_i = terms.a[static_cast<std::size_t>(i)].data();
              for (int j = 0; j < nj; ++j) a[j] += wi * a_i[j];
            }
          for (int j = 0; j < nj; ++j) tau_k[j] = a[j] * sdd + bb[j] * sd2 + gg[j];
        } else {
          // the torques' cubic in time (PreparedTrajectory::torques)
          const std::array<double, 4>& wk = traj.torques.weights[k];
          double sum[kMaxJointVector] = {};
          for (int i = first; i < end; ++i) {
            const double wi = wk[static_cast<std::size_t>(i - first)];
            const double* tau_i = taus[static_cast<std::size_t>(i)].data();
            for (int j = 0; j < nj; ++j) sum[j] += wi * tau_i[j];
          }
          for (int j = 0; j < nj; ++j) tau_k[j] = sum[j];
        }
        add(k, tau_k);
      }
    };
    if (n == 6) {
      between(std::integral_constant<int, 6>{});
    } else {
      between(std::integral_constant<int, 0>{});
    }
    add(d1, taus[m + 1]);
    // the margin keeps rounding (partial_ff and the final ff are computed differently) from stopping
    // the branch that ends lowest
    if (integ.partial_ff() > bound * (1.0 + 1e-9)) {
      o.outranked = true;
      return;
    }
  }
  o.wear = integ.finish();
}

namespace {

// The outcome of one trajectory from the shared tracking: its branches' results, their dynamics, and
// the policy branch.
void finish_outcome(const PreparedProblem& problem, const Candidate& candidate, std::size_t trajectory, std::size_t member,
                    EvaluationScratch& scratch, Series* series, const std::string& branch_name, Outcome& out) {
  const PreparedTrajectory& traj = problem.trajectories[trajectory];
  const SearchSpec& search = problem.study.search;
  scratch.kept.clear();
  for (const SharedBranchResult& b : scratch.tracked) {
    if (search.branches == SearchSpec::Branches::kList &&
        std::find(search.branch_list.begin(), search.branch_list.end(), b.name) == search.branch_list.end())
      continue;
    const TrackedTrajectory& on = b.on[member];
    BranchOutcome o;
    o.name = b.name;
    o.status = on.status;
    o.failed_sample = on.failed_sample;
    o.failed_time = on.failed_time;
    o.samples_done = on.samples_done;
    o.detail = on.detail;
    o.min_singularity = on.min_singularity_measure;
    o.min_clearance = INFINITY;
    // a valid trajectory followed the branch over every sample: the branch's clearance is its own
    if (o.status == Rejection::kValid && problem.world)
      o.min_clearance = scratch.tracks[static_cast<std::size_t>(&b - scratch.tracked.data())].result.min_clearance;
    out.branches.push_back(std::move(o));
    scratch.kept.push_back(&b);
  }

  // dynamics of the valid branches: this thread's last policy branch first, so that its ff bounds the
  // others' (policy best: a branch stops as soon as its ff so far exceeds the lowest complete one, since
  // ff only grows along the path); the order changes only the work, never the result
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < out.branches.size(); ++i)
    if (out.branches[i].status == Rejection::kValid) order.push_back(i);
  std::string& lead = scratch.lead[trajectory];
  std::stable_partition(order.begin(), order.end(), [&](std::size_t i) { return out.branches[i].name == lead; });
  const bool may_stop_early = !series && search.branches != SearchSpec::Branches::kAll && !problem.study.simulation.torque_limits;
  double bound = INFINITY;
  for (const std::size_t i : order) {
    BranchOutcome& o = out.branches[i];
    if (!branch_name.empty() && o.name != branch_name) {
      o.outranked = true;  // another branch was asked for
      continue;
    }
    const std::size_t tracked = static_cast<std::size_t>(scratch.kept[i] - scratch.tracked.data());
    evaluate_branch_dynamics(problem, traj, candidate, *scratch.kept[i], o, scratch, series, may_stop_early ? bound : INFINITY,
                             &scratch.terms[tracked]);
    if (o.status == Rejection::kValid && !o.outranked) bound = std::min(bound, o.wear.ff);
  }
  scratch.kept.clear();

  // the policy branch: the lowest ff among the valid ones; else the one that got furthest
  for (std::size_t i = 0; i < out.branches.size(); ++i) {
    const BranchOutcome& o = out.branches[i];
    if (o.status != Rejection::kValid || o.outranked) continue;
    if (!branch_name.empty() && o.name != branch_name) continue;
    if (out.branch < 0 || o.wear.ff < out.branches[static_cast<std::size_t>(out.branch)].wear.ff) out.branch = static_cast<int>(i);
  }
  if (out.branch >= 0) {
    out.status = Rejection::kValid;
    lead = out.branches[static_cast<std::size_t>(out.branch)].name;
    return;
  }
  for (std::size_t i = 0; i < out.branches.size(); ++i) {
    const BranchOutcome& o = out.branches[i];
    if (!branch_name.empty() && o.name != branch_name) continue;
    const BranchOutcome* best = out.chosen();
    if (!best || o.samples_done > best->samples_done || (o.samples_done == best->samples_done && o.status < best->status))
      out.branch = static_cast<int>(i);
  }
  if (const BranchOutcome* b = out.chosen()) {
    out.status = b->status;
    out.failed_sample = b->failed_sample;
    out.failed_time = b->failed_time;
  } else {
    out.status = Rejection::kUnreachable;  // no IK solution at the first sample
    out.failed_sample = 0;
  }
}

// A held arm variant's branch as the whole arm's: the held joint at its value, still (q' = q'' = 0); its
// name with the variant's prefix.
void expand_branch(const ArmVariant& arm, const SharedBranchResult& b, SharedBranchResult& out) {
  out.name = arm.prefix + b.name;
  out.newton_steps = b.newton_steps;
  out.on = b.on;
  auto expand_all = [&](const std::vector<JointVector>& from, double fill, std::vector<JointVector>& to) {
    to.resize(from.size());
    for (std::size_t k = 0; k < from.size(); ++k) arm.expand(from[k], fill, to[k]);
  };
  expand_all(b.q, arm.value, out.q);
  expand_all(b.dq, 0.0, out.dq);
  expand_all(b.ddq, 0.0, out.ddq);
}

// Evaluates the trajectories `members` (places in the group) of group `g` together at the roll of
// `candidate` (roll_angle); out[i] for members[i].
void evaluate_at_roll(const PreparedProblem& problem, const Candidate& candidate, std::size_t g,
                      const std::vector<std::size_t>& members, EvaluationScratch& scratch, Series* series,
                      const std::string& branch_name, std::vector<Outcome>& out) {
  const PreparedGroup& group = problem.groups[g];
  const double roll = roll_angle(problem, candidate);
  const Pose X_TipTcp = rolled_tcp(problem, roll);
  // the reach screen's point: the tip's origin, the same for every roll when it lies on the TCP's z axis
  const bool own_tip_points = roll != 0.0 && !problem.rolls.tip_on_axis;
  const Vector3 p_TcpTip = own_tip_points ? Vector3(X_TipTcp.inverse().translation()) : Vector3::Zero();
  auto p_CTip = [&](std::size_t k) { return own_tip_points ? Vector3(group.X_CT[k] * p_TcpTip) : group.p_CTip[k]; };
  const Pose X_CB = candidate_pose(problem, candidate);
  const Pose X_BC = X_CB.inverse();
  const Matrix3 R_BC = X_BC.linear();
  out.assign(members.size(), Outcome{});
  auto screened = [&](std::size_t k) {
    for (std::size_t i = 0; i < members.size(); ++i) {
      out[i].status = Rejection::kUnreachable;
      out[i].screened = true;
      out[i].failed_sample = static_cast<int>(k);
      out[i].failed_time = problem.trajectories[group.trajectories[members[i]]].timing.t[k];
    }
  };

  // reach screen: the bounding sphere of the path decides most candidates at once
  std::optional<StageTimer> timer(std::in_place, scratch.seconds.screen);
  const Vector3 p_O1 = problem.screen.p_BaseO1;
  const double tcp_offset = X_TipTcp.translation().norm();
  const double centre_distance = (X_BC * group.centre - p_O1).norm();
  if (centre_distance - group.radius - tcp_offset > problem.screen.reach) {
    screened(0);
    return;
  }
  const bool surely_inside = centre_distance + group.radius + tcp_offset <= problem.screen.reach;
  const std::size_t N = group.s.size();
  if (!surely_inside)
    for (std::size_t k = 0; k < N; ++k)
      if (!problem.screen.passes(Vector3(X_BC * p_CTip(k)))) {
        screened(k);
        return;
      }
  std::vector<PathPoint>& points = scratch.points[g];
  auto make_point = [&](std::size_t k) {
    PathPoint& pt = points[k];
    pt.u = group.s[k];
    pt.X_BaseTcp = X_BC * group.X_CT[k];
    pt.V_u << R_BC * group.V_s[k].head<3>(), R_BC * group.V_s[k].tail<3>();
    pt.A_u << R_BC * group.A_s[k].head<3>(), R_BC * group.A_s[k].tail<3>();
  };
  make_point(0);
  timer.emplace(scratch.seconds.kinematics);
  // most candidates that pass the screen have no solution at the first sample: the rest of the path is
  // not needed for them (the tracker would find no branch to follow)
  const auto starts = [&](const ArmVariant& arm) {
    return has_first_solution(arm.model, arm.ur, X_TipTcp, points[0].X_BaseTcp, scratch.tracker, arm.wrist_form());
  };
  if (std::none_of(problem.arms.begin(), problem.arms.end(), starts)) {
    for (std::size_t i = 0; i < members.size(); ++i) {
      out[i].status = Rejection::kUnreachable;  // no IK solution at the first sample
      out[i].failed_sample = 0;
    }
    return;
  }
  // the other points as the tracker reaches them, 64 at a time: most candidates' branches all stop
  // early (a collision, a speed limit), and their later points would be made for nothing
  struct Points final : PointSource {
    const decltype(make_point)& make;
    std::size_t count;
    Points(const decltype(make_point)& m, std::size_t n) : make(m), count(n) {}
    std::size_t prepare(std::size_t k) override {
      const std::size_t end = std::min(count, k + 64);
      for (std::size_t i = k; i < end; ++i) make(i);
      return end;
    }
  } source(make_point, N);

  // kinematics with the clearance of every sample a branch passes: a branch that collides stops there
  // (its later samples are never computed), and its first failure is the earliest of all the checks.
  // Branch i of arm variant v is tracked branch `offset + i`; a held joint is put back before the
  // whole arm's clearance.
  struct Clearance final : SampleCheck {
    const PreparedProblem& problem;
    const Pose& X_CB;
    EvaluationScratch& scratch;
    const ArmVariant* arm = nullptr;
    std::size_t offset = 0;
    Clearance(const PreparedProblem& p, const Pose& X, EvaluationScratch& s) : problem(p), X_CB(X), scratch(s) {}
    void begin(std::size_t branches) override {
      if (scratch.tracks.size() < offset + branches) scratch.tracks.resize(offset + branches);
      for (std::size_t i = 0; i < branches; ++i) problem.world->reset(scratch.tracks[offset + i]);
    }
    bool accept(std::size_t i, std::size_t, const JointVector& q, const KinematicsData& fk, Rejection& reason, std::string& detail) override {
      // its CPU time from every 64th call, times 64 (clock reads at every call cost much of the check)
      const bool timed = (scratch.clearance_calls++ & 63u) == 0;
      const double t0 = timed ? seconds_now() : 0.0;
      const JointVector* q_arm = &q;
      const KinematicsData* fk_arm = &fk;
      if (arm->held >= 0) {
        arm->expand(q, arm->value, scratch.arm_q);
        calc_forward_kinematics(problem.model, scratch.arm_q, *scratch.arm_fk);
        q_arm = &scratch.arm_q;
        fk_arm = &*scratch.arm_fk;
      }
      ClearanceTrack& track = scratch.tracks[offset + i];
      const bool clear = problem.world->step(track, *q_arm, *fk_arm, X_CB, *scratch.clearance);
      if (timed) scratch.seconds.clearance += 64.0 * (seconds_now() - t0);
      if (!clear) {
        reason = Rejection::kCollision;
        detail = track.result.what;
      }
      return clear;
    }
  };
  std::optional<Clearance> clearance;
  if (problem.world) clearance.emplace(problem, X_CB, scratch);
  const double clearance_before = scratch.seconds.clearance;
  timer.emplace(scratch.seconds.kinematics);
  std::vector<const PathTiming*> timings;
  for (const std::size_t m : members) timings.push_back(&problem.trajectories[group.trajectories[m]].timing);
  // every branch of every arm variant, tracked one variant after the other, into scratch.tracked
  std::size_t tracked = 0;
  for (const ArmVariant& arm : problem.arms) {
    if (clearance) {
      clearance->arm = &arm;
      clearance->offset = tracked;
    }
    // q'' is used only at the dynamics samples, but everywhere for a series (its dynamics at every sample)
    TrackRequest request{arm.model, arm.ur, X_TipTcp, points, timings, problem.checks};
    request.extra = clearance ? &*clearance : nullptr;
    request.source = &source;
    request.solved_ddq = series ? nullptr : &group.at_dynamics_sample;
    request.wrist = arm.wrist_form();
    request.held_joint = arm.held;
    if (arm.held < 0) {
      track_branches_shared(request, scratch.tracker, scratch.tracked);
      tracked = scratch.tracked.size();
      continue;
    }
    track_branches_shared(request, scratch.tracker, scratch.arm_tracked);
    if (scratch.tracked.size() < tracked + scratch.arm_tracked.size()) scratch.tracked.resize(tracked + scratch.arm_tracked.size());
    for (const SharedBranchResult& b : scratch.arm_tracked) expand_branch(arm, b, scratch.tracked[tracked++]);
  }
  scratch.tracked.resize(tracked);
  timer.reset();
  scratch.seconds.kinematics -= scratch.seconds.clearance - clearance_before;  // the clearance inside it, counted apart
  // the dynamics terms of each branch, shared by the trajectories of the group
  if (scratch.terms.size() < scratch.tracked.size()) scratch.terms.resize(scratch.tracked.size());
  for (BranchDynamicsTerms& terms : scratch.terms) terms.reset();
  for (std::size_t i = 0; i < members.size(); ++i)
    finish_outcome(problem, candidate, group.trajectories[members[i]], i, scratch, series, branch_name, out[i]);
  for (Outcome& o : out) o.roll = roll;
}

// a's outcome beats b's: valid against invalid, a lower ff, or further along the path (ties: b, the earlier roll)
bool better_roll(const Outcome& a, const Outcome& b) {
  const bool va = a.status == Rejection::kValid, vb = b.status == Rejection::kValid;
  if (va != vb) return va;
  if (va) return a.chosen()->wear.ff < b.chosen()->wear.ff;
  return a.failed_sample > b.failed_sample;
}

// The members at the candidate's roll, or with a free roll and none given, at every sampled roll, each
// member keeping its best (a trajectory picks its own roll as it picks its branch).
void evaluate_members(const PreparedProblem& problem, const Candidate& candidate, std::size_t g,
                      const std::vector<std::size_t>& members, EvaluationScratch& scratch, Series* series,
                      const std::string& branch_name, std::vector<Outcome>& out) {
  if (!problem.rolls.free || std::isfinite(candidate.roll)) {
    evaluate_at_roll(problem, candidate, g, members, scratch, series, branch_name, out);
    return;
  }
  Candidate at = candidate;
  std::vector<Outcome> rolled;
  for (std::size_t k = 0; k < problem.rolls.angles.size(); ++k) {
    at.roll = problem.rolls.angles[k];
    evaluate_at_roll(problem, at, g, members, scratch, series, branch_name, k == 0 ? out : rolled);
    if (k == 0) {
      // screened out at one roll, screened out at all when the screen's point does not turn
      if (problem.rolls.tip_on_axis && std::all_of(out.begin(), out.end(), [](const Outcome& o) { return o.screened; })) return;
      continue;
    }
    for (std::size_t i = 0; i < out.size(); ++i)
      if (better_roll(rolled[i], out[i])) out[i] = std::move(rolled[i]);
  }
}

}  // namespace

Outcome evaluate_candidate(const PreparedProblem& problem, const Candidate& candidate, std::size_t trajectory,
                           EvaluationScratch& scratch, Series* series, const std::string& branch_name) {
  const bool roll_open = problem.rolls.free && !std::isfinite(candidate.roll);
  if (series && (branch_name.empty() || roll_open)) {
    // the series of the policy branch (at its best roll): find it first, then follow only that branch
    // at that roll with the series
    const Outcome first = evaluate_candidate(problem, candidate, trajectory, scratch, nullptr, branch_name);
    if (first.status != Rejection::kValid) return first;
    Candidate at = candidate;
    at.roll = first.roll;
    return evaluate_candidate(problem, at, trajectory, scratch, series, first.chosen()->name);
  }
  // the trajectory alone in its group: the same result as with the others (each timing's result is
  // what following it alone gives)
  const PreparedTrajectory& traj = problem.trajectories[trajectory];
  std::vector<Outcome> out;
  evaluate_members(problem, candidate, traj.group, {traj.member}, scratch, series, branch_name, out);
  return std::move(out[0]);
}

void evaluate_group(const PreparedProblem& problem, const Candidate& candidate, std::size_t group, EvaluationScratch& scratch,
                    std::vector<Outcome>& out) {
  std::vector<std::size_t> members(problem.groups[group].trajectories.size());
  for (std::size_t m = 0; m < members.size(); ++m) members[m] = m;
  evaluate_members(problem, candidate, group, members, scratch, nullptr, {}, out);
}

}  // namespace wearplace
