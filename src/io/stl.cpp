#include "io/stl.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/read_file.hpp"

namespace wearplace::io {

namespace {

void put_float(std::string& out, double v) {
  const float f = static_cast<float>(v);
  char b[4];
  std::memcpy(b, &f, 4);
  out.append(b, 4);
}

}  // namespace

std::string binary_stl(const std::vector<Vector3>& corners, const std::string& header) {
  std::string out(80, ' ');
  out.replace(0, std::min<std::size_t>(header.size(), 80), header.substr(0, 80));
  const std::uint32_t n = static_cast<std::uint32_t>(corners.size() / 3);
  char b[4];
  std::memcpy(b, &n, 4);
  out.append(b, 4);
  for (std::uint32_t t = 0; t < n; ++t) {
    const Vector3& a = corners[3 * t];
    const Vector3& p = corners[3 * t + 1];
    const Vector3& c = corners[3 * t + 2];
    Vector3 normal = (p - a).cross(c - a);
    if (normal.norm() > 0) normal.normalize();
    for (int i = 0; i < 3; ++i) put_float(out, normal[i]);
    for (const Vector3* v : {&a, &p, &c})
      for (int i = 0; i < 3; ++i) put_float(out, (*v)[i]);
    out.append(2, '\0');
  }
  return out;
}

std::vector<Vector3> read_binary_stl(const std::string& path) {
  const std::optional<std::string> bytes = read_file(path);
  if (!bytes) throw InputError(fmt::format("cannot read mesh '{}'", path), "the output folder is incomplete: rerun the study");
  const std::string& s = *bytes;
  std::uint32_t n = 0;
  if (s.size() >= 84) std::memcpy(&n, s.data() + 80, 4);
  if (s.size() < 84 || s.size() != 84 + 50 * static_cast<std::size_t>(n))
    throw InputError(fmt::format("'{}' is not a binary STL file ({} bytes; {} triangles declared)", path, s.size(), n),
                     "the output folder is damaged: rerun the study");
  std::vector<Vector3> out;
  out.reserve(3 * n);
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* rec = s.data() + 84 + 50 * static_cast<std::size_t>(t) + 12;
    for (int v = 0; v < 3; ++v) {
      float f[3];
      std::memcpy(f, rec + 12 * v, 12);
      out.emplace_back(f[0], f[1], f[2]);
    }
  }
  return out;
}

}  // namespace wearplace::io
