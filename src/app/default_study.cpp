#include "app/default_study.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wearplace::embedded {
extern const char default_study[];
extern const char default_path_a[], default_path_b[], default_path_c[], default_path_d[], default_path_e[];
}  // namespace wearplace::embedded

namespace wearplace::app {

namespace fs = std::filesystem;

DefaultStudy::DefaultStudy() {
  char name[] = "/tmp/wearplace-default-XXXXXX";
  if (!mkdtemp(name)) throw OutputError("cannot make a temporary folder for the default study");
  root_ = name;
  // the same layout as in the source tree: ur3-paper/study.yaml refers to ../paths/X.yaml
  const std::pair<const char*, const char*> files[] = {{"ur3-paper/study.yaml", embedded::default_study}, {"paths/A.yaml", embedded::default_path_a},
                                                       {"paths/B.yaml", embedded::default_path_b},       {"paths/C.yaml", embedded::default_path_c},
                                                       {"paths/D.yaml", embedded::default_path_d},       {"paths/E.yaml", embedded::default_path_e}};
  for (const auto& [file, text] : files) {
    const fs::path p = fs::path(root_) / file;
    fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary);
    out << text;
    if (!out) throw OutputError(fmt::format("cannot write the default study to '{}'", p.string()));
  }
  study_ = (fs::path(root_) / "ur3-paper/study.yaml").string();
}

DefaultStudy::~DefaultStudy() {
  std::error_code ec;
  fs::remove_all(root_, ec);
}

}  // namespace wearplace::app
