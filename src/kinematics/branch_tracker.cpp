// The tracker of track_branches_shared (path_kinematics.hpp): every branch of the first sample followed
// sample to sample, in named phases. At each sample: predict every live branch and evaluate the Newton
// starts together (in SIMD lanes where the arm allows), then per branch solve (the Newton step, or the
// closed form nearest the prediction), check (singularity, jumps, speed limits, the extra check) and
// commit; at the end, fit the position limits.

#include <cmath>
#include <cstdint>
#include <optional>
#include <type_traits>

#include <Eigen/LU>

#include <fmt/format.h>

#include "kinematics/arm_lanes.hpp"
#include "kinematics/path_kinematics.hpp"
#include "kinematics/wrist_ik.hpp"

namespace wearplace {

namespace {

// The Newton step from the prediction is accepted where it moves no joint more than kNewtonStep (rad
// or m), and tried only where the last sample's singularity bound was at least kNewtonMeasure.
constexpr double kNewtonStep = 1e-7;
constexpr double kNewtonMeasure = 1e-3;
// below this bound 1 / |S^-1|_F the singularity measure is solved for (the bounds come from S^-1,
// whose error grows as the measure falls)
constexpr double kBoundsFrom = 1e-3;
// a second Newton step where the first moved no joint more than kSecondStep, with the last sample's
// singularity bound at least kSecondMeasure
constexpr double kSecondStep = 1e-4;
constexpr double kSecondMeasure = 1e-2;
const double kWristSingular = std::asin(1e-3);  // rad

// IK solutions at one sample: a closed form (the UR's, or the spherical wrist's: all branches), or
// numeric (all seeds at the first sample, one seed after)
template <class V>
std::vector<IkSolution> solutions_at(const RobotModel& model, const std::optional<UrGeometry>& ur, const WristGeometry* wrist, const Pose& X,
                                     const V* seed) {
  if (ur) return solve_ur_ik(model, *ur, X, seed ? (*seed)[5] : 0.0, seed ? (*seed)[0] : 0.0);
  if (wrist) {
    std::vector<IkSolution> out;
    solve_wrist_ik(*wrist, X, out, seed ? (*seed)[3] : 0.0);
    return out;
  }
  if (!seed) return solve_numeric_ik_all(model, X);
  std::vector<IkSolution> out;
  if (const std::optional<VectorX> q = solve_numeric_ik(model, X, VectorX(*seed))) out.push_back(make_ik_solution("", *q));
  return out;
}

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
// joint j's number in messages: its place in the whole arm, which counts a joint held out of the chain
int joint_number(int j, int held) { return j + 1 + (held >= 0 && j >= held ? 1 : 0); }

std::optional<int> fit_position_limits(const RobotModel& model, const std::vector<JointVector>& qs, std::size_t count, int held,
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
                               joint_number(j, held), joint.name, lo, hi, joint.q_min, joint.q_max);
        }
        break;
      }
    }
  }
  return first_bad;
}

// The evaluation of a branch at one state for an arm the lanes do not take (any joint count).
struct Evaluation {
  KinematicsData* data = nullptr;
  Jacobian J;
  Matrix6 S_inv;
  bool invertible = false;
  Vector6 newton;                 // the Newton step from the last evaluation at a Newton start
  double newton_size = INFINITY;  // its largest entry
  double inv_sq_norm = INFINITY;  // |S^-1|_F^2
  Vector6 rates;                  // S^-1 D V = J^-1 V
};

template <int N>
struct Types {
  static constexpr bool kSix = N == 6;
  // fixed-size vectors where the arm has 6 joints, which Eigen unrolls and keeps in registers
  using Vec = std::conditional_t<N == Eigen::Dynamic, JointVector, Eigen::Matrix<double, N, 1>>;
  using Jac = std::conditional_t<kSix, Matrix6, Jacobian>;
  using Eval = std::conditional_t<kSix, ArmEvaluation, Evaluation>;
};

