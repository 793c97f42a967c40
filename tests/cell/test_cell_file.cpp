#include "cell/cell.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::input_error_message;
using testing::source_path;
using testing::TempDir;
using testing::write_text;

TEST(CellFile, TheSampleCellLoadsInMillimetresWithItsBoundsAndRoles) {
  const CellSpec spec = load_cell_file(source_path("assets/cells/workcell/cell.yaml"));
  ASSERT_EQ(spec.objects.size(), 4u);
  EXPECT_DOUBLE_EQ(spec.collision.margin, 0.01);
  EXPECT_DOUBLE_EQ(spec.collision.horizon, 0.2);
  Diagnostics d;
  const Cell cell = build_cell(spec, d);
  EXPECT_EQ(d.warning_count(), 0u);
  const CellObject& table = cell.objects[0];
  EXPECT_EQ(table.spec.role, ObjectRole::kMount);
  EXPECT_EQ(cell.objects[2].spec.role, ObjectRole::kWorkpiece);
  EXPECT_EQ(table.info.triangles, 60u);  // five boxes
  EXPECT_TRUE(table.info.watertight);
  EXPECT_LT((table.bounds.min() - Vector3(-0.6, -0.4, 0.0)).norm(), 1e-6);
  EXPECT_LT((table.bounds.max() - Vector3(0.6, 0.4, 0.8)).norm(), 1e-6);
  // one note per object: triangles, scale and bounds
  std::size_t notes = 0;
  for (const Diagnostic& x : d.items())
    if (x.severity == Severity::kNote && x.message.find("triangles, scale units (0.001 m per unit)") != std::string::npos) ++notes;
  EXPECT_EQ(notes, 4u);
}

// Units that make no sense: a part read at the wrong scale is 50 to 100 m across (refused beyond), or
// lands more than 20 m from the cell origin; a warning names the likely unit. Read right, no warning.
TEST(CellFile, AMeshAtAnUnlikelyScaleOrPlaceIsWarnedOf) {
  TempDir dir("units");
  auto warnings = [&](const std::string& object) {
    write_text(dir.file("cell.yaml"), fmt::format("objects:\n  - {{name: part, mesh: {}, {}}}\n", source_path("tests/data/meshes/box_mm.stl"), object));
    Diagnostics d;
    build_cell(load_cell_file(dir.file("cell.yaml")), d);
    std::string all;
    for (const Diagnostic& x : d.items())
      if (x.severity == Severity::kWarning) all += x.message + "\n";
    return all;
  };
  EXPECT_EQ(warnings("units: mm"), "");
  EXPECT_EQ(warnings("units: mm, xyz: [5, 0, 0]"), "");
  // (the box spans 100 to 500 mm: scaled by 0.05 it reaches 25 m out, by 0.15 it is 81 m across)
  const std::string far = warnings("scale: [0.05, 0.05, 0.05]");
  EXPECT_NE(far.find("object 'part' reaches 25 m from the cell origin"), std::string::npos) << far;
  EXPECT_NE(far.find("`units: mm`"), std::string::npos) << far;
  EXPECT_EQ(far.find("across"), std::string::npos) << far;
  const std::string big = warnings("scale: [0.15, 0.15, 0.15]");
  EXPECT_NE(big.find("80.78 m across"), std::string::npos) << big;
  EXPECT_NE(big.find("reaches 75 m"), std::string::npos) << big;
  const std::string placed = warnings("units: mm, xyz: [30, 0, 0]");
  EXPECT_NE(placed.find("reaches 30.5 m from the cell origin"), std::string::npos) << placed;
  EXPECT_NE(placed.find("placement (`xyz`) in millimetres"), std::string::npos) << placed;
}

