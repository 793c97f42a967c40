#include "measure/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "core/text.hpp"
#include "kinematics/forward_kinematics.hpp"

namespace wearplace {

namespace {

// the TCP's linear and angular speed at every sample of a joint motion (base frame)
struct SpeedSignal {
  std::vector<double> v, w;
};

SpeedSignal tcp_speeds(const RobotModel& model, const Vector3& p_TipTcp, const std::vector<VectorX>& q, const std::vector<VectorX>& qd) {
  KinematicsData data(model);
  Jacobian J(6, model.dof());
  SpeedSignal s;
  for (std::size_t i = 0; i < q.size(); ++i) {
    calc_forward_kinematics(model, q[i], data);
    calc_tip_jacobian(model, data, p_TipTcp, J);
    const Eigen::Matrix<double, 6, 1> x = J * qd[i];
    s.v.push_back(x.head<3>().norm());
    s.w.push_back(x.tail<3>().norm());
  }
  return s;
}

// where time x falls among ascending sample times: the sample before it and the fraction to the next
// (clamped to the first and last samples)
struct Bracket {
  std::size_t k = 0;
  double f = 0.0;
};
Bracket bracket(const std::vector<double>& t, double x) {
  if (x <= t.front()) return {0, 0.0};
  if (x >= t.back()) return {t.size() - 2, 1.0};
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1;
  return {k, (x - t[k]) / (t[k + 1] - t[k])};
}
double lerp(const std::vector<double>& y, const Bracket& b) { return y[b.k] + (y[b.k + 1] - y[b.k]) * b.f; }
VectorX lerp(const std::vector<VectorX>& y, const Bracket& b) { return y[b.k] + (y[b.k + 1] - y[b.k]) * b.f; }

double square(double x) { return x * x; }

// The log lined up with the simulation, one phase after the other: the speeds of both, a scan of every
// offset on the log's step, the runs picked from the scan's minima, each run's shift refined, and the
// criterion measured over the runs.
class LogAlignment {
 public:
  LogAlignment(const RobotModel& model, const Pose& X_TipTcp, const SimulatedMotion& sim, const RtdeLog& log, const CompareOptions& o,
               const std::string& what)
      : model_(model), sim_(sim), log_(log), o_(o), what_(what) {
    const Vector3 p = X_TipTcp.translation();
    sim_speed_ = tcp_speeds(model, p, sim.q, sim.qd);
    log_speed_ = tcp_speeds(model, p, log.q, log.qd);
    v_scale_ = std::max(*std::max_element(sim_speed_.v.begin(), sim_speed_.v.end()), 1e-3);
    w_scale_ = std::max(*std::max_element(sim_speed_.w.begin(), sim_speed_.w.end()), 0.1);
    duration_ = sim.t.back();
    step_ = log.median_step();
  }

  // every offset on the log's step at which the whole trajectory fits in the log (and its window)
  void scan() {
    lo_ = std::max(log_.t.front(), o_.window_from);
    hi_ = std::min(log_.t.back(), o_.window_to) - duration_;
    const double span = std::min(log_.t.back(), o_.window_to) - std::max(log_.t.front(), o_.window_from);
    if (hi_ < lo_)
      throw InputError(Problem{{log_.file, 0, 0, {}},
                               fmt::format("the log{} spans {:.3f} s, shorter than {}'s {:.3f} s", std::isfinite(o_.window_from) || std::isfinite(o_.window_to) ? "'s window" : "",
                                           std::max(span, 0.0), what_, duration_),
                               "record the whole trajectory (the paper runs it five times in a row)"});
    // a few hundred of the simulation's samples suffice to tell where the runs are
    const std::size_t every = std::max<std::size_t>(1, sim_.t.size() / 400);
    for (std::size_t i = 0; i < sim_.t.size(); i += every) coarse_.push_back(i);
    const long n = static_cast<long>(std::floor((hi_ - lo_) / step_)) + 1;
    for (long m = 0; m < n; ++m) {
      const double tau = lo_ + static_cast<double>(m) * step_;
      offsets_.push_back(tau);
      mismatch_.push_back(speed_mismatch(tau, coarse_));
    }
  }

