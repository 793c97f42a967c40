#include "path/path_file.hpp"

#include <functional>

#include <gtest/gtest.h>

#include "path/timed_path.hpp"
#include "path_test_support.hpp"

namespace wearplace {
namespace {

// the message of the InputError that loading (and building) the path raises
std::string error_of(const std::string& yaml) {
  testing::TempDir dir("pathfile");
  const std::string file = dir.file("p.yaml");
  testing::write_text(file, yaml);
  try {
    TimedPath::build(load_path_file(file));
  } catch (const InputError& e) {
    std::string msg = e.what();
    // make messages independent of the temp folder
    for (std::size_t at; (at = msg.find(file)) != std::string::npos;) msg.replace(at, file.size(), "p.yaml");
    return msg;
  }
  ADD_FAILURE() << "expected an InputError for:\n" << yaml;
  return {};
}

const std::string kHead = "start: [0, 0, 0]\norientation: {rpy_deg: [180, 0, 0]}\n";

TEST(PathFile, ExamplesLoad) {
  for (const std::string letter : {"A", "B", "C", "D", "E"}) {
    const PathSpec spec = load_path_file(testing::source_path("examples/paths/" + letter + ".yaml"));
    EXPECT_EQ(spec.name, letter);
    EXPECT_TRUE(spec.closed);
    EXPECT_NO_THROW(TimedPath::build(spec));
  }
}

TEST(PathFile, ExampleArcsAreWideEnoughForTheFasterSpeed) {
  // radii of arcs and blends at least v^2 / a_max = 0.04 m at 0.2 m/s, inside a 0.35 m cube
  for (const std::string letter : {"A", "B", "C", "D", "E"}) {
    const TimedPath path = TimedPath::build(load_path_file(testing::source_path("examples/paths/" + letter + ".yaml")));
    Eigen::AlignedBox3d box;
    for (const PathSample& s : path.sample(0.01)) box.extend(s.p);
    EXPECT_LE(box.sizes().maxCoeff(), 0.35) << letter;
    for (const PathPiece& piece : path.geometry().pieces)
      if (piece.kind == PathPiece::Kind::kArc) {
        EXPECT_GE(piece.radius, 0.04 - 1e-12) << letter;
      }
  }
}

TEST(PathFile, EveryUnknownKeyIsReported) {
  const std::string msg = error_of(kHead + "timing: {sped: 0.1, accell: 2}\nsegmnts: []\n");
  EXPECT_NE(msg.find("p.yaml:3:10: 'timing.sped': unknown key 'sped' in 'timing' (did you mean 'speed'?"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'timing.accell': unknown key 'accell'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("p.yaml:4:1: 'segmnts': unknown key 'segmnts' at the top level (did you mean 'segments'?"), std::string::npos) << msg;
}

TEST(PathFile, ZeroLengthSegment) {
  const std::string msg = error_of(kHead + "segments:\n  - line: [0.1, 0, 0]\n  - line: [0.1, 0, 0]\n");
  EXPECT_NE(msg.find("p.yaml:5:11: 'segments[1].line': zero-length segment"), std::string::npos) << msg;
}

TEST(PathFile, CollinearArc) {
  const std::string msg = error_of(kHead + "segments:\n  - arc: {via: [0.1, 0, 0], to: [0.2, 0, 0]}\n");
  EXPECT_NE(msg.find("p.yaml:4:10: 'segments[0].arc': the arc's start, via and end points are collinear"), std::string::npos) << msg;
}

TEST(PathFile, BlendTooLarge) {
  const std::string msg = error_of(kHead + "segments:\n  - line: {to: [0.1, 0, 0], blend_radius: 0.2}\n  - line: [0.1, 0.3, 0]\n");
  EXPECT_NE(msg.find("'segments[0].line': the blend needs 0.2 m of each adjacent line"), std::string::npos) << msg;
  const std::string both = error_of(kHead + "segments:\n  - line: {to: [0.1, 0, 0], blend_radius: 0.06}\n"
                                           "  - line: {to: [0.1, 0.1, 0], blend_radius: 0.06}\n  - line: [0, 0.1, 0]\n");
  EXPECT_NE(both.find("'segments[1].line': the blend needs 0.06 m of each adjacent line (radius 0.06 m, turn 90.0 deg) but "
                      "only 0.04 m and 0.1 m are free"),
            std::string::npos)
      << both;
}

TEST(PathFile, NonPositiveTimingAndFractionAboveOne) {
  EXPECT_NE(error_of(kHead + "timing: {speed: 0}\nsegments:\n  - line: [0.1, 0, 0]\n")
                .find("p.yaml:3:17: 'timing.speed': must be a positive number of m/s, got 0"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "timing: {accel: -1}\nsegments:\n  - line: [0.1, 0, 0]\n")
                .find("'timing.accel': must be a positive number of m/s^2, got -1"),
            std::string::npos);
  const std::string msg = error_of(kHead + "segments:\n  - line: {to: [0.1, 0, 0], speed_fraction: 1.5}\n");
  EXPECT_NE(msg.find("p.yaml:4:45: 'segments[0].line.speed_fraction': speed_fraction must be in (0, 1], got 1.5"), std::string::npos) << msg;
}

TEST(PathFile, ClosedPathThatIsNot) {
  const std::string msg = error_of("closed: true\n" + kHead + "segments:\n  - line: [0.1, 0, 0]\n");
  EXPECT_NE(msg.find("p.yaml:1:9: 'closed': the path is marked closed but ends 0.1 m from its start"), std::string::npos) << msg;
}

TEST(PathFile, NanAndTypos) {
  EXPECT_NE(error_of(kHead + "segments:\n  - line: [0.1, .nan, 0]\n").find("'segments[0].line[1]': expected a finite number, got '.nan'"),
            std::string::npos);
  EXPECT_NE(error_of(kHead + "segments:\n  - lien: [0.1, 0, 0]\n").find("unknown segment type 'lien' (did you mean 'line'?)"),
            std::string::npos);
  EXPECT_NE(error_of("start: [0, 0, 0]\nsegments:\n  - line: [0.1, 0, 0]\n").find("no TCP orientation given"),
            std::string::npos);
}

TEST(PathFile, FollowTangentNeedsBlendedCorners) {
  const std::string msg = error_of("start: [0, 0, 0]\norientation: {follow_tangent: true}\n"
                                   "segments:\n  - line: [0.1, 0, 0]\n  - line: [0.1, 0.1, 0]\n");
  EXPECT_NE(msg.find("'segments[1].line': follow_tangent needs a tangent-continuous path"), std::string::npos) << msg;
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// a path start at +.inf crashed PathGeometry::at; an infinite number is refused where it enters
TEST(PathFile, AnInfiniteNumberIsRefusedWithItsKey) {
  const std::string m = error_of("name: p\nstart: [+.inf, 0, 0]\norientation: {rpy_deg: [180, 0, 0]}\ntiming: {speed: 0.1, accel: 1.0}\n"
                                 "segments:\n  - line: [0.1, 0, 0]\n");
  EXPECT_NE(m.find("p.yaml:2:9: 'start[0]': expected a finite number, got '+.inf'"), std::string::npos) << m;
  const std::string rpy = error_of("name: p\nstart: [0, 0, 0]\norientation: {rpy_deg: [.inf, 0, 0]}\nsegments:\n  - line: [0.1, 0, 0]\n");
  EXPECT_NE(rpy.find("expected a finite number, got '.inf'"), std::string::npos) << rpy;
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// A path the reorientation limits hold back says so: the tool following the tangent round a circle
// tilted 30 degrees about x, asked at 0.1 m/s, is held to 0.0195 m/s in the turn-rate ramps by the
// angular acceleration limit, and reaches 0.065 m/s between them (each stretch of an arc has its own
// bound). The samples stay within both limits, and the turn rate comes near its own: the bound is safe
// and not far from tight. The example paths at their 0.1 m/s run at the speed asked, without a warning.
TEST(PathFile, APathHeldBelowItsSpeedByTheToolsReorientationSaysSo) {
  testing::TempDir dir("held");
  testing::write_text(dir.file("p.yaml"), "start: [0.3, 0.0, 0.2]\norientation: {follow_tangent: true, down: [0, 0, -1]}\ntiming: {speed: 0.1}\n"
                                          "segments:\n  - circle: {center: [0.3, 0.04330127018922193, 0.175], axis: [0, 0.5, 0.8660254037844386]}\n");
  Diagnostics d;
  const TimedPath tilted = TimedPath::build(load_path_file(dir.file("p.yaml")), &d);
  EXPECT_NEAR(tilted.summary().limited_speed, 0.0195, 0.0001);
  EXPECT_NEAR(tilted.summary().max_speed, 0.0649, 0.0001);
  EXPECT_EQ(tilted.summary().binding_limit, "angular_accel_deg");
  EXPECT_NEAR(tilted.summary().speed_ratio, 0.195, 0.001);
  ASSERT_EQ(d.warning_count(), 1u);
  const std::string w = d.items().front().message;
  EXPECT_NE(w.find("the path cannot run at the speed asked: the tool's reorientation holds it to 0.0195 m/s on part of segment 1, 19 % of the "
                   "0.1 m/s asked (the angular acceleration limit, 360 deg/s^2 in timing, binds); its top speed is 0.0649 m/s"),
            std::string::npos)
      << w;
  EXPECT_NE(w.find("raise timing.angular_accel_deg"), std::string::npos) << w;
  double w_max = 0.0, alpha_max = 0.0;
  for (const PathSample& s : tilted.sample(0.001)) {
    w_max = std::max(w_max, s.w.norm());
    alpha_max = std::max(alpha_max, s.alpha.norm());
  }
  EXPECT_LE(w_max, M_PI / 2);         // 90 deg/s
  EXPECT_LE(alpha_max, 2 * M_PI);     // 360 deg/s^2
  EXPECT_GE(w_max, 0.9 * M_PI / 2);   // the turn rate bound is within 10 % of tight
  for (const std::string letter : {"A", "B", "C", "D", "E"}) {
    Diagnostics example;
    TimedPath::build(load_path_file(testing::source_path("examples/paths/" + letter + ".yaml")), &example);
    EXPECT_EQ(example.warning_count(), 0u) << letter;
  }
}

}  // namespace
}  // namespace wearplace
