// STEP and IGES through OpenCASCADE on real files (tests/data/cad): their bounds against an independent
// reading of the file (a box's vertices, a bilinear patch's corner points, read here from the text), an
// assembly split into its named solids, the tessellation's bound added to the margin, and bad files.

#include <fstream>
#include <algorithm>
#include <map>
#include <sstream>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cell/clearance.hpp"
#include "cell/collision_shapes.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "robot/urdf_loader.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::input_error_message;
using testing::read_text;
using testing::source_path;
using testing::TempDir;
using testing::write_text;

TriangleMesh load(const std::string& file, MeshInfo& info, Diagnostics& d, double tessellation = 0.0005) {
  MeshImport import;
  import.file = source_path("tests/data/cad/" + file);
  import.tessellation = tessellation;
  import.where.key = "cell.objects[0].mesh";
  return load_mesh(import, info, d);
}

// the box of a STEP file's vertices (VERTEX_POINT -> CARTESIAN_POINT), read from its text (mm), entity by
// entity ("#12 = CARTESIAN_POINT('',(0.,0.,0.));"; no std::regex: GCC 12 warns inside it under ASan)
Eigen::AlignedBox3d step_vertex_box(const std::string& file) {
  const std::string text = read_text(source_path("tests/data/cad/" + file));
  std::map<std::string, std::string> entities;  // "#12" -> "CARTESIAN_POINT('',(0.,0.,0.))"
  for (std::size_t at = text.find('#'); at != std::string::npos; at = text.find('#', at + 1)) {
    const std::size_t eq = text.find('=', at), end = text.find(';', at);
    if (eq == std::string::npos || end == std::string::npos || eq > end) continue;
    std::string id = text.substr(at, eq - at), body = text.substr(eq + 1, end - eq - 1);
    id.erase(std::remove_if(id.begin(), id.end(), ::isspace), id.end());
    body.erase(std::remove_if(body.begin(), body.end(), ::isspace), body.end());
    if (id.find_first_not_of("#0123456789") == std::string::npos) entities[id] = body;
    at = end;
  }
  Eigen::AlignedBox3d box;
  for (const auto& [id, body] : entities) {
    if (body.rfind("VERTEX_POINT(", 0) != 0) continue;
    const std::string point = entities.at(body.substr(body.find('#'), body.find(')') - body.find('#')));
    const std::string inner = point.substr(point.find(",(") + 2, point.find("))") - point.find(",(") - 2);
    std::stringstream in(inner);
    std::string x, y, z;
    std::getline(in, x, ',');
    std::getline(in, y, ',');
    std::getline(in, z, ',');
    box.extend(Vector3(std::stod(x), std::stod(y), std::stod(z)));
  }
  return box;
}

TEST(Cad, AStepBoxHasTheBoundsOfItsVertices) {
  MeshInfo info;
  Diagnostics d;
  const TriangleMesh mesh = load("test_ocaf.stp", info, d);
  const Eigen::AlignedBox3d truth = step_vertex_box("test_ocaf.stp");
  ASSERT_NEAR(truth.diagonal().norm(), std::sqrt(3.0) * 100.0, 1e-9);  // a 100 mm cube
  EXPECT_LT((mesh.bounds().min() - 1e-3 * truth.min()).norm(), 1e-12);
  EXPECT_LT((mesh.bounds().max() - 1e-3 * truth.max()).norm(), 1e-12);
  EXPECT_EQ(mesh.size(), 12u);  // six flat faces, two triangles each
  EXPECT_TRUE(info.watertight);
  EXPECT_NE(info.scale_source.find("millimetre"), std::string::npos) << info.scale_source;
  EXPECT_DOUBLE_EQ(info.tessellation, 0.0005);
}

TEST(Cad, AnIgesPatchHasTheBoundsOfItsCornersAndItsMisreadUnitIsCorrected) {
  MeshInfo info;
  Diagnostics d;
  const TriangleMesh mesh = load("testfile.igs", info, d);
  // the file's one surface (entity 128, degree 1 by 1) is the bilinear patch of these four corner points (mm),
  // read from its parameter section
  const Vector3 corners[] = {{0.6478892123989652, -1.511404777835494, 0}, {-17.4713751196072, 18.99888250379516, 0},
                             {22.26938756285151, 9.955893545296618, 0}, {1.831971402399674, 39.01970722272699, 0}};
  ASSERT_NE(read_text(source_path("tests/data/cad/testfile.igs")).find("-17.4713751196072D0,18.99888250379516D0"), std::string::npos);
  Eigen::AlignedBox3d truth;
  for (const Vector3& c : corners) truth.extend(1e-3 * c);
  EXPECT_LT((mesh.bounds().min() - truth.min()).norm(), 1e-9);
  EXPECT_LT((mesh.bounds().max() - truth.max()).norm(), 1e-9);
  // OpenCASCADE took the file for inches (25.4 times too large): the file's own unit flag (2, mm) wins, and says so
  ASSERT_FALSE(d.items().empty());
  bool said = false;
  for (const Diagnostic& item : d.items()) said = said || item.to_string().find("unit flag 2, which OpenCASCADE read as flag 1") != std::string::npos;
  EXPECT_TRUE(said);
  EXPECT_FALSE(info.watertight);  // a surface, not a solid
}