  // the scan's local minima within the match limit, best first, that do not overlap one another
  void pick_runs() {
    std::vector<std::size_t> minima;
    for (std::size_t m = 0; m < offsets_.size(); ++m) {
      const bool left = m == 0 || mismatch_[m] <= mismatch_[m - 1];
      const bool right = m + 1 == offsets_.size() || mismatch_[m] <= mismatch_[m + 1];
      if (left && right && mismatch_[m] <= o_.match_limit) minima.push_back(m);
    }
    std::stable_sort(minima.begin(), minima.end(), [&](std::size_t a, std::size_t b) { return mismatch_[a] < mismatch_[b]; });
    for (std::size_t m : minima) {
      if (o_.repetitions > 0 && static_cast<int>(starts_.size()) == o_.repetitions) break;
      const bool apart = std::all_of(starts_.begin(), starts_.end(), [&](double s) { return std::abs(s - offsets_[m]) >= 0.8 * duration_; });
      if (apart) starts_.push_back(offsets_[m]);
    }
    std::sort(starts_.begin(), starts_.end());
    if (starts_.empty()) {
      const std::size_t best = static_cast<std::size_t>(std::min_element(mismatch_.begin(), mismatch_.end()) - mismatch_.begin());
      throw InputError(Problem{{log_.file, 0, 0, {}},
                               fmt::format("no stretch of the log follows {}: the TCP speeds differ from the simulation's by {:.0f} % at best "
                                           "(at t = {:.3f} s), over the {:.0f} % a run may differ",
                                           what_, 100 * mismatch_[best], offsets_[best], 100 * o_.match_limit),
                               "is it a recording of another path, or at another speed? compare it with its own trajectory"});
    }
    if (o_.repetitions > 0 && static_cast<int>(starts_.size()) < o_.repetitions)
      throw InputError(Problem{{log_.file, 0, 0, "--repetitions"},
                               fmt::format("--repetitions {}: the log holds {} of {} (at t = {})", o_.repetitions, count_of(static_cast<long>(starts_.size()), "run"),
                                           what_, join_numbers(starts_)),
                               "give the number of runs the log holds, or leave --repetitions out to take every run found"});
  }

  // each run's shift to a fraction of a sample: on the joint positions where they match, else on the
  // speeds; then its measured wear
  void refine_and_measure(const VectorX& tau_max, const VectorX& omega_max, Comparison& c) {
    std::vector<std::size_t> every(sim_.t.size());
    std::iota(every.begin(), every.end(), 0);
    VectorX W_sum = VectorX::Zero(model_.dof());
    const int n = model_.dof();
    VectorX tau_err2 = VectorX::Zero(n), omega_err2 = VectorX::Zero(n);
    double q_err2 = 0.0;
    long error_samples = 0, q_samples = 0;
    for (double start : starts_) {
      const bool matches = q_rms(start) <= o_.location_limit;
      const auto cost = [&](double tau) { return matches ? q_rms(tau) : speed_mismatch(tau, every); };
      const double tau = golden_minimum(cost, std::max(lo_, start - 1.5 * step_), std::min(hi_, start + 1.5 * step_));
      MeasuredRun run;
      run.start = tau;
      run.end = tau + duration_;
      run.speed_mismatch = speed_mismatch(tau, every);
      run.q_rms = q_rms(tau);
      q_err2 += square(run.q_rms) * static_cast<double>(sim_.t.size());
      q_samples += static_cast<long>(sim_.t.size());
      WearIntegrator integrator(tau_max, omega_max);
      const bool first = c.runs.empty();
      const auto add = [&](double t_log, const VectorX& tau_log, const VectorX& qd_log) {
        integrator.add(t_log - tau, tau_log, qd_log);
        const Bracket s = bracket(sim_.t, t_log - tau);
        const VectorX tau_sim = lerp(sim_.tau, s);
        tau_err2 += (tau_log - tau_sim).array().square().matrix();
        omega_err2 += (qd_log - lerp(sim_.qd, s)).array().square().matrix();
        ++error_samples;
        if (first) {
          c.t.push_back(t_log - tau);
          c.tau_sim.push_back(tau_sim);
          c.tau_real.push_back(tau_log);
        }
      };
      const Bracket b0 = bracket(log_.t, run.start), b1 = bracket(log_.t, run.end);
      add(run.start, lerp(log_.tau, b0), lerp(log_.qd, b0));
      for (std::size_t k = b0.k + 1; k <= b1.k; ++k)
        if (log_.t[k] > run.start && log_.t[k] < run.end) {
          add(log_.t[k], log_.tau[k], log_.qd[k]);
          ++run.samples;
        }
      add(run.end, lerp(log_.tau, b1), lerp(log_.qd, b1));
      run.wear = integrator.finish();
      W_sum += run.wear.W;
      c.runs.push_back(std::move(run));
    }
    const double runs = static_cast<double>(c.runs.size());
    c.real.W = W_sum / runs;
    c.real.w = (c.real.W.array() / (tau_max.array() * omega_max.array())).matrix();
    summarise_wear(c.real.w, c.real.A, c.real.sigma, c.real.ff);
    c.real.duration = duration_;
    c.rms_tau_error = (tau_err2 / static_cast<double>(error_samples)).cwiseSqrt();
    c.rms_omega_error = (omega_err2 / static_cast<double>(error_samples)).cwiseSqrt();
    c.q_rms = std::sqrt(q_err2 / static_cast<double>(q_samples));
    c.same_location = c.q_rms <= o_.location_limit;
  }

  double step() const { return step_; }

 private:
  // RMS over the simulation's samples `at` of the TCP speed differences, each on its own scale
  double speed_mismatch(double tau, const std::vector<std::size_t>& at) const {
    double sum = 0.0;
    for (std::size_t i : at) {
      const Bracket b = bracket(log_.t, sim_.t[i] + tau);
      sum += square((lerp(log_speed_.v, b) - sim_speed_.v[i]) / v_scale_) + square((lerp(log_speed_.w, b) - sim_speed_.w[i]) / w_scale_);
    }
    return std::sqrt(sum / static_cast<double>(at.size()));
  }

