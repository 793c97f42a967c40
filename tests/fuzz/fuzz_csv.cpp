// The CSV readers: joint states (`wearplace torques --states`) and timed poses (`wearplace path` of a
// recording, a study's trajectory from a CSV); the first byte chooses which.
#include "fuzz_support.hpp"
#include "io/csv.hpp"
#include "path/pose_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wearplace;
  if (size == 0) return 0;
  const bool poses = data[0] & 1;
  const std::string file = fuzz::write_input(data + 1, size - 1, poses ? "poses.csv" : "states.csv");
  fuzz::expect_only_input_errors([&] {
    if (poses)
      import_pose_csv(file);
    else
      io::read_numeric_csv(file);
  });
  return 0;
}
