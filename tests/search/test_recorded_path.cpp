// Recorded paths in studies (docs/study-format.md, "Recorded paths"): a timed CSV of path A, sampled from
// the path itself, gives the locations the path gives; its times are its own (speed refused, time_scale
// honoured); wrong forms are refused at their key.

#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "path/path_file.hpp"
#include "path/pose_csv.hpp"
#include "search/evaluate.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::input_error_message;
using testing::source_path;
using testing::TempDir;
using testing::write_text;

StudySpec study_with(const std::string& path_item) {
  return parse_study(fmt::format(R"(name: recorded
robot: {{urdf: ur3}}
cell:
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
trajectories:
  - {}
)",
                                 path_item),
                     "study.yaml", source_path("."));
}

// path A at 0.1 m/s sampled every `dt` into a timed CSV (t, x, y, z, quaternion), as `wearplace path` writes it
std::string timed_csv_of_a(const TempDir& dir, double dt) {
  PathSpec spec = load_path_file(source_path("examples/paths/A.yaml"));
  spec.timing.speed = 0.1;
  std::ostringstream out;
  write_samples_csv(TimedPath::build(spec).sample(dt), out);
  write_text(dir.file("A1.csv"), out.str());
  return dir.file("A1.csv");
}

TEST(RecordedPath, ATimedCsvOfAPathGivesTheLocationsThePathGives) {
  TempDir dir("recorded");
  const std::string csv = timed_csv_of_a(dir, 0.004);
  const auto path = prepare_problem(study_with(fmt::format("{{name: A1, path: {}, speed: 0.1}}", source_path("examples/paths/A.yaml"))));
  const auto recorded = prepare_problem(study_with(fmt::format("{{name: A1, path: {}}}", csv)));
  EXPECT_NEAR(recorded->trajectories[0].duration, path->trajectories[0].duration, 0.004);
  EXPECT_NEAR(recorded->trajectories[0].length, path->trajectories[0].length, 1e-9);
  EXPECT_NEAR(recorded->study.trajectories[0].speed, 0.8 / 8.4, 1e-3);  // the mean speed
  EvaluationScratch a(*path), b(*recorded);
  int valid = 0;
  for (const Vector3& at : {Vector3(0.0, -0.3, -0.3), Vector3(0.2, -0.3, -0.2), Vector3(-0.3, 0.1, -0.2), Vector3(0.3, 0.3, 0.0),
                            Vector3(0.0, 0.0, 0.0), Vector3(0.6, 0.0, -0.3)}) {
    Candidate c;
    c.p = at;
    const Outcome x = evaluate_candidate(*path, c, 0, a), y = evaluate_candidate(*recorded, c, 0, b);
    EXPECT_EQ(x.status, y.status) << at.transpose();
    if (x.status != Rejection::kValid || y.status != Rejection::kValid) continue;
    ++valid;
    // the CSV's velocities and accelerations are differences of its poses: exact but for the steps
    // where the speed profile's acceleration jumps
    EXPECT_NEAR(y.chosen()->wear.ff / x.chosen()->wear.ff, 1.0, 0.01) << at.transpose();
  }
  EXPECT_GE(valid, 3);
}

TEST(RecordedPath, ItsTimesAreItsOwnAndTimeScaleStretchesThem) {
  TempDir dir("recorded-times");
  const std::string csv = timed_csv_of_a(dir, 0.008);
  const auto slow = prepare_problem(study_with(fmt::format("{{name: A, path: {{csv: {}, time_scale: 2}}}}", csv)));
  EXPECT_NEAR(slow->trajectories[0].duration, 2 * 8.4, 1e-9);
  const PathSample& mid = slow->trajectories[0].samples[100];  // on the first line, at cruise
  EXPECT_NEAR(mid.v.norm(), 0.05, 1e-9);
  // placed in the cell: half a turn about z and moved by 1 m in x
  const auto placed = prepare_problem(study_with(fmt::format("{{name: A, path: {{csv: {}, placement: {{xyz: [1, 0, 0], rpy_deg: [0, 0, 180]}}}}}}", csv)));
  const PathSample& first = placed->trajectories[0].samples.front();
  EXPECT_NEAR((first.p - Vector3(1.15, 0.05, 0.0)).norm(), 0.0, 1e-12);
}

