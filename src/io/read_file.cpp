#include "io/read_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wearplace::io {

void check_input_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) return;
  if (!fs::is_regular_file(status))
    throw InputError(Problem{{path, 0, 0, {}},
                             fmt::format("is not a regular file but {}", fs::is_directory(status) ? "a folder" : "a FIFO, socket or device"),
                             "give the path of a file"});
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxInputFileBytes)
    throw InputError(Problem{{path, 0, 0, {}}, fmt::format("is {:.1f} GiB, more than the {} GiB an input file may be", static_cast<double>(size) / (1 << 30),
                                                           kMaxInputFileBytes >> 30),
                             "reduce the file (a mesh: decimate it in the CAD tool)"});
}

std::optional<std::string> read_file(const std::string& path) {
  check_input_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return ss.str();
}

}  // namespace wearplace::io
