#pragma once
// A nightly series of output folders (run --timestamped): base/<UTC stamp>/ per run, base/latest
// pointing at the newest, the oldest pruned beyond a count.

#include <filesystem>
#include <string>
#include <vector>

namespace wearplace::io {

// base/latest -> name, replaced atomically (a symbolic link renamed over the old one); OutputError on failure
void point_latest(const std::filesystem::path& base, const std::string& name);

// The stamped runs in base beyond the newest `keep` (0: keep all), oldest first, removed; only folders
// this tool wrote (with its marker) and named by a stamp are touched. Returns their names.
std::vector<std::string> prune_stamped(const std::filesystem::path& base, int keep);

}  // namespace wearplace::io