TEST(RecordedPath, WrongFormsAreRefusedAtTheirKey) {
  TempDir dir("recorded-errors");
  const std::string csv = timed_csv_of_a(dir, 0.008);
  EXPECT_NE(input_error_message([&] { study_with(fmt::format("{{name: A, path: {}, speed: 0.2}}", csv)); })
                .find("'trajectories[0].speed': a timed CSV keeps its own times: speed does not apply"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] {
              study_with(fmt::format("{{name: A, path: {}, process_wrench: [{{segments: [1], force: [0, 0, -5]}}]}}", csv));
            }).find("a timed CSV has no segments"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] { study_with(fmt::format("{{name: A, path: {{csv: {}, time_scale: 1000}}}}", csv)); })
                .find("time_scale 1000 is outside 0.01 to 100"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] { study_with(fmt::format("{{name: A, path: {{csv: {0}, rtde_log: {0}}}}}", csv)); }).find("both csv and rtde_log"),
            std::string::npos);
  const std::string missing = input_error_message([&] { study_with("{name: A, path: nowhere.csv}"); });
  EXPECT_NE(missing.find("study.yaml:7:"), std::string::npos) << missing;
  EXPECT_NE(missing.find("nowhere.csv"), std::string::npos) << missing;
  // an RTDE log without the TCP's pose
  write_text(dir.file("joints.log"), "timestamp actual_q_0\n0 0\n0.008 0\n0.016 0\n");
  const std::string no_pose = input_error_message([&] { study_with(fmt::format("{{name: A, path: {{rtde_log: {}}}}}", dir.file("joints.log"))); });
  EXPECT_NE(no_pose.find("missing column 'actual_TCP_pose_0'"), std::string::npos) << no_pose;
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

TEST(UrScriptPath, AStudyTakesAProgramAndItsPartAndRefusesItsSpeed) {
  TempDir dir("urscript-study");
  write_text(dir.file("glue.script"), R"(def glue():
  movej([0, -1.57, 1.57, -1.57, -1.57, 0])
  movel(p[-0.15, -0.05, 0, 3.14159265358979, 0, 0], a=1.2, v=0.25)
  movel(p[0.15, -0.05, 0, 3.14159265358979, 0, 0], a=1.0, v=0.1)
  movel(p[0.15, 0.05, 0, 3.14159265358979, 0, 0], a=1.0, v=0.1)
end
)");
  // the whole program has a movej: refused at its line, named from the study's key
  const std::string whole = input_error_message([&] { study_with(fmt::format("{{name: G, path: {}}}", dir.file("glue.script"))); });
  EXPECT_NE(whole.find("glue.script:2: movej is not a move along the tool path"), std::string::npos) << whole;
  // lines 3 to 5: the tool path alone, placed 0.1 m up
  const auto p = prepare_problem(study_with(fmt::format("{{name: G, path: {{urscript: {}, lines: [3, 5], placement: {{xyz: [0, 0, 0.1]}}}}}}",
                                                        dir.file("glue.script"))));
  EXPECT_NEAR(p->trajectories[0].length, 0.4, 1e-12);
  EXPECT_NEAR(p->trajectories[0].duration, 3.1 + 1.1, 1e-9);  // 0.3 m and 0.1 m at 0.1 m/s with 0.1 s ramps
  EXPECT_NEAR(p->trajectories[0].samples.front().p.z(), 0.1, 1e-12);
  EXPECT_NE(input_error_message([&] {
              study_with(fmt::format("{{name: G, path: {{urscript: {}, lines: [3, 5]}}, speed: 0.2}}", dir.file("glue.script")));
            }).find("a URScript program's moves keep their own speeds"),
            std::string::npos);
}

}  // namespace
}  // namespace wearplace
