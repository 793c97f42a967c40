#include "cell/mesh.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cctype>
#include <csignal>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <tuple>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/material.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cell/cad_import.hpp"
#include "cell/file_checks.hpp"
#include "core/text.hpp"
#include "io/read_file.hpp"

// AddressSanitizer's shadow memory needs the whole address space: no RLIMIT_AS under it
#if defined(__SANITIZE_ADDRESS__)
#define WEARPLACE_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WEARPLACE_ADDRESS_SANITIZER 1
#endif
#endif
#ifndef WEARPLACE_ADDRESS_SANITIZER
#define WEARPLACE_ADDRESS_SANITIZER 0
#endif
#if WEARPLACE_ADDRESS_SANITIZER
#include <sanitizer/common_interface_defs.h>
#endif

namespace wearplace {

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (const Vector3& v : vertices) box.extend(v);
  return box;
}

void TriangleMesh::transform(const Pose& X) {
  for (Vector3& v : vertices) v = X * v;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

std::optional<double> parse_length_unit(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "mm") return 0.001;
  if (unit == "cm") return 0.01;
  if (unit == "in") return 0.0254;
  return std::nullopt;
}

const std::vector<std::string>& supported_mesh_formats() {
  static const std::vector<std::string> formats = {"stl", "obj", "ply", "gltf", "glb", "dae", "3mf", "step", "stp", "iges", "igs"};
  return formats;
}

namespace {

std::string lower_extension(const std::string& file) {
  std::string ext = std::filesystem::path(file).extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

[[noreturn]] void fail(const MeshImport& import, const std::string& what, const std::string& hint = {}) {
  throw InputError(Problem{import.where, fmt::format("mesh '{}': {}", import.file, what), hint});
}

// the diffuse colour of a mesh's material, when it has one
std::optional<std::array<float, 3>> material_colour(const aiScene* scene, const aiMesh* mesh) {
  if (mesh->mMaterialIndex >= scene->mNumMaterials) return std::nullopt;
  const aiMaterial* material = scene->mMaterials ? scene->mMaterials[mesh->mMaterialIndex] : nullptr;
  if (!material) return std::nullopt;
  aiString name;
  // (assimp gives a file without materials, an STL say, a grey one of its own: not the file's colour)
  if (material->Get(AI_MATKEY_NAME, name) == AI_SUCCESS && std::string(name.C_Str()) == AI_DEFAULT_MATERIAL_NAME) return std::nullopt;
  aiColor4D c;
  if (aiGetMaterialColor(material, AI_MATKEY_COLOR_DIFFUSE, &c) != AI_SUCCESS) return std::nullopt;
  return std::array<float, 3>{std::clamp(c.r, 0.0f, 1.0f), std::clamp(c.g, 0.0f, 1.0f), std::clamp(c.b, 0.0f, 1.0f)};
}

// every mesh of the node tree, its transforms applied; `colours` gets each triangle's material colour.
// The tree is walked with a stack of its own (a file may nest nodes deeper than a thread's stack), and
// a scene assimp left inconsistent is an error, not an index past an array.
std::string flatten(const aiScene* scene, TriangleMesh& out, std::vector<std::optional<std::array<float, 3>>>& colours, std::size_t& skipped, std::size_t& bad) {
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack = {{scene->mRootNode, aiMatrix4x4()}};
  std::size_t nodes = 0;
  while (!stack.empty()) {
    const auto [node, parent] = stack.back();
    stack.pop_back();
    if (++nodes > 10'000'000) return "its scene has more than 10 million nodes";
    const aiMatrix4x4 X = parent * node->mTransformation;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const unsigned index = node->mMeshes ? node->mMeshes[m] : scene->mNumMeshes;
      const aiMesh* mesh = scene->mMeshes && index < scene->mNumMeshes ? scene->mMeshes[index] : nullptr;
      if (!mesh || (mesh->mNumVertices > 0 && !mesh->mVertices) || (mesh->mNumFaces > 0 && !mesh->mFaces))
        return fmt::format("its scene refers to mesh {} of {}, which assimp did not make", index, scene->mNumMeshes);
      const std::optional<std::array<float, 3>> colour = material_colour(scene, mesh);
      const int offset = static_cast<int>(out.vertices.size());
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const aiVector3D p = X * mesh->mVertices[v];
        out.vertices.emplace_back(p.x, p.y, p.z);
      }
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices != 3 || !face.mIndices) {
          ++skipped;  // points and lines have no surface
          continue;
        }
        if (face.mIndices[0] >= mesh->mNumVertices || face.mIndices[1] >= mesh->mNumVertices || face.mIndices[2] >= mesh->mNumVertices) {
          ++bad;  // refers to a vertex the file does not have
          continue;
        }
        out.triangles.push_back({offset + static_cast<int>(face.mIndices[0]), offset + static_cast<int>(face.mIndices[1]),
                                 offset + static_cast<int>(face.mIndices[2])});
        colours.push_back(colour);
      }
    }
    // (children pushed last first: the walk visits them in their order, as a recursion would)
    for (unsigned c = node->mNumChildren; c > 0; --c)
      if (node->mChildren && node->mChildren[c - 1]) stack.emplace_back(node->mChildren[c - 1], X);
  }
  return {};
}