// One branch's state from sample to sample.
template <int N>
struct Branch {
  using Vec = typename Types<N>::Vec;
  SharedBranchResult* b = nullptr;
  unsigned branch_bit = 0;  // its closed-form branch as a bit of ur_branch_index (all 8 for another name)
  Vec q_prev, dq_prev, ddq_prev;
  Vec q_angles, cos_prev, sin_prev;  // cos_prev and sin_prev are those of q_angles: q_prev, or after a
                                     // Newton step the prediction it started from
  Vec dddq_prev;                     // the third derivative, from the last two second ones (has_dddq)
  bool has_dddq = false;
  bool ddq_solved = true;            // ddq_prev from the bias acceleration (not extrapolated)
  bool newton_prev = false;          // the last sample solved by one Newton step
  double lower_prev = 0.0;           // the singularity bound 1 / |S^-1|_F at q_prev
  std::vector<char> following;       // per timing
  std::vector<std::size_t> limits_count;  // per timing: samples its position limits cover
  bool live = true;                  // some timing still follows it
  SingularityMinimum minimum;        // the least singularity measure so far
  Vector6 power;                     // the power step's vector of the singularity bounds (power_ready)
  bool power_ready = false;
  // this sample's prediction, and its Newton start where newton_try (cosines and sines with it)
  Vec q_pred, q_newton, cos_pred, sin_pred;
  bool wrist_singular = false;
  bool newton_try = false;
  bool one_step = false;  // the first Newton step was within kNewtonStep
};

// The buffers of one joint count, kept from call to call.
template <int N>
struct Buffers {
  using Vec = typename Types<N>::Vec;
  using Eval = typename Types<N>::Eval;
  std::vector<Branch<N>> branches;
  std::vector<KinematicsData> datas;
  std::vector<Eval> evals;
  // the Newton starts of a sample, as ArmLanes takes them
  std::vector<const Vec*> batch_c, batch_s;
  std::vector<Eval*> batch_out;
  std::vector<Branch<N>*> batch_branches;
  std::vector<IkSolution> starts, common, common_all, mine;
};

}  // namespace

struct TrackerData::Impl {
  Buffers<6> six;
  Buffers<Eigen::Dynamic> any;
  // results beyond a call's branches wait here, buffers and all, for a call with more: resizing would
  // free the buffers and the next call would fault in fresh pages for them
  std::vector<SharedBranchResult> spare;
  std::vector<IkSolution> first;  // has_first_solution's
  // the time form (track_branches)
  std::vector<PathPoint> points;
  PathTiming timing;
  std::vector<SharedBranchResult> shared;
};

TrackerData::TrackerData() : impl_(std::make_unique<Impl>()) {}
TrackerData::~TrackerData() = default;
TrackerData::TrackerData(TrackerData&&) noexcept = default;
TrackerData& TrackerData::operator=(TrackerData&&) noexcept = default;
TrackerData::Impl& TrackerData::impl() { return *impl_; }

namespace {

template <int N>
class BranchTracker {
  using Vec = typename Types<N>::Vec;
  using Jac = typename Types<N>::Jac;
  using Eval = typename Types<N>::Eval;
  static constexpr bool kSix = Types<N>::kSix;

 public:
  BranchTracker(const TrackRequest& request, Buffers<N>& buffers, std::vector<SharedBranchResult>& spare,
                std::vector<SharedBranchResult>& out)
      : r_(request),
        model_(request.model),
        points_(request.points),
        timings_(request.timings),
        checks_(request.checks),
        ur_(request.ur),
        extra_(request.extra),
        solved_ddq_(request.solved_ddq),
        n_(model_.dof()),
        T_(request.timings.size()),
        reach_(arm_reach(model_)),
        inv_reach_(1.0 / reach_),
        X_TcpTip_(request.X_TipTcp.inverse()),
        p_TipTcp_(request.X_TipTcp.translation()),
        tcp_is_tip_(request.X_TipTcp.matrix() == Eigen::Matrix4d::Identity()),
        layout_(model_),
        buf_(buffers),
        spare_(spare),
        out_(out) {}

  void run() {
    if (points_.empty()) {
      out_.clear();
      return;
    }
    start_branches();
    prepare_evaluations();
    std::size_t ready = r_.source ? 1 : points_.size();  // points made so far
    for (std::size_t k = 0; k < points_.size(); ++k) {
      if (k >= ready) ready = r_.source->prepare(k);
      if (!begin_sample(k)) break;
      if (k > 0) {
        predict(k);
        newton_steps();
      }
      for (Branch<N>& br : buf_.branches)
        if (br.live) follow(br, k);
    }
    for (Branch<N>& br : buf_.branches) fit_limits(br);
  }

 private:
  // --- set-up

  // without a tool the TCP is the tip: no product (with the identity it would give the same numbers)
  Pose tip_pose(std::size_t k) const { return tcp_is_tip_ ? points_[k].X_BaseTcp : Pose(points_[k].X_BaseTcp * X_TcpTip_); }

