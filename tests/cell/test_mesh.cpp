#include "cell/mesh.hpp"

#include <gtest/gtest.h>

#include "cell/cell.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::input_error_message;
using testing::source_path;
using testing::TempDir;
using testing::write_text;

const Eigen::AlignedBox3d kBox(Vector3(0.1, 0.2, 0.3), Vector3(0.5, 0.5, 0.5));

TriangleMesh load(const std::string& relative, std::optional<double> units, std::optional<UpAxis> up, MeshInfo& info,
                  Diagnostics& d) {
  MeshImport import;
  import.file = source_path("tests/data/meshes/" + relative);
  import.units = units;
  import.up_axis = up;
  return load_mesh(import, info, d);
}

TEST(Mesh, OneBoxInEveryFormatUnitAndUpAxisGivesOneWorldBoundingBox) {
  struct Case {
    const char* file;
    std::optional<double> units;
    std::optional<UpAxis> up;
  };
  // (tests/data/meshes/make_meshes.py writes the same box in each)
  for (const Case& c : {Case{"box_mm.stl", 0.001, {}}, Case{"box_mm_ascii.stl", 0.001, {}}, Case{"box_m.obj", 1.0, {}},
                        Case{"box_in_zup.dae", {}, {}}, Case{"box_m_yup.dae", {}, {}}, Case{"box.gltf", {}, {}},
                        Case{"box_mm.3mf", {}, {}}, Case{"box_mm_quads.ply", 0.001, {}}, Case{"box_m.ply", 1.0, {}}}) {
    SCOPED_TRACE(c.file);
    MeshInfo info;
    Diagnostics d;
    const TriangleMesh mesh = load(c.file, c.units, c.up, info, d);
    EXPECT_EQ(mesh.size(), 12u);
    EXPECT_EQ(info.triangles, 12u);
    EXPECT_TRUE(info.watertight);
    const Eigen::AlignedBox3d box = mesh.bounds();
    EXPECT_LT((box.min() - kBox.min()).norm(), 1e-6) << box.min().transpose();
    EXPECT_LT((box.max() - kBox.max()).norm(), 1e-6) << box.max().transpose();
    EXPECT_EQ(d.warning_count(), 0u);
  }
}

TEST(Mesh, AnUpAxisGivenForAFormatThatCarriesOneOverridesItWithAWarning) {
  // the glTF box read as z up: y and z swap back
  MeshInfo info;
  Diagnostics d;
  const TriangleMesh mesh = load("box.gltf", {}, UpAxis::kZ, info, d);
  EXPECT_EQ(d.warning_count(), 1u);
  EXPECT_NE(d.items()[0].message.find("overrides"), std::string::npos);
  EXPECT_NEAR(mesh.bounds().max().y(), 0.5, 1e-6);   // was z: 0.3 + 0.2
  EXPECT_NEAR(mesh.bounds().min().z(), -0.5, 1e-6);  // was -y
  // a Z_UP DAE read with up_axis y: the file's own direction is ignored, its z becomes -y
  const TriangleMesh dae = load("box_in_zup.dae", {}, UpAxis::kY, info, d);
  EXPECT_NEAR(dae.bounds().min().y(), -0.5, 1e-6);
}

TEST(Mesh, UnitsAreRequiredWhereTheFormatHasNone) {
  for (const char* f : {"box_mm.stl", "box_m.obj"}) {
    MeshInfo info;
    Diagnostics d;
    const std::string msg = input_error_message([&] { load(f, {}, {}, info, d); });
    EXPECT_NE(msg.find("carry no unit"), std::string::npos) << msg;
    EXPECT_NE(msg.find("units: mm"), std::string::npos) << msg;
  }
}

