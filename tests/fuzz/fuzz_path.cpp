// A path file (docs/path-format.md) read and sampled at 8 ms, as `wearplace path` does.
#include <algorithm>

#include "fuzz_support.hpp"
#include "path/path_file.hpp"
#include "path/timed_path.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wearplace;
  const std::string file = fuzz::write_input(data, size, "path.yaml");
  fuzz::expect_only_input_errors([&] {
    const PathSpec spec = load_path_file(file);
    const TimedPath path = TimedPath::build(spec, nullptr);
    // a legitimate path of up to kMaxPathSamples takes some 15 s to sample under ASan (an arc whose via
    // point makes a 125 m radius): long paths are sampled more coarsely, so that a timeout means a hang
    path.sample(std::max(0.008, path.duration() / 2e5));
  });
  return 0;
}