  // one branch per solution at the first sample, each into an element of `out` (buffers reused)
  void start_branches() {
    std::vector<IkSolution>& starts = buf_.starts;
    starts = solutions_at<Vec>(model_, ur_, r_.wrist, tip_pose(0), nullptr);
    while (out_.size() > starts.size()) {
      spare_.push_back(std::move(out_.back()));
      out_.pop_back();
    }
    while (out_.size() < starts.size()) {
      if (spare_.empty()) {
        out_.emplace_back();
      } else {
        out_.push_back(std::move(spare_.back()));
        spare_.pop_back();
      }
    }
    buf_.branches.resize(starts.size());
    const Vec zero = Vec::Zero(n_);
    for (std::size_t i = 0; i < starts.size(); ++i) {
      Branch<N>& t = buf_.branches[i];
      SharedBranchResult& b = out_[i];
      t.b = &b;
      b.name = starts[i].branch;
      const int index = ur_branch_index(b.name);
      t.branch_bit = index < 0 ? kAllUrBranches : 1u << index;
      b.newton_steps = 0;
      b.on.assign(T_, TrackedTrajectory{});
      b.q.clear();
      b.dq.clear();
      b.ddq.clear();
      b.q.reserve(points_.size());
      b.dq.reserve(points_.size());
      b.ddq.reserve(points_.size());
      t.following.assign(T_, 1);
      t.limits_count.assign(T_, 0);
      t.q_prev = starts[i].q;
      t.dq_prev = zero;
      t.ddq_prev = zero;
      t.q_angles = starts[i].q;
      t.cos_prev = starts[i].cos_q;
      t.sin_prev = starts[i].sin_q;
      t.dddq_prev = zero;
      t.has_dddq = false;
      t.ddq_solved = true;
      t.newton_prev = false;
      t.lower_prev = 0.0;
      t.live = true;
      t.minimum = SingularityMinimum{};
      t.minimum.reset(reach_);
      t.power_ready = false;
      t.q_pred = zero;
      t.q_newton = zero;
      t.cos_pred = zero;
      t.sin_pred = zero;
      t.wrist_singular = false;
      t.newton_try = false;
      t.one_step = false;
    }
    if (extra_) extra_->begin(buf_.branches.size());
  }

  // each branch's evaluation (its own forward kinematics, Jacobian, S^-1, Newton step and rates): in
  // SIMD lanes where the arm's joints allow (arm_lanes.hpp), each with the numbers it would have alone
  void prepare_evaluations() {
    lanes_ = kSix && ArmLanes::supports(layout_);
    if (lanes_) arms_.emplace(layout_);
    const std::size_t count = buf_.branches.size();
    if (buf_.datas.size() < count) buf_.datas.resize(count, layout_);
    if (buf_.evals.size() < count) buf_.evals.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      buf_.datas[i] = layout_;
      buf_.evals[i].data = &buf_.datas[i];
      if constexpr (!kSix) buf_.evals[i].J.resize(6, n_);
    }
    const Vec zero = Vec::Zero(n_);
    q_ = dq_ = ddq_ = candidate_ = qd_ = cos_q_ = sin_q_ = step_ = expected_ = q_second_ = cos_second_ = sin_second_ = zero;
    omega_limit_ = zero;  // the speed limits, +infinity where a joint has none
    for (int j = 0; j < n_; ++j) {
      const double limit = model_.joints[static_cast<std::size_t>(j)].omega_max;
      omega_limit_[j] = limit > 0 ? limit : INFINITY;
    }
    target_.p_TipTcp = p_TipTcp_;
    target_.inv_reach = inv_reach_;
  }

  Vector6 scale_rows(Vector6 x) const {
    x.head<3>() *= inv_reach_;
    return x;
  }
  Eval& eval_of(const Branch<N>& br) { return buf_.evals[static_cast<std::size_t>(&br - buf_.branches.data())]; }

  // --- the phases of one sample

  // this sample's target; false once no branch is followed
  bool begin_sample(std::size_t k) {
    const PathPoint& point = points_[k];
    X_tip_ = tip_pose(k);
    du_last_ = k > 0 ? point.u - points_[k - 1].u : 0.0;
    inv_du_last_ = du_last_ > 0.0 ? 1.0 / du_last_ : 0.0;
    // the closed form for the live branches, solved when a branch first needs it in this sample; all 8
    // where a branch's nearest solution carries another name or is not close (two roots meeting)
    buf_.common.clear();
    buf_.common_all.clear();
    live_ = 0;
    solved_ = false;
    if (k > 0) {
      for (const Branch<N>& br : buf_.branches)
        if (br.live) live_ |= br.branch_bit;
      if (live_ == 0) return false;
    }
    target_.R_tip = X_tip_.linear();
    target_.p_tcp = point.X_BaseTcp.translation();
    target_.V_scaled = scale_rows(point.V_u);
    target_.A = point.A_u;
    if (arms_) arms_->set_target(target_);
    k_ = k;
    return true;
  }