// the sizes of a cell object's box diagonal (m) past which a file's unit is taken for a mistake
constexpr double kLargestObjectDiagonal = 100.0, kSmallestObjectDiagonal = 0.01;

// What the importer makes of a file: the triangles of every mesh of its scene (points and lines
// skipped, faces that refer to missing vertices counted), or why it could not read it.
struct Imported {
  std::string error;  // empty: read
  TriangleMesh mesh;
  std::size_t skipped = 0, bad = 0;
  bool out_of_memory = false;  // past ImportLimits' memory
  // STEP and IGES: the file's unit, and its parts one after the other in `mesh` (their vertices and
  // triangles in blocks, in order)
  std::string unit, unit_note;  // unit_note: an IGES unit OpenCASCADE misread, corrected
  float colour[3] = {0, 0, 0};  // assimp: the material colour of most of the triangles
  std::uint32_t has_colour = 0;
  double untessellated_diagonal = 0;  // STEP and IGES: > 0, the box diagonal (m) of shapes too large to tessellate
  struct Part {
    std::uint64_t vertices = 0, triangles = 0;
    float colour[3] = {0, 0, 0};
    std::uint32_t has_colour = 0;
  };
  std::vector<Part> parts;
  std::vector<char> names;  // the parts' names, each ended by '\0'
};

Imported import_cad_file(const MeshImport& import) {
  Imported r;
  CadFile cad = import_cad(import.file, lower_extension(import.file), import.tessellation, kLargestObjectDiagonal);
  r.error = cad.error;
  r.untessellated_diagonal = cad.untessellated_diagonal;
  r.unit = cad.unit;
  r.unit_note = cad.corrected_unit;
  for (CadPart& part : cad.parts) {
    Imported::Part head;
    head.vertices = part.mesh.vertices.size();
    head.triangles = part.mesh.triangles.size();
    head.has_colour = part.has_colour ? 1 : 0;
    for (int k = 0; k < 3; ++k) head.colour[k] = part.colour[static_cast<std::size_t>(k)];
    r.parts.push_back(head);
    r.names.insert(r.names.end(), part.name.begin(), part.name.end());
    r.names.push_back('\0');
    r.mesh.append(part.mesh);
  }
  return r;
}

Imported import_scene(const MeshImport& import) {
  if (is_cad_format(lower_extension(import.file))) return import_cad_file(import);
  Imported r;
  Assimp::Importer importer;
  // the up axis of a DAE file is applied by assimp (to y up) unless the study gives its own
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, import.up_axis.has_value());
  // no JoinIdenticalVertices: it dominates the load time (docs/dependencies.md), and collision needs no shared vertices
  const aiScene* scene = importer.ReadFile(import.file, aiProcess_Triangulate);
  if (!scene || !scene->mRootNode) {
    r.error = importer.GetErrorString();
    if (r.error.empty()) r.error = "no scene";
    return r;
  }
  std::vector<std::optional<std::array<float, 3>>> colours;
  r.error = flatten(scene, r.mesh, colours, r.skipped, r.bad);
  if (!r.error.empty()) return r;
  // the colour most of the triangles have (a part has one colour in the renders)
  std::map<std::array<float, 3>, std::size_t> count;
  for (const auto& c : colours)
    if (c) ++count[*c];
  const auto most = std::max_element(count.begin(), count.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  if (most != count.end() && 2 * most->second >= colours.size()) {
    r.colour[0] = most->first[0], r.colour[1] = most->first[1], r.colour[2] = most->first[2];
    r.has_colour = 1;
  }
  return r;
}