TEST(Cad, AnAssemblySplitsIntoItsNamedSolidsPlacedAsTheFileSays) {
  TempDir dir("cad");
  write_text(dir.file("cell.yaml"), fmt::format("objects:\n  - {{name: as1, mesh: {0}}}\n  - {{name: parts, mesh: {0}, split: true, xyz: [1, 0, 0]}}\n",
                                                source_path("tests/data/cad/as1-oc-214.stp")));
  Diagnostics d;
  const Cell cell = build_cell(load_cell_file(dir.file("cell.yaml")), d);
  ASSERT_EQ(cell.objects.size(), 19u);  // the whole, and its 18 solids
  const CellObject& whole = cell.objects[0];
  EXPECT_TRUE(whole.info.watertight);
  std::set<std::string> kinds;
  std::size_t triangles = 0;
  Eigen::AlignedBox3d parts;
  for (std::size_t i = 1; i < cell.objects.size(); ++i) {
    const CellObject& o = cell.objects[i];
    ASSERT_EQ(o.spec.name.rfind("parts/", 0), 0u) << o.spec.name;
    kinds.insert(o.spec.name.substr(6, o.spec.name.find('_') - 6));
    triangles += o.mesh.size();
    parts.extend(o.bounds);
    EXPECT_TRUE(o.info.watertight) << o.spec.name;
    EXPECT_DOUBLE_EQ(o.inflate, 0.0005);
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"bolt", "l-bracket", "nut", "plate", "rod"}));
  EXPECT_EQ(triangles, whole.mesh.size());
  // the parts together are the whole, 1 m along x
  EXPECT_LT((parts.min() - whole.bounds.min() - Vector3(1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((parts.max() - whole.bounds.max() - Vector3(1, 0, 0)).norm(), 1e-12);
}

TEST(Cad, TheTessellationsBoundIsAddedToTheMarginAgainstThePart) {
  // the STEP cube and the same cube as a box primitive, 0.35 m in front of the arm: the clearance to the
  // tessellated cube is the primitive's less the tessellation bound (flat faces: the triangles are exact)
  const RobotModel model = load_robot("ur3");
  VectorX q(6);
  q << 0.0, -1.2, 1.4, -1.8, -1.57, 0.0;
  KinematicsData fk(model);
  calc_forward_kinematics(model, q, fk);
  double clearance[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    CellObjectSpec o;
    o.name = "cube";
    if (k == 0) {
      o.shape = ShapeKind::kMesh;
      o.mesh.file = source_path("tests/data/cad/test_ocaf.stp");
      o.mesh.tessellation = 0.002;
      o.X_PO = make_pose(Vector3(0.30, -0.05, -0.05));
    } else {
      o.shape = ShapeKind::kBox;
      o.size = Vector3::Constant(0.1);
      o.X_PO = make_pose(Vector3(0.35, 0.0, 0.0));
    }
    CellSpec spec;
    spec.objects.push_back(o);
    spec.collision.horizon = 1.0;
    Diagnostics d;
    const Cell cell = build_cell(spec, d);
    CollisionWorld world(model, cell, make_robot_shapes(model, {}, *model.find_frame("tool0"), spec.collision, d));
    const auto data = world.make_data();
    clearance[k] = world.check_pose(fk, Pose::Identity(), *data).min_clearance;
  }
  ASSERT_LT(clearance[1], 0.5);
  EXPECT_NEAR(clearance[1] - clearance[0], 0.002, 1e-9) << clearance[0] << " " << clearance[1];
}

TEST(Cad, AFinerTessellationHasMoreTrianglesWithinTheCoarsersBound) {
  MeshInfo fine, coarse;
  Diagnostics d;
  const TriangleMesh a = load("eight_cyl.stp", fine, d, 0.0002), b = load("eight_cyl.stp", coarse, d, 0.005);
  EXPECT_GT(a.size(), b.size());
  // both lie within the coarse bound of the surface, so their bounds agree to it
  EXPECT_LT((a.bounds().min() - b.bounds().min()).cwiseAbs().maxCoeff(), 0.005);
  EXPECT_LT((a.bounds().max() - b.bounds().max()).cwiseAbs().maxCoeff(), 0.005);
}

// The unit mistake a cell designer makes: an assembly drawn in millimetres whose file says metres. Its
// shapes' box is measured before tessellation (at 0.5 mm, a 200 m assembly would be tessellated for
// minutes), and the diagonal the refusal gives is 1000 times the one of the file read right.
TEST(Cad, AnAssemblyFarTooLargeIsRefusedBeforeItIsTessellated) {
  MeshInfo info;
  Diagnostics d;
  const double right = load("as1-oc-214.stp", info, d).bounds().diagonal().norm();
  std::string text = read_text(source_path("tests/data/cad/as1-oc-214.stp"));
  int units = 0;
  for (std::size_t at = text.find("SI_UNIT(.MILLI.,.METRE.)"); at != std::string::npos; at = text.find("SI_UNIT(.MILLI.,.METRE.)"), ++units)
    text.replace(at, 24, "SI_UNIT($,.METRE.)");
  ASSERT_GT(units, 0);
  ASSERT_EQ(text.find(".MILLI."), std::string::npos);  // (each of its 27 contexts)
  TempDir dir("cad-huge");
  write_text(dir.file("as1-in-metres.stp"), text);
  MeshImport import;
  import.file = dir.file("as1-in-metres.stp");
  import.tessellation = 0.0005;
  import.where.key = "cell.objects[0].mesh";
  const std::string m = input_error_message([&] { load_mesh(import, info, d); });
  EXPECT_NE(m.find("measured on its shapes before tessellation, too large for a cell object"), std::string::npos) << m;
  EXPECT_NE(m.find("re-export it with the unit of its drawing"), std::string::npos) << m;
  EXPECT_EQ(m.find("units: mm"), std::string::npos) << m;  // (a STEP file's unit is its own: `units` is refused)
  const std::string marker = "diagonal is ";
  ASSERT_NE(m.find(marker), std::string::npos) << m;
  const double refused = std::stod(m.substr(m.find(marker) + marker.size()));
  // the tessellation's vertices lie on the surfaces, so the two boxes agree to the chordal bound (0.5 mm
  // of the right reading), and the message gives 4 digits
  EXPECT_NEAR(refused / 1000.0, right, 5e-4 * right + 0.0005) << m;
}

TEST(Cad, BadFilesAndKeysAreClearErrors) {
  TempDir dir("cad-bad");
  MeshInfo info;
  Diagnostics d;
  const auto message = [&](const std::string& file, const std::string& text) {
    write_text(dir.file(file), text);
    MeshImport import;
    import.file = dir.file(file);
    import.where.key = "cell.objects[0].mesh";
    return input_error_message([&] { load_mesh(import, info, d); });
  };
  const std::string cut = message("cut.step", read_text(source_path("tests/data/cad/as1-oc-214.stp")).substr(0, 4000));
  EXPECT_NE(cut.find("OpenCASCADE"), std::string::npos) << cut;
  EXPECT_NE(cut.find("cut.step"), std::string::npos) << cut;
  EXPECT_NE(message("empty.stp", "").find("OpenCASCADE"), std::string::npos);
  EXPECT_NE(message("junk.igs", "this is not IGES\n").find("OpenCASCADE"), std::string::npos);
  // a unit given for a file that carries its own
  MeshImport with_units;
  with_units.file = source_path("tests/data/cad/test_ocaf.stp");
  with_units.units = 0.001;
  EXPECT_NE(input_error_message([&] { load_mesh(with_units, info, d); }).find("STEP files carry their own unit"), std::string::npos);
  // the cell file's keys
  const auto cell_error = [&](const std::string& object) {
    write_text(dir.file("cell.yaml"), "objects:\n  - " + object + "\n");
    return input_error_message([&] { load_cell_file(dir.file("cell.yaml")); });
  };
  EXPECT_NE(cell_error(fmt::format("{{name: a, mesh: {}, tessellation_mm: 100}}", source_path("tests/data/cad/test_ocaf.stp")))
                .find("tessellation_mm 100 is outside 0.01 to 50 mm"),
            std::string::npos);
  EXPECT_NE(cell_error(fmt::format("{{name: a, mesh: {}, units: mm, split: true}}", source_path("tests/data/meshes/box_mm.stl")))
                .find("'split' applies to a STEP or IGES file, not to a stl mesh"),
            std::string::npos);
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// The robot's look (robot_visual_meshes): the KUKA KR16's URDF with its visual meshes pointed at the
// package's real collision STLs draws each body as that mesh, placed by its <visual> origin; with the
// URDF as published (its visual DAEs are not in the test data) each body falls back to its capsules,
// and a note says so.
TEST(RobotVisuals, EachBodyIsItsVisualMeshOrNothingWhenTheMeshIsMissing) {
  const std::string dir = source_path("tests/data/robots/kuka_kr16_support");
  RobotLoadOptions options;
  options.package_paths = {source_path("tests/data/robots")};
  Diagnostics d;
  const RobotModel as_published = load_robot(dir + "/urdf/kr16_2.urdf", options, &d);
  const std::vector<TriangleMesh> none = robot_visual_meshes(as_published, d);
  for (const TriangleMesh& m : none) EXPECT_TRUE(m.triangles.empty());
  bool noted = false;
  for (const Diagnostic& item : d.items()) noted = noted || item.to_string().find("the renders draw its collision capsules") != std::string::npos;
  EXPECT_TRUE(noted);

  std::string urdf = read_text(dir + "/urdf/kr16_2.urdf");
  for (std::size_t at = urdf.find("/visual/"); at != std::string::npos; at = urdf.find("/visual/")) urdf.replace(at, 8, "/collision/");
  for (std::size_t at = urdf.find(".dae"); at != std::string::npos; at = urdf.find(".dae")) urdf.replace(at, 4, ".stl");
  TempDir tmp("visuals");
  write_text(tmp.file("kr16.urdf"), urdf);
  Diagnostics d2;
  const RobotModel drawn = load_robot(tmp.file("kr16.urdf"), options, &d2);
  const std::vector<TriangleMesh> visuals = robot_visual_meshes(drawn, d2);
  int bodies = 0;
  for (std::size_t b = 0; b < drawn.bodies.size(); ++b) {
    if (drawn.bodies[b].visuals.empty()) continue;
    ++bodies;
    // the same triangles as the STL read on its own, moved by the visual's origin
    const Geometry& g = drawn.bodies[b].visuals.front();
    MeshImport import;
    import.file = g.mesh_path;
    import.scale = g.mesh_scale;
    MeshInfo info;
    TriangleMesh alone = load_mesh(import, info, d2);
    alone.transform(g.X_BG);
    ASSERT_EQ(visuals[b].size(), alone.size()) << drawn.bodies[b].name;
    EXPECT_LT((visuals[b].bounds().min() - alone.bounds().min()).norm(), 1e-12);
    EXPECT_LT((visuals[b].bounds().max() - alone.bounds().max()).norm(), 1e-12);
  }
  EXPECT_EQ(bodies, 7);
  // primitives: the built-in UR3 draws its cylinders
  const RobotModel ur3 = load_robot("ur3");
  const std::vector<TriangleMesh> cylinders = robot_visual_meshes(ur3, d2);
  int drawn_bodies = 0;
  for (const TriangleMesh& m : cylinders) drawn_bodies += m.triangles.empty() ? 0 : 1;
  EXPECT_EQ(drawn_bodies, 7);
}

TEST(RobotVisuals, ASphereMeshIsClosedAndOnItsRadius) {
  const TriangleMesh s = make_sphere_mesh(0.2);
  EXPECT_TRUE(is_watertight(s));
  for (const Vector3& v : s.vertices) EXPECT_NEAR(v.norm(), 0.2, 1e-12);
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// assimp's formats keep their material colour too (the colour most of the triangles have); a file
// without materials has none (not assimp's own default grey)
TEST(MeshColour, AnObjWithAMaterialKeepsItsDiffuseColour) {
  TempDir dir("colour");
  write_text(dir.file("part.mtl"), "newmtl orange\nKd 0.9 0.5 0.1\n");
  write_text(dir.file("part.obj"),
             "mtllib part.mtl\nv 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\nusemtl orange\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  MeshImport import;
  import.file = dir.file("part.obj");
  import.units = 1.0;
  MeshInfo info;
  Diagnostics d;
  load_mesh(import, info, d);
  ASSERT_EQ(info.parts.size(), 1u);
  ASSERT_TRUE(info.parts[0].colour.has_value());
  EXPECT_NEAR((*info.parts[0].colour)[0], 0.9f, 1e-6);
  EXPECT_NEAR((*info.parts[0].colour)[1], 0.5f, 1e-6);
  EXPECT_NEAR((*info.parts[0].colour)[2], 0.1f, 1e-6);
  MeshImport stl;
  stl.file = source_path("tests/data/meshes/box_mm.stl");
  stl.units = 0.001;
  MeshInfo plain;
  load_mesh(stl, plain, d);
  EXPECT_TRUE(plain.parts.empty());
}

}  // namespace
}  // namespace wearplace
