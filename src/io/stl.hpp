#pragma once
// Binary STL, the format of the meshes an output folder keeps for its 3-D views (scene/*.stl, metres):
// readable by every CAD viewer, and by the report without the cell's importers.

#include <string>
#include <vector>

#include "core/spatial.hpp"

namespace wearplace::io {

// `corners` holds 3 vertices per triangle; normals are computed
std::string binary_stl(const std::vector<Vector3>& corners, const std::string& header = "wearplace");
// InputError naming the file when it is missing, truncated or not binary STL
std::vector<Vector3> read_binary_stl(const std::string& path);

}  // namespace wearplace::io
