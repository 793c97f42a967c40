// URScript programs as tool paths: hand-written programs against hand-computed lengths and durations
// (UR's trapezoid per move), against the same path written in YAML (sample for sample), and refusals
// of what is not a tool path, by line.

#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "io/yaml.hpp"
#include "path/path_file.hpp"
#include "path/timed_path.hpp"
#include "path/urscript.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::input_error_message;

const char* kSquare = R"(def glue():
  # two sides of a square, 0.2 m each, the tool pointing down
  start = p[0.3, -0.1, 0.2, 3.14159265358979, 0, 0]
  corner = p[0.5, -0.1, 0.2, 3.14159265358979, 0, 0]
  movel(start, a=1.2, v=0.25)   # to the start
  movel(corner, a=1.0, v=0.1{})
  movel(p[0.5, 0.1, 0.2, 3.14159265358979, 0, 0], 1.0, {})
end
)";

PathSpec yaml_path(const std::string& text) {
  const io::YamlDocument doc = io::YamlDocument::parse(text, "path.yaml");
  PathSpec spec = read_path(doc.root());
  doc.finish();
  return spec;
}

void expect_same_samples(const PathSpec& a, const PathSpec& b) {
  const std::vector<PathSample> x = TimedPath::build(a).sample(0.008), y = TimedPath::build(b).sample(0.008);
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(x[i].t, y[i].t, 1e-12);
    EXPECT_LT((x[i].p - y[i].p).norm(), 1e-12) << i;
    EXPECT_LT((x[i].v - y[i].v).norm(), 1e-12) << i;
    EXPECT_LT(x[i].q.angularDistance(y[i].q), 1e-9) << i;
  }
}

TEST(UrScript, TwoMovesTakeTheTrapezoidsTheirAAndVGive) {
  const TimedPath path = TimedPath::build(parse_urscript(fmt::format(kSquare, "", "0.1"), "glue.script"));
  // each 0.2 m move: 0.1 s up to 0.1 m/s at 1 m/s^2 (0.005 m), 1.9 s at 0.1 m/s, 0.1 s down: 2.1 s
  EXPECT_NEAR(path.length(), 0.4, 1e-12);
  EXPECT_NEAR(path.duration(), 4.2, 1e-9);
  // the second move at half the speed: 0.05 s ramps (0.00125 m each), 0.1975 m at 0.05 m/s: 4.05 s
  const TimedPath slower = TimedPath::build(parse_urscript(fmt::format(kSquare, "", "0.05"), "glue.script"));
  EXPECT_NEAR(slower.duration(), 2.1 + 4.05, 1e-9);
}

TEST(UrScript, AProgramIsTheSamePathAsItsYaml) {
  const PathSpec program = parse_urscript(fmt::format(kSquare, ", r=0.02", "0.1"), "glue.script");
  const PathSpec yaml = yaml_path(R"(start: [0.3, -0.1, 0.2]
orientation: {rpy_deg: [180, 0, 0]}
timing: {speed: 0.1, accel: 1.0}
segments:
  - line: {to: [0.5, -0.1, 0.2], blend_distance: 0.02}
  - line: [0.5, 0.1, 0.2]
)");
  expect_same_samples(program, yaml);
}

TEST(UrScript, MovecIsTheArcThroughItsViaPoint) {
  const std::string text = "movel(p[0.3, 0, 0.2, 3.14159265358979, 0, 0])\n"
                           "movec(p[0.4, 0.1, 0.2, 3.14159265358979, 0, 0], p[0.5, 0, 0.2, 3.14159265358979, 0, 0], a=1.0, v=0.1)\n"
                           "movej([0, -1.57, 0, -1.57, 0, 0])\n";
  UrScriptOptions o;
  o.lines = std::make_pair(1, 2);  // the path alone: the movej after it is left out
  const TimedPath arc = TimedPath::build(parse_urscript(text, "arc.script", o));
  // a half circle of radius 0.1 m: pi 0.1 m, at 0.1 m/s with 0.1 s ramps
  EXPECT_NEAR(arc.length(), M_PI * 0.1, 1e-9);
  EXPECT_NEAR(arc.duration(), (M_PI * 0.1 - 0.01) / 0.1 + 0.2, 1e-6);
  EXPECT_LT((arc.at(arc.duration() / 2).p - Vector3(0.4, 0.1, 0.2)).norm(), 1e-9);
  EXPECT_NE(input_error_message([&] { parse_urscript(text, "arc.script"); }).find("arc.script:3: movej is not a move along the tool path"),
            std::string::npos);
}

TEST(UrScript, ThePlacementPutsTheProgramsFrameInTheCell) {
  UrScriptOptions o;
  o.placement = make_pose(Vector3(1, 0, 0), Vector3(0, 0, M_PI / 2));
  const PathSpec placed = parse_urscript(fmt::format(kSquare, "", "0.1"), "glue.script", o);
  EXPECT_LT((placed.start - Vector3(1.1, 0.3, 0.2)).norm(), 1e-12);
  EXPECT_LT((placed.segments.back().to - Vector3(0.9, 0.5, 0.2)).norm(), 1e-12);
}

TEST(UrScript, WhatIsNotAToolPathIsRefusedByLine) {
  const auto message = [](const std::string& text) { return input_error_message([&] { parse_urscript(text, "p.script"); }); };
  const std::string move = "movel(p[0.3, 0, 0.2, 3.1416, 0, 0])\n";
  EXPECT_NE(message(move + "while True:\n" + move).find("p.script:2: 'while': control flow is not a tool path"), std::string::npos);
  EXPECT_NE(message(move + "servoj([0, 0, 0, 0, 0, 0])\n").find("p.script:2: servoj is not a move along the tool path"), std::string::npos);
  EXPECT_NE(message(move + "set_tcp(p[0, 0, 0.1, 0, 0, 0])\n").find("p.script:2: 'set_tcp(p[0, 0, 0.1, 0, 0, 0])' is not a tool-path move"),
            std::string::npos);
  const std::string unknown = message("wp_one = p[0.3, 0, 0.2, 3.1416, 0, 0]\nmovel(wp_one)\nmovel(wp_onw)\n");
  EXPECT_NE(unknown.find("p.script:3: 'wp_onw' is neither a pose"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean 'wp_one'"), std::string::npos) << unknown;
  EXPECT_NE(message(move + "movel(p[0.4, 0, 0.2, 3.1416, 0], v=0.1)\n").find("a pose has 6 numbers"), std::string::npos);
  EXPECT_NE(message(move + "movel(p[0.4, 0, 0.2, 3.1416, 0, 0], t=2)\n").find("a move timed by its duration"), std::string::npos);
  EXPECT_NE(message(move + "movel(p[0.4, 0, 0.2, 3.1416, 0, 0], v=-1)\n").find("speed v = -1 is not positive"), std::string::npos);
  EXPECT_NE(message("# nothing but a start\n" + move).find("the program has 1 tool-path moves"), std::string::npos);
}

}  // namespace
}  // namespace wearplace