const char* importer_name(const MeshImport& import) { return is_cad_format(lower_extension(import.file)) ? "OpenCASCADE" : "assimp"; }

// The bytes of an Imported, and of a request for one, through a socket.
bool send_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL);  // (a dead peer is an error here, not a SIGPIPE)
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}
bool receive_all(int fd, void* data, std::size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}
template <class T>
void put_vector(std::string& out, const std::vector<T>& v) {
  const std::uint64_t n = v.size();
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  if (n > 0) out.append(reinterpret_cast<const char*>(v.data()), n * sizeof(T));
}
template <class T>
bool read_vector(const std::string& bytes, std::size_t& at, std::vector<T>& v) {
  std::uint64_t n = 0;
  if (bytes.size() - at < sizeof n) return false;
  std::memcpy(&n, bytes.data() + at, sizeof n);
  at += sizeof n;
  if (n > (bytes.size() - at) / sizeof(T)) return false;
  v.resize(n);
  if (n > 0) std::memcpy(static_cast<void*>(v.data()), bytes.data() + at, n * sizeof(T));  // (an empty vector's data() may be null)
  at += n * sizeof(T);
  return true;
}
bool send_message(int fd, const std::string& bytes) {
  const std::uint64_t n = bytes.size();
  return send_all(fd, &n, sizeof n) && send_all(fd, bytes.data(), bytes.size());
}
bool receive_message(int fd, std::string& bytes, std::uint64_t most) {
  std::uint64_t n = 0;
  if (!receive_all(fd, &n, sizeof n) || n > most) return false;
  bytes.resize(n);
  return receive_all(fd, bytes.data(), n);
}

