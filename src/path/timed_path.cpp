#include "path/timed_path.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

namespace wearplace {

namespace {

// quintic smootherstep h(u) = 10u^3 - 15u^4 + 6u^5: h' and h'' vanish at both ends, so the angular
// velocity is continuous (zero at each waypoint) and the angular acceleration finite
struct Smooth {
  double h, dh, ddh;
};
Smooth smootherstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  const double u2 = u * u, u3 = u2 * u;
  return {u3 * (10.0 - 15.0 * u + 6.0 * u2), 30.0 * u2 * (1.0 - u) * (1.0 - u), 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u)};
}
constexpr double kMaxDh = 15.0 / 8.0;            // max h' at u = 1/2
const double kMaxDdh = 10.0 / std::sqrt(3.0);    // max |h''| at u = 1/2 -+ sqrt(3)/6

// second-order jets: value and first and second derivatives with respect to s (exact arithmetic)
struct Jet {
  double v = 0, d = 0, dd = 0;
};
Jet operator+(Jet a, Jet b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
Jet operator-(Jet a, Jet b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
Jet operator*(Jet a, Jet b) { return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2 * a.d * b.d + a.v * b.dd}; }
Jet reciprocal_sqrt(Jet a) {
  // f = a^(-1/2): f' = -a'/(2 a^(3/2)), f'' = 3 a'^2 / (4 a^(5/2)) - a'' / (2 a^(3/2))
  const double f = 1.0 / std::sqrt(a.v);
  const double f3 = f * f * f;
  return {f, -0.5 * a.d * f3, 0.75 * a.d * a.d * f3 * f * f - 0.5 * a.dd * f3};
}
using JetVec = std::array<Jet, 3>;
Jet dot(const JetVec& a, const JetVec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
JetVec cross(const JetVec& a, const JetVec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
JetVec scale(const JetVec& a, Jet k) { return {a[0] * k, a[1] * k, a[2] * k}; }

Vector3 vee_skew(const Matrix3& M) {
  return {0.5 * (M(2, 1) - M(1, 2)), 0.5 * (M(0, 2) - M(2, 0)), 0.5 * (M(1, 0) - M(0, 1))};
}

// Where on an arc of length L the tool's tangent is taken: sigma(s) = s between two ramps of length l;
// in a ramp sigma' rises from 0 to 1 (f(x) = 18x^2 - 32x^3 + 15x^4, x = s / l, whose integral over [0, 1]
// is 1, so sigma(l) = l; f' = 0 at both ends, so the angular acceleration is continuous too). The tool
// x axis is exact between the ramps and lags the tangent by at most 0.2 l of arc length inside them;
// the turn rate peaks at 1.51 times the arc's.
struct Warp {
  double sigma, d, dd;
};
Warp arc_warp(double s, double L, double l) {
  auto ramp = [&](double u) {  // u: distance from the arc's nearer end, in [0, l]
    const double x = u / l, x2 = x * x;
    return Warp{l * x2 * x * (6.0 - 8.0 * x + 3.0 * x2), x2 * (18.0 - 32.0 * x + 15.0 * x2),
                x * (36.0 - 96.0 * x + 60.0 * x2) / l};
  };
  if (s <= l) return ramp(std::max(s, 0.0));
  if (s >= L - l) {
    const Warp w = ramp(std::max(L - s, 0.0));
    return {L - w.sigma, w.d, -w.dd};
  }
  return {s, 1.0, 0.0};
}

double ramp_length(const PathPiece& piece, double tangent_ramp) { return std::min(tangent_ramp, piece.length / 3.0); }

// tool frame with x along the (ramped) tangent and z as close to `down` as possible, with s-derivatives
void follow_tangent(const PathPiece& piece, double s_local, double tangent_ramp, const Vector3& down, Matrix3& R,
                    Vector3& w_s, Vector3& dw_s) {
  JetVec x, d;
  Vector3 t = piece.dir, dt = Vector3::Zero(), ddt = Vector3::Zero();
  if (piece.kind == PathPiece::Kind::kArc) {
    const Warp w = arc_warp(s_local, piece.length, ramp_length(piece, tangent_ramp));
    const PathPiece::Point pt = piece.at(w.sigma);
    t = pt.d1;
    dt = pt.d2 * w.d;
    ddt = pt.d3 * (w.d * w.d) + pt.d2 * w.dd;
  }
  for (int i = 0; i < 3; ++i) {
    x[i] = {t[i], dt[i], ddt[i]};
    d[i] = {down[i], 0.0, 0.0};
  }
  const Jet dx = dot(d, x);
  JetVec z_raw;
  for (int i = 0; i < 3; ++i) z_raw[i] = d[i] - dx * x[i];
  const JetVec z = scale(z_raw, reciprocal_sqrt(dot(z_raw, z_raw)));
  const JetVec y = cross(z, x);
  Matrix3 R0, R1, R2;
  for (int i = 0; i < 3; ++i) {
    R0.row(i) << x[i].v, y[i].v, z[i].v;
    R1.row(i) << x[i].d, y[i].d, z[i].d;
    R2.row(i) << x[i].dd, y[i].dd, z[i].dd;
  }
  R = R0;
  w_s = vee_skew(R1 * R0.transpose());
  dw_s = vee_skew(R2 * R0.transpose());  // (R' R^T)' = R'' R^T + R' R'^T, the second term symmetric
}

[[noreturn]] void fail(const SourceLocation& where, const std::string& what, const std::string& hint) {
  throw InputError(Problem{where, what, hint});
}

}  // namespace

GeometricPoint TimedPath::orientation_at(double s, const PathPiece::Point& point) const {
  GeometricPoint g{point.p, point.d1, point.d2, Matrix3::Identity(), Vector3::Zero(), Vector3::Zero()};
  if (windows_.empty()) {
    const PathPiece& piece = geometry_.pieces[geometry_.piece_at(s)];
    follow_tangent(piece, std::clamp(s - piece.s0, 0.0, piece.length), spec_.orientation.tangent_ramp,
                   spec_.orientation.down_C, g.R, g.w_s, g.dw_s);
    return g;
  }
  // the window that holds s (windows tile [0, L])
  auto it = std::upper_bound(windows_.begin(), windows_.end(), s, [](double v, const Window& w) { return v < w.s_a; });
  const Window& w = *(it == windows_.begin() ? it : it - 1);
  const double span = w.s_b - w.s_a;
  const Smooth h = smootherstep(span > 0 ? (s - w.s_a) / span : 1.0);
  g.R = w.R_a * Eigen::AngleAxisd(w.theta * h.h, w.axis_T).toRotationMatrix();
  if (w.theta != 0.0 && span > 0) {
    const Vector3 axis_C = w.R_a * w.axis_T;  // a fixed axis, the same in C before and after
    g.w_s = axis_C * (w.theta * h.dh / span);
    g.dw_s = axis_C * (w.theta * h.ddh / (span * span));
  }
  return g;
}

TimedPath TimedPath::build(const PathSpec& spec, Diagnostics* diagnostics) {
  TimedPath path;
  path.spec_ = spec;
  const TimingSpec& timing = spec.timing;
  if (!(timing.speed > 0) || !(timing.accel > 0) || !(timing.angular_speed > 0) || !(timing.angular_accel > 0))
    fail(spec.where, "speed, acceleration and angular limits must be positive", "check the 'timing' values");
  path.geometry_ = build_geometry(spec);
  const PathGeometry& g = path.geometry_;

  // orientation: windows between consecutive waypoints, or the tangent
  if (spec.orientation.kind == OrientationSpec::Kind::kFollowTangent) {
    for (std::size_t k = 0; k < g.smooth_join.size(); ++k)
      if (!g.smooth_join[k])
        fail(spec.segments[static_cast<std::size_t>(g.pieces[k + 1].segment)].where,
             "follow_tangent needs a tangent-continuous path, but the direction jumps where this segment starts",
             "add a blend at the corner (blend_radius) or give the orientation explicitly");
    for (const SegmentSpec& seg : spec.segments)
      if (seg.R_end) fail(seg.where, "a waypoint orientation on a path that follows the tangent", "remove one of them");
  } else {
    if (spec.orientation.kind == OrientationSpec::Kind::kNone)
      fail(spec.where, "no TCP orientation given",
           "add 'orientation' with rpy_deg: [r, p, y], quaternion: [x, y, z, w], or follow_tangent: true");
    Matrix3 R = spec.orientation.R_CT;
    for (std::size_t i = 0; i < spec.segments.size(); ++i) {
      Window w;
      w.s_a = g.waypoint_s[i];
      w.s_b = g.waypoint_s[i + 1];
      w.R_a = R;
      if (spec.segments[i].R_end) {
        const Eigen::AngleAxisd turn(R.transpose() * *spec.segments[i].R_end);
        w.theta = turn.angle();
        w.axis_T = turn.axis();
        R = *spec.segments[i].R_end;
      }
      path.windows_.push_back(w);
    }
  }

  // limits per piece: nominal speed times the segment's fraction; reorientation limits bound the speed
  // through |w| = |w_s| v and |alpha| <= |w_s'| v^2 + |w_s| a, each term held to half of the limit
  std::vector<ProfileInterval> intervals;
  for (std::size_t k = 0; k < g.pieces.size(); ++k) {
    const PathPiece& piece = g.pieces[k];
    double fraction = spec.segments[static_cast<std::size_t>(piece.segment)].speed_fraction;
    if (piece.is_blend)
      fraction = std::min(fraction, spec.segments[static_cast<std::size_t>(piece.segment) + 1].speed_fraction);
    // stretches of the piece with their bounds of |w_s| and |w_s'|: a tangent-following arc's two
    // turn-rate ramps and its middle apart (its ramps' |w_s'| would hold the whole arc back), else the piece
    struct Stretch {
      double length = 0.0, w1 = 0.0, w2 = 0.0;
    };
    std::vector<Stretch> stretches;
    if (path.windows_.empty() && piece.kind == PathPiece::Kind::kArc) {
      const double l = ramp_length(piece, spec.orientation.tangent_ramp);
      for (const auto& [a, b] : {std::pair<double, double>{0.0, l}, {l, piece.length - l}, {piece.length - l, piece.length}}) {
        if (!(b - a > 0.0)) continue;
        Stretch st{b - a, 0.0, 0.0};
        for (int i = 0; i <= 32; ++i) {  // (the stretch's ends included: where its bounds peak)
          const GeometricPoint gp = path.at_s(piece.s0 + a + (b - a) * i / 32.0);
          st.w1 = std::max(st.w1, gp.w_s.norm());
          st.w2 = std::max(st.w2, gp.dw_s.norm());
        }
        st.w1 *= 1.05;
        st.w2 *= 1.05;
        stretches.push_back(st);
      }
    } else {
      Stretch st{piece.length, 0.0, 0.0};
      for (const Window& w : path.windows_) {
        const double span = w.s_b - w.s_a;
        const bool overlaps = w.s_a < piece.s0 + piece.length && w.s_b > piece.s0;
        if (!overlaps || w.theta == 0.0 || span <= 0) continue;
        st.w1 = std::max(st.w1, w.theta * kMaxDh / span);
        st.w2 = std::max(st.w2, w.theta * kMaxDdh / (span * span));
      }
      stretches.push_back(st);
    }
    for (std::size_t i = 0; i < stretches.size(); ++i) {
      const Stretch& st = stretches[i];
      ProfileInterval iv;
      iv.length = st.length;
      const double asked = timing.speed * fraction;
      iv.max_speed = asked;
      iv.max_accel = timing.accel;
      const char* binds = nullptr;
      if (st.w1 > 0) {
        if (timing.angular_speed / st.w1 < iv.max_speed) iv.max_speed = timing.angular_speed / st.w1, binds = "angular_speed_deg";
        iv.max_accel = std::min(iv.max_accel, 0.5 * timing.angular_accel / st.w1);
      }
      if (st.w2 > 0 && std::sqrt(0.5 * timing.angular_accel / st.w2) < iv.max_speed)
        iv.max_speed = std::sqrt(0.5 * timing.angular_accel / st.w2), binds = "angular_accel_deg";
      if (binds && iv.max_speed / asked < path.summary_.speed_ratio) {
        path.summary_.speed_ratio = iv.max_speed / asked;
        path.summary_.limited_speed = iv.max_speed;
        path.summary_.binding_limit = binds;
        path.summary_.limited_segment = piece.segment;
      }
      iv.stop_after = i + 1 == stretches.size() && (k + 1 == g.pieces.size() || !g.smooth_join[k]);
      intervals.push_back(iv);
    }
  }
  path.profile_ = plan_profile(intervals);

  // summary and centripetal warnings
  PathSummary& sum = path.summary_;
  sum.length = g.length;
  sum.duration = path.profile_.duration;
  for (const ProfilePhase& p : path.profile_.phases) {
    sum.max_speed = std::max({sum.max_speed, p.v0, p.v0 + p.a * p.duration});
    sum.max_tangential_accel = std::max(sum.max_tangential_accel, std::abs(p.a));
  }
  if (diagnostics && sum.speed_ratio < kSpeedWarningRatio) {
    const bool turn = sum.binding_limit == "angular_speed_deg";
    diagnostics->warn(spec.segments[static_cast<std::size_t>(sum.limited_segment)].where,
                      fmt::format("the path cannot run at the speed asked: the tool's reorientation holds it to {:.3g} m/s on part of "
                                  "segment {}, {:.0f} % of the {:.3g} m/s asked (the {} limit, {:.4g} deg/s{} in timing, binds); its top "
                                  "speed is {:.3g} m/s",
                                  sum.limited_speed, sum.limited_segment + 1, 100.0 * sum.speed_ratio, sum.limited_speed / sum.speed_ratio,
                                  turn ? "turn rate" : "angular acceleration", (turn ? timing.angular_speed : timing.angular_accel) * 180.0 / M_PI,
                                  turn ? "" : "^2", sum.max_speed) +
                          fmt::format("; raise timing.{} if the robot allows it, or turn the tool over a longer stretch "
                                      "(orientation windows, or a longer tangent_ramp)",
                                      sum.binding_limit));
  }
  for (std::size_t k = 0; k < g.pieces.size(); ++k) {
    const PathPiece& piece = g.pieces[k];
    if (piece.kind != PathPiece::Kind::kArc) continue;
    // highest speed on the arc: at its two ends or at a phase change inside it
    const double s_end = piece.s0 + piece.length;
    const SpeedProfile& prof = path.profile_;
    double v_max = std::max(prof.at(prof.time_at(piece.s0)).sd, prof.at(prof.time_at(s_end)).sd);
    for (const ProfilePhase& p : prof.phases)
      if (p.s0 > piece.s0 && p.s0 < s_end) v_max = std::max(v_max, std::abs(p.v0));
    const double centripetal = v_max * v_max / piece.radius;
    sum.max_centripetal_accel = std::max(sum.max_centripetal_accel, centripetal);
    if (diagnostics && centripetal > timing.centripetal_warning)
      diagnostics->warn(spec.segments[static_cast<std::size_t>(piece.segment)].where,
                        fmt::format("centripetal acceleration v^2/r = {:.3g} m/s^2 on a{} of radius {:.4g} m at {:.3g} m/s "
                                    "exceeds {:.3g} m/s^2",
                                    centripetal, piece.is_blend ? " blend" : "n arc", piece.radius, v_max,
                                    timing.centripetal_warning));
  }
  return path;
}

GeometricPoint TimedPath::at_s(double s) const { return orientation_at(s, geometry_.at(s)); }

PathSample TimedPath::at(double t) const {
  const SpeedProfile::State st = profile_.at(t);
  return make_sample(t, st, at_s(st.s));
}

PathSample TimedPath::at_arc_length(double s) const {
  const double t = profile_.time_at(s);
  SpeedProfile::State st = profile_.at(t);
  st.s = s;
  return make_sample(t, st, at_s(s));
}

PathSample TimedPath::make_sample(double t, const SpeedProfile::State& st, const GeometricPoint& g) {
  PathSample out;
  out.t = t;
  out.p = g.p;
  out.q = Eigen::Quaterniond(g.R);
  out.v = g.dp * st.sd;
  out.a = g.ddp * (st.sd * st.sd) + g.dp * st.sdd;
  out.w = g.w_s * st.sd;
  out.alpha = g.dw_s * (st.sd * st.sd) + g.w_s * st.sdd;
  out.s = st.s;
  out.sd = st.sd;
  out.sdd = st.sdd;
  return out;
}

std::vector<PathSample> TimedPath::sample(double dt) const {
  if (!(dt > 0)) throw InputError(Problem{{}, fmt::format("time step {} s is not positive", dt), "give dt > 0"});
  const double T = duration();
  // the work is bounded before it is done: a path of 1e5 m, a speed of 1e-6 m/s or a dt of 1e-9 s would
  // make more samples than memory holds
  const double count = T / dt;
  if (!(count <= kMaxPathSamples))
    throw InputError(Problem{{}, fmt::format("the path takes {:.4g} s and would make {:.3g} samples at dt {} s, more than wearplace makes ({:.0e})",
                                             T, count, dt, kMaxPathSamples),
                             "check the path's length, speed and acceleration (SI units: m, m/s, m/s^2) and dt"});
  std::vector<PathSample> out;
  const auto steps = static_cast<long>(std::floor(T / dt + 1e-9));
  out.reserve(static_cast<std::size_t>(steps) + 2);
  for (long k = 0; k <= steps; ++k) out.push_back(at(std::min(k * dt, T)));
  if (T - out.back().t > 1e-9) {
    out.push_back(at(T));
  } else {
    out.back() = at(T);
  }
  // keep quaternion signs continuous
  for (std::size_t k = 1; k < out.size(); ++k)
    if (out[k].q.coeffs().dot(out[k - 1].q.coeffs()) < 0) out[k].q.coeffs() *= -1.0;
  return out;
}

bool same_geometry(const PathSpec& a, const PathSpec& b) {
  auto same_orientation = [](const OrientationSpec& x, const OrientationSpec& y) {
    return x.kind == y.kind && x.R_CT == y.R_CT && x.down_C == y.down_C && x.tangent_ramp == y.tangent_ramp;
  };
  auto same_segment = [](const SegmentSpec& x, const SegmentSpec& y) {
    return x.kind == y.kind && x.to == y.to && x.via == y.via && x.center == y.center && x.axis == y.axis && x.angle == y.angle &&
           x.blend_radius == y.blend_radius && x.blend_distance == y.blend_distance && x.R_end.has_value() == y.R_end.has_value() &&
           (!x.R_end || *x.R_end == *y.R_end);
  };
  if (a.start != b.start || a.closed != b.closed || !same_orientation(a.orientation, b.orientation) ||
      a.segments.size() != b.segments.size())
    return false;
  for (std::size_t i = 0; i < a.segments.size(); ++i)
    if (!same_segment(a.segments[i], b.segments[i])) return false;
  return true;
}

std::vector<double> TimedPath::geometric_breakpoints() const {
  std::vector<double> at;
  for (const PathPiece& piece : geometry_.pieces) at.push_back(piece.s0);
  for (const Window& w : windows_) {
    at.push_back(w.s_a);
    at.push_back(w.s_b);
  }
  // a tool following the tangent: the ends of the turn-rate ramps on arcs, where the angular jerk jumps
  if (windows_.empty() && spec_.orientation.kind == OrientationSpec::Kind::kFollowTangent)
    for (const PathPiece& piece : geometry_.pieces)
      if (piece.kind == PathPiece::Kind::kArc) {
        const double l = ramp_length(piece, spec_.orientation.tangent_ramp);
        at.push_back(piece.s0 + l);
        at.push_back(piece.s0 + piece.length - l);
      }
  at.push_back(length());
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }), at.end());
  return at;
}

std::vector<double> TimedPath::breakpoints() const {
  std::vector<double> times;
  for (const ProfilePhase& p : profile_.phases) times.push_back(p.t0);
  for (const double s : geometric_breakpoints()) times.push_back(profile_.time_at(s));
  times.push_back(duration());
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }),
              times.end());
  return times;
}

}  // namespace wearplace
