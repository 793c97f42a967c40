// The CSV readers: joint states (`wearplace torques --states`), timed poses (`wearplace path` of a
// recording, a study's trajectory from a CSV), a UR robot's RTDE log (`wearplace compare`) and its TCP
// poses (a study's path from a log); the first byte's two low bits choose which.
#include "fuzz_support.hpp"
#include "io/csv.hpp"
#include "measure/rtde_log.hpp"
#include "path/pose_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wearplace;
  if (size == 0) return 0;
  const int kind = data[0] & 3;
  const char* names[] = {"states.csv", "poses.csv", "rtde.csv", "rtde_tcp.csv"};
  const std::string file = fuzz::write_input(data + 1, size - 1, names[kind]);
  fuzz::expect_only_input_errors([&] {
    if (kind == 0) io::read_numeric_csv(file);
    if (kind == 1) import_pose_csv(file);
    if (kind == 2) {
      RtdeReadOptions o;
      o.dof = (data[0] >> 2) % 8 + 1;
      if (data[0] & 0x80) o.torque = TorqueSource::kCurrent, o.torque_constants.assign(static_cast<std::size_t>(o.dof), 0.1);
      read_rtde_log(file, o);
    }
    if (kind == 3) import_rtde_tcp_poses(file, {});
  });
  return 0;
}
