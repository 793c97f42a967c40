#include "kinematics/path_kinematics.hpp"

#include <cmath>
#include <cstdint>
#include <type_traits>

#include <Eigen/LU>

#include <fmt/format.h>

#include "kinematics/arm_lanes.hpp"

namespace wearplace {

namespace {

const double kWristSingular = std::asin(1e-3);  // rad

// IK solutions at one sample: the closed form, or numeric (all seeds at the first sample, one seed after)
template <class V>
std::vector<IkSolution> solutions_at(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X, const V* seed) {
  if (ur) return solve_ur_ik(model, *ur, X, seed ? (*seed)[5] : 0.0, seed ? (*seed)[0] : 0.0);
  if (!seed) return solve_numeric_ik_all(model, X);
  std::vector<IkSolution> out;
  if (const std::optional<VectorX> q = solve_numeric_ik(model, X, VectorX(*seed))) out.push_back(make_ik_solution("", *q));
  return out;
}

// The tracker's Newton step from its prediction (see track_branches_shared): accepted where it moves no
// joint more than kNewtonStep (rad or m), and tried only where the last sample's singularity bound was
// at least kNewtonMeasure (well clear of any place where two IK roots meet).
constexpr double kNewtonStep = 1e-7;
constexpr double kNewtonMeasure = 1e-3;
// below this bound 1 / |S^-1|_F the singularity measure is solved for (the error of S^-1 grows as the
// measure falls, and the bounds come from S^-1)
constexpr double kBoundsFrom = 1e-3;
// a second Newton step where the first moved no joint more than kSecondStep, with the last sample's
// singularity bound at least kSecondMeasure
constexpr double kSecondStep = 1e-4;
constexpr double kSecondMeasure = 1e-2;

// cos and sin of q_new from those of q_old, by the sum formulas where the joint moved little (the
// Taylor series of cos and sin of the difference d in Horner form: below 0.02 rad the first term left
// out, d^9 / 9! or d^8 / 8!, is under 1e-18), else directly
template <class V>
void advance_angles(const V& q_old, const V& c_old, const V& s_old, const V& q_new, V& c_new, V& s_new) {
  constexpr double s3 = -1.0 / 6, s5 = 1.0 / 120, s7 = -1.0 / 5040;
  constexpr double c2 = -0.5, c4 = 1.0 / 24, c6 = -1.0 / 720;
  using A = Eigen::Array<double, V::RowsAtCompileTime, 1, 0, V::MaxRowsAtCompileTime, 1>;
  const A step = q_new.array() - q_old.array();
  if (step.abs().maxCoeff() < 0.02) {
    // every joint (the usual case): the same series as below, joint by joint in vector form
    const A step2 = step * step;
    const A sd = step * (1.0 + step2 * (s3 + step2 * (s5 + step2 * s7)));
    const A cd = 1.0 + step2 * (c2 + step2 * (c4 + step2 * c6));
    c_new = (c_old.array() * cd - s_old.array() * sd).matrix();
    s_new = (s_old.array() * cd + c_old.array() * sd).matrix();
    return;
  }
  for (Eigen::Index j = 0; j < q_new.size(); ++j) {
    const double d = q_new[j] - q_old[j], d2 = d * d;
    if (std::abs(d) < 0.02) {
      const double sd = d * (1.0 + d2 * (s3 + d2 * (s5 + d2 * s7)));
      const double cd = 1.0 + d2 * (c2 + d2 * (c4 + d2 * c6));
      c_new[j] = c_old[j] * cd - s_old[j] * sd;
      s_new[j] = s_old[j] * cd + c_old[j] * sd;
    } else {
      c_new[j] = std::cos(q_new[j]);
      s_new[j] = std::sin(q_new[j]);
    }
  }
}

// the rotation vector of a rotation within about 1e-4 rad of the identity (the neglected terms are of
// third order in the angle)
Vector3 small_rotation_vector(const Matrix3& R) { return 0.5 * Vector3(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1)); }

// the 2 pi offsets (revolute joints with limits) that put the range swept by q[0..count) inside the
// limits, into `shift`; the first failing sample when there is none
std::optional<int> fit_position_limits(const RobotModel& model, const std::vector<JointVector>& qs, std::size_t count,
                                       JointVector& shift, std::string& detail) {
  const int n = model.dof();
  shift = JointVector::Zero(n);
  std::optional<int> first_bad;
  for (int j = 0; j < n; ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    if (joint.type == JointType::kContinuous || !std::isfinite(joint.q_min) || !std::isfinite(joint.q_max)) continue;
    double lo = 1e300, hi = -1e300;
    for (std::size_t k = 0; k < count; ++k) {
      lo = std::min(lo, qs[k][j]);
      hi = std::max(hi, qs[k][j]);
    }
    bool fits = lo >= joint.q_min && hi <= joint.q_max;
    if (!fits && joint.type == JointType::kRevolute) {
      // integer m with lo + 2 pi m >= q_min and hi + 2 pi m <= q_max; the smallest |m| first
      const double m_lo = std::ceil((joint.q_min - lo) / (2 * M_PI) - 1e-12);
      const double m_hi = std::floor((joint.q_max - hi) / (2 * M_PI) + 1e-12);
      if (m_lo <= m_hi) {
        const double m = m_lo > 0 ? m_lo : (m_hi < 0 ? m_hi : 0.0);
        shift[j] = 2 * M_PI * m;
        fits = true;
      }
    }
    if (fits) continue;
    for (std::size_t k = 0; k < count; ++k) {
      const double v = qs[k][j];
      if (v < joint.q_min || v > joint.q_max) {
        if (!first_bad || static_cast<int>(k) < *first_bad) {
          first_bad = static_cast<int>(k);
          detail = fmt::format("joint {} ({}) sweeps [{:.4g}, {:.4g}] rad, more than its limits [{:.4g}, {:.4g}] allow",
                               j + 1, joint.name, lo, hi, joint.q_min, joint.q_max);
        }
        break;
      }
    }
  }
  return first_bad;
}

}  // namespace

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

