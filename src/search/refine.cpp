// The refinement past the grid (search.refine): from the best grid locations of distinct basins, NLopt's
// COBYLA moves the base within the cell of grid points around each start. COBYLA, not BOBYQA: validity
// is a constraint (the share of the path left unfollowed, 0 when valid), never a penalty in the
// objective, and BOBYQA takes bounds only. Every point is evaluated by evaluate_candidate, as the grid's.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>

#include <nlopt.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "search/search.hpp"

namespace wearplace {

namespace {

// What the optimiser learns of one point.
struct PointValue {
  bool valid = false;
  double path_left = 1.0;  // the share of the path no branch followed (0 when valid)
  WearMetrics wear;        // valid: the trajectory's, or the task's combined
  std::optional<Record> record;  // a trajectory's
};

// What is minimised: one trajectory's ff, or the task's (every trajectory valid, work weighted).
class Objective {
 public:
  Objective(const PreparedProblem& problem, std::optional<std::size_t> trajectory) : p_(problem), trajectory_(trajectory) {
    for (const PreparedTrajectory& t : p_.trajectories) weights_.push_back(t.weight);
  }
  PointValue at(const Candidate& c, EvaluationScratch& scratch) const {
    PointValue v;
    if (trajectory_) {
      const Outcome o = evaluate_candidate(p_, c, *trajectory_, scratch);
      v.record = make_record(o);
      v.valid = o.status == Rejection::kValid;
      v.path_left = v.valid ? 0.0 : unfollowed(o, *trajectory_);
      if (v.valid) v.wear = v.record->wear;
      return v;
    }
    // the task: its groups in turn, stopping at the first that leaves a trajectory invalid
    std::vector<Record> records(p_.trajectories.size());
    double left = 0.0;
    bool valid = true;
    std::vector<Outcome> outcomes;
    for (std::size_t g = 0; g < p_.groups.size() && valid; ++g) {
      evaluate_group(p_, c, g, scratch, outcomes);
      for (std::size_t m = 0; m < outcomes.size(); ++m) {
        const std::size_t t = p_.groups[g].trajectories[m];
        records[t] = make_record(outcomes[m]);
        if (outcomes[m].status != Rejection::kValid) {
          valid = false;
          left += unfollowed(outcomes[m], t);
        }
      }
    }
    v.valid = valid;
    if (!valid) {
      v.path_left = std::max(left / static_cast<double>(p_.trajectories.size()), 1e-6);
      return v;
    }
    std::vector<const WearMetrics*> parts;
    for (const Record& r : records) parts.push_back(&r.wear);
    v.path_left = 0.0;
    v.wear = combine_work(parts, weights_, p_.tau_max, p_.omega_max);
    return v;
  }

