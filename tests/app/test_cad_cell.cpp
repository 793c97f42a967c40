// A cell with a STEP assembly through the whole pipeline: the run reads it split into its named solids,
// and scene.json (the report's views) keeps the colours the file gives them.

#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "app/run_binary.hpp"
#include "io/json_reader.hpp"

namespace wearplace {
namespace {

using testing::run;
using testing::source_path;
using testing::TempDir;

TEST(CadCell, AStepAssemblyIsSearchedAroundWithItsPartsAndTheirColours) {
  TempDir dir("cad-cell");
  testing::write_text(dir.file("study.yaml"), fmt::format(R"(name: step cell
robot: {{urdf: ur3}}
cell:
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
    - {{name: as1, mesh: {}, split: true, xyz: [0.25, 0.1, -0.35]}}
trajectories:
  - {{name: A1, path: {}, speed: 0.1}}
search:
  spacing: 0.1
  region: {{min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.0]}}
)",
                                                          source_path("tests/data/cad/as1-oc-214.stp"), source_path("examples/paths/A.yaml")));
  const auto r = run(fmt::format("run {} --out {} -q", dir.file("study.yaml"), dir.file("out")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::Json scene = io::read_json_file(dir.file("out/scene.json"));
  std::set<std::vector<double>> colours;
  int parts = 0;
  for (const io::Json& o : scene["objects"].elements()) {
    if (o["name"].str().rfind("as1/", 0) != 0) continue;
    ++parts;
    ASSERT_TRUE(o.has("colour")) << o["name"].str();
    colours.insert(o["colour"].numbers());
  }
  EXPECT_EQ(parts, 18);
  EXPECT_GE(colours.size(), 3u);  // the file paints nuts, rods, plates and brackets apart
  const io::Json results = io::read_json_file(dir.file("out/results.json"));
  bool found = false;
  for (const io::Json& o : results["cell"].elements()) found = found || o["name"].str() == "as1/plate_1";
  EXPECT_TRUE(found);
  // the robot as its URDF draws it: the built-in UR3's visual cylinders, one mesh per body, and the
  // capsules of those bodies left out of the renders
  ASSERT_EQ(scene["robot_visuals"].size(), 7u);
  for (const io::Json& v : scene["robot_visuals"].elements()) EXPECT_GT(v["triangles"].integer(), 0);
  const io::Json& robot = scene["robots"][0];
  EXPECT_EQ(robot["body_poses"].size(), 7u);  // the root and the 6 moving bodies
  for (const io::Json& c : robot["capsules"].elements()) EXPECT_TRUE(c["has_visual"].boolean()) << c["link"].str();
}

}  // namespace
}  // namespace wearplace