  // each live branch's prediction (Taylor series of q in u), and its Newton start where it is clear of
  // singular places, evaluated together with the other branches'
  void predict(std::size_t k) {
    batch_clear();
    // whether some branch may read the first step's accelerations: one whose sample, if that step
    // takes it, does not extrapolate q'' (where the step is not taken, the branch is evaluated again)
    bool accelerations = false;
    const double du = points_[k].u - points_[k - 1].u;
    for (Branch<N>& tr : buf_.branches) {
      tr.newton_try = false;
      if (!tr.live) continue;
      tr.q_pred = tr.q_prev + tr.dq_prev * du + 0.5 * tr.ddq_prev * du * du;
      // |sin q5| < 1e-3, without the sine: q5 within asin(1e-3) of 0 or of +-pi
      const double q5 = std::abs(wrap_to_pi(tr.q_prev[4]));
      tr.wrist_singular = ur_ && (q5 < kWristSingular || M_PI - q5 < kWristSingular);
      tr.newton_try = !tr.wrist_singular && tr.lower_prev >= kNewtonMeasure;
      if (!tr.newton_try) continue;
      // to third order where the last two samples give the third derivative by their difference
      tr.q_newton = tr.q_pred;
      if (tr.has_dddq) tr.q_newton += tr.dddq_prev * (du * du * du / 6.0);
      advance_angles(tr.q_angles, tr.cos_prev, tr.sin_prev, tr.q_newton, tr.cos_pred, tr.sin_pred);
      batch_add(tr, eval_of(tr));
      accelerations = accelerations || !may_extrapolate(tr, k);
    }
    batch_evaluate(accelerations);
  }

  // a second Newton step from the first's end where the first was short but not short enough (after a
  // change of curvature), for branches well clear of singular places: evaluated together too
  void newton_steps() {
    batch_clear();
    for (Branch<N>& tr : buf_.branches) {
      if (!tr.newton_try) continue;
      Eval& ev = eval_of(tr);
      const double size = ev.newton_size;
      tr.one_step = size <= kNewtonStep;
      if (!(size > kNewtonStep && size <= kSecondStep && tr.lower_prev >= kSecondMeasure)) continue;
      q_second_ = tr.q_newton + ev.newton;
      advance_angles(tr.q_newton, tr.cos_pred, tr.sin_pred, q_second_, cos_second_, sin_second_);
      tr.q_newton = q_second_;
      tr.cos_pred = cos_second_;
      tr.sin_pred = sin_second_;
      batch_add(tr, ev);
    }
    batch_evaluate(true);
  }

  // one branch at this sample: solve, check, commit (or stop it)
  void follow(Branch<N>& tr, std::size_t k) {
    Eval& ev = eval_of(tr);
    if (!solve(tr, ev, k)) return;
    if (!evaluated_) evaluate_at(ev, q_, cos_q_, sin_q_, false);
    if (!check_singularity(tr, ev)) return;
    joint_rates(tr, ev, k);
    if (!check_timings(tr, k)) return;
    if (exact_ && measure_ < threshold()) {
      stop_all(tr, Rejection::kSingularity, fmt::format("singularity measure {:.3g} < {:.3g}", measure_, checks_.singularity_threshold), true);
      return;
    }
    if (extra_) {
      Rejection why = Rejection::kValid;
      std::string detail;
      if (!extra_->accept(static_cast<std::size_t>(&tr - buf_.branches.data()), k, q_, *ev.data, why, detail)) {
        stop_all(tr, why, detail, true);
        return;
      }
    }
    commit(tr, k);
  }

