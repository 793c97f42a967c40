#pragma once
// The cell: what the robot must keep clear of, what it works on, and what it stands on
// (docs/cell-format.md). A description (plain structs, read from YAML) and the loaded cell (meshes in
// metres, z up, in the cell frame; or in the base frame for a mount that follows the base).

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cell/mesh.hpp"
#include "io/yaml.hpp"

namespace wearplace {

enum class ObjectRole {
  kObstacle,   // every link keeps clear
  kWorkpiece,  // the tool and the last link may touch it; every other link keeps clear
  kMount,      // what the robot stands on: an obstacle to every link but the base link
};
const char* to_string(ObjectRole role);

enum class ShapeKind { kMesh, kBox, kCylinder, kSphere, kPlane };
const char* to_string(ShapeKind kind);

struct CellObjectSpec {
  std::string name;
  ObjectRole role = ObjectRole::kObstacle;
  // a mount that moves with each candidate base; its pose is then in the robot's base frame
  bool follows_base = false;
  ShapeKind shape = ShapeKind::kBox;
  MeshImport mesh;                  // kMesh
  bool split = false;               // kMesh from STEP or IGES: one object per solid of the assembly
  Vector3 size = Vector3::Zero();   // kBox (m)
  double radius = 0.0;              // kCylinder, kSphere (m)
  double length = 0.0;              // kCylinder (m), along z of the object frame
  // kPlane: the plane z = 0 of the object frame, solid below (a floor or a table top)
  Pose X_PO = Pose::Identity();     // in the cell frame, or in the base frame when follows_base
  // a mount: the links that may touch it, replacing the list sampled for a mount that follows the base
  // (the links that touch it in every sampled pose) and the root link alone for a fixed one
  std::optional<std::vector<std::string>> touch_links;
  SourceLocation where;
};

struct CollisionSettings {
  double margin = 0.01;         // m, every link and the tool to obstacles
  double self_margin = 0.0;     // m, between links
  double horizon = 0.2;         // m, clearances beyond it read as "more than the horizon"
  bool self_collision = true;
  int allowed_samples = 20000;  // random joint poses for the allowed-collision list
  // link pairs never checked for self-collision, beside the adjacent, SRDF and sampled ones
  std::vector<std::pair<std::string, std::string>> allowed_pairs;
  std::vector<SourceLocation> allowed_pairs_where;  // each pair's place in the cell file, for messages
  bool skip_by_displacement = true;  // along a trajectory (docs/cell-format.md, the bound)
};

struct CellSpec {
  std::vector<CellObjectSpec> objects;
  CollisionSettings collision;
};

// A cell description from YAML (a study's `cell:` or a cell file's root); relative mesh paths resolve
// against `base_dir`. Unknown keys are recorded in the node's document.
CellSpec read_cell(const io::YamlNode& node, const std::string& base_dir);
CellSpec load_cell_file(const std::string& file);

struct CellObject {
  CellObjectSpec spec;
  TriangleMesh mesh;   // kMesh, kBox, kCylinder: in the cell frame (base frame when follows_base)
  MeshInfo info;       // triangle count, scale applied, watertight
  // STEP and IGES: the tessellation's bound (m), added to the margin against this object, so that the
  // chordal error stays on the safe side; and the colour the file gives the part (sRGB 0..1)
  double inflate = 0.0;
  std::optional<std::array<float, 3>> colour;
  Eigen::AlignedBox3d bounds;  // in the same frame as the mesh (planes: empty)
  // analytic shapes in the same frame: sphere centre, plane point and upward normal
  Vector3 center = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();
};

struct Cell {
  std::vector<CellObject> objects;
  CollisionSettings collision;
  std::size_t triangle_count() const;
};

// Loads every mesh and places every object. Diagnostics: per object, its triangles, scale and bounds;
// warnings for dropped triangles, overridden axes and meshes that are not closed (a link inside them
// reads as clear).
Cell build_cell(const CellSpec& spec, Diagnostics& diagnostics);

}  // namespace wearplace
