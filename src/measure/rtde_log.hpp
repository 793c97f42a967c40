#pragma once
// Recordings of a real UR robot over RTDE (docs/measurement.md): the file of UR's RTDE client `record`
// example (space-separated) and of ur_rtde's startFileRecording (comma-separated), one header of RTDE
// field names with the joint index after an underscore (`actual_q_0` ... `actual_q_5`), one row per
// controller cycle (125 Hz on a CB3, 500 Hz on an e-Series). Other recorders' names map onto RTDE's by
// the study's `measurement.rtde_columns`.

#include <map>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/spatial.hpp"

namespace wearplace {

// Where the joint torques of a log come from: the controller's model torque (target_moment), or the
// motor currents times per-joint torque constants (an approximation: no friction, no gear losses).
enum class TorqueSource { kTargetMoment, kCurrent };
const char* to_string(TorqueSource source);

struct RtdeReadOptions {
  int dof = 6;
  TorqueSource torque = TorqueSource::kTargetMoment;
  std::vector<double> torque_constants;  // N m per A, one per joint (kCurrent)
  // an RTDE field ("timestamp", "actual_q", ...) -> the recorder's column; `{j}` stands for the joint's
  // 0-based index and `{J}` for its 1-based one ("q{J}" reads q1 ... q6)
  std::map<std::string, std::string> columns;
  SourceLocation columns_where;  // the study's key, for messages
};

struct RtdeLog {
  std::string file;
  std::vector<double> t;              // s, the controller's clock, strictly increasing
  std::vector<VectorX> q, qd, tau;    // rad, rad/s, N m per sample
  std::vector<int> lines;             // the file's line of each sample
  std::string q_field, qd_field, tau_field;  // the RTDE fields read: actual_q or target_q, ...
  double median_step() const;         // s
};

// InputError naming the file, line and column: a missing column (with the ones there are), another
// joint count than the robot's, times that do not increase, fewer than two samples.
RtdeLog read_rtde_log(const std::string& file, const RtdeReadOptions& options);
// `name` stands for the file in messages
RtdeLog parse_rtde_log(const std::string& text, const std::string& name, const RtdeReadOptions& options);

}  // namespace wearplace
