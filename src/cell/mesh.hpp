#pragma once
// Triangle meshes of the cell: loading CAD files (assimp stays inside mesh.cpp), unit and up-axis
// handling, primitives as meshes, and the checks every mesh passes (finite, not empty, sane size).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "core/spatial.hpp"

namespace wearplace {

struct TriangleMesh {
  std::vector<Vector3> vertices;
  std::vector<std::array<int, 3>> triangles;

  std::size_t size() const { return triangles.size(); }
  Eigen::AlignedBox3d bounds() const;
  void transform(const Pose& X);  // moves every vertex
  void append(const TriangleMesh& other);
};

enum class UpAxis { kZ, kY };

struct MeshImport {
  std::string file;              // resolved path
  std::optional<double> units;   // metres per file unit (m 1, mm 0.001, in 0.0254), when given
  std::optional<Vector3> scale;  // an explicit scale (replaces units)
  std::optional<UpAxis> up_axis; // when given; else the format's own (glTF y, DAE its file's, others z)
  double tessellation = 0.0005;  // STEP and IGES: the chordal tolerance of their triangles (m)
  SourceLocation where;          // the object's key, for messages
};

// One named solid of a STEP or IGES assembly: a run of the loaded mesh's triangles.
struct MeshPart {
  std::string name;              // as the file names it ("" when it does not)
  std::optional<std::array<float, 3>> colour;  // sRGB 0..1, when the file gives one
  std::size_t first = 0, count = 0;  // its triangles in the mesh
};

struct MeshInfo {
  std::string format;          // "stl", "obj", ...
  std::size_t triangles = 0;   // kept
  std::size_t degenerate = 0;  // dropped (zero area)
  Vector3 scale = Vector3::Ones();  // applied to the file's coordinates
  std::string scale_source;    // "units: mm", "scale", "DAE <unit>", "3MF default (mm)", "glTF (metres)"
  UpAxis up_axis = UpAxis::kZ; // of the file, as used
  bool watertight = false;     // closed and consistently oriented: every edge used as often in each
                               // direction (after merging equal vertices), so ray parity is sound
  // STEP and IGES: the chordal tolerance used (m; 0 for other formats: their triangles are the surface)
  // and the assembly's solids, in the mesh's order
  double tessellation = 0.0;
  std::vector<MeshPart> parts;
};

// What one import may take: assimp believes the counts a corrupt file declares and may allocate and loop
// without end, so its child process runs under a CPU time and an address space limit (the latter not
// under AddressSanitizer, whose shadow memory needs the address space). Past either, the file is refused.
struct ImportLimits {
  double cpu_seconds = 120.0;
  double memory_bytes = 1.0 * (1ull << 30);  // beyond the child's size at the import's start ...
  double memory_per_file_byte = 200.0;       // ... plus this much per byte of the file
};
void set_import_limits(const ImportLimits& limits);  // for every later import (tests and fuzzing take smaller ones)

// Forks the importer's child now if it is not running. Call it before other threads start (Embree's and
// TBB's workers): a fork while another thread holds an allocator lock leaves the child waiting on it for
// ever (seen under AddressSanitizer, whose allocator takes no lock around a fork).
void start_mesh_importer();

// Metres per unit for a `units` value ("m", "mm", "cm", "in"); nullopt for anything else.
std::optional<double> parse_length_unit(const std::string& unit);

// The file extensions read here (lower case, no dot): assimp's, then STEP and IGES (OpenCASCADE).
const std::vector<std::string>& supported_mesh_formats();

// Loads a mesh file in metres, z up, in the object's own frame (node transforms flattened, the root's
// included). InputError (exit code 2) for: a missing file, a format that does not load, a corrupt file
// (with what assimp or OpenCASCADE said), a format without units given neither `units` nor `scale`, a
// unit given for a STEP or IGES file (they carry theirs), an empty mesh, non-finite vertices, a size
// that suggests a unit mistake. Zero-area triangles are dropped and counted.
TriangleMesh load_mesh(const MeshImport& import, MeshInfo& info, Diagnostics& diagnostics);

// Drops zero-area triangles (returns how many), checks for non-finite vertices (an InputError that
// names `name` at `where`).
std::size_t clean_mesh(TriangleMesh& mesh, const std::string& name, const SourceLocation& where);

// Whether the surface is closed and consistently oriented: once vertices at equal positions are merged,
// every edge is used as often in one direction as in the other.
bool is_watertight(const TriangleMesh& mesh);

// Primitive solids as closed meshes, centred on their frame (cylinder axis z). The cylinder's polygon
// circumscribes the circle, so its surface is never inside the true cylinder (at most
// r (1 / cos(pi / sides) - 1) outside: 0.2 % of r with 48 sides).
TriangleMesh make_box_mesh(const Vector3& size);
TriangleMesh make_cylinder_mesh(double radius, double length, int sides = 48);
// A sphere as latitude and longitude bands, for drawing (inscribed: not for clearances).
TriangleMesh make_sphere_mesh(double radius, int bands = 12);

}  // namespace wearplace
