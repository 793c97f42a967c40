#pragma once
// A whole file's bytes, or nothing when it cannot be opened or read (callers say why, with their hint).

#include <optional>
#include <string>

namespace wearplace::io {

std::optional<std::string> read_file(const std::string& path);

}  // namespace wearplace::io