 private:
  // the share of trajectory t's samples past the furthest branch's failure (above 0: invalid)
  double unfollowed(const Outcome& o, std::size_t t) const {
    const double n = static_cast<double>(std::max<std::size_t>(1, p_.trajectories[t].timing.t.size()));
    return std::max(1.0 - static_cast<double>(std::max(0, o.failed_sample)) / n, 1e-6);
  }
  const PreparedProblem& p_;
  std::optional<std::size_t> trajectory_;
  std::vector<double> weights_;
};

// Where one start may move: the cell of grid points around it within the region (axes 0 to 2, in grid
// steps), a free roll's angle within a roll sample either way (axis 3, in roll samples), and where the
// study searches them, the base's tilt about the cell's x and y (axes 4, 5) and, unless it is a q1
// offset, its yaw (axis 6), each within half the gap to the nearest other searched value, at most
// kMaxTilt and kMaxYaw (in units of that bound).
struct StartBox {
  std::vector<int> axes;          // the axes the optimiser moves (not z in a 2-D search)
  std::vector<double> lo, hi;     // per moved axis, in its units from the start
  double tilt = 0.0, yaw = 0.0;   // rad: the bounds of axes 4, 5 and 6
};
constexpr int kRollAxis = 3, kTiltX = 4, kTiltY = 5, kYawAxis = 6;
constexpr double kMaxTilt = 10.0 * M_PI / 180.0, kMaxYaw = 15.0 * M_PI / 180.0;

// half the smallest angle between two of the study's mountings (the angle of R_a^T R_b), at most kMaxTilt
double tilt_bound(const std::vector<Mounting>& mountings) {
  double least = 2.0 * kMaxTilt;
  for (std::size_t a = 0; a < mountings.size(); ++a)
    for (std::size_t b = a + 1; b < mountings.size(); ++b)
      least = std::min(least, Eigen::AngleAxisd(mountings[a].R.transpose() * mountings[b].R).angle());
  return 0.5 * least;
}
// half the smallest gap between two of the study's yaws (over the circle), at most kMaxYaw
double yaw_bound(const std::vector<double>& yaws) {
  double least = 2.0 * kMaxYaw;
  for (std::size_t a = 0; a < yaws.size(); ++a)
    for (std::size_t b = a + 1; b < yaws.size(); ++b) {
      const double d = std::abs(std::remainder(yaws[a] - yaws[b], 2.0 * M_PI));
      if (d > 1e-12) least = std::min(least, d);
    }
  return 0.5 * least;
}

StartBox start_box(const PreparedProblem& p, const Candidate& start_candidate) {
  const Vector3& start = start_candidate.p;
  StartBox b;
  auto add = [&](int axis) {
    b.axes.push_back(axis);
    b.lo.push_back(-1.0);
    b.hi.push_back(1.0);
  };
  if (std::isfinite(start_candidate.roll) && p.rolls.free) add(kRollAxis);
  if (p.study.search.mountings.size() > 1) {
    b.tilt = tilt_bound(p.study.search.mountings);
    if (b.tilt > 1e-9) add(kTiltX), add(kTiltY);
  }
  if (p.study.search.yaw.size() > 1 && !yaw_is_q1_offset(p.model)) {
    b.yaw = yaw_bound(p.study.search.yaw);
    if (b.yaw > 1e-9) add(kYawAxis);
  }
  const double h = p.grid.spacing;
  for (int k = 0; k < 3; ++k) {
    if (k == 2 && p.study.search.height) continue;
    const double lo = std::max(-1.0, (p.grid.region.min[k] - start[k]) / h);
    const double hi = std::min(1.0, (p.grid.region.max[k] - start[k]) / h);
    if (!(hi - lo > 1e-9)) continue;
    b.axes.push_back(k);
    b.lo.push_back(lo);
    b.hi.push_back(hi);
  }
  return b;
}

// X_CB's rotation of a start turned by `turn`: Rx(tilt x) Ry(tilt y) R_mount Rz(yaw + yaw offset)
Matrix3 turned_base(const PreparedProblem& p, const Candidate& start, const Vector3& turn) {
  const Matrix3 R0 = candidate_pose(p, start).linear();
  return (Eigen::AngleAxisd(turn[0], Vector3::UnitX()) * Eigen::AngleAxisd(turn[1], Vector3::UnitY())).toRotationMatrix() * R0 *
         Eigen::AngleAxisd(turn[2], Vector3::UnitZ()).toRotationMatrix();
}

// One start's local search: NLopt asks for the objective and then the constraint at each point, so a
// point's value is kept until the next point; the best valid point seen is the answer (never worse than
// the start, which is evaluated first).
class LocalSearch {
 public:
  LocalSearch(const PreparedProblem& p, const Objective& objective, const Candidate& start, EvaluationScratch& scratch,
              const std::atomic<bool>* stop)
      : p_(p), objective_(objective), start_(start), scratch_(scratch), stop_(stop), box_(start_box(p, start)) {}

  RefinedStart run(RefinedStart best, std::optional<Record>& record) {
    best_ = std::move(best);
    best_.at = start_;
    best_.at.point = -1;
    if (!box_.axes.empty()) optimise();
    if (error_) std::rethrow_exception(error_);
    record = std::move(best_record_);
    return best_;
  }

