// A URDF read into the robot model, with the checks a study makes of it (masses).
#include "fuzz_support.hpp"
#include "robot/urdf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wearplace;
  const std::string file = fuzz::write_input(data, size, "robot.urdf");
  fuzz::expect_only_input_errors([&] {
    RobotLoadOptions options;
    options.use_ros_package_path = false;
    Diagnostics diagnostics;
    const RobotModel model = load_robot(file, options, &diagnostics);
    missing_mass_problems(model);
  });
  return 0;
}
