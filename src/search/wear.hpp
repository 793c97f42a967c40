#pragma once
// The joint-wear criterion of Kot et al. (2021), docs/conventions.md, The criterion:
//
//   W_j   = integral of |tau_j omega_j| dt            mechanical work of joint j, absolute value (J)
//   w_j   = W_j / (tau_mj omega_mj)                   relative wear factor (s)
//   A     = mean_j w_j                                 overall wear
//   sigma = sqrt(mean_j (w_j - A)^2)                   imbalance (population standard deviation)
//   ff    = sqrt(A^2 + sigma^2)                        fitness, lower is better (= RMS of w_j)
//
// plus what a designer weighs against it: mechanical energy (the integral of the positive power, summed
// over joints), peak |tau_j| / tau_mj, RMS torque, peak |omega_j| / omega_mj.

#include <vector>

#include "core/spatial.hpp"

namespace wearplace {

struct WearMetrics {
  VectorX W;                 // J
  VectorX w;                 // s
  double A = 0.0, sigma = 0.0, ff = 0.0;
  double energy = 0.0;       // J, sum over joints of the integral of max(tau omega, 0)
  VectorX peak_tau_ratio;    // max |tau_j| / tau_mj
  VectorX rms_tau;           // N m, sqrt(integral tau_j^2 dt / duration)
  VectorX peak_omega_ratio;  // max |omega_j| / omega_mj
  double duration = 0.0;     // s
};

// A, sigma and ff of relative wear factors w.
void summarise_wear(const VectorX& w, double& A, double& sigma, double& ff);

// Integrates samples in time order by the trapezoid rule on the actual sample times. No heap allocation
// per sample (it runs at every kinematic sample of every valid branch).
class WearIntegrator {
 public:
  // tau_max, omega_max: the normalisation of each joint (Kot et al., Table 1); both positive.
  WearIntegrator(const VectorX& tau_max, const VectorX& omega_max);
  void add(double t, const Eigen::Ref<const VectorX>& tau, const Eigen::Ref<const VectorX>& omega);
  // the same with omega_j = dq_j * s_dot (q' along the path times the path speed), made here with the
  // same product: the search's way, with no joint vector made per sample
  void add_path(double t, const double* tau, const double* dq, double s_dot);
  int samples() const { return samples_; }
  // ff of the work integrated so far: it only grows as samples are added (W_j never decreases), so it
  // is a lower bound of the final ff
  double partial_ff() const;
  WearMetrics finish() const;

 private:
  template <int N>
  void add_n(double t, const double* tau, const double* dq, double s_dot);
  JointVector tau_max_, omega_max_;
  JointVector W_, tau2_, peak_tau_, peak_omega_, last_abs_power_, last_tau_sq_;
  double energy_ = 0.0, t0_ = 0.0, last_t_ = 0.0, last_positive_ = 0.0;
  int samples_ = 0;
};

// Metrics of a task from its trajectories' work: combined W_j = sum_t weight_t W_jt, then w, A, sigma, ff
// as usual (the other fields are left empty).
WearMetrics combine_work(const std::vector<const WearMetrics*>& parts, const std::vector<double>& weights,
                         const VectorX& tau_max, const VectorX& omega_max);

// 100 (1 - ff_best / ff_other): the improvement of the best over another location, in percent.
double improvement_pct(double ff_best, double ff_other);

}  // namespace wearplace