bool has_first_solution(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X_TipTcp,
                        const Pose& X_BaseTcp) {
  if (!ur) return true;
  thread_local std::vector<IkSolution> found;
  solve_ur_ik(model, *ur, Pose(X_BaseTcp * X_TipTcp.inverse()), found);  // as solutions_at for the first sample
  return !found.empty();
}

std::vector<BranchResult> track_branches(const RobotModel& model, const std::optional<UrGeometry>& ur,
                                         const Pose& X_TipTcp, const std::vector<TcpSample>& samples,
                                         const KinematicChecks& checks) {
  std::vector<BranchResult> out;
  track_branches(model, ur, X_TipTcp, samples, checks, out);
  return out;
}

void track_branches(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X_TipTcp,
                    const std::vector<TcpSample>& samples, const KinematicChecks& checks, std::vector<BranchResult>& out,
                    SampleCheck* extra) {
  // the time itself as the parameter: u = t, u_dot = 1, u_ddot = 0 (buffers kept by the thread)
  thread_local std::vector<PathPoint> points;
  thread_local PathTiming timing;
  points.resize(samples.size());
  timing.t.resize(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    points[k].u = samples[k].t;
    points[k].X_BaseTcp = samples[k].X_BaseTcp;
    points[k].V_u = samples[k].V;
    points[k].A_u = samples[k].A;
    timing.t[k] = samples[k].t;
  }
  timing.ud.assign(samples.size(), 1.0);
  timing.udd.assign(samples.size(), 0.0);
  // the shared results' buffers stay with the thread and trade places with `out`'s (swap, no copy): a
  // caller that reuses `out` allocates nothing once both have grown
  thread_local std::vector<SharedBranchResult> shared;
  track_branches_shared(model, ur, X_TipTcp, points, {&timing}, checks, shared, extra);
  out.resize(shared.size());
  for (std::size_t i = 0; i < shared.size(); ++i) {
    SharedBranchResult& s = shared[i];
    BranchResult& b = out[i];
    const TrackedTrajectory& on = s.on[0];
    b.name = s.name;
    b.newton_steps = s.newton_steps;
    static_cast<TrackedTrajectory&>(b) = on;
    // the fully tracked samples before the failure
    const std::size_t keep = std::min(s.dq.size(), static_cast<std::size_t>(on.samples_done));
    b.q.swap(s.q);
    b.qd.swap(s.dq);
    b.qdd.swap(s.ddq);
    b.q.resize(keep);
    b.qd.resize(keep);
    b.qdd.resize(keep);
  }
}

