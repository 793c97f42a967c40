// A study file (docs/study-format.md) read and checked, as `wearplace validate` begins; the files it
// names are mostly absent, which is one more kind of bad input.
#include "fuzz_support.hpp"
#include "study/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wearplace;
  const std::string file = fuzz::write_input(data, size, "study.yaml");
  fuzz::expect_only_input_errors([&] { load_study_file(file); });
  return 0;
}
