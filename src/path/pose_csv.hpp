#pragma once
// Timed pose lists (CAM exports, robot recordings) as path samples, and path samples as CSV.
//
// Import: CSV with header t,x,y,z,qx,qy,qz,qw (quaternion x, y, z, w) or t,x,y,z,roll_deg,pitch_deg,yaw_deg
// (fixed-axis roll-pitch-yaw, degrees); time strictly increasing. Velocities and accelerations come from
// three-point centred differences on the actual (possibly uneven) sample times: second-order accurate in
// the step for velocities (error about |p'''| h^2 / 6) and for accelerations on even steps; at the two end
// samples the one-sided formulas of the same quadratic are used. Angular rates use the same formulas on
// rotation vectors relative to each sample. Near a jump in acceleration (a profile phase change) the error
// is of order |jump| h for one sample on either side.

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "path/timed_path.hpp"

namespace wearplace {

std::vector<PathSample> import_pose_csv(const std::string& file);

// The TCP poses a UR controller logged over RTDE (actual_TCP_pose: x, y, z in m and a rotation vector, in
// the robot's base frame), with the log's timestamps, as path samples the same way. `columns`: the
// study's measurement.rtde_columns.
std::vector<PathSample> import_rtde_tcp_poses(const std::string& file, const std::map<std::string, std::string>& columns);

// The column of RTDE field `field` for joint (or component) j in a log (j < 0: a field of one value):
// `columns` maps a field to the recorder's name, {j} / {J} standing for j and j + 1; else FIELD_j.
std::string rtde_column_name(const std::map<std::string, std::string>& columns, const std::string& field, int j);

// Poses at strictly increasing times, as read from a file (InputError naming the line when a time does
// not increase), and their samples with velocities and accelerations by the differences above.
struct TimedPoses {
  std::string file, time_key = "t";  // for messages
  std::vector<double> t;
  std::vector<Vector3> p;
  std::vector<Matrix3> R;
  void add(double time, const Vector3& position, const Matrix3& rotation, int line);
};
std::vector<PathSample> timed_samples(const TimedPoses& poses);

// header t,x,y,z,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz,ax,ay,az,alx,aly,alz,s,sd,sdd; 17 significant digits
void write_samples_csv(const std::vector<PathSample>& samples, std::ostream& out);

}  // namespace wearplace
