#pragma once
// Path samples of the cell frame as TCP samples of a robot base (for the kinematics tests and
// benchmarks; the search stage will own this conversion).

#include <vector>

#include "kinematics/path_kinematics.hpp"
#include "path/timed_path.hpp"

namespace wearplace::testing {

// the samples of a cell-frame path seen from a base at X_CellBase (the base does not move)
inline std::vector<TcpSample> in_base_frame(const std::vector<PathSample>& path, const Pose& X_CellBase) {
  const Pose X_BC = X_CellBase.inverse();
  const Matrix3 R_BC = X_BC.linear();
  std::vector<TcpSample> out;
  out.reserve(path.size());
  for (const PathSample& s : path) {
    TcpSample t;
    t.t = s.t;
    Pose X_CT = Pose::Identity();
    X_CT.linear() = s.q.toRotationMatrix();
    X_CT.translation() = s.p;
    t.X_BaseTcp = X_BC * X_CT;
    t.V << R_BC * s.v, R_BC * s.w;
    t.A << R_BC * s.a, R_BC * s.alpha;
    out.push_back(t);
  }
  return out;
}

}  // namespace wearplace::testing