  // q of this sample: the Newton step where it was short enough (q is then the solution to about 1e-13,
  // and the rates and forward kinematics those at the prediction, within kNewtonStep of q), else the
  // closed form (or numeric solution) nearest the prediction; false (stopped) where none exists
  bool solve(Branch<N>& tr, Eval& ev, std::size_t k) {
    evaluated_ = false;
    one_step_ = false;
    if (k == 0) {
      q_ = tr.q_prev;
      cos_q_ = tr.cos_prev;
      sin_q_ = tr.sin_prev;
      return true;
    }
    if (tr.newton_try) {
      one_step_ = tr.one_step;
      if (ev.newton_size <= kNewtonStep) {
        q_ = tr.q_newton + ev.newton;
        evaluated_ = true;
        ++tr.b->newton_steps;
        return true;
      }
    }
    // near the wrist singularity the closed form needs this branch's own q6
    const bool own = !ur_ || tr.wrist_singular;
    if (!own) solve_common();
    buf_.mine.clear();
    if (own) buf_.mine = solutions_at(model_, ur_, r_.wrist, X_tip_, &tr.q_prev);
    double best = 1e300;
    const IkSolution* chosen = nearest(own ? buf_.mine : buf_.common, tr.q_pred, best);
    // all 8 also where the branch's own solution is not close to its prediction (1e-4 rad; a smooth
    // path at 125 Hz predicts to about 1e-8): there another branch's root may be nearer
    if (!own && live_ != kAllUrBranches && (!chosen || chosen->branch != tr.b->name || best > 1e-4)) {
      if (buf_.common_all.empty()) solve_ur_ik(model_, *ur_, X_tip_, buf_.common_all, 0.0);
      chosen = nearest(buf_.common_all, tr.q_pred, best);
    }
    if (!chosen) {
      stop_all(tr, Rejection::kUnreachable, "no inverse kinematics solution", false);
      return false;
    }
    // q differs from the solution's angles by multiples of 2 pi at most: the same cosines and sines
    cos_q_ = chosen->cos_q;
    sin_q_ = chosen->sin_q;
    return true;
  }

  void solve_common() {
    if (solved_) return;
    solved_ = true;
    solve_ur_ik(model_, *ur_, X_tip_, buf_.common, 0.0, 0.0, live_);
    if (live_ == kAllUrBranches) buf_.common_all = buf_.common;
  }

  // the solution nearest q_pred (max norm), unwrapped onto it, into q_; null where none
  const IkSolution* nearest(const std::vector<IkSolution>& found, const Vec& q_pred, double& best) {
    const IkSolution* chosen = nullptr;
    best = 1e300;
    for (const IkSolution& sol : found) {
      double d = 0.0;
      for (int j = 0; j < n_; ++j) {
        candidate_[j] = model_.joints[static_cast<std::size_t>(j)].is_revolute() ? q_pred[j] + wrap_to_pi(sol.q[j] - q_pred[j]) : sol.q[j];
        d = std::max(d, std::abs(candidate_[j] - q_pred[j]));
      }
      if (d < best) {
        best = d;
        q_ = candidate_;
        chosen = &sol;
      }
    }
    return chosen;
  }

  double threshold() const { return checks_.singularity ? checks_.singularity_threshold : 0.0; }

  // The singularity measure, or bounds of it, from S^-1: 1 / |S^-1|_F <= sigma_min <= sqrt(6) / |S^-1|_F.
  // The exact measure (an eigen solve) only where the bounds cannot decide the check, and for the least
  // measure along the path only where they cannot rule the sample out. False (stopped) where singular.
  bool check_singularity(Branch<N>& tr, Eval& ev) {
    const double inv_norm = ev.invertible ? std::sqrt(ev.inv_sq_norm) : INFINITY;
    lower_ = std::isfinite(inv_norm) && inv_norm > 0 ? 1.0 / inv_norm : 0.0;
    const double surely_clear = threshold() * (1.0 + 1e-9);  // a lower bound above this passes the check
    exact_ = true;
    MeasureBounds bounds;
    if (lower_ >= kBoundsFrom) {
      bounds.lower = lower_;
      bounds.upper = std::sqrt(6.0) * lower_;
      if (!(lower_ > surely_clear) || !(lower_ > tr.minimum.bound())) {
        bounds = bound_singularity_measure(ev.S_inv, inv_norm * inv_norm, tr.power, !tr.power_ready);
        tr.power_ready = true;
      }
      exact_ = !(bounds.lower > surely_clear);
    }
    measure_ = exact_ ? calc_singularity_measure(jacobian(ev), reach_) : bounds.upper;
    if (exact_) {
      tr.minimum.add_exact(measure_);
    } else if (tr.minimum.keeps(bounds)) {
      // (asked first, so that the lanes' Jacobian is made only where it is kept)
      if constexpr (kSix) {
        tr.minimum.add(jacobian(ev), bounds);
      } else {
        tr.minimum.add(Matrix6(jacobian(ev)), bounds);
      }
    }
    if (!ev.invertible || !(measure_ > 1e-9)) {
      stop_all(tr, Rejection::kSingularity, fmt::format("Jacobian singular (measure {:.3g})", measure_), false);
      return false;
    }
    return true;
  }

  // the Jacobian itself only where it is read (the lanes do not store it)
  const Jac& jacobian(Eval& ev) const {
    if constexpr (kSix) {
      if (lanes_) return arm_jacobian(ev, p_TipTcp_);
    }
    return ev.J;
  }

