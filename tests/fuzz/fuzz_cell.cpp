// A cell file (docs/cell-format.md) read and built (its shapes, its meshes where they exist).
#include "cell/cell.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wearplace;
  const std::string file = fuzz::write_input(data, size, "cell.yaml");
  fuzz::expect_only_input_errors([&] {
    Diagnostics diagnostics;
    build_cell(load_cell_file(file), diagnostics);
  });
  return 0;
}