namespace {

// The tracker for N joints (Eigen::Dynamic: any number): fixed-size vectors where the arm has 6, which
// Eigen unrolls and keeps in registers
template <int N>
void track_shared(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X_TipTcp,
                  const std::vector<PathPoint>& points, const std::vector<const PathTiming*>& timings,
                  const KinematicChecks& checks, std::vector<SharedBranchResult>& out, SampleCheck* extra,
                  PointSource* source, const std::vector<char>* solved_ddq) {
  using Vec = std::conditional_t<N == Eigen::Dynamic, JointVector, Eigen::Matrix<double, N, 1>>;
  const int n = model.dof();
  const std::size_t T = timings.size();
  const double reach = arm_reach(model);
  const double inv_reach = 1.0 / reach;  // products, not quotients, at every sample
  const Pose X_TcpTip = X_TipTcp.inverse();
  const Vector3 p_TipTcp = X_TipTcp.translation();
  // without a tool the TCP is the tip: no product (with the identity it would give the same numbers)
  const bool tcp_is_tip = X_TipTcp.matrix() == Eigen::Matrix4d::Identity();
  auto tip_pose = [&](std::size_t k) { return tcp_is_tip ? points[k].X_BaseTcp : Pose(points[k].X_BaseTcp * X_TcpTip); };
  if (points.empty()) {
    out.clear();
    return;
  }

  // one tracker per branch of the first sample; samples outer, so that the closed form of a sample
  // serves every branch. The results reuse `out`'s elements and their buffers (no allocation per call
  // once they have grown).
  struct Tracker {
    SharedBranchResult* b = nullptr;
    unsigned branch_bit = 0;  // its closed-form branch as a bit of ur_branch_index (all 8 for another name)
    Vec q_prev, dq_prev, ddq_prev;
    Vec q_angles, cos_prev, sin_prev;  // cos_prev and sin_prev are those of q_angles: q_prev, or
                                       // after a Newton step the prediction it started from
    Vec dddq_prev;                     // the third derivative, from the last two second ones (has_dddq)
    bool has_dddq = false;
    bool ddq_solved = true;            // ddq_prev from the bias acceleration (not extrapolated)
    bool newton_prev = false;          // the last sample solved by one Newton step (a good prediction)
    double lower_prev = 0.0;         // the singularity bound 1 / |S^-1|_F at q_prev
    std::vector<char> following;  // per timing
    std::vector<std::size_t> limits_count;  // per timing: samples its position limits cover
    bool live = true;              // some timing still follows it
    SingularityMinimum minimum;      // the least singularity measure so far
    Vector6 power;                   // the power step's vector of the singularity bounds (power_ready)
    bool power_ready = false;
    // this sample's prediction, and its Newton start where newton_try (cosines and sines with it)
    Vec q_pred, q_newton, cos_pred, sin_pred;
    bool wrist_singular = false;
    bool newton_try = false;
    bool one_step = false;  // the first Newton step was within kNewtonStep
  };
  const std::vector<IkSolution> starts = solutions_at<Vec>(model, ur, tip_pose(0), nullptr);
  // results beyond this call's branches wait with the thread, buffers and all, for a call with more:
  // resizing would free the buffers and the next call would fault in fresh pages for them
  thread_local std::vector<SharedBranchResult> spare;
  while (out.size() > starts.size()) {
    spare.push_back(std::move(out.back()));
    out.pop_back();
  }
  while (out.size() < starts.size()) {
    if (spare.empty()) {
      out.emplace_back();
    } else {
      out.push_back(std::move(spare.back()));
      spare.pop_back();
    }
  }
  std::vector<Tracker> trackers(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    Tracker& t = trackers[i];
    SharedBranchResult& b = out[i];
    t.b = &b;
    b.name = starts[i].branch;
    const int index = ur_branch_index(b.name);
    t.branch_bit = index < 0 ? kAllUrBranches : 1u << index;
    b.newton_steps = 0;
    b.on.assign(T, TrackedTrajectory{});
    b.q.clear();
    b.dq.clear();
    b.ddq.clear();
    b.q.reserve(points.size());
    b.dq.reserve(points.size());
    b.ddq.reserve(points.size());
    t.following.assign(T, 1);
    t.limits_count.assign(T, 0);
    t.q_prev = starts[i].q;
    t.dq_prev = Vec::Zero(n);
    t.ddq_prev = Vec::Zero(n);
    t.q_angles = starts[i].q;
    t.cos_prev = starts[i].cos_q;
    t.sin_prev = starts[i].sin_q;
    t.dddq_prev = Vec::Zero(n);
    t.minimum.reset(reach);
    t.power_ready = false;
  }
  if (extra) extra->begin(trackers.size());
  const KinematicsData layout(model);
  // each branch's evaluation (its own forward kinematics, Jacobian, S^-1, Newton step and rates): where
  // the arm's joints allow (arm_lanes.hpp), the branches' Newton starts are evaluated together in SIMD
  // lanes, each with the numbers it would have alone
  constexpr bool six = N == 6;
  const bool lanes = six && ArmLanes::supports(layout);
  std::optional<ArmLanes> arms;
  if (lanes) arms.emplace(layout);
  // fixed-size where the arm has 6 joints (the Jacobian and the bias acceleration unrolled)
  using Jac = std::conditional_t<six, Matrix6, Jacobian>;
  struct Evaluation {
    KinematicsData* data = nullptr;
    Jac J;
    Matrix6 S_inv;
    bool invertible = false;
    Vector6 newton;  // from the last evaluation at a Newton start (newton_size: its largest entry)
    double newton_size = INFINITY;
    double inv_sq_norm = INFINITY;  // |S^-1|_F^2
    Vector6 rates;                  // S^-1 D V = J^-1 V
  };
  using Eval = std::conditional_t<six, ArmEvaluation, Evaluation>;
  // (kept by the thread: copied into, no allocation once they have grown)
  thread_local std::vector<KinematicsData> datas;
  thread_local std::vector<Eval> evals;
  if (datas.size() < trackers.size()) datas.resize(trackers.size(), layout);
  if (evals.size() < trackers.size()) evals.resize(trackers.size());
  for (std::size_t i = 0; i < trackers.size(); ++i) {
    datas[i] = layout;
    evals[i].data = &datas[i];
    if constexpr (!six) evals[i].J.resize(6, n);
  }
  Vec q = Vec::Zero(n), dq = q, ddq = q, candidate = q, qd = q, cos_q = q, sin_q = q, step = q, expected = q, q_second = q,
      cos_second = q, sin_second = q;
  for (Tracker& t : trackers) {
    t.q_pred = q;
    t.q_newton = q;
    t.cos_pred = q;
    t.sin_pred = q;
  }
  Vec omega_limit = Vec::Zero(n);  // the speed limits, +infinity where a joint has none
  for (int j = 0; j < n; ++j) {
    const double limit = model.joints[static_cast<std::size_t>(j)].omega_max;
    omega_limit[j] = limit > 0 ? limit : INFINITY;
  }
  Matrix6 S;
  ArmTarget target;  // this sample's, for the lanes
  target.p_TipTcp = p_TipTcp;
  target.inv_reach = inv_reach;
  auto scale_rows = [&](Vector6 x) {
    x.head<3>() *= inv_reach;
    return x;
  };
  // forward kinematics, the Jacobian and the inverse of the scaled Jacobian S = D J (linear rows / reach)
  // at x, whose cosines and sines are c and s, with the rates of this sample (`target`); `newton`: the
  // Newton step towards its pose as well (the lanes make it in any case)
  auto evaluate_at = [&](Eval& ev, const Vec& x, const Vec& c, const Vec& s, bool newton) {
    if constexpr (six) {
      if (lanes) {
        const Vec* cp = &c;
        const Vec* sp = &s;
        Eval* ep = &ev;
        arms->evaluate(&cp, &sp, &ep, 1);
        return;
      }
    }
    KinematicsData& data = *ev.data;
    if constexpr (six) {
      calc_forward_kinematics(x, c, s, data);
      calc_tip_jacobian(data, p_TipTcp, ev.J);
    } else {
      calc_forward_kinematics(model, x, c, s, data);
      calc_tip_jacobian(model, data, p_TipTcp, ev.J);
    }
    S.topRows<3>() = ev.J.template topRows<3>() * inv_reach;
    S.bottomRows<3>() = ev.J.template bottomRows<3>();
    ev.invertible = invert6(S, ev.S_inv);
    if (!ev.invertible) {
      ev.newton.setZero();
      ev.newton_size = INFINITY;
      ev.inv_sq_norm = INFINITY;
      ev.rates.setZero();
      return;
    }
    ev.inv_sq_norm = ev.S_inv.squaredNorm();
    ev.rates = ev.S_inv * target.V_scaled;
    if (newton) {
      Vector6 e;
      e.head<3>() = (target.p_tcp - data.X_RTip * p_TipTcp) * inv_reach;
      e.tail<3>() = small_rotation_vector(target.R_tip * data.X_RTip.linear().transpose());
      ev.newton = ev.S_inv * e;
      ev.newton_size = ev.newton.cwiseAbs().maxCoeff();
    }
  };
  // the Newton starts of a sample, evaluated together (batch_c, batch_s, batch_out as ArmLanes takes
  // them; batch_trackers for the one-by-one evaluation of arms the lanes do not take)
  thread_local std::vector<const Vec*> batch_c, batch_s;
  thread_local std::vector<Eval*> batch_out;
  thread_local std::vector<Tracker*> batch_trackers;
  auto batch_clear = [&] {
    batch_c.clear();
    batch_s.clear();
    batch_out.clear();
    batch_trackers.clear();
  };
  auto batch_add = [&](Tracker& tr, Eval& ev) {
    batch_c.push_back(&tr.cos_pred);
    batch_s.push_back(&tr.sin_pred);
    batch_out.push_back(&ev);
    batch_trackers.push_back(&tr);
  };
  auto batch_evaluate = [&](bool accelerations) {
    if constexpr (six) {
      if (lanes) {
        if (!batch_out.empty())
          arms->evaluate(batch_c.data(), batch_s.data(), batch_out.data(), static_cast<int>(batch_out.size()), accelerations);
        return;
      }
    }
    for (std::size_t i = 0; i < batch_out.size(); ++i)
      evaluate_at(*batch_out[i], batch_trackers[i]->q_newton, *batch_c[i], *batch_s[i], true);
  };
  std::vector<IkSolution> common, common_all, mine;  // reused from sample to sample
  std::size_t ready = source ? 1 : points.size();  // points made so far
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k >= ready) ready = source->prepare(k);
    const Pose X_tip = tip_pose(k);
    // the step in u from the last sample, and its inverse (for the third derivative by difference)
    const double du_last = k > 0 ? points[k].u - points[k - 1].u : 0.0;
    const double inv_du_last = du_last > 0.0 ? 1.0 / du_last : 0.0;
    // the closed form for the branches still followed, solved when a branch first needs it in this
    // sample; all 8 (once per sample, when needed) where a branch's nearest solution carries another name
    // or is not close, as near a place where two roots meet and their names swap: the choice is then the
    // nearest of all 8, as without the restriction
    common.clear();
    common_all.clear();
    unsigned live = 0;
    bool solved = false;
    if (k > 0) {
      for (const Tracker& tr : trackers)
        if (tr.live) live |= tr.branch_bit;
      if (live == 0) break;
    }
    target.R_tip = X_tip.linear();
    target.p_tcp = points[k].X_BaseTcp.translation();
    target.V_scaled = scale_rows(points[k].V_u);
    target.A = points[k].A_u;
    if (arms) arms->set_target(target);
    // each branch's prediction, and its Newton start where it is clear of singular places: the Newton
    // starts of all branches evaluated at once where the lanes take the arm
    batch_clear();
    // whether some branch may read the first step's accelerations: one whose sample, if that step
    // takes it, does not extrapolate q'' (see `extrapolated` below; where the step is not taken, the
    // branch is evaluated again)
    bool first_accelerations = false;
    if (k > 0)
      for (Tracker& tr : trackers) {
        tr.newton_try = false;
        if (!tr.live) continue;
        const double du = points[k].u - points[k - 1].u;
        tr.q_pred = tr.q_prev + tr.dq_prev * du + 0.5 * tr.ddq_prev * du * du;
        // |sin q5| < 1e-3, without the sine: q5 within asin(1e-3) of 0 or of +-pi
        const double q5 = std::abs(wrap_to_pi(tr.q_prev[4]));
        tr.wrist_singular = ur && (q5 < kWristSingular || M_PI - q5 < kWristSingular);
        tr.newton_try = !tr.wrist_singular && tr.lower_prev >= kNewtonMeasure;
        if (!tr.newton_try) continue;
        // to third order where the last two samples give the third derivative by their difference
        tr.q_newton = tr.q_pred;
        if (tr.has_dddq) tr.q_newton += tr.dddq_prev * (du * du * du / 6.0);
        advance_angles(tr.q_angles, tr.cos_prev, tr.sin_prev, tr.q_newton, tr.cos_pred, tr.sin_pred);
        batch_add(tr, evals[static_cast<std::size_t>(&tr - trackers.data())]);
        first_accelerations = first_accelerations || !(solved_ddq && tr.newton_prev && tr.has_dddq && tr.ddq_solved &&
                                                      !(*solved_ddq)[k] && !(*solved_ddq)[k - 1]);
      }
    batch_evaluate(first_accelerations);
    // a second step from the first's end where the first was short but not short enough (after a
    // change of curvature the prediction is off by more than 1e-7, and one step leaves an error of the
    // order of its square) and the branch is well clear of singular places: these evaluated together too
    batch_clear();
    for (Tracker& tr : trackers) {
      if (!tr.newton_try) continue;
      Eval& ev = evals[static_cast<std::size_t>(&tr - trackers.data())];
      const double size = ev.newton_size;
      tr.one_step = size <= kNewtonStep;
      if (!(size > kNewtonStep && size <= kSecondStep && tr.lower_prev >= kSecondMeasure)) continue;
      q_second = tr.q_newton + ev.newton;
      advance_angles(tr.q_newton, tr.cos_pred, tr.sin_pred, q_second, cos_second, sin_second);
      tr.q_newton = q_second;
      tr.cos_pred = cos_second;
      tr.sin_pred = sin_second;
      batch_add(tr, ev);
    }
    batch_evaluate(true);
    auto solve_common = [&] {
      if (solved) return;
      solved = true;
      solve_ur_ik(model, *ur, X_tip, common, 0.0, 0.0, live);
      if (live == kAllUrBranches) common_all = common;
    };
    for (Tracker& tr : trackers) {
      if (!tr.live) continue;
      SharedBranchResult& b = *tr.b;
      Eval& ev = evals[static_cast<std::size_t>(&tr - trackers.data())];
      KinematicsData& data = *ev.data;
      Vec& q_pred = tr.q_pred;
      Vec& q_newton = tr.q_newton;
      Vec& cos_pred = tr.cos_pred;
      Vec& sin_pred = tr.sin_pred;
      // timing i stops following the branch at sample k; `with_q`: q of this sample counts for its
      // position limits (they come first in the order of reasons)
      auto stop = [&](std::size_t i, Rejection why, const std::string& detail, bool with_q) {
        TrackedTrajectory& on = b.on[i];
        on.status = why;
        on.failed_sample = static_cast<int>(k);
        on.failed_time = timings[i]->t[k];
        on.detail = detail;
        on.min_singularity_measure = tr.minimum.value();
        tr.following[i] = 0;
        tr.limits_count[i] = k + (with_q ? 1 : 0);
      };
      auto stop_all = [&](Rejection why, const std::string& detail, bool with_q) {
        for (std::size_t i = 0; i < T; ++i)
          if (tr.following[i]) stop(i, why, detail, with_q);
        if (with_q) b.q.emplace_back(q);
        tr.live = false;
      };
      bool evaluated = false;  // evaluate_at done (at the prediction, by the Newton step)
      bool one_step = false;   // solved by the first Newton step: the prediction was within 1e-7
      if (k == 0) {
        q = tr.q_prev;
        cos_q = tr.cos_prev;
        sin_q = tr.sin_prev;
      } else {
        const bool wrist_singular = tr.wrist_singular;
        // Newton's step from the prediction where the branch is clear of singular places: a smooth
        // path's prediction is within about 1e-9 of the solution, and one step with the Jacobian there
        // leaves an error of the order of the step squared. Accepted when it moves no joint more than
        // kNewtonStep: q is then the solution to about 1e-13, and the rates and the forward kinematics (for
        // the clearance) are those at the prediction, within kNewtonStep of q. Anything else (a corner, a
        // change of the speed profile's phase, a singular place) is solved by the closed form as before.
        if (tr.newton_try) {
          // (evaluated above, with the other branches': the first step, and the second where it was made)
          const Vector6& newton = ev.newton;
          one_step = tr.one_step;
          if (ev.newton_size <= kNewtonStep) {
            q = q_newton + newton;
            evaluated = true;
            ++b.newton_steps;
          }
        }
        if (!evaluated) {
          // the solution nearest the prediction, unwrapped onto it; near the wrist singularity the
          // closed form needs this branch's own q6
          const bool own = !ur || wrist_singular;
          if (!own) solve_common();
          mine.clear();
          if (own) mine = solutions_at(model, ur, X_tip, &tr.q_prev);
          double best = 1e300;
          auto nearest = [&](const std::vector<IkSolution>& found) {
            const IkSolution* chosen = nullptr;
            best = 1e300;
            for (const IkSolution& sol : found) {
              double d = 0.0;
              for (int j = 0; j < n; ++j) {
                candidate[j] = model.joints[static_cast<std::size_t>(j)].is_revolute() ? q_pred[j] + wrap_to_pi(sol.q[j] - q_pred[j])
                                                                                     : sol.q[j];
                d = std::max(d, std::abs(candidate[j] - q_pred[j]));
              }
              if (d < best) {
                best = d;
                q = candidate;
                chosen = &sol;
              }
            }
            return chosen;
          };
          const IkSolution* chosen = nearest(own ? mine : common);
          // all 8 also where the branch's own solution is not close to its prediction (1e-4 rad; a
          // smooth path at 125 Hz predicts to about 1e-8): there another branch's root may be nearer
          if (!own && live != kAllUrBranches && (!chosen || chosen->branch != b.name || best > 1e-4)) {
            if (common_all.empty()) solve_ur_ik(model, *ur, X_tip, common_all, 0.0);
            chosen = nearest(common_all);
          }
          if (!chosen) {
            stop_all(Rejection::kUnreachable, "no inverse kinematics solution", false);
            continue;
          }
          // q differs from the solution's angles by multiples of 2 pi at most: the same cosines and sines
          cos_q = chosen->cos_q;
          sin_q = chosen->sin_q;
        }
      }
      if (!evaluated) evaluate_at(ev, q, cos_q, sin_q, false);
      // the Jacobian itself only where it is read (the lanes do not store it)
      auto jacobian = [&]() -> const Jac& {
        if constexpr (six) {
          if (lanes) return arm_jacobian(ev, p_TipTcp);
        }
        return ev.J;
      };
      const Matrix6& S_inv = ev.S_inv;
      const bool invertible = ev.invertible;
      // one inverse of the scaled Jacobian serves both the rates, J^-1 x = S^-1 D x, and the singularity
      // bound: 1 / |S^-1|_F <= sigma_min <= sqrt(6) / |S^-1|_F (the Newton step's test). The exact
      // measure (an eigen solve) only where bounds cannot decide the check, and for the least measure
      // along the path only where they cannot rule the sample out (SingularityMinimum): the tighter
      // bounds of bound_singularity_measure where the first ones leave the sample in doubt
      const double inv_norm = invertible ? std::sqrt(ev.inv_sq_norm) : INFINITY;
      const double lower = std::isfinite(inv_norm) && inv_norm > 0 ? 1.0 / inv_norm : 0.0;
      const double threshold = checks.singularity ? checks.singularity_threshold : 0.0;
      const double surely_clear = threshold * (1.0 + 1e-9);  // a lower bound above this passes the check
      bool exact = true;  // the measure is needed
      MeasureBounds bounds;
      if (lower >= kBoundsFrom) {
        bounds.lower = lower;
        bounds.upper = std::sqrt(6.0) * lower;
        if (!(lower > surely_clear) || !(lower > tr.minimum.bound())) {
          bounds = bound_singularity_measure(S_inv, inv_norm * inv_norm, tr.power, !tr.power_ready);
          tr.power_ready = true;
        }
        exact = !(bounds.lower > surely_clear);
      }
      const double measure = exact ? calc_singularity_measure(jacobian(), reach) : bounds.upper;
      if (exact) {
        tr.minimum.add_exact(measure);
      } else if (tr.minimum.keeps(bounds)) {
        // (asked first, so that the lanes' Jacobian is made only where it is kept)
        if constexpr (six) {
          tr.minimum.add(jacobian(), bounds);
        } else {
          tr.minimum.add(Matrix6(jacobian()), bounds);
        }
      }
      if (!invertible || !(measure > 1e-9)) {
        stop_all(Rejection::kSingularity, fmt::format("Jacobian singular (measure {:.3g})", measure), false);
        continue;
      }
      // derivatives with respect to u; the bias acceleration is quadratic in the joint rates. Where the
      // caller needs q'' only at marked samples, an unmarked sample solved by one Newton step right after
      // another such sample whose q'' was solved takes q'' from it and the third derivative instead (see
      // track_branches_shared)
      dq = ev.rates;
      // (this sample and the last each solved by one Newton step, where the series predicts well, and
      // the last not a marked one: the third derivative then comes from two samples of one smooth
      // stretch where the caller marks those either side of each corner)
      const bool extrapolated = solved_ddq && one_step && tr.newton_prev && tr.has_dddq && tr.ddq_solved && !(*solved_ddq)[k] &&
                                !(*solved_ddq)[k - 1];
      if (extrapolated) {
        ddq = tr.ddq_prev + tr.dddq_prev * du_last;
      } else if (lanes) {
        if constexpr (six) ddq = ev.accelerations;  // (made with the rates by the lanes)
      } else {
        Vector6 bias;
        if constexpr (N == 6) {
          bias = calc_tip_bias_acceleration(data, dq, p_TipTcp);
        } else {
          bias = calc_tip_bias_acceleration(model, data, dq, p_TipTcp);
        }
        const Vector6 ddq6 = S_inv * scale_rows(points[k].A_u - bias);
        ddq = ddq6;
      }
      // per timing: a jump (the step differs from what its joint speeds explain by the trapezoid rule
      // in its own time: where the path stops at a corner q' jumps, q' s_dot does not), then its speed limits
      bool any = false;
      if (k > 0) step = q - tr.q_prev;
      for (std::size_t i = 0; i < T; ++i) {
        if (!tr.following[i]) continue;
        const PathTiming& timing = *timings[i];
        if (k > 0) {
          const double dt = timing.t[k] - timing.t[k - 1];
          expected = ((tr.dq_prev * timing.ud[k - 1] + dq * timing.ud[k]) * 0.5) * dt;
          const auto off = (step - expected).cwiseAbs().array() > (0.1 * expected.cwiseAbs()).cwiseMax(1e-3).array();
          if (off.any()) {
            int jumped = 0;
            while (!off[jumped]) ++jumped;
            stop(i, Rejection::kJump,
                 fmt::format("joint {} steps {:.4g} rad where its speed gives {:.4g}", jumped + 1, step[jumped], expected[jumped]), false);
            continue;
          }
        }
        if (checks.speed_limits) {
          qd = dq * timing.ud[k];
          const auto fast = qd.cwiseAbs().array() > omega_limit.array();
          if (fast.any()) {
            int over = 0;
            while (!fast[over]) ++over;
            stop(i, Rejection::kSpeedLimit,
                 fmt::format("joint {} speed {:.4g} > {:.4g}", over + 1, std::abs(qd[over]),
                             model.joints[static_cast<std::size_t>(over)].omega_max),
                 true);
            continue;
          }
        }
        any = true;
      }
      if (!any) {
        b.q.emplace_back(q);
        tr.live = false;
        continue;
      }
      if (exact && measure < threshold) {
        stop_all(Rejection::kSingularity, fmt::format("singularity measure {:.3g} < {:.3g}", measure, checks.singularity_threshold),
                 true);
        continue;
      }
      if (extra) {
        Rejection why = Rejection::kValid;
        std::string detail;
        if (!extra->accept(static_cast<std::size_t>(&tr - trackers.data()), k, q, data, why, detail)) {
          stop_all(why, detail, true);
          continue;
        }
      }
      b.q.emplace_back(q);
      b.dq.emplace_back(dq);
      // q'' only where the caller reads it (every sample, or the marked ones): the stores of the
      // per-sample arrays are much of the tracker's memory traffic
      if (!solved_ddq || (*solved_ddq)[k]) b.ddq.emplace_back(ddq);
      tr.has_dddq = du_last > 0.0;
      if (tr.has_dddq) tr.dddq_prev = (ddq - tr.ddq_prev) * inv_du_last;
      tr.q_prev = q;
      tr.dq_prev = dq;
      tr.ddq_prev = ddq;
      tr.ddq_solved = !extrapolated;
      tr.newton_prev = one_step;
      if (evaluated) {
        tr.q_angles = q_newton;  // the next sample's angles follow on from the prediction's
        tr.cos_prev = cos_pred;
        tr.sin_prev = sin_pred;
      } else {
        tr.q_angles = q;
        tr.cos_prev = cos_q;
        tr.sin_prev = sin_q;
      }
      tr.lower_prev = lower;
    }
  }

  for (Tracker& tr : trackers) {
    SharedBranchResult& b = *tr.b;
    // the offsets of a timing still valid after its fit: valid timings cover every sample, so one set
    // serves them all
    std::optional<JointVector> valid_shift;
    // the fit over a count of samples (none yet: no timing covers SIZE_MAX), kept for the next timing
    // with the same count
    std::size_t fitted_count = SIZE_MAX;
    std::optional<int> fitted_bad;
    JointVector fitted_shift;
    std::string fitted_detail;
    for (std::size_t i = 0; i < T; ++i) {
      TrackedTrajectory& on = b.on[i];
      if (tr.following[i]) {
        tr.limits_count[i] = points.size();
        on.min_singularity_measure = tr.minimum.value();
      }
      // position limits over what this timing followed: the 2 pi offsets that fit, or the first sample outside
      JointVector shift = JointVector::Zero(n);
      if (checks.position_limits) {
        if (fitted_count != tr.limits_count[i]) {
          fitted_detail.clear();
          fitted_bad = fit_position_limits(model, b.q, tr.limits_count[i], fitted_shift, fitted_detail);
          fitted_count = tr.limits_count[i];
        }
        shift = fitted_shift;
        const std::optional<int>& bad = fitted_bad;
        const std::string& detail = fitted_detail;
        if (bad && (on.status == Rejection::kValid || *bad <= on.failed_sample)) {
          on.status = Rejection::kPositionLimit;
          on.failed_sample = *bad;
          on.failed_time = timings[i]->t[static_cast<std::size_t>(*bad)];
          on.detail = detail;
        }
      }
      on.samples_done = on.status == Rejection::kValid ? static_cast<int>(points.size()) : on.failed_sample;
      if (on.status == Rejection::kValid && checks.position_limits) valid_shift = shift;
    }
    if (valid_shift)
      for (JointVector& q_k : b.q) q_k += *valid_shift;
    // keep the fully followed samples
    b.q.resize(b.dq.size());
  }
}

}  // namespace

void track_branches_shared(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X_TipTcp,
                           const std::vector<PathPoint>& points, const std::vector<const PathTiming*>& timings,
                           const KinematicChecks& checks, std::vector<SharedBranchResult>& out, SampleCheck* extra,
                           PointSource* source, const std::vector<char>* solved_ddq) {
  if (model.dof() == 6) {
    track_shared<6>(model, ur, X_TipTcp, points, timings, checks, out, extra, source, solved_ddq);
  } else {
    track_shared<Eigen::Dynamic>(model, ur, X_TipTcp, points, timings, checks, out, extra, source, solved_ddq);
  }
}

}  // namespace wearplace