// assimp asserts (aborts the process) on some malformed files, such as a 3MF whose zip entry fails its
// checksum: imports run in a child process, forked at the first import and serving every later one, and
// the child's death is an InputError of the file it was reading, not ours; the next import forks anew.
// (Even where the child dies in our own code: a library's heap corruption surfaces late, in the next
// free, as fuzz_mesh found in assimp's scene destructor after a PLY.)
// The child holds only its socket and stderr (sent to /dev/null: assimp's messages are not ours to
// print), so that it keeps no lock or file of the parent's open.
class ImporterProcess {
 public:
  static ImporterProcess& instance() {
    static ImporterProcess process;
    return process;
  }
  // the child forked now, if it is not running (false when it cannot be)
  bool ensure_started() {
    std::lock_guard<std::mutex> lock(mutex_);
    return pid_ >= 0 || start();
  }
  Imported import(const MeshImport& import) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pid_ < 0 && !start()) return import_scene(import);  // (no fork: in this process)
    Request head;
    head.up_axis_given = import.up_axis.has_value();
    head.tessellation = import.tessellation;
    head.cpu_seconds = limits_.cpu_seconds;
    std::error_code ec;
    const double size = static_cast<double>(std::filesystem::file_size(import.file, ec));
    head.memory_bytes = limits_.memory_bytes + limits_.memory_per_file_byte * (ec ? 0.0 : size);
    std::string request(reinterpret_cast<const char*>(&head), sizeof head);
    request += import.file;
    std::string answer;
    if (!send_message(fd_, request) || !receive_message(fd_, answer, std::uint64_t(1) << 40)) {
      const int status = reap();
      if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
        fail(import, fmt::format("the importer ({}) took more than {:.0f} s of CPU time on it", importer_name(import), head.cpu_seconds),
             "the file may be malformed, or far larger than a cell part needs: repair, re-export or simplify it");
      if (WIFSIGNALED(status))
        fail(import, fmt::format("the importer ({}) crashed on it ({})", importer_name(import), strsignal(WTERMSIG(status))),
             "the file is malformed: repair or re-export it");
      fail(import, fmt::format("the importer ({}) ended without an answer", importer_name(import)), "the file may be malformed: repair or re-export it");
    }
    Imported r;
    AnswerHead fixed;
    std::vector<char> error, unit, unit_note;
    std::size_t at = sizeof fixed;
    const bool whole = answer.size() >= sizeof fixed && (std::memcpy(&fixed, answer.data(), sizeof fixed), true) &&
                       read_vector(answer, at, error) && read_vector(answer, at, r.mesh.vertices) &&
                       read_vector(answer, at, r.mesh.triangles) && read_vector(answer, at, unit) && read_vector(answer, at, unit_note) && read_vector(answer, at, r.parts) &&
                       read_vector(answer, at, r.names) && at == answer.size();
    r.unit.assign(unit.begin(), unit.end());
    r.unit_note.assign(unit_note.begin(), unit_note.end());
    if (!whole) fail(import, fmt::format("the importer ({}) answered in pieces", importer_name(import)), "the file may be malformed: repair or re-export it");
    r.skipped = fixed.skipped;
    r.bad = fixed.bad;
    std::memcpy(r.colour, fixed.colour, sizeof r.colour);
    r.has_colour = fixed.has_colour;
    r.untessellated_diagonal = fixed.untessellated_diagonal;
    if (fixed.out_of_memory != 0)
      fail(import, fmt::format("the importer ({}) needed more than {:.3g} GB of memory for it", importer_name(import), head.memory_bytes / 1e9),
           "the file may be malformed (a count far beyond its contents), or far larger than a cell part needs: repair, re-export or simplify it");
    r.error.assign(error.begin(), error.end());
    return r;
  }

  void set_limits(const ImportLimits& limits) {
    std::lock_guard<std::mutex> lock(mutex_);
    limits_ = limits;
  }

 private:
  struct Request {
    double cpu_seconds = 0.0, memory_bytes = 0.0, tessellation = 0.0;
    bool up_axis_given = false;
  };
  // an answer's fixed-size fields (Imported's), before its vectors (the child is a fork: one layout)
  struct AnswerHead {
    std::uint64_t skipped = 0, bad = 0, out_of_memory = 0;
    float colour[3] = {0, 0, 0};
    std::uint32_t has_colour = 0;
    double untessellated_diagonal = 0;
  };
  ImporterProcess() = default;
  ~ImporterProcess() {
    if (pid_ >= 0) reap();  // (closing the socket ends the child's requests: it exits)
  }

  bool start() {
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) return false;
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      return false;
    }
    if (pid == 0) serve(fds[1]);
    ::close(fds[1]);
    pid_ = pid;
    fd_ = fds[0];
    return true;
  }

  [[noreturn]] static void serve(int fd) {
    // a crash kills the child at once: a sanitizer's or fuzzer's handler inherited from the parent would
    // report it (and run a symbolizer, a second each, and write a fuzzer artifact), though it is the file's
    for (const int s : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) std::signal(s, SIG_DFL);
#if WEARPLACE_ADDRESS_SANITIZER
    __sanitizer_set_death_callback(nullptr);  // (libFuzzer's, which writes a crash artifact for the child's death)
#endif
    if (const int null = ::open("/dev/null", O_WRONLY); null >= 0) ::dup2(null, 2);
    if (fd != 3) {
      ::dup2(fd, 3);
      fd = 3;
    }
    ::close_range(4, ~0U, 0);
    std::string request;
    while (receive_message(fd, request, 1 << 16) && request.size() >= sizeof(Request)) {
      Request head;
      std::memcpy(&head, request.data(), sizeof head);
      MeshImport import;
      if (head.up_axis_given) import.up_axis = UpAxis::kZ;  // (only whether it is given matters to import_scene)
      import.tessellation = head.tessellation;
      import.file = request.substr(sizeof head);
      limit(head);
      Imported r;
      try {
        r = import_scene(import);
      } catch (const std::bad_alloc&) {
        r = Imported{};
        r.out_of_memory = true;
      } catch (const std::exception& e) {
        r.error = e.what();
      }
      if (r.error.find("bad_alloc") != std::string::npos) r.out_of_memory = true;  // (assimp catches it and says so)
      unlimit();
      std::string answer;
      AnswerHead fixed;
      fixed.skipped = r.skipped;
      fixed.bad = r.bad;
      fixed.out_of_memory = r.out_of_memory ? 1 : 0;
      std::memcpy(fixed.colour, r.colour, sizeof fixed.colour);
      fixed.has_colour = r.has_colour;
      fixed.untessellated_diagonal = r.untessellated_diagonal;
      answer.append(reinterpret_cast<const char*>(&fixed), sizeof fixed);
      put_vector(answer, std::vector<char>(r.error.begin(), r.error.end()));
      put_vector(answer, r.mesh.vertices);
      put_vector(answer, r.mesh.triangles);
      put_vector(answer, std::vector<char>(r.unit.begin(), r.unit.end()));
      put_vector(answer, std::vector<char>(r.unit_note.begin(), r.unit_note.end()));
      put_vector(answer, r.parts);
      put_vector(answer, r.names);
      if (!send_message(fd, answer)) break;
    }
    ::_exit(0);  // (no destructors, no exit handlers: the parent's state is not the child's to tear down)
  }

  // the child's limits for one import: its CPU time so far plus the budget, its address space now plus
  // the budget (not under AddressSanitizer)
  static void limit(const Request& head) {
    rusage used{};
    ::getrusage(RUSAGE_SELF, &used);
    const double cpu = static_cast<double>(used.ru_utime.tv_sec + used.ru_stime.tv_sec) + 1e-6 * static_cast<double>(used.ru_utime.tv_usec + used.ru_stime.tv_usec);
    rlimit r{};
    ::getrlimit(RLIMIT_CPU, &r);
    r.rlim_cur = std::min<rlim_t>(r.rlim_max, static_cast<rlim_t>(std::ceil(cpu + head.cpu_seconds)));
    ::setrlimit(RLIMIT_CPU, &r);
#if !WEARPLACE_ADDRESS_SANITIZER
    std::ifstream statm("/proc/self/statm");
    double pages = 0.0;
    if (statm >> pages) {
      ::getrlimit(RLIMIT_AS, &r);
      r.rlim_cur = std::min<rlim_t>(r.rlim_max, static_cast<rlim_t>(pages * static_cast<double>(::sysconf(_SC_PAGESIZE)) + head.memory_bytes));
      ::setrlimit(RLIMIT_AS, &r);
    }
#endif
  }
  static void unlimit() {
#if !WEARPLACE_ADDRESS_SANITIZER
    rlimit r{};
    ::getrlimit(RLIMIT_AS, &r);
    r.rlim_cur = r.rlim_max;
    ::setrlimit(RLIMIT_AS, &r);
#endif
  }

  int reap() {
    ::close(fd_);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    fd_ = -1;
    return status;
  }

  std::mutex mutex_;
  ImportLimits limits_;
  pid_t pid_ = -1;
  int fd_ = -1;
};

}  // namespace

