// A mesh file loaded and cleaned as a cell object's is; the first byte chooses the format (and so the
// file's extension, which picks assimp's importer or OpenCASCADE's).
#include "cell/mesh.hpp"
#include "fuzz_support.hpp"

// a file that keeps the importer busy is refused after 2 s of its CPU time (the default, 120 s, would make
// every such input a hang of the harness's 10 s)
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  wearplace::ImportLimits limits;
  limits.cpu_seconds = 2.0;
  wearplace::set_import_limits(limits);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wearplace;
  if (size == 0) return 0;
  const std::vector<std::string>& formats = supported_mesh_formats();
  const std::string& ext = formats[data[0] % formats.size()];
  MeshImport import;
  import.file = fuzz::write_input(data + 1, size - 1, "mesh." + ext);
  if (ext == "stl" || ext == "obj" || ext == "ply") import.units = 0.001;  // (they carry none: else refused before reading)
  fuzz::expect_only_input_errors([&] {
    MeshInfo info;
    Diagnostics diagnostics;
    load_mesh(import, info, diagnostics);
  });
  return 0;
}
