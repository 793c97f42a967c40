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
#include <string>
#include <vector>

#include "path/timed_path.hpp"

namespace wearplace {

std::vector<PathSample> import_pose_csv(const std::string& file);

// header t,x,y,z,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz,ax,ay,az,alx,aly,alz,s,sd,sdd; 17 significant digits
void write_samples_csv(const std::vector<PathSample>& samples, std::ostream& out);

}  // namespace wearplace