std::size_t clean_mesh(TriangleMesh& mesh, const std::string& name, const SourceLocation& where) {
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite())
      throw InputError(Problem{where, fmt::format("mesh '{}': vertex {} is not finite ({}, {}, {})", name, i, mesh.vertices[i].x(),
                                                  mesh.vertices[i].y(), mesh.vertices[i].z()),
                               "repair or re-export the mesh"});
  }
  const long vertices = static_cast<long>(mesh.vertices.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (const int v : mesh.triangles[f])
      if (v < 0 || v >= vertices)
        throw InputError(Problem{where, fmt::format("mesh '{}': triangle {} refers to vertex {} of {}", name, f, v, vertices), "repair or re-export the mesh"});
  const std::size_t before = mesh.triangles.size();
  mesh.triangles.erase(std::remove_if(mesh.triangles.begin(), mesh.triangles.end(),
                                      [&](const std::array<int, 3>& t) {
                                        const Vector3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
                                        const Vector3& b = mesh.vertices[static_cast<std::size_t>(t[1])];
                                        const Vector3& c = mesh.vertices[static_cast<std::size_t>(t[2])];
                                        return !((b - a).cross(c - a).squaredNorm() > 0.0);
                                      }),
                       mesh.triangles.end());
  return before - mesh.triangles.size();
}