 private:
  void optimise() {
    const auto n = static_cast<unsigned>(box_.axes.size());
    std::unique_ptr<nlopt_opt_s, void (*)(nlopt_opt)> opt(nlopt_create(NLOPT_LN_COBYLA, n), nlopt_destroy);
    if (!opt) throw Error(ExitCode::kUnexpected, "NLopt could not make its COBYLA optimiser");
    const SearchSpec::Refine& spec = p_.study.search.refine;
    nlopt_set_lower_bounds(opt.get(), box_.lo.data());
    nlopt_set_upper_bounds(opt.get(), box_.hi.data());
    nlopt_set_min_objective(opt.get(), &LocalSearch::objective, this);
    nlopt_add_inequality_constraint(opt.get(), &LocalSearch::constraint, this, 0.0);
    nlopt_set_xtol_abs1(opt.get(), spec.tolerance_m / p_.grid.spacing);
    nlopt_set_maxeval(opt.get(), spec.max_evaluations);
    nlopt_set_initial_step1(opt.get(), 0.25);  // a quarter of a grid step
    std::vector<double> x(n, 0.0);
    double f = 0.0;
    const nlopt_result r = nlopt_optimize(opt.get(), x.data(), &f);
    best_.budget_spent = r == NLOPT_MAXEVAL_REACHED;
  }

  const PointValue& value(const double* x) {
    if (has_last_ && std::equal(last_x_.begin(), last_x_.end(), x)) return last_;
    last_x_.assign(x, x + box_.axes.size());
    has_last_ = true;
    Candidate c = start_;
    c.point = -1;
    Vector3 turn = Vector3::Zero();  // tilt about x, y and yaw (rad)
    for (std::size_t i = 0; i < box_.axes.size(); ++i) {
      const int axis = box_.axes[i];
      if (axis == kRollAxis) c.roll = start_.roll + x[i] * roll_step();
      else if (axis == kTiltX || axis == kTiltY) turn[axis - kTiltX] = x[i] * box_.tilt;
      else if (axis == kYawAxis) turn[2] = x[i] * box_.yaw;
      else c.p[axis] = start_.p[axis] + x[i] * p_.grid.spacing;
    }
    ++best_.evaluations;
    last_ = PointValue{};
    if (!admits(p_.study.search, p_.grid, c.p)) return last_;  // (a keep-out box or outside the polygon: nothing followed)
    std::shared_ptr<const BaseOrientation> base;
    if (!turn.isZero(0.0)) {
      base = std::make_shared<const BaseOrientation>(p_, turned_base(p_, start_, turn));
      c.base = base.get();
    }
    last_ = objective_.at(c, scratch_);
    if (last_.valid && last_.wear.ff < best_.wear.ff) {
      best_.at = c;
      best_.turn = turn;
      best_.base = base;
      best_.wear = last_.wear;
      best_.branch = last_.record ? last_.record->branch : std::string();
      best_record_ = last_.record;
    }
    return last_;
  }

  // NLopt's callbacks: no exception may cross NLopt, so one stops it and is thrown again after
  template <class F>
  static double guarded(void* self, F f) {
    auto* s = static_cast<LocalSearch*>(self);
    try {
      if (s->stop_ && s->stop_->load()) throw InterruptedError();
      return f(*s);
    } catch (...) {
      if (!s->error_) s->error_ = std::current_exception();
      return 0.0;
    }
  }
  static double objective(unsigned, const double* x, double*, void* self) {
    return guarded(self, [&](LocalSearch& s) {
      const PointValue& v = s.value(x);
      return v.valid ? v.wear.ff : s.start_ff_();
    });
  }
  static double constraint(unsigned, const double* x, double*, void* self) {
    return guarded(self, [&](LocalSearch& s) { return s.value(x).path_left; });
  }
  double start_ff_() const { return best_.start_ff; }
  double roll_step() const { return 2.0 * M_PI / static_cast<double>(p_.rolls.angles.size()); }