  // Where the caller needs q'' only at marked samples, an unmarked sample solved by one Newton step
  // right after another such sample whose q'' was solved takes q'' from the third derivative instead.
  bool may_extrapolate(const Branch<N>& tr, std::size_t k) const {
    return solved_ddq_ && tr.newton_prev && tr.has_dddq && tr.ddq_solved && !(*solved_ddq_)[k] && !(*solved_ddq_)[k - 1];
  }

  // q' and q'' with respect to u (the bias acceleration is quadratic in the joint rates)
  void joint_rates(const Branch<N>& tr, Eval& ev, std::size_t k) {
    dq_ = ev.rates;
    extrapolated_ = one_step_ && may_extrapolate(tr, k);
    if (extrapolated_) {
      ddq_ = tr.ddq_prev + tr.dddq_prev * du_last_;
    } else if (lanes_) {
      if constexpr (kSix) ddq_ = ev.accelerations;  // (made with the rates by the lanes)
    } else {
      Vector6 bias;
      if constexpr (N == 6) {
        bias = calc_tip_bias_acceleration(*ev.data, dq_, p_TipTcp_);
      } else {
        bias = calc_tip_bias_acceleration(model_, *ev.data, dq_, p_TipTcp_);
      }
      const Vector6 ddq6 = ev.S_inv * scale_rows(points_[k].A_u - bias);
      ddq_ = ddq6;
    }
  }

  // Per timing: a jump (the step differs from what its joint speeds explain by the trapezoid rule in its
  // own time: where the path stops at a corner q' jumps, q' s_dot does not), then its speed limits.
  // False (the branch stopped) when no timing follows it any more.
  bool check_timings(Branch<N>& tr, std::size_t k) {
    bool any = false;
    if (k > 0) step_ = q_ - tr.q_prev;
    for (std::size_t i = 0; i < T_; ++i) {
      if (!tr.following[i]) continue;
      const PathTiming& timing = *timings_[i];
      if (k > 0) {
        const double dt = timing.t[k] - timing.t[k - 1];
        expected_ = ((tr.dq_prev * timing.ud[k - 1] + dq_ * timing.ud[k]) * 0.5) * dt;
        const auto off = (step_ - expected_).cwiseAbs().array() > (0.1 * expected_.cwiseAbs()).cwiseMax(1e-3).array();
        if (off.any()) {
          int jumped = 0;
          while (!off[jumped]) ++jumped;
          stop(tr, i, Rejection::kJump,
               fmt::format("joint {} steps {:.4g} rad where its speed gives {:.4g}", joint_number(jumped, r_.held_joint), step_[jumped],
                           expected_[jumped]),
               false);
          continue;
        }
      }
      if (checks_.speed_limits) {
        qd_ = dq_ * timing.ud[k];
        const auto fast = qd_.cwiseAbs().array() > omega_limit_.array();
        if (fast.any()) {
          int over = 0;
          while (!fast[over]) ++over;
          stop(tr, i, Rejection::kSpeedLimit,
               fmt::format("joint {} speed {:.4g} > {:.4g}", joint_number(over, r_.held_joint), std::abs(qd_[over]),
                           model_.joints[static_cast<std::size_t>(over)].omega_max),
               true);
          continue;
        }
      }
      any = true;
    }
    if (!any) {
      tr.b->q.emplace_back(q_);
      tr.live = false;
    }
    return any;
  }

  // the sample passed every check: keep q, q' (and q'' where the caller reads it) and move on
  void commit(Branch<N>& tr, std::size_t k) {
    SharedBranchResult& b = *tr.b;
    b.q.emplace_back(q_);
    b.dq.emplace_back(dq_);
    // (the stores of the per-sample arrays are much of the tracker's memory traffic)
    if (!solved_ddq_ || (*solved_ddq_)[k]) b.ddq.emplace_back(ddq_);
    tr.has_dddq = du_last_ > 0.0;
    if (tr.has_dddq) tr.dddq_prev = (ddq_ - tr.ddq_prev) * inv_du_last_;
    tr.q_prev = q_;
    tr.dq_prev = dq_;
    tr.ddq_prev = ddq_;
    tr.ddq_solved = !extrapolated_;
    tr.newton_prev = one_step_;
    if (evaluated_) {
      tr.q_angles = tr.q_newton;  // the next sample's angles follow on from the prediction's
      tr.cos_prev = tr.cos_pred;
      tr.sin_prev = tr.sin_pred;
    } else {
      tr.q_angles = q_;
      tr.cos_prev = cos_q_;
      tr.sin_prev = sin_q_;
    }
    tr.lower_prev = lower_;
  }

