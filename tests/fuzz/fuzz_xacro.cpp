// A xacro file expanded as the robot loader expands it, with the real packages of tests/data in the
// package path (so $(find ...) and includes of the input reach their files) and UR's arguments given.
#include "fuzz_support.hpp"
#include "robot/xacro.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wearplace;
  const std::string file = fuzz::write_input(data, size, "robot.urdf.xacro");
  fuzz::expect_only_input_errors([&] {
    XacroOptions options;
    options.args = {{"ur_type", "ur5e"}, {"name", "ur5e"}};
    options.package_dirs = {WEARPLACE_SOURCE_DIR "/tests/data/robots", WEARPLACE_SOURCE_DIR "/tests/data/xacro"};
    expand_xacro(file, std::string(reinterpret_cast<const char*>(data), size), options);
  });
  return 0;
}
