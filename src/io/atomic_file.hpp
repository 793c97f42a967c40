#pragma once
// One file replaced whole: a reader never sees half of it, and a failed write leaves the previous one.

#include <string>

namespace wearplace::io {

// Writes `content` to `path` through a temporary file in the same folder and a rename. OutputError on failure.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace wearplace::io
