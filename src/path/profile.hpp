#pragma once
// Time parameterisation along the path: a trapezoidal speed profile s(t) from rest to rest over each
// run of tangent-continuous pieces, under a piecewise-constant speed limit and acceleration limit.
// Exact: every phase has constant acceleration, so s, sdot and sddot are closed-form.

#include <vector>

namespace wearplace {

// One constant-acceleration phase: s(t) = s0 + v0 (t - t0) + a (t - t0)^2 / 2 for t in [t0, t0 + T].
struct ProfilePhase {
  double t0 = 0.0, s0 = 0.0, v0 = 0.0, a = 0.0, duration = 0.0;
  double end_time() const { return t0 + duration; }
  double end_s() const { return s0 + v0 * duration + 0.5 * a * duration * duration; }
};

// One interval of the path with its limits: the speed limit applies over [s0, s0 + length].
struct ProfileInterval {
  double length = 0.0;     // m
  double max_speed = 0.0;  // m/s, > 0
  double max_accel = 0.0;  // m/s^2, > 0
  bool stop_after = false; // the TCP comes to rest at the end (a sharp corner, or the end of the path)
};

struct SpeedProfile {
  std::vector<ProfilePhase> phases;  // consecutive in time and in s
  double duration = 0.0;
  double length = 0.0;

  struct State {
    double s = 0.0, sd = 0.0, sdd = 0.0;
  };
  State at(double t) const;       // clamped to [0, duration]
  double time_at(double s) const;  // the first time the TCP is at s
};

// The fastest trapezoidal profile that starts and ends at rest, stops where asked, and keeps
// |sdot| <= max_speed and |sddot| <= max_accel of every interval.
SpeedProfile plan_profile(const std::vector<ProfileInterval>& intervals);

}  // namespace wearplace