  // RMS over every simulated sample and joint of the log's joint positions at shift tau against the
  // simulation's (revolute joints' differences wrapped into (-pi, pi]: a turn more is the same pose)
  double q_rms(double tau) const {
    double sum = 0.0;
    const int n = model_.dof();
    for (std::size_t i = 0; i < sim_.t.size(); ++i) {
      const VectorX q = lerp(log_.q, bracket(log_.t, sim_.t[i] + tau));
      for (int j = 0; j < n; ++j) {
        double d = q[j] - sim_.q[i][j];
        if (model_.joints[static_cast<std::size_t>(j)].is_revolute()) d = std::remainder(d, 2 * M_PI);
        sum += d * d;
      }
    }
    return std::sqrt(sum / static_cast<double>(sim_.t.size() * static_cast<std::size_t>(n)));
  }

  template <class F>
  static double golden_minimum(const F& f, double a, double b) {
    const double r = (std::sqrt(5.0) - 1) / 2;
    double x1 = b - r * (b - a), x2 = a + r * (b - a), f1 = f(x1), f2 = f(x2);
    for (int i = 0; i < 40 && b - a > 1e-7; ++i) {
      if (f1 <= f2) {
        b = x2, x2 = x1, f2 = f1, x1 = b - r * (b - a), f1 = f(x1);
      } else {
        a = x1, x1 = x2, f1 = f2, x2 = a + r * (b - a), f2 = f(x2);
      }
    }
    return f1 <= f2 ? x1 : x2;
  }

  static std::string join_numbers(const std::vector<double>& v) {
    std::string s;
    for (double x : v) s += fmt::format("{}{:.3f} s", s.empty() ? "" : ", ", x);
    return s;
  }

  const RobotModel& model_;
  const SimulatedMotion& sim_;
  const RtdeLog& log_;
  const CompareOptions& o_;
  std::string what_;
  SpeedSignal sim_speed_, log_speed_;
  double v_scale_ = 1.0, w_scale_ = 1.0, duration_ = 0.0, step_ = 0.0, lo_ = 0.0, hi_ = 0.0;
  std::vector<std::size_t> coarse_;
  std::vector<double> offsets_, mismatch_, starts_;
};

}  // namespace

Comparison compare_with_log(const RobotModel& model, const Pose& X_TipTcp, const SimulatedMotion& sim, const RtdeLog& log,
                            const VectorX& tau_max, const VectorX& omega_max, const CompareOptions& options, const std::string& what) {
  Comparison c;
  LogAlignment alignment(model, X_TipTcp, sim, log, options, what);
  c.log_step = alignment.step();
  for (std::size_t k = 1; k < log.t.size(); ++k) {
    const double step = log.t[k] - log.t[k - 1];
    if (step > 1.5 * c.log_step) ++c.gaps;
    c.largest_gap = std::max(c.largest_gap, step);
  }
  alignment.scan();
  alignment.pick_runs();
  alignment.refine_and_measure(tau_max, omega_max, c);
  if (!c.same_location)
    c.warnings.push_back(fmt::format("the log's joint positions are {:.3g} rad RMS from the simulation's at this location (over {:.3g} rad): "
                                     "is it a recording of another location or branch? the ratio then compares two different motions",
                                     c.q_rms, options.location_limit));
  for (std::size_t r = 0; r < c.runs.size(); ++r)
    if (c.runs[r].speed_mismatch > 0.1)
      c.warnings.push_back(fmt::format("run {} (t = {:.3f} s) follows the simulated TCP speeds only within {:.0f} %: the controller's timing "
                                       "differs from the simulation's",
                                       r + 1, c.runs[r].start, 100 * c.runs[r].speed_mismatch));
  if (c.gaps > 0)
    c.warnings.push_back(fmt::format("{} in the log (the longest {:.1f} ms, against a step of {:.1f} ms): dropped samples, bridged by the "
                                     "trapezoid rule",
                                     count_of(c.gaps, "gap"), 1e3 * c.largest_gap, 1e3 * c.log_step));
  return c;
}

double rank_correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = a.size();
  if (n < 2 || b.size() != n) return NAN;
  const auto ranks = [n](const std::vector<double>& x) {
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return x[i] < x[j]; });
    std::vector<double> r(n);
    for (std::size_t i = 0; i < n;) {
      std::size_t j = i;
      while (j + 1 < n && x[order[j + 1]] == x[order[i]]) ++j;
      for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j) + 1;
      i = j + 1;
    }
    return r;
  };
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double mean = 0.5 * static_cast<double>(n + 1);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += square(ra[i] - mean);
    sbb += square(rb[i] - mean);
  }
  if (saa == 0 || sbb == 0) return NAN;
  return sab / std::sqrt(saa * sbb);
}

}  // namespace wearplace
