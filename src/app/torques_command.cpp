#include "app/torques_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ostream>
#include <sstream>

#include <fmt/format.h>

#include "core/text.hpp"
#include "dynamics/inverse_dynamics.hpp"
#include "io/csv.hpp"
#include "robot/urdf_loader.hpp"
#include "study/study.hpp"

namespace wearplace::app {

Vector3 parse_vector3(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    const bool decimal = !item.empty() && item.find_first_not_of("0123456789+-.eE ") == std::string::npos;
    if (end == item.c_str() || *end != '\0' || !decimal || !std::isfinite(v))
      throw InputError(Problem{{{}, 0, 0, option}, fmt::format("'{}' is not a number (in '{}')", item, text),
                               "write three numbers separated by commas, e.g. 0,0,-9.81"});
    values.push_back(v);
  }
  if (values.size() != 3)
    throw InputError(Problem{{{}, 0, 0, option}, fmt::format("expected 3 numbers, got {} in '{}'", values.size(), text),
                             "write three numbers separated by commas, e.g. 0,0,-9.81"});
  return {values[0], values[1], values[2]};
}

void run_torques(const TorquesRequest& request, std::ostream& out, Diagnostics& diagnostics) {
  RobotLoadOptions load;
  load.tip = request.tip;
  load.package_paths = request.package_paths;
  load.xacro_args = request.xacro_args;
  if (!request.drives_file.empty()) load.drives = load_drive_file(request.drives_file);
  const RobotModel robot = load_robot(request.robot, load, &diagnostics);
  if (request.motor && !any_drive_given(robot)) {
    SourceLocation where;
    where.key = "--torque";
    throw InputError(Problem{where, fmt::format("the motor's torque, but no joint of robot '{}' has a drive (no <dynamics> in its URDF, no --drives)", robot.name),
                             "give --drives FILE.yaml ({JOINT: {armature, viscous, coulomb}}), or --torque gear"});
  }
  // torques of a robot without masses would be the payload's alone: refused (the torques command has
  // no robot.links; a study does)
  if (std::vector<Problem> problems = missing_mass_problems(robot); !problems.empty() && !(request.payload_mass > 0)) throw InputError(std::move(problems));
  const int n = robot.dof();

  // the columns this robot needs, by name
  const io::CsvTable table = io::read_numeric_csv(request.states_csv);
  std::vector<std::string> expected;
  for (const char* prefix : {"q", "qd", "qdd"})
    for (int j = 1; j <= n; ++j) expected.push_back(fmt::format("{}{}", prefix, j));
  std::vector<std::string> unknown;
  for (const std::string& h : table.header)
    if (std::find(expected.begin(), expected.end(), h) == expected.end()) unknown.push_back(h);
  if (table.header.size() != expected.size() || !unknown.empty()) {
    std::string what = fmt::format("robot '{}' has {} joints, so the header needs {} columns q1..q{}, qd1..qd{}, "
                                   "qdd1..qdd{}; found {}",
                                   robot.name, n, expected.size(), n, n, n, table.header.size());
    if (!unknown.empty()) what += " with unexpected " + quoted_list(unknown);
    throw InputError(Problem{{table.file, 1, 0, {}}, what, "columns found: " + quoted_list(table.header)});
  }
  std::vector<std::size_t> column(expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) column[k] = table.require_column(expected[k]);

  DynamicsOptions options;
  options.gravity_R = request.gravity;
  options.payload.mass = request.payload_mass;
  options.payload.p_TipCom = request.payload_com;
  options.torque = request.motor ? JointTorque::kMotor : JointTorque::kGear;
  const DynamicsModel dynamics(robot, options);
  DynamicsData data(dynamics);

  VectorX q(n), qd(n), qdd(n), tau(n);
  std::string text;
  for (int j = 1; j <= n; ++j) text += fmt::format("{}tau{}", j > 1 ? "," : "", j);
  text += '\n';
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<double>& row = table.rows[r];
    for (int j = 0; j < n; ++j) {
      q[j] = row[column[static_cast<std::size_t>(j)]];
      qd[j] = row[column[static_cast<std::size_t>(n + j)]];
      qdd[j] = row[column[static_cast<std::size_t>(2 * n + j)]];
    }
    calc_inverse_dynamics(dynamics, data, q, qd, qdd, tau);
    // a finite state whose torques overflow (qd1 = 1e308) is no state of a robot
    if (!tau.allFinite()) {
      Eigen::Index worst = 0;
      const VectorX state = (VectorX(3 * n) << q, qd, qdd).finished();
      state.cwiseAbs().maxCoeff(&worst);
      throw InputError(Problem{{table.file, table.lines[r], 0, expected[static_cast<std::size_t>(worst)]},
                               fmt::format("{} = {:.6g} gives torques beyond any number (not finite)", expected[static_cast<std::size_t>(worst)],
                                           state[worst]),
                               "give joint positions (rad), speeds (rad/s) and accelerations (rad/s^2) a robot can have"});
    }
    for (int j = 0; j < n; ++j) text += fmt::format("{}{:.17g}", j > 0 ? "," : "", tau[j]);
    text += '\n';
  }
  out << text << std::flush;
}

}  // namespace wearplace::app
