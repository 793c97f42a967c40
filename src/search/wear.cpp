#include "search/wear.hpp"

#include <algorithm>
#include <cmath>

namespace wearplace {

void summarise_wear(const VectorX& w, double& A, double& sigma, double& ff) {
  const double n = static_cast<double>(w.size());
  A = w.sum() / n;
  sigma = std::sqrt((w.array() - A).square().sum() / n);
  ff = std::sqrt(A * A + sigma * sigma);
}

WearIntegrator::WearIntegrator(const VectorX& tau_max, const VectorX& omega_max)
    : tau_max_(tau_max),
      omega_max_(omega_max),
      W_(VectorX::Zero(tau_max.size())),
      tau2_(VectorX::Zero(tau_max.size())),
      peak_tau_(VectorX::Zero(tau_max.size())),
      peak_omega_(VectorX::Zero(tau_max.size())),
      last_abs_power_(VectorX::Zero(tau_max.size())),
      last_tau_sq_(VectorX::Zero(tau_max.size())) {}

void WearIntegrator::add(double t, const Eigen::Ref<const VectorX>& tau, const Eigen::Ref<const VectorX>& omega) {
  add_path(t, tau.data(), omega.data(), 1.0);  // (omega_j * 1 is omega_j)
}

void WearIntegrator::add_path(double t, const double* tau, const double* dq, double s_dot) {
  if (W_.size() == 6) {
    add_n<6>(t, tau, dq, s_dot);
  } else {
    add_n<0>(t, tau, dq, s_dot);
  }
}

// N: the joint count where it is known when compiling (the loops unrolled), else 0. Plain loops over
// raw arrays with the inputs copied first (no aliasing of the sums): this runs at every kinematic sample
// of every valid branch. The last sample is kept as |tau_j omega_j| and tau_j^2, what the next
// trapezoid reads.
template <int N>
void WearIntegrator::add_n(double t, const double* tau_in, const double* dq, double s_dot) {
  constexpr int kMax = N > 0 ? N : kMaxJointVector;
  const int n = N > 0 ? N : static_cast<int>(W_.size());
  double tau[kMax], power[kMax], abs_power[kMax], tau_sq[kMax], abs_omega[kMax];
  double positive = 0.0;
  for (int j = 0; j < n; ++j) {
    tau[j] = tau_in[j];
    const double omega = dq[j] * s_dot;
    power[j] = tau[j] * omega;
    abs_power[j] = std::abs(power[j]);
    tau_sq[j] = tau[j] * tau[j];
    abs_omega[j] = std::abs(omega);
  }
  for (int j = 0; j < n; ++j) positive += power[j] > 0.0 ? power[j] : 0.0;  // in joint order
  double* W = W_.data();
  double* tau2 = tau2_.data();
  double* last_abs_power = last_abs_power_.data();
  double* last_tau_sq = last_tau_sq_.data();
  if (samples_ == 0) {
    t0_ = t;
  } else {
    const double h = 0.5 * (t - last_t_);  // (0.5 dt x is (0.5 dt) x)
    for (int j = 0; j < n; ++j) {
      W[j] += h * (abs_power[j] + last_abs_power[j]);
      tau2[j] += h * (tau_sq[j] + last_tau_sq[j]);
    }
    energy_ += h * (positive + last_positive_);
  }
  double* peak_tau = peak_tau_.data();
  double* peak_omega = peak_omega_.data();
  for (int j = 0; j < n; ++j) {
    peak_tau[j] = std::max(peak_tau[j], std::abs(tau[j]));
    peak_omega[j] = std::max(peak_omega[j], abs_omega[j]);
    last_abs_power[j] = abs_power[j];
    last_tau_sq[j] = tau_sq[j];
  }
  last_positive_ = positive;
  last_t_ = t;
  ++samples_;
}

double WearIntegrator::partial_ff() const {
  return std::sqrt((W_.array() / (tau_max_.array() * omega_max_.array())).square().sum() / static_cast<double>(W_.size()));
}

WearMetrics WearIntegrator::finish() const {
  WearMetrics m;
  m.W = W_;
  m.w = W_.array() / (tau_max_.array() * omega_max_.array());
  summarise_wear(m.w, m.A, m.sigma, m.ff);
  m.energy = energy_;
  m.duration = last_t_ - t0_;
  m.peak_tau_ratio = peak_tau_.array() / tau_max_.array();
  m.peak_omega_ratio = peak_omega_.array() / omega_max_.array();
  m.rms_tau = m.duration > 0 ? VectorX((tau2_.array() / m.duration).sqrt()) : VectorX(VectorX::Zero(W_.size()));
  return m;
}

WearMetrics combine_work(const std::vector<const WearMetrics*>& parts, const std::vector<double>& weights,
                         const VectorX& tau_max, const VectorX& omega_max) {
  WearMetrics m;
  m.W = VectorX::Zero(tau_max.size());
  for (std::size_t i = 0; i < parts.size(); ++i) m.W += weights[i] * parts[i]->W;
  m.w = m.W.array() / (tau_max.array() * omega_max.array());
  summarise_wear(m.w, m.A, m.sigma, m.ff);
  return m;
}

double improvement_pct(double ff_best, double ff_other) { return ff_other > 0 ? 100.0 * (1.0 - ff_best / ff_other) : 0.0; }

}  // namespace wearplace