  const PreparedProblem& p_;
  const Objective& objective_;
  Candidate start_;
  EvaluationScratch& scratch_;
  const std::atomic<bool>* stop_;
  StartBox box_;
  RefinedStart best_;
  std::optional<Record> best_record_;
  std::vector<double> last_x_;
  bool has_last_ = false;
  PointValue last_;
  std::exception_ptr error_;
};

// The best valid candidates of distinct basins: by ff (ties by index), each not a grid neighbour (same
// mounting and yaw) of one taken before.
std::vector<long> choose_starts(const PreparedProblem& p, const std::vector<std::pair<double, long>>& ranked, int k) {
  const long per_point = static_cast<long>(p.study.search.mountings.size() * p.study.search.yaw.size());
  std::vector<long> starts;
  for (const std::pair<double, long>& entry : ranked) {
    const long c = entry.second;  // (not a structured binding: the lambda below captures it)
    if (static_cast<int>(starts.size()) >= k) break;
    const auto& i = p.grid.points[static_cast<std::size_t>(c / per_point)].index;
    const bool neighbour = std::any_of(starts.begin(), starts.end(), [&](long s) {
      if (s % per_point != c % per_point) return false;
      const auto& j = p.grid.points[static_cast<std::size_t>(s / per_point)].index;
      return std::abs(i[0] - j[0]) <= 1 && std::abs(i[1] - j[1]) <= 1 && std::abs(i[2] - j[2]) <= 1;
    });
    if (!neighbour) starts.push_back(c);
  }
  return starts;
}

// The ball's sample offsets (m) around a point: 26 directions (8 in a 2-D search) at 1/4 .. 4/4 of the
// step, by radius first.
std::vector<Vector3> ball_offsets(double step, bool planar) {
  std::vector<Vector3> out;
  for (int q = 1; q <= 4; ++q)
    for (int dz = planar ? 0 : -1; dz <= (planar ? 0 : 1); ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          out.push_back(Vector3(dx, dy, dz).normalized() * (step * q / 4.0));
        }
  return out;
}

// One refinement job: an objective (a trajectory or the task) and its statistics.
struct Job {
  std::optional<std::size_t> trajectory;  // none: the task
  Objective objective;
  Statistics* statistics;
  std::vector<std::pair<double, long>> ranked;  // valid candidates by ff
  std::vector<long> starts;
  std::optional<double> ff_reference;            // the reference's ff, valid
};

}  // namespace

void refine_results(SearchResults& r, const SearchOptions& options) {
  const PreparedProblem& p = *r.problem;
  const SearchSpec::Refine& spec = p.study.search.refine;
  if (!spec.enabled) return;
  const std::size_t T = p.trajectories.size();
  const long n = static_cast<long>(p.candidate_count());

  // the jobs: every trajectory, then the task, each from its valid candidates by ff
  std::vector<Job> jobs;
  for (std::size_t t = 0; t <= T; ++t) {
    const bool task = t == T;
    const std::optional<std::size_t> trajectory = task ? std::nullopt : std::optional<std::size_t>(t);
    Job job{trajectory, Objective(p, trajectory), task ? &r.task : &r.trajectories[t], {}, {}, {}};
    const CandidateResults& table = *r.candidates;
    for (long c = 0; c < n; ++c) {
      if (task ? !table.task_valid(c) : !table.valid(c, t)) continue;
      job.ranked.emplace_back(task ? table.task_ff(c) : table.ff(c, t), c);
    }
    std::sort(job.ranked.begin(), job.ranked.end());
    job.starts = choose_starts(p, job.ranked, spec.starts);
    if (!task && job.statistics->reference_record && job.statistics->reference_record->status == Rejection::kValid)
      job.ff_reference = job.statistics->reference_record->wear.ff;
    if (task && p.study.search.reference) {
      std::vector<const WearMetrics*> parts;
      std::vector<double> weights;
      for (std::size_t u = 0; u < T; ++u) {
        const auto& rr = r.trajectories[u].reference_record;
        if (rr && rr->status == Rejection::kValid) parts.push_back(&rr->wear);
        weights.push_back(p.trajectories[u].weight);
      }
      if (parts.size() == T) job.ff_reference = combine_work(parts, weights, p.tau_max, p.omega_max).ff;
    }
    jobs.push_back(std::move(job));
  }

  // every (job, start) alone in its own slot: the same bytes whatever the thread count
  struct Slot {
    std::size_t job;
    long start;
    RefinedStart out;
    std::optional<Record> record;
  };
  std::vector<Slot> slots;
  std::vector<long> starts;
  for (std::size_t j = 0; j < jobs.size(); ++j)
    for (long c : jobs[j].starts) slots.push_back({j, c, {}, {}}), starts.push_back(c);
  r.keep(starts);  // their full records, before the threads read them
  if (options.refining) options.refining(static_cast<long>(slots.size()));
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(std::max(1, r.threads)));
  tbb::enumerable_thread_specific<std::shared_ptr<EvaluationScratch>> scratch([&] { return std::make_shared<EvaluationScratch>(p); });
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, slots.size(), 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          Slot& s = slots[i];
          const Job& job = jobs[s.job];
          RefinedStart first;
          first.start_candidate = s.start;
          if (!job.trajectory) {
            first.wear = r.task_wear(s.start);
          } else {
            const Record& rec = r.record(s.start, *job.trajectory);
            first.wear = rec.wear;
            first.branch = rec.branch;
            s.record = rec;
          }
          first.start_ff = first.wear.ff;
          // a trajectory's start at its best sampled roll, refined with the position; the task's trajectories
          // each take their best sample at every point
          Candidate start = r.candidate(s.start);
          if (job.trajectory && p.rolls.free) start.roll = r.record(s.start, *job.trajectory).roll;
          LocalSearch search(p, job.objective, start, *scratch.local(), options.stop);
          std::optional<Record> refined_record;
          s.out = search.run(first, refined_record);
          if (refined_record) s.record = refined_record;
        }
      },
      tbb::simple_partitioner());
  if (options.stop && options.stop->load()) throw InterruptedError();

  // each job's refinement: its starts, the best of them
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (jobs[j].starts.empty()) continue;
    Refinement ref;
    for (Slot& s : slots) {
      if (s.job != j) continue;
      if (ref.starts.empty() || s.out.wear.ff < ref.refined().wear.ff) {
        ref.best = ref.starts.size();
        ref.record = s.record;
      }
      ref.starts.push_back(std::move(s.out));
    }
    if (!jobs[j].trajectory) ref.record.reset();
    jobs[j].statistics->refined = std::move(ref);
  }

  // the placement tolerance of each job's refined point: the ball's points, each in its own slot
  const auto ball_start = std::chrono::steady_clock::now();
  const std::vector<Vector3> ball = ball_offsets(p.grid.spacing, p.study.search.height.has_value());
  std::vector<PointValue> values(jobs.size() * ball.size());
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, values.size(), 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          const Job& job = jobs[i / ball.size()];
          if (!job.statistics->refined) continue;
          if (options.stop && options.stop->load()) return;
          const RefinedStart& best = job.statistics->refined->refined();
          Candidate c = best.at;
          c.p += ball[i % ball.size()];
          // (a turned base's dynamics data is one thread's: each point makes its own)
          std::optional<BaseOrientation> base;
          if (best.base) c.base = &base.emplace(p, best.base->R_CB);
          values[i] = job.objective.at(c, *scratch.local());
        }
      },
      tbb::simple_partitioner());
  if (options.stop && options.stop->load()) throw InterruptedError();
  r.times.tolerance = std::chrono::duration<double>(std::chrono::steady_clock::now() - ball_start).count();
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (!jobs[j].statistics->refined) continue;
    Refinement& ref = *jobs[j].statistics->refined;
    PlacementTolerance& tol = ref.tolerance;
    tol.radius = p.grid.spacing;
    tol.against_reference = jobs[j].ff_reference.has_value();
    tol.ff_lost = jobs[j].ff_reference ? *jobs[j].ff_reference : jobs[j].statistics->ff_mean;
    tol.ff_min = tol.ff_max = ref.refined().wear.ff;
    bool kept = ref.refined().wear.ff < tol.ff_lost;
    const std::size_t per_radius = ball.size() / 4;
    for (std::size_t b = 0; b < ball.size(); ++b) {
      const PointValue& v = values[j * ball.size() + b];
      ++tol.points;
      if (!v.valid) {
        ++tol.invalid;
        kept = false;
      } else {
        tol.ff_min = std::min(tol.ff_min, v.wear.ff);
        tol.ff_max = std::max(tol.ff_max, v.wear.ff);
        kept = kept && v.wear.ff < tol.ff_lost;
      }
      if ((b + 1) % per_radius == 0 && kept) tol.keeps_gain = ball[b].norm();
    }
  }
}

}  // namespace wearplace
