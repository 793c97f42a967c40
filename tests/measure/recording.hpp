#pragma once
// Recordings of the real robot written by the tests themselves (no robot here): a simulation at a known
// location, resampled the way a UR controller logs it over RTDE, with its flaws: sample times off by up to
// a millisecond, dropped samples, measurement noise, a lead-in and pauses with a return move between
// repeated runs, and torques scaled as a real robot's differ from the model's.

#include <cmath>
#include <optional>
#include <random>
#include <string>

#include <fmt/format.h>

#include "kinematics/forward_kinematics.hpp"
#include "search/evaluate.hpp"

namespace wearplace::testing {

struct Recording {
  double clock_start = 1000.0;  // s: the controller's clock at the first sample
  double first_run = 1003.2117; // s: where the first run starts (the time shift to recover)
  int runs = 5;
  double pause = 1.5;           // s between runs: half held, half a return move to the start
  double step = 0.008;          // s, 125 Hz
  double jitter = 0.001;        // s, uniform
  double drop = 0.01;           // share of samples left out
  double tau_scale = 1.0;       // the real robot's torques against the model's
  double tau_noise = 0.02, qd_noise = 0.002, q_noise = 1e-5;  // standard deviations
  double torque_constant = 0.125;  // N m per A, for the actual_current columns
  bool spaces = false;          // the RTDE record example's layout, else ur_rtde's CSV
  unsigned seed = 7;
  // with a model: actual_TCP_pose too (its TCP X_TipTcp, in the robot's base frame, from q)
  const RobotModel* model = nullptr;
  Pose X_TipTcp = Pose::Identity();
};

// the series at time s of its own clock (linear between samples, clamped)
inline void state_at(const Series& m, double s, VectorX& q, VectorX& qd, VectorX& tau) {
  std::size_t k = 0;
  while (k + 2 < m.t.size() && m.t[k + 1] < s) ++k;
  const double f = std::clamp((s - m.t[k]) / (m.t[k + 1] - m.t[k]), 0.0, 1.0);
  q = m.q[k] + (m.q[k + 1] - m.q[k]) * f;
  qd = m.qd[k] + (m.qd[k + 1] - m.qd[k]) * f;
  tau = m.tau[k] + (m.tau[k + 1] - m.tau[k]) * f;
}

// The log of `r.runs` runs of `m` (a simulation, finer than the log), as the text of a file.
inline std::string record(const Series& m, const Recording& r) {
  std::mt19937 rng(r.seed);
  std::uniform_real_distribution<double> jitter(-r.jitter, r.jitter), coin(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = static_cast<int>(m.q.front().size());
  const double T = m.t.back();
  const double end = r.first_run + r.runs * T + (r.runs - 1) * r.pause + 1.0;
  const char sep = r.spaces ? ' ' : ',';
  std::string out = "timestamp";
  for (const char* field : {"actual_q", "actual_qd", "target_moment", "actual_current"})
    for (int j = 0; j < n; ++j) out += fmt::format("{}{}_{}", sep, field, j);
  if (r.model)
    for (int j = 0; j < 6; ++j) out += fmt::format("{}actual_TCP_pose_{}", sep, j);
  out += "\n";
  std::optional<KinematicsData> fk;
  if (r.model) fk.emplace(*r.model);
  VectorX q, qd, tau, q_end, qd_end, tau_end, q0, qd0, tau0;
  state_at(m, 0.0, q0, qd0, tau0);
  state_at(m, T, q_end, qd_end, tau_end);
  for (long k = 0;; ++k) {
    const double t = r.clock_start + static_cast<double>(k) * r.step + jitter(rng);
    if (t > end) break;
    if (coin(rng) < r.drop) continue;
    const double since = t - r.first_run;
    const int run = since < 0 ? -1 : static_cast<int>(std::floor(since / (T + r.pause)));
    const double in_run = since - run * (T + r.pause);
    if (run < 0) {
      q = q0, qd = VectorX::Zero(n), tau = tau0;
    } else if (run < r.runs && in_run <= T) {
      state_at(m, in_run, q, qd, tau);
    } else if (run >= r.runs - 1 || in_run - T < r.pause / 2) {
      q = q_end, qd = VectorX::Zero(n), tau = tau_end;
    } else {  // the return move: a smooth step from the end back to the start
      const double d = r.pause / 2, x = (in_run - T - r.pause / 2) / d;
      const double s = x * x * (3 - 2 * x), ds = 6 * x * (1 - x) / d;
      q = q_end + (q0 - q_end) * s;
      qd = (q0 - q_end) * ds;
      tau = tau_end + (tau0 - tau_end) * s;
    }
    out += fmt::format("{:.6f}", t);
    for (int j = 0; j < n; ++j) out += fmt::format("{}{:.9g}", sep, q[j] + r.q_noise * normal(rng));
    for (int j = 0; j < n; ++j) out += fmt::format("{}{:.9g}", sep, qd[j] + r.qd_noise * normal(rng));
    VectorX real(n);
    for (int j = 0; j < n; ++j) real[j] = r.tau_scale * tau[j] + r.tau_noise * normal(rng);
    for (int j = 0; j < n; ++j) out += fmt::format("{}{:.9g}", sep, real[j]);
    for (int j = 0; j < n; ++j) out += fmt::format("{}{:.9g}", sep, real[j] / r.torque_constant);
    if (r.model) {
      calc_forward_kinematics(*r.model, q, *fk);
      const Pose X = fk->X_RTip * r.X_TipTcp;
      const Eigen::AngleAxisd aa(X.linear());
      const Vector3 rv = aa.axis() * aa.angle();
      for (double x : {X.translation().x(), X.translation().y(), X.translation().z(), rv.x(), rv.y(), rv.z()}) out += fmt::format("{}{:.9g}", sep, x);
    }
    out += "\n";
  }
  return out;
}

}  // namespace wearplace::testing