TEST(CellFile, PrimitivesPosesAndSettings) {
  TempDir dir("cell");
  write_text(dir.file("cell.yaml"), R"(margin: 0.02
self_margin: 0.005
horizon: 0.3
self_collision: false
objects:
  - name: floor
    plane: true
    role: mount
  - name: pedestal
    cylinder: {radius: 0.1, length: 0.5}
    xyz: [0, 0, -0.25]
    role: mount
    follows_base: true
  - name: ball
    sphere: 0.05
    xyz: [0.4, 0, 0.3]
  - name: post
    box: [0.1, 0.1, 1.0]
    xyz: [0.5, 0.5, 0.5]
    rpy_deg: [0, 0, 45]
)");
  const CellSpec spec = load_cell_file(dir.file("cell.yaml"));
  EXPECT_DOUBLE_EQ(spec.collision.margin, 0.02);
  EXPECT_DOUBLE_EQ(spec.collision.self_margin, 0.005);
  EXPECT_FALSE(spec.collision.self_collision);
  ASSERT_EQ(spec.objects.size(), 4u);
  EXPECT_TRUE(spec.objects[1].follows_base);
  Diagnostics d;
  const Cell cell = build_cell(spec, d);
  // the post turned 45 degrees about z: its x extent is the diagonal of its square section
  EXPECT_NEAR(cell.objects[3].bounds.sizes().x(), 0.1 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(cell.objects[1].bounds.min().z(), -0.5, 1e-12);
  EXPECT_EQ(cell.triangle_count(), 12u + 48u * 4u);
}

std::string cell_error(const std::string& yaml) {
  TempDir dir("cell");
  write_text(dir.file("box_mm.stl"), testing::read_text(source_path("tests/data/meshes/box_mm.stl")));
  write_text(dir.file("cell.yaml"), yaml);
  return input_error_message([&] {
    Diagnostics d;
    build_cell(load_cell_file(dir.file("cell.yaml")), d);
  });
}

TEST(CellFile, MistakesNameTheFileLineAndKeyAndSayHowToFixThem) {
  std::string m = cell_error("objects:\n  - name: a\n    box: [1, 1, 1]\n    rol: mount\n");
  EXPECT_NE(m.find("cell.yaml:4"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'role'"), std::string::npos) << m;
  m = cell_error("objects:\n  - name: a\n    box: [1, 1, 1]\n    sphere: 1\n");
  EXPECT_NE(m.find("one shape"), std::string::npos) << m;
  m = cell_error("objects:\n  - name: a\n    mesh: box_mm.stl\n");
  EXPECT_NE(m.find("carry no unit"), std::string::npos) << m;
  EXPECT_NE(m.find("cell.yaml:3"), std::string::npos) << m;
  m = cell_error("objects:\n  - name: a\n    mesh: box_mm.stl\n    units: milimeter\n");
  EXPECT_NE(m.find("unknown unit 'milimeter'"), std::string::npos) << m;
  m = cell_error("objects:\n  - name: a\n    mesh: box_mm.stl\n    units: m\n");
  EXPECT_NE(m.find("too large"), std::string::npos) << m;
  m = cell_error("objects:\n  - name: a\n    box: [1, 1, 1]\n    follows_base: true\n");
  EXPECT_NE(m.find("only a mount can follow the base"), std::string::npos) << m;
  m = cell_error("objects:\n  - name: a\n    box: [1, 0, 1]\n");
  EXPECT_NE(m.find("positive"), std::string::npos) << m;
  m = cell_error("objects:\n  - name: a\n    box: [1, 1, 1]\n  - name: a\n    sphere: 1\n");
  EXPECT_NE(m.find("used twice"), std::string::npos) << m;
  m = cell_error("margin: 0.3\nobjects: []\n");
  EXPECT_NE(m.find("horizon"), std::string::npos) << m;
  m = cell_error("objects:\n  - name: a\n    box: [1, 1, 1]\n    units: mm\n");
  EXPECT_NE(m.find("applies to a mesh"), std::string::npos) << m;
}

}  // namespace
}  // namespace wearplace
