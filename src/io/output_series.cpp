#include "io/output_series.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/output_folder.hpp"

namespace wearplace::io {

void point_latest(const std::filesystem::path& base, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path tmp = base / ".latest.tmp", latest = base / "latest";
  std::error_code ec;
  fs::remove(tmp, ec);
  fs::create_directory_symlink(name, tmp, ec);
  if (!ec) fs::rename(tmp, latest, ec);
  if (ec) throw OutputError(fmt::format("cannot point '{}' at '{}': {}", latest.string(), name, ec.message()));
}

std::vector<std::string> prune_stamped(const std::filesystem::path& base, int keep) {
  namespace fs = std::filesystem;
  std::vector<std::string> removed;
  if (keep <= 0) return removed;
  std::vector<std::string> runs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(base, ec)) {
    const std::string name = e.path().filename().string();
    const bool stamp = name.size() >= 16 && name[8] == 'T' && name[15] == 'Z' &&
                       std::all_of(name.begin(), name.begin() + 8, [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
    if (stamp && e.is_directory() && !e.is_symlink() && fs::exists(e.path() / io::kOutputMarker)) runs.push_back(name);
  }
  std::sort(runs.begin(), runs.end());
  for (std::size_t i = 0; i + static_cast<std::size_t>(keep) < runs.size(); ++i) {
    fs::remove_all(base / runs[i], ec);
    if (ec) continue;
    fs::remove(base / ("." + runs[i] + ".lock"), ec);  // its writer's lock file (io::OutputFolder)
    removed.push_back(runs[i]);
  }
  return removed;
}

}  // namespace wearplace::io