bool is_watertight(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return false;
  // merge vertices at bit-identical positions (STL repeats every vertex), then count directed edges:
  // a closed, consistently oriented surface uses every edge as often in one direction as in the other
  // (once each for a manifold; closed parts that touch along an edge share it, which ray parity allows)
  std::map<std::tuple<double, double, double>, int> ids;
  std::vector<int> id(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vector3& v = mesh.vertices[i];
    id[i] = ids.emplace(std::make_tuple(v.x(), v.y(), v.z()), static_cast<int>(ids.size())).first->second;
  }
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{id[static_cast<std::size_t>(t[k])], id[static_cast<std::size_t>(t[(k + 1) % 3])]}];
  for (const auto& [edge, count] : edges) {
    const auto back = edges.find({edge.second, edge.first});
    if (back == edges.end() || back->second != count) return false;
  }
  return true;
}

void set_import_limits(const ImportLimits& limits) { ImporterProcess::instance().set_limits(limits); }

void start_mesh_importer() { ImporterProcess::instance().ensure_started(); }

namespace {

// What a box diagonal was measured on: a mesh read by assimp (scaled by the study or its format), a STEP or IGES
// file's tessellation or its shapes before tessellation (its unit the file's own)
enum class Measured { kMesh, kCadMesh, kCadShapes };

// a bounding box that suggests a unit mistake is refused
void check_size(const MeshImport& import, double diagonal, const MeshInfo& info, Measured measured) {
  if (diagonal <= kLargestObjectDiagonal && diagonal >= kSmallestObjectDiagonal) return;
  const bool big = diagonal > kLargestObjectDiagonal, cad = measured != Measured::kMesh;
  const char* hint = cad   ? "were its lengths drawn in another unit than the one the file names? re-export it with the unit of its drawing"
                     : big ? "is the file in millimetres? set `units: mm`"
                           : "is the file in metres while `units` says mm? set `units: m`";
  fail(import,
       fmt::format("its bounding box diagonal is {:.4g} m after scaling ({}){}, {} for a cell object", diagonal, info.scale_source,
                   measured == Measured::kCadShapes ? ", measured on its shapes before tessellation" : "", big ? "too large" : "too small"),
       hint);
}

// A STEP or IGES file's parts (metres already, z up as CAD is): each cleaned on its own, then one after
// the other in the mesh, with their names and colours.
TriangleMesh finish_cad_mesh(const MeshImport& import, const Imported& imported, MeshInfo& info, Diagnostics& diagnostics) {
  info.scale = Vector3::Ones();
  info.scale_source = imported.unit.empty() ? std::string("the file's unit") : fmt::format("the file's unit, {}", imported.unit);
  info.up_axis = UpAxis::kZ;
  info.tessellation = import.tessellation;
  if (!imported.unit_note.empty()) diagnostics.warn(import.where, fmt::format("'{}': {}", import.file, imported.unit_note));
  if (imported.untessellated_diagonal > 0) check_size(import, imported.untessellated_diagonal, info, Measured::kCadShapes);
  TriangleMesh mesh;
  std::size_t vertex = 0, triangle = 0, name = 0;
  for (const Imported::Part& head : imported.parts) {
    TriangleMesh part;
    part.vertices.assign(imported.mesh.vertices.begin() + static_cast<std::ptrdiff_t>(vertex),
                         imported.mesh.vertices.begin() + static_cast<std::ptrdiff_t>(vertex + head.vertices));
    for (std::size_t t = triangle; t < triangle + head.triangles; ++t) {
      const auto& tri = imported.mesh.triangles[t];
      part.triangles.push_back({tri[0] - static_cast<int>(vertex), tri[1] - static_cast<int>(vertex), tri[2] - static_cast<int>(vertex)});
    }
    vertex += head.vertices;
    triangle += head.triangles;
    MeshPart p;
    const std::size_t end = std::find(imported.names.begin() + static_cast<std::ptrdiff_t>(name), imported.names.end(), '\0') - imported.names.begin();
    p.name.assign(imported.names.begin() + static_cast<std::ptrdiff_t>(name), imported.names.begin() + static_cast<std::ptrdiff_t>(end));
    name = end + 1;
    if (head.has_colour) p.colour = std::array<float, 3>{head.colour[0], head.colour[1], head.colour[2]};
    info.degenerate += clean_mesh(part, import.file, import.where);
    p.first = mesh.triangles.size();
    p.count = part.triangles.size();
    mesh.append(part);
    if (p.count > 0) info.parts.push_back(std::move(p));
  }
  if (info.degenerate > 0)
    diagnostics.note(import.where, fmt::format("'{}': {} degenerate (zero-area) triangle(s) of the tessellation dropped", import.file, info.degenerate));
  if (mesh.triangles.empty()) fail(import, "has only degenerate triangles", "re-export the part");
  check_size(import, mesh.bounds().diagonal().norm(), info, Measured::kCadMesh);
  info.triangles = mesh.triangles.size();
  info.watertight = is_watertight(mesh);
  return mesh;
}

}  // namespace

