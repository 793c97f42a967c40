#pragma once
// The common pose keys of every input file: `xyz` (m), and `rpy_deg` (roll, pitch, yaw about fixed
// x, y, z) or `quaternion` ([x, y, z, w], normalised to 1e-3).

#include <optional>

#include "io/yaml.hpp"

namespace wearplace::io {

// rpy_deg or quaternion in the map `node`, if either is there (both: an error).
std::optional<Matrix3> read_rotation(const YamlNode& node);

// xyz and the rotation of the map `node`; identity parts where absent.
Pose read_pose(const YamlNode& node);

}  // namespace wearplace::io
