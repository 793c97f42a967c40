#include "path/timed_path.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "path_test_support.hpp"

namespace wearplace {
namespace {

using testing::example_path;
using testing::path_from_yaml;

const std::string kDown = "orientation: {rpy_deg: [180, 0, 0]}\n";

TEST(TimedPath, LineLengthsAndDurationsByHand) {
  // A: two 0.3 m and two 0.1 m lines, a stop at each corner: T = sum(L / v + v / a)
  for (double v : {0.1, 0.2}) {
    const TimedPath a = example_path("A", v);
    EXPECT_NEAR(a.length(), 0.8, 1e-12);
    EXPECT_NEAR(a.duration(), 0.8 / v + 4 * v / 1.0, 1e-12) << v;
  }
}

TEST(TimedPath, ArcAndCircleLengthsByHand) {
  // B: half circle r 0.1, line 0.05, circle r 0.05, line 0.05, half circle r 0.1, line 0.1
  const TimedPath b = example_path("B", 0.1);
  EXPECT_NEAR(b.length(), M_PI * 0.1 + 0.05 + 2 * M_PI * 0.05 + 0.05 + M_PI * 0.1 + 0.1, 1e-12);
  // one run, start to end, all tangent-continuous: T = L / v + v / a
  EXPECT_NEAR(b.duration(), b.length() / 0.1 + 0.1 / 1.0, 1e-12);
  const TimedPath arc = TimedPath::build(path_from_yaml(
      "start: [0.1, 0, 0]\n" + kDown + "segments:\n  - arc: {center: [0, 0, 0], axis: [0, 0, 1], angle_deg: -90}\n"));
  EXPECT_NEAR(arc.length(), M_PI / 2 * 0.1, 1e-14);
  EXPECT_TRUE(arc.at(arc.duration()).p.isApprox(Vector3(0, -0.1, 0), 1e-14));
}

TEST(TimedPath, BlendLengthAndUrStyleDistanceByHand) {
  // two 0.2 m lines at 90 degrees with a blend of radius 0.05: 0.4 - 2 r + pi r / 2
  const std::string lines = "start: [0, 0, 0]\n" + kDown + "segments:\n  - line: {to: [0.2, 0, 0], ";
  const TimedPath by_radius = TimedPath::build(path_from_yaml(lines + "blend_radius: 0.05}\n  - line: [0.2, 0.2, 0]\n"));
  EXPECT_NEAR(by_radius.length(), 0.4 - 0.1 + M_PI * 0.05 / 2, 1e-12);
  // UR style: blending starts 0.05 m before the waypoint; at 90 degrees that is the same arc
  const TimedPath by_distance = TimedPath::build(path_from_yaml(lines + "blend_distance: 0.05}\n  - line: [0.2, 0.2, 0]\n"));
  EXPECT_NEAR(by_distance.length(), by_radius.length(), 1e-12);
  // at 60 degrees of turn: d = r tan(30 deg)
  const TimedPath turn60 = TimedPath::build(path_from_yaml(
      lines + "blend_distance: 0.05}\n  - line: [" + std::to_string(0.2 + 0.2 * std::cos(M_PI / 3)) + ", " +
      std::to_string(0.2 * std::sin(M_PI / 3)) + ", 0]\n"));
  const double r = 0.05 / std::tan(M_PI / 6);
  EXPECT_NEAR(turn60.length(), 0.4 - 0.1 + r * M_PI / 3, 1e-6);
  // the blended corner does not stop the TCP: the whole path is one run
  EXPECT_NEAR(by_radius.duration(), by_radius.length() / 0.1 + 0.1 / 1.0, 1e-12);
}

TEST(TimedPath, SpeedIsNominalInCruiseNeverAboveAndAccelerationWithinLimits) {
  for (const std::string letter : {"A", "B", "C", "D", "E"}) {
    for (double v : {0.1, 0.2}) {
      const TimedPath path = example_path(letter, v);
      const std::vector<PathSample> samples = path.sample(0.002);
      double top = 0.0;
      for (const PathSample& s : samples) {
        EXPECT_LE(s.v.norm(), v + 1e-12) << letter << " t " << s.t;
        EXPECT_LE(std::abs(s.sdd), 1.0 + 1e-12) << letter << " t " << s.t;
        EXPECT_NEAR(s.v.norm(), s.sd, 1e-12);
        top = std::max(top, s.sd);
      }
      EXPECT_NEAR(top, v, 1e-12) << letter << " reaches the nominal speed";
      EXPECT_NEAR(samples.front().sd, 0.0, 0.0);
      EXPECT_NEAR(samples.back().sd, 0.0, 1e-15);
    }
  }
}

TEST(TimedPath, PositionAndVelocityAreContinuous) {
  for (const std::string letter : {"A", "B", "C", "D", "E"}) {
    const TimedPath path = example_path(letter, 0.2);
    const double dt = 1e-4;
    const std::vector<PathSample> samples = path.sample(dt);
    for (std::size_t k = 1; k < samples.size(); ++k) {
      const double h = samples[k].t - samples[k - 1].t;
      EXPECT_LE((samples[k].p - samples[k - 1].p).norm(), 0.2 * h + 1e-12) << letter;
      // |dv| <= |a| h with |a| bounded by tangential plus centripetal (1 + 1 m/s^2 here)
      EXPECT_LE((samples[k].v - samples[k - 1].v).norm(), 2.0 * h + 1e-12) << letter << " t " << samples[k].t;
      // |dw| <= alpha_max h: continuous, and the reorientation acceleration limit holds
      EXPECT_LE((samples[k].w - samples[k - 1].w).norm(), path.spec().timing.angular_accel * h * (1 + 1e-9) + 1e-12)
          << letter << " t " << samples[k].t;
    }
  }
}

// centred differences of the sampled poses against the analytic velocity and acceleration: the error
// shrinks as h^2 away from breakpoints and is bounded by O(a h) within h of them
TEST(TimedPath, AnalyticDerivativesMatchFiniteDifferences) {
  for (const std::string letter : {"B", "D", "E"}) {
    const TimedPath path = example_path(letter, 0.2);
    const std::vector<double> breaks = path.breakpoints();
    double worst[2] = {0, 0};
    for (int j = 0; j < 2; ++j) {
      const double h = j == 0 ? 1e-3 : 5e-4;
      for (int i = 1; i < 400; ++i) {
        const double t = path.duration() * i / 400.0;
        const PathSample c = path.at(t), m = path.at(t - h), p = path.at(t + h);
        const Vector3 v_fd = (p.p - m.p) / (2 * h);
        const Vector3 a_fd = (p.v - m.v) / (2 * h);
        const Vector3 w_fd = testing::angular_rate(m.q, p.q, 2 * h);
        const Vector3 al_fd = (p.w - m.w) / (2 * h);
        const double err = std::max({(v_fd - c.v).norm(), (a_fd - c.a).norm(), (w_fd - c.w).norm(), (al_fd - c.alpha).norm()});
        const double near = testing::distance_to_breakpoint(breaks, t);
        if (near > 1.5 * h) {
          worst[j] = std::max(worst[j], err);
        } else {
          // velocities are continuous at breakpoints; accelerations jump by at most ~2 a_max
          EXPECT_LT((v_fd - c.v).norm(), 2.0 * h) << letter << " t " << t;
        }
      }
    }
    // absolute size: E's tangent ramps have a large third derivative (the rate of change of alpha)
    EXPECT_LT(worst[0], 1e-2) << letter;
    EXPECT_LT(worst[1], worst[0] / 3.0 + 1e-10) << letter << ": the error must fall like h^2";
  }
}

TEST(TimedPath, OrientationIsUnitAndReachesEachWaypoint) {
  const TimedPath d = example_path("D", 0.1);
  const std::vector<PathSample> samples = d.sample(0.008);
  for (const PathSample& s : samples) EXPECT_NEAR(s.q.norm(), 1.0, 1e-12);
  // D's waypoints 2 and 3 are tilted by 20 degrees about y; waypoint 4 is back to pointing down
  const std::vector<double>& ws = d.geometry().waypoint_s;
  const Matrix3 down = rotation_from_rpy(M_PI, 0, 0);
  const Matrix3 tilted = rotation_from_rpy(M_PI, 20 * M_PI / 180, 0);
  EXPECT_TRUE(d.at_s(ws[1]).R.isApprox(down, 1e-12));
  EXPECT_TRUE(d.at_s(ws[2]).R.isApprox(tilted, 1e-12));
  EXPECT_TRUE(d.at_s(ws[3]).R.isApprox(tilted, 1e-12));
  EXPECT_TRUE(d.at_s(ws[4]).R.isApprox(down, 1e-12));
  // zero angular velocity at each waypoint, and the reorientation limits hold everywhere
  for (double s : ws) EXPECT_LT(d.at_s(s).w_s.norm(), 1e-12);
  for (const PathSample& s : samples) {
    EXPECT_LE(s.w.norm(), M_PI / 2 + 1e-9);
    EXPECT_LE(s.alpha.norm(), 2 * M_PI + 1e-9);
  }
}

TEST(TimedPath, FollowTangentKeepsToolXAlongThePath) {
  // exact on lines and between the ramps of each arc; within a ramp of length l the tool x axis lags the
  // tangent by at most 0.2 l / r (the lag of the ramp's arc length, 0.1975 l, turned at 1 / r)
  const TimedPath e = example_path("E", 0.1);
  const double ramp = e.spec().orientation.tangent_ramp;
  for (const PathSample& s : e.sample(0.002)) {
    const Matrix3 R = s.q.toRotationMatrix();
    const GeometricPoint g = e.at_s(s.s);
    const PathPiece& piece = e.geometry().pieces[e.geometry().piece_at(s.s)];
    const double local = s.s - piece.s0;
    const double deviation = std::acos(std::clamp(R.col(0).dot(g.dp), -1.0, 1.0));
    if (piece.kind == PathPiece::Kind::kLine) {
      EXPECT_LT(deviation, 1e-7) << "t " << s.t;
    } else {
      const double l = std::min(ramp, piece.length / 3);
      const bool in_ramp = local < l || local > piece.length - l;
      const double bound = in_ramp ? 0.2 * l / piece.radius : 0.0;
      EXPECT_LE(deviation, bound + 1e-7) << "t " << s.t;
    }
    // tool z points as far down as the tangent allows: z is in the plane of tool x and -Z
    EXPECT_LT(std::abs(R.col(2).dot(Vector3(0, 0, -1).cross(R.col(0)))), 1e-12);
    EXPECT_LT(R.col(2).z(), 0.0);
  }
}

TEST(TimedPath, SamplesEndExactlyAtTheDuration) {
  const TimedPath a = example_path("A", 0.1);  // T = 8.4 s, a multiple of 0.008 s
  const std::vector<PathSample> s1 = a.sample(0.008);
  EXPECT_EQ(s1.size(), 1051u);
  EXPECT_EQ(s1.back().t, a.duration());
  const std::vector<PathSample> s2 = a.sample(0.011);  // 8.4 / 0.011 is not whole
  EXPECT_EQ(s2.back().t, a.duration());
  EXPECT_NEAR(s2[s2.size() - 2].t, 763 * 0.011, 1e-12);
  EXPECT_TRUE(s2.back().p.isApprox(Vector3(-0.15, -0.05, 0.0), 1e-14));
}

TEST(TimedPath, CentripetalAccelerationIsReportedAndWarned) {
  const std::string yaml = "start: [0.1, 0, 0]\n" + kDown +
                           "timing: {speed: 0.2, centripetal_warning: 0.3}\n"
                           "segments:\n  - circle: {center: [0, 0, 0]}\n";
  Diagnostics diagnostics;
  const TimedPath path = TimedPath::build(path_from_yaml(yaml), &diagnostics);
  EXPECT_NEAR(path.summary().max_centripetal_accel, 0.2 * 0.2 / 0.1, 1e-12);
  ASSERT_EQ(diagnostics.warning_count(), 1u);
  EXPECT_NE(diagnostics.items()[0].message.find("centripetal acceleration v^2/r = 0.4"), std::string::npos)
      << diagnostics.items()[0].message;
}

TEST(TimedPath, SlowSegmentsTakeTheirFraction) {
  const std::string yaml = "start: [0, 0, 0]\n" + kDown +
                           "segments:\n  - line: [0.1, 0, 0]\n  - line: {to: [0.2, 0, 0], speed_fraction: 0.5}\n";
  const TimedPath path = TimedPath::build(path_from_yaml(yaml));
  EXPECT_NEAR(path.at(path.profile().time_at(0.15)).sd, 0.05, 1e-12);
  EXPECT_NEAR(path.at(path.profile().time_at(0.05)).sd, 0.1, 1e-12);
}

}  // namespace
}  // namespace wearplace