TriangleMesh load_mesh(const MeshImport& import, MeshInfo& info, Diagnostics& diagnostics) {
  const std::string ext = lower_extension(import.file);
  info.format = ext;
  std::error_code ec;
  if (!std::filesystem::exists(import.file, ec))
    fail(import, ec && ec != std::errc::no_such_file_or_directory ? ec.message() : std::string("file not found"),
         "check the path (relative paths start at the study file's folder)");
  try {
    io::check_input_file(import.file);  // (a FIFO or a device would hang the importer)
  } catch (const InputError& e) {
    fail(import, e.problems().front().what, e.problems().front().hint);
  }
  const auto& formats = supported_mesh_formats();
  if (std::find(formats.begin(), formats.end(), ext) == formats.end())
    fail(import, fmt::format("format '{}' is not supported", ext), fmt::format("use one of: {}", quoted_list(formats)));

  const bool has_units = import.units || import.scale;
  if (!has_units && (ext == "stl" || ext == "obj" || ext == "ply"))
    fail(import, fmt::format("{} files carry no unit", ext == "stl" ? "STL" : ext == "obj" ? "OBJ" : "PLY"),
         "add `units: mm` (or m, cm, in) or an explicit `scale`");

  const std::optional<FileProblem> problem = ext == "ply"                    ? ply_header_problem(import.file)
                                            : ext == "step" || ext == "stp" ? step_entity_problem(import.file)
                                                                            : std::nullopt;
  if (problem) fail(import, problem->what, problem->hint);
  const bool cad = is_cad_format(ext);
  if (cad && (import.units || import.scale))
    fail(import, fmt::format("{} files carry their own unit", ext == "step" || ext == "stp" ? "STEP" : "IGES"), "leave `units` and `scale` out");
  if (cad && !(import.tessellation >= 1e-5 && import.tessellation <= 0.05))
    fail(import, fmt::format("tessellation {:.4g} mm is outside 0.01 to 50 mm", import.tessellation * 1e3), "the default is 0.5 mm");

  Imported imported = ImporterProcess::instance().import(import);
  if (!imported.error.empty())
    fail(import, cad ? imported.error : fmt::format("assimp could not read it: {}", imported.error),
         "check that the file is complete and of the format its extension says");
  if (cad) return finish_cad_mesh(import, imported, info, diagnostics);
  TriangleMesh mesh = std::move(imported.mesh);
  const std::size_t skipped = imported.skipped, bad = imported.bad;
  if (bad > 0) fail(import, fmt::format("{} face(s) refer to vertices the file does not have", bad), "repair or re-export the mesh");
  if (mesh.triangles.empty()) fail(import, "contains no triangles", "export the surfaces, not only curves or points");

  // units: the file's own for DAE (applied by assimp from <unit>), mm for 3MF, metres for glTF
  UpAxis file_up = UpAxis::kZ;
  if (ext == "gltf" || ext == "glb" || ext == "dae") file_up = UpAxis::kY;  // DAE: assimp turned it to y up
  info.scale = Vector3::Ones();
  if (import.scale) {
    info.scale = *import.scale;
    info.scale_source = "scale";
  } else if (import.units && ext != "dae") {
    info.scale.setConstant(*import.units);
    info.scale_source = fmt::format("units ({} m per unit)", *import.units);
  } else if (ext == "dae") {
    info.scale_source = "DAE <unit>";
    if (import.units)
      diagnostics.warn(import.where, fmt::format("'{}': DAE files carry their own unit, which assimp applies; `units` is "
                                                 "ignored (use `scale` to rescale on top)", import.file));
  } else if (ext == "3mf") {
    info.scale.setConstant(0.001);
    info.scale_source = "3MF default (mm)";
  } else {
    info.scale_source = "glTF (metres)";
  }
  if (import.up_axis) {
    if (ext == "gltf" || ext == "glb" || ext == "dae")
      diagnostics.warn(import.where, fmt::format("'{}': up_axis {} overrides the file's own up axis", import.file,
                                                 *import.up_axis == UpAxis::kY ? "y" : "z"));
    file_up = *import.up_axis;
  }
  info.up_axis = file_up;
  for (Vector3& v : mesh.vertices) {
    v = v.cwiseProduct(info.scale);
    if (file_up == UpAxis::kY) v = Vector3(v.x(), -v.z(), v.y());  // y up -> z up
  }
  if (skipped > 0)
    diagnostics.note(import.where, fmt::format("'{}': {} point or line primitive(s) ignored", import.file, skipped));
  info.degenerate = clean_mesh(mesh, import.file, import.where);
  if (info.degenerate > 0)
    diagnostics.warn(import.where, fmt::format("'{}': {} degenerate (zero-area) triangle(s) dropped", import.file, info.degenerate));
  if (mesh.triangles.empty()) fail(import, "has only degenerate triangles", "re-export the mesh");
  check_size(import, mesh.bounds().diagonal().norm(), info, Measured::kMesh);
  info.triangles = mesh.triangles.size();
  info.watertight = is_watertight(mesh);
  if (imported.has_colour) {
    MeshPart part;
    part.colour = std::array<float, 3>{imported.colour[0], imported.colour[1], imported.colour[2]};
    part.count = mesh.triangles.size();
    info.parts.push_back(part);
  }
  return mesh;
}

