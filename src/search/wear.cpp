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
      last_power_(VectorX::Zero(tau_max.size())),
      last_tau_(VectorX::Zero(tau_max.size())) {}

void WearIntegrator::add(double t, const Eigen::Ref<const VectorX>& tau, const Eigen::Ref<const VectorX>& omega) {
  const JointVector power = tau.cwiseProduct(omega);
  const double positive = power.array().max(0.0).sum();
  if (samples_ == 0) {
    t0_ = t;
  } else {
    const double dt = t - last_t_;
    W_.array() += 0.5 * dt * (power.array().abs() + last_power_.array().abs());
    tau2_.array() += 0.5 * dt * (tau.array().square() + last_tau_.array().square());
    energy_ += 0.5 * dt * (positive + last_positive_);
  }
  peak_tau_ = peak_tau_.cwiseMax(tau.cwiseAbs());
  peak_omega_ = peak_omega_.cwiseMax(omega.cwiseAbs());
  last_power_ = power;
  last_tau_ = tau;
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
