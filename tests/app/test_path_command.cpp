// End-to-end tests of `wearplace path` through the real binary.
#include <gtest/gtest.h>

#include "app/run_binary.hpp"
#include "io/csv.hpp"
#include "path/path_file.hpp"
#include "path/timed_path.hpp"

namespace wearplace {
namespace {

using testing::run;

const std::string kHeader = "t,x,y,z,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz,ax,ay,az,alx,aly,alz,s,sd,sdd";

TEST(PathCommand, PrintsSamplesAndASummary) {
  const std::string file = testing::source_path("examples/paths/A.yaml");
  const testing::CommandResult r = run("path " + file);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, kHeader.size() + 1), kHeader + "\n");
  const io::CsvTable csv = io::parse_numeric_csv(r.out, "stdout");
  EXPECT_EQ(csv.rows.size(), 1051u);  // 8.4 s at 0.008 s
  EXPECT_NEAR(csv.rows.back()[0], 8.4, 1e-12);
  EXPECT_NE(r.err.find("path A: length 0.8 m, duration 8.4 s, max speed 0.1 m/s"), std::string::npos) << r.err;
  // the library gives the same numbers, to the last digit
  const TimedPath path = TimedPath::build(load_path_file(file));
  EXPECT_EQ(csv.rows.back()[0], path.duration());
  const PathSample s = path.at(csv.rows[100][0]);
  EXPECT_EQ(csv.rows[100][1], s.p.x());
  EXPECT_EQ(csv.rows[100][8], s.v.x());
}

TEST(PathCommand, SpeedAndStepOptions) {
  const std::string file = testing::source_path("examples/paths/A.yaml");
  const testing::CommandResult r = run("path " + file + " --speed 0.2 --dt 0.01");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("duration 4.8 s, max speed 0.2 m/s"), std::string::npos) << r.err;
  EXPECT_EQ(io::parse_numeric_csv(r.out, "stdout").rows.size(), 481u);
}

TEST(PathCommand, ImportsATimedPoseList) {
  testing::TempDir dir("import");
  const std::string csv = dir.file("recorded.csv");
  const testing::CommandResult sampled = run("path " + testing::source_path("examples/paths/B.yaml"));
  testing::write_text(csv, sampled.out);
  const testing::CommandResult r = run("path " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("timed poses"), std::string::npos);
  EXPECT_EQ(io::parse_numeric_csv(r.out, "stdout").rows.size(), io::parse_numeric_csv(sampled.out, "s").rows.size());
  const testing::CommandResult bad = run("path " + csv + " --speed 0.2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--speed and --dt apply to YAML path files"), std::string::npos) << bad.err;
}

TEST(PathCommand, BadInputExitsTwoNamingFileLineAndKey) {
  testing::TempDir dir("badpath");
  const std::string file = dir.file("p.yaml");
  testing::write_text(file, "start: [0, 0, 0]\norientation: {rpy_deg: [180, 0, 0]}\nsegments:\n  - line: [0, 0, 0]\n");
  const testing::CommandResult r = run("path " + file);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(file + ":4:11: 'segments[0].line': zero-length segment"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  const testing::CommandResult dt = run("path " + testing::source_path("examples/paths/A.yaml") + " --dt 0");
  EXPECT_EQ(dt.exit_code, 2);
  EXPECT_NE(dt.err.find("'--dt': 0 s is not a positive time step"), std::string::npos) << dt.err;
  EXPECT_EQ(run("path /no/such.yaml").exit_code, 2);
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// a path that would make more samples than memory holds (an acceleration of 1e-9, a speed of 1e-6, a dt
// of 1e-9) is refused at once, naming the file and the count, instead of running out of memory or time
TEST(PathCommand, APathOfTooManySamplesIsRefusedBeforeTheyAreMade) {
  testing::TempDir dir("huge");
  std::string slow = testing::read_text(testing::source_path("examples/paths/A.yaml"));
  slow.replace(slow.find("accel: 1.0"), 10, "accel: 1e-09");
  testing::write_text(dir.file("slow.yaml"), slow);
  for (const std::string& args : {dir.file("slow.yaml"), testing::source_path("examples/paths/A.yaml") + " --speed 1e-6",
                                  testing::source_path("examples/paths/A.yaml") + " --dt 1e-9"}) {
    const testing::CommandResult r = testing::run("path " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find("samples at dt"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(".yaml"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

}  // namespace
}  // namespace wearplace