TriangleMesh make_box_mesh(const Vector3& size) {
  TriangleMesh m;
  const Vector3 h = 0.5 * size;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  // outward, counter-clockwise faces
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

TriangleMesh make_cylinder_mesh(double radius, double length, int sides) {
  TriangleMesh m;
  const double R = radius / std::cos(M_PI / sides);  // circumscribed polygon
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * M_PI * k / sides;
    m.vertices.emplace_back(R * std::cos(a), R * std::sin(a), -0.5 * length);
    m.vertices.emplace_back(R * std::cos(a), R * std::sin(a), 0.5 * length);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, -0.5 * length);
  m.vertices.emplace_back(0.0, 0.0, 0.5 * length);
  for (int k = 0; k < sides; ++k) {
    const int a0 = 2 * k, a1 = 2 * k + 1, b0 = 2 * ((k + 1) % sides), b1 = b0 + 1;
    m.triangles.push_back({a0, b0, b1});
    m.triangles.push_back({a0, b1, a1});
    m.triangles.push_back({bottom, b0, a0});
    m.triangles.push_back({bottom + 1, a1, b1});
  }
  return m;
}

TriangleMesh make_sphere_mesh(double radius, int bands) {
  TriangleMesh m;
  const int around = 2 * bands;
  m.vertices.emplace_back(0.0, 0.0, radius);
  for (int i = 1; i < bands; ++i) {
    const double polar = M_PI * i / bands;
    for (int k = 0; k < around; ++k) {
      const double a = 2 * M_PI * k / around;
      m.vertices.emplace_back(radius * std::sin(polar) * std::cos(a), radius * std::sin(polar) * std::sin(a), radius * std::cos(polar));
    }
  }
  m.vertices.emplace_back(0.0, 0.0, -radius);
  const int south = static_cast<int>(m.vertices.size()) - 1;
  const auto ring = [&](int i, int k) { return 1 + (i - 1) * around + (k % around); };
  for (int k = 0; k < around; ++k) {
    m.triangles.push_back({0, ring(1, k), ring(1, k + 1)});
    m.triangles.push_back({south, ring(bands - 1, k + 1), ring(bands - 1, k)});
    for (int i = 1; i + 1 < bands; ++i) {
      m.triangles.push_back({ring(i, k), ring(i + 1, k), ring(i + 1, k + 1)});
      m.triangles.push_back({ring(i, k), ring(i + 1, k + 1), ring(i, k + 1)});
    }
  }
  return m;
}

}  // namespace wearplace
