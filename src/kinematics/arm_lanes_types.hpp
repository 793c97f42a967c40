#pragma once
// The plain structs of the arm lanes' kernel (arm_lanes.hpp, arm_lanes_kernel.hpp): no Eigen, no
// inline functions, so that the AVX2 file can include them (see arm_lanes_kernel.hpp).

namespace wearplace {
namespace lanes {

// the arm's joints as the kernel reads them (KinematicsData::Link, all mapped)
struct Layout {
  struct Link {
    int index[3];  // the joint frame's turn: column j of R_RJ is sign[j] times column index[j] of R_RP
    double sign[3];
    int offset_count;  // the joint frame's offset, its nonzero components
    int offset_axis[3];
    double offset_value[3];
  } links[6];
  int tip_body;
  bool tip_exact;  // the tip's turn an axis map (tip_index, tip_sign), else R_BTip[col][row]
  int tip_index[3];
  double tip_sign[3];
  double R_BTip[3][3];
  int tip_offset_count;
  int tip_offset_axis[3];
  double tip_offset_value[3];
};

// ArmTarget as plain numbers
struct Target {
  double R_tip[3][3];  // [row][col]
  double p_tcp[3], p_TipTcp[3];
  double inv_reach;
  double V_scaled[6];
  double A[6];  // the TCP's acceleration (unscaled)
};

// Where each lane's results go (Eigen's column-major storage)
struct LaneTargets {
  double* body[7][4];  // X_RB[1..6] and X_RTip: the 4 x 4 matrix of each
  double* S_inv[4];
  double* residual[4];
  double* newton[4];
  double* rates[4];
  double* accelerations[4];
  double* scalars[4];  // newton_size, inv_sq_norm
  bool want_accelerations = true;  // false: the accelerations are neither made nor stored (none is needed)
};

// the 4-lane kernel compiled for AVX2 (arm_lanes_avx2.cpp)
int kernel4_avx2(const Layout& layout, const Target& target, const double* const* c, const double* const* s, const LaneTargets& out);

}  // namespace lanes
}  // namespace wearplace