  // timing i stops following the branch at this sample; `with_q`: q of this sample counts for its
  // position limits (they come first in the order of reasons)
  void stop(Branch<N>& tr, std::size_t i, Rejection why, const std::string& detail, bool with_q) {
    TrackedTrajectory& on = tr.b->on[i];
    on.status = why;
    on.failed_sample = static_cast<int>(k_);
    on.failed_time = timings_[i]->t[k_];
    on.detail = detail;
    on.min_singularity_measure = tr.minimum.value();
    tr.following[i] = 0;
    tr.limits_count[i] = k_ + (with_q ? 1 : 0);
  }
  void stop_all(Branch<N>& tr, Rejection why, const std::string& detail, bool with_q) {
    for (std::size_t i = 0; i < T_; ++i)
      if (tr.following[i]) stop(tr, i, why, detail, with_q);
    if (with_q) tr.b->q.emplace_back(q_);
    tr.live = false;
  }

  // --- the evaluation of Newton starts, together where the lanes take the arm

  void batch_clear() {
    buf_.batch_c.clear();
    buf_.batch_s.clear();
    buf_.batch_out.clear();
    buf_.batch_branches.clear();
  }
  void batch_add(Branch<N>& tr, Eval& ev) {
    buf_.batch_c.push_back(&tr.cos_pred);
    buf_.batch_s.push_back(&tr.sin_pred);
    buf_.batch_out.push_back(&ev);
    buf_.batch_branches.push_back(&tr);
  }
  void batch_evaluate(bool accelerations) {
    if constexpr (kSix) {
      if (lanes_) {
        if (!buf_.batch_out.empty())
          arms_->evaluate(buf_.batch_c.data(), buf_.batch_s.data(), buf_.batch_out.data(), static_cast<int>(buf_.batch_out.size()), accelerations);
        return;
      }
    }
    for (std::size_t i = 0; i < buf_.batch_out.size(); ++i)
      evaluate_at(*buf_.batch_out[i], buf_.batch_branches[i]->q_newton, *buf_.batch_c[i], *buf_.batch_s[i], true);
  }

  // forward kinematics, the Jacobian and the inverse of the scaled Jacobian S = D J (linear rows / reach)
  // at x (cosines c, sines s), with this sample's rates; `newton`: the Newton step towards its pose too
  void evaluate_at(Eval& ev, const Vec& x, const Vec& c, const Vec& s, bool newton) {
    if constexpr (kSix) {
      if (lanes_) {
        const Vec* cp = &c;
        const Vec* sp = &s;
        Eval* ep = &ev;
        arms_->evaluate(&cp, &sp, &ep, 1);
        return;
      }
    }
    KinematicsData& data = *ev.data;
    if constexpr (kSix) {
      calc_forward_kinematics(x, c, s, data);
      calc_tip_jacobian(data, p_TipTcp_, ev.J);
    } else {
      calc_forward_kinematics(model_, x, c, s, data);
      calc_tip_jacobian(model_, data, p_TipTcp_, ev.J);
    }
    S_.template topRows<3>() = ev.J.template topRows<3>() * inv_reach_;
    S_.template bottomRows<3>() = ev.J.template bottomRows<3>();
    ev.invertible = invert6(S_, ev.S_inv);
    if (!ev.invertible) {
      ev.newton.setZero();
      ev.newton_size = INFINITY;
      ev.inv_sq_norm = INFINITY;
      ev.rates.setZero();
      return;
    }
    ev.inv_sq_norm = ev.S_inv.squaredNorm();
    ev.rates = ev.S_inv * target_.V_scaled;
    if (newton) {
      Vector6 e;
      e.head<3>() = (target_.p_tcp - data.X_RTip * p_TipTcp_) * inv_reach_;
      e.tail<3>() = small_rotation_vector(target_.R_tip * data.X_RTip.linear().transpose());
      ev.newton = ev.S_inv * e;
      ev.newton_size = ev.newton.cwiseAbs().maxCoeff();
    }
  }

  // --- the end: position limits over what each timing followed

