#include "app/init_command.hpp"

#include <filesystem>
#include <fstream>
#include <ostream>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wearplace::embedded {
extern const char init_study[], init_path[], init_cell[];
}  // namespace wearplace::embedded

namespace wearplace::app {

namespace fs = std::filesystem;

int run_init(const InitRequest& request, std::ostream& out) {
  std::string study = embedded::init_study;
  const std::string builtin = "  urdf: ur3                   # a URDF file, or a built-in robot: ur3";
  if (request.robot != "ur3") {
    const std::size_t at = study.find(builtin);
    std::string line = fmt::format("  urdf: {}   # a URDF file, or a built-in robot: ur3", request.robot);
    if (!request.xacro_args.empty()) {
      line += "\n  xacro_args:";
      for (const auto& [name, value] : request.xacro_args) line += fmt::format("\n    {}: \"{}\"", name, value);
    }
    if (at != std::string::npos) study.replace(at, builtin.size(), line);
  }
  const std::pair<std::string, std::string> files[] = {{"study.yaml", study}, {"path.yaml", embedded::init_path}, {"cell.yaml", embedded::init_cell}};
  std::error_code ec;
  fs::create_directories(request.dir, ec);
  if (ec) throw OutputError(fmt::format("cannot make '{}': {}", request.dir, ec.message()));
  if (!request.force)
    for (const auto& [name, text] : files)
      if (fs::exists(fs::path(request.dir) / name))
        throw InputError(fmt::format("'{}' exists already", (fs::path(request.dir) / name).string()),
                         "choose an empty folder, or pass --force to overwrite the starter files");
  for (const auto& [name, text] : files) {
    const fs::path p = fs::path(request.dir) / name;
    std::ofstream f(p, std::ios::binary);
    f << text;
    if (!f) throw OutputError(fmt::format("cannot write '{}'", p.string()));
    out << "wrote " << p.string() << '\n';
  }
  const std::string study_file = (fs::path(request.dir) / "study.yaml").string();
  out << fmt::format("next: wearplace validate {0}   (what it understood, how long it takes)\n"
                     "      wearplace run {0}        (the search and the report)\n",
                     study_file);
  if (request.robot != "ur3")
    out << "note: the starter path and cell are sized for a UR3; check them against your robot's reach\n";
  return 0;
}

}  // namespace wearplace::app
