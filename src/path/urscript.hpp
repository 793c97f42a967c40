#pragma once
// URScript programs as tool paths (docs/path-format.md, "URScript programs"): the moves along the tool
// path, `movel`, `movep` and `movec`, with their a, v and r, poses p[x, y, z, rx, ry, rz] (metres, a
// rotation vector, in the robot's base frame) given literally or through variables, inside `def` ...
// `end`, with comments. The first move's target is where the path starts. Anything else in the
// lines read (movej, servoj, loops, calls) is refused with its line: `lines` takes part of a program.

#include <optional>
#include <string>
#include <utility>

#include "path/path_spec.hpp"

namespace wearplace {

struct UrScriptOptions {
  Pose placement = Pose::Identity();               // the program's frame (the robot's base) in the cell
  std::optional<std::pair<int, int>> lines;         // only these lines (1-based, inclusive)
  SourceLocation where;                              // the key that names the program, for messages
};

// InputError naming the file and line of what cannot be read or is not a tool-path move.
PathSpec load_urscript(const std::string& file, const UrScriptOptions& options = {});
PathSpec parse_urscript(const std::string& text, const std::string& name, const UrScriptOptions& options = {});

}  // namespace wearplace