TEST(Mesh, BadFilesAreClearErrors) {
  TempDir dir("mesh");
  MeshInfo info;
  Diagnostics d;
  auto message = [&](const std::string& file, std::optional<double> units = 0.001) {
    MeshImport import;
    import.file = file;
    import.units = units;
    import.where.key = "cell.objects[0].mesh";
    return input_error_message([&] { load_mesh(import, info, d); });
  };
  EXPECT_NE(message(dir.file("nope.stl")).find("file not found"), std::string::npos);
  write_text(dir.file("part.step"), "ISO-10303-21;\n");
  const std::string step = message(dir.file("part.step"), std::nullopt);
  EXPECT_NE(step.find("OpenCASCADE could not read it as STEP"), std::string::npos) << step;
  write_text(dir.file("part.fbx"), "x");
  EXPECT_NE(message(dir.file("part.fbx")).find("not supported"), std::string::npos);
  // corrupt: a binary STL header that promises triangles it does not have
  write_text(dir.file("broken.stl"), std::string(80, ' ') + std::string("\x10\x00\x00\x00", 4) + "xx");
  const std::string broken = message(dir.file("broken.stl"));
  EXPECT_NE(broken.find("assimp could not read it"), std::string::npos) << broken;
  EXPECT_NE(broken.find("broken.stl"), std::string::npos) << broken;
  // empty
  write_text(dir.file("empty.obj"), "# nothing\nv 0 0 0\n");
  const std::string empty = message(dir.file("empty.obj"));
  EXPECT_NE(empty.find("contains no triangles"), std::string::npos) << empty;
  // not finite
  write_text(dir.file("nan.obj"), "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  const std::string nan = message(dir.file("nan.obj"), 1.0);
  EXPECT_NE(nan.find("vertex 2 is not finite"), std::string::npos) << nan;
  EXPECT_NE(nan.find("nan.obj"), std::string::npos) << nan;
  // a unit mistake: a 0.4 m box said to be in metres while drawn in mm
  const std::string huge = message(source_path("tests/data/meshes/box_mm.stl"), 1.0);
  EXPECT_NE(huge.find("too large"), std::string::npos) << huge;
  EXPECT_NE(huge.find("units: mm"), std::string::npos) << huge;
  const std::string tiny = message(source_path("tests/data/meshes/box_m.obj"), 0.001);
  EXPECT_NE(tiny.find("too small"), std::string::npos) << tiny;
}

// The importer's child process serves every import; when a file kills it (assimp aborts on a broken
// 3MF zip), that file is refused and the next import forks a new child.
TEST(Mesh, TheImporterOutlivesAFileThatKillsIt) {
  MeshInfo info;
  Diagnostics d;
  const Eigen::AlignedBox3d before = load("box_m.obj", 1.0, std::nullopt, info, d).bounds();
  for (int round = 0; round < 3; ++round) {
    MeshImport broken;
    broken.file = source_path("tests/data/meshes/broken_zip.3mf");
    const std::string m = input_error_message([&] { load_mesh(broken, info, d); });
    EXPECT_NE(m.find("the importer (assimp) crashed on it (Aborted)"), std::string::npos) << m;
    const Eigen::AlignedBox3d after = load("box_m.obj", 1.0, std::nullopt, info, d).bounds();
    EXPECT_TRUE(after.isApprox(before)) << round;
    EXPECT_EQ(load("box_mm.stl", 0.001, std::nullopt, info, d).triangles.size(), 12u) << round;
  }
}

// the importer's CPU limit: a file that keeps assimp busy is refused once its budget is spent (here 1 s,
// with the memory limit out of the way)
TEST(Mesh, AnImportPastItsCpuTimeIsRefused) {
  ImportLimits limits;
  limits.cpu_seconds = 1.0;
  limits.memory_bytes = 64e9;
  set_import_limits(limits);
  MeshImport bomb;
  bomb.file = source_path("tests/data/meshes/count_bomb.dae");
  MeshInfo info;
  Diagnostics d;
  const std::string m = input_error_message([&] { load_mesh(bomb, info, d); });
  set_import_limits(ImportLimits{});
#if defined(__SANITIZE_ADDRESS__)
  // (under AddressSanitizer there is no address space limit, and its allocator may abort the child first)
  EXPECT_TRUE(m.find("took more than 1 s of CPU time on it") != std::string::npos || m.find("crashed on it") != std::string::npos) << m;
#else
  EXPECT_NE(m.find("the importer (assimp) took more than 1 s of CPU time on it"), std::string::npos) << m;
#endif
  EXPECT_EQ(load("box_m.obj", 1.0, std::nullopt, info, d).triangles.size(), 12u);
}

TEST(Mesh, DegenerateTrianglesAreDroppedAndCounted) {
  TempDir dir("mesh");
  write_text(dir.file("deg.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 2 4\nf 1 1 3\n");
  MeshImport import;
  import.file = dir.file("deg.obj");
  import.units = 1.0;
  MeshInfo info;
  Diagnostics d;
  const TriangleMesh mesh = load_mesh(import, info, d);
  EXPECT_EQ(mesh.size(), 1u);
  EXPECT_EQ(info.degenerate, 2u);
  EXPECT_EQ(d.warning_count(), 1u);  // the dropped triangles (not being closed is warned by the cell)
  EXPECT_FALSE(info.watertight);
}

TEST(Mesh, PrimitivesAreClosedAndOutward) {
  for (const TriangleMesh& m : {make_box_mesh(Vector3(0.2, 0.4, 0.6)), make_cylinder_mesh(0.1, 0.5)}) {
    EXPECT_TRUE(is_watertight(m));
    // divergence theorem: the signed volume is positive when the faces point outwards
    double volume = 0.0;
    for (const auto& t : m.triangles)
      volume += m.vertices[static_cast<std::size_t>(t[0])].dot(
                    m.vertices[static_cast<std::size_t>(t[1])].cross(m.vertices[static_cast<std::size_t>(t[2])])) / 6.0;
    EXPECT_GT(volume, 0.0);
  }
  // one face turned inside out, or one missing: not closed
  TriangleMesh flipped = make_box_mesh(Vector3::Ones());
  std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
  EXPECT_FALSE(is_watertight(flipped));
  TriangleMesh open = make_box_mesh(Vector3::Ones());
  open.triangles.pop_back();
  EXPECT_FALSE(is_watertight(open));
  // two closed boxes sharing an edge are still closed
  TriangleMesh pair = make_box_mesh(Vector3::Ones());
  TriangleMesh other = make_box_mesh(Vector3::Ones());
  other.transform(make_pose(Vector3(1, 1, 0)));
  pair.append(other);
  EXPECT_TRUE(is_watertight(pair));
  // the cylinder's polygon circumscribes: its faces never come inside the true radius
  const TriangleMesh c = make_cylinder_mesh(0.1, 0.5, 48);
  for (const Vector3& v : c.vertices) {
    if (v.head<2>().norm() > 0) {
      EXPECT_GE(v.head<2>().norm(), 0.1);
    }
  }
}

}  // namespace
}  // namespace wearplace
