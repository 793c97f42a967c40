#include "path/profile.hpp"

#include <algorithm>
#include <cmath>

namespace wearplace {

namespace {

// appends a phase of constant acceleration a from speed v0 over `length` (skips empty ones)
void add_phase(std::vector<ProfilePhase>& phases, double& t, double& s, double v0, double v1, double a, double length) {
  if (length <= 0.0) return;
  double duration = 0.0;
  if (a == 0.0) {
    duration = length / v0;
  } else {
    duration = (v1 - v0) / a;
  }
  if (!(duration > 0.0)) return;
  phases.push_back({t, s, v0, a, duration});
  t += duration;
  s += length;
}

}  // namespace

SpeedProfile plan_profile(const std::vector<ProfileInterval>& intervals) {
  SpeedProfile profile;
  const std::size_t n = intervals.size();
  // boundary speeds: 0 at rest points, else the lower of the two limits
  std::vector<double> w(n + 1, 0.0);
  for (std::size_t k = 1; k < n; ++k)
    w[k] = intervals[k - 1].stop_after ? 0.0 : std::min(intervals[k - 1].max_speed, intervals[k].max_speed);
  // forward pass: what acceleration allows; backward pass: what braking allows
  for (std::size_t k = 0; k < n; ++k)
    w[k + 1] = std::min(w[k + 1], std::sqrt(w[k] * w[k] + 2.0 * intervals[k].max_accel * intervals[k].length));
  for (std::size_t k = n; k-- > 0;)
    w[k] = std::min(w[k], std::sqrt(w[k + 1] * w[k + 1] + 2.0 * intervals[k].max_accel * intervals[k].length));

  double t = 0.0, s = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const ProfileInterval& iv = intervals[k];
    const double a = iv.max_accel, L = iv.length, va = w[k], vb = w[k + 1];
    // peak speed of accelerate-then-brake within the interval, capped by its limit
    const double peak = std::min(iv.max_speed, std::sqrt(0.5 * (2.0 * a * L + va * va + vb * vb)));
    const double accel_len = std::max(0.0, (peak * peak - va * va) / (2.0 * a));
    const double decel_len = std::max(0.0, (peak * peak - vb * vb) / (2.0 * a));
    const double cruise_len = std::max(0.0, L - accel_len - decel_len);
    const double s_end = s + L;
    add_phase(profile.phases, t, s, va, peak, a, accel_len);
    add_phase(profile.phases, t, s, peak, peak, 0.0, cruise_len);
    add_phase(profile.phases, t, s, peak, vb, -a, decel_len);
    s = s_end;  // no drift from rounding of the phase lengths
  }
  profile.duration = t;
  profile.length = s;
  return profile;
}

SpeedProfile::State SpeedProfile::at(double t) const {
  if (phases.empty()) return {};
  if (t <= 0.0) return {0.0, 0.0, phases.front().a};
  if (t >= duration) return {length, 0.0, phases.back().a};
  // last phase that starts at or before t, where a start within 1e-9 s counts as reached: at a phase
  // change the new phase's acceleration is used, whatever rounding put t a hair before it (samples at
  // k dt land exactly on phase changes, and the acceleration jumps there)
  const auto it = std::upper_bound(phases.begin(), phases.end(), t,
                                   [](double time, const ProfilePhase& p) { return time + 1e-9 < p.t0; });
  const ProfilePhase& p = *(it - 1);
  const double tau = std::max(0.0, std::min(t - p.t0, p.duration));
  return {p.s0 + p.v0 * tau + 0.5 * p.a * tau * tau, p.v0 + p.a * tau, p.a};
}

double SpeedProfile::time_at(double s) const {
  if (phases.empty() || s <= 0.0) return 0.0;
  if (s >= length) return duration;
  const auto it = std::upper_bound(phases.begin(), phases.end(), s,
                                   [](double value, const ProfilePhase& p) { return value < p.s0; });
  const ProfilePhase& p = *(it - 1);
  const double ds = s - p.s0;
  // tau from s0 + v0 tau + a tau^2 / 2 = s, in the form that is stable for v0 = 0 and a = 0
  const double root = std::sqrt(std::max(0.0, p.v0 * p.v0 + 2.0 * p.a * ds));
  return p.t0 + (p.v0 + root > 0.0 ? 2.0 * ds / (p.v0 + root) : 0.0);
}

}  // namespace wearplace
