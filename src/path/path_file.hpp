#pragma once
// Reading path files (YAML, docs/path-format.md) into a PathSpec, with file, line and key in every error.

#include <string>

#include "io/yaml.hpp"
#include "path/path_spec.hpp"

namespace wearplace {

// A path file. Every unknown key is reported (all of them, with "did you mean").
PathSpec load_path_file(const std::string& file);

// A path given as a YAML mapping (a file's root, or inline in a study); unknown keys are recorded in
// the node's document (call YamlDocument::finish()).
PathSpec read_path(const io::YamlNode& node);

}  // namespace wearplace