  void fit_limits(Branch<N>& tr) {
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
    for (std::size_t i = 0; i < T_; ++i) {
      TrackedTrajectory& on = b.on[i];
      if (tr.following[i]) {
        tr.limits_count[i] = points_.size();
        on.min_singularity_measure = tr.minimum.value();
      }
      // the 2 pi offsets that fit, or the first sample outside
      JointVector shift = JointVector::Zero(n_);
      if (checks_.position_limits) {
        if (fitted_count != tr.limits_count[i]) {
          fitted_detail.clear();
          fitted_bad = fit_position_limits(model_, b.q, tr.limits_count[i], r_.held_joint, fitted_shift, fitted_detail);
          fitted_count = tr.limits_count[i];
        }
        shift = fitted_shift;
        if (fitted_bad && (on.status == Rejection::kValid || *fitted_bad <= on.failed_sample)) {
          on.status = Rejection::kPositionLimit;
          on.failed_sample = *fitted_bad;
          on.failed_time = timings_[i]->t[static_cast<std::size_t>(*fitted_bad)];
          on.detail = fitted_detail;
        }
      }
      on.samples_done = on.status == Rejection::kValid ? static_cast<int>(points_.size()) : on.failed_sample;
      if (on.status == Rejection::kValid && checks_.position_limits) valid_shift = shift;
    }
    if (valid_shift)
      for (JointVector& q_k : b.q) q_k += *valid_shift;
    // keep the fully followed samples
    b.q.resize(b.dq.size());
  }

  // the call's inputs
  const TrackRequest& r_;
  const RobotModel& model_;
  const std::vector<PathPoint>& points_;
  const std::vector<const PathTiming*>& timings_;
  const KinematicChecks checks_;
  const std::optional<UrGeometry>& ur_;
  SampleCheck* const extra_;
  const std::vector<char>* const solved_ddq_;
  const int n_;
  const std::size_t T_;
  const double reach_, inv_reach_;  // (products, not quotients, at every sample)
  const Pose X_TcpTip_;
  const Vector3 p_TipTcp_;
  const bool tcp_is_tip_;
  const KinematicsData layout_;
  Buffers<N>& buf_;
  std::vector<SharedBranchResult>& spare_;
  std::vector<SharedBranchResult>& out_;
  bool lanes_ = false;
  std::optional<ArmLanes> arms_;
  // this sample's
  std::size_t k_ = 0;
  Pose X_tip_ = Pose::Identity();
  double du_last_ = 0.0, inv_du_last_ = 0.0;
  unsigned live_ = 0;   // the live branches' closed-form bits
  bool solved_ = false;  // the closed form of the live branches solved (common)
  ArmTarget target_;
  // this sample's, for the branch being followed
  Vec q_, dq_, ddq_, candidate_, qd_, cos_q_, sin_q_, step_, expected_, q_second_, cos_second_, sin_second_, omega_limit_;
  Matrix6 S_;
  bool evaluated_ = false;  // evaluate_at done (at the prediction, by the Newton step)
  bool one_step_ = false;   // solved by the first Newton step
  bool extrapolated_ = false;
  bool exact_ = true;       // the singularity measure solved for
  double measure_ = 0.0, lower_ = 0.0;
};

}  // namespace

void track_branches_shared(const TrackRequest& request, TrackerData& data, std::vector<SharedBranchResult>& out) {
  TrackerData::Impl& d = data.impl();
  if (request.model.dof() == 6) {
    BranchTracker<6>(request, d.six, d.spare, out).run();
  } else {
    BranchTracker<Eigen::Dynamic>(request, d.any, d.spare, out).run();
  }
}

bool has_first_solution(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X_TipTcp, const Pose& X_BaseTcp,
                        TrackerData& data, const WristGeometry* wrist) {
  std::vector<IkSolution>& found = data.impl().first;
  const Pose X_tip(X_BaseTcp * X_TipTcp.inverse());  // as solutions_at for the first sample
  if (ur) {
    solve_ur_ik(model, *ur, X_tip, found);
  } else if (wrist) {
    solve_wrist_ik(*wrist, X_tip, found);
  } else {
    return true;
  }
  return !found.empty();
}

void track_branches(const RobotModel& model, const std::optional<UrGeometry>& ur, const Pose& X_TipTcp, const std::vector<TcpSample>& samples,
                    const KinematicChecks& checks, std::vector<BranchResult>& out, TrackerData& data, SampleCheck* extra) {
  // the time itself as the parameter: u = t, u_dot = 1, u_ddot = 0
  TrackerData::Impl& d = data.impl();
  std::vector<PathPoint>& points = d.points;
  PathTiming& timing = d.timing;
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
  // the shared results trade places with `out`'s (swap, no copy): a caller that reuses `out` and
  // `data` allocates nothing once both have grown
  std::vector<SharedBranchResult>& shared = d.shared;
  const std::vector<const PathTiming*> timings{&timing};
  TrackRequest request{model, ur, X_TipTcp, points, timings, checks};
  request.extra = extra;
  track_branches_shared(request, data, shared);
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

}  // namespace wearplace
