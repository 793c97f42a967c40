#pragma once
// The tracker's evaluation of a 6-joint arm for several states at once: forward kinematics, the tip
// Jacobian, S^-1 of the scaled Jacobian, the Newton step, the joint rates and accelerations, in SIMD
// lanes (core/simd_lanes.hpp), each state with the bits it would have alone (docs/kinematics.md).
// It takes arms whose 6 joints turn about z of joint frames their parents carry over unturned or by
// quarter turns (KinematicsData::Link::mapped), as the built-in UR3 and URDFs that write pi/2 in full.

#include "kinematics/arm_lanes_types.hpp"
#include "kinematics/joint_rates.hpp"

namespace wearplace {

// What is wanted at one sample, shared by every state evaluated there
struct ArmTarget {
  Matrix3 R_tip = Matrix3::Identity();  // the tip frame's orientation, root frame
  Vector3 p_tcp = Vector3::Zero();      // the TCP's position, root frame
  Vector3 p_TipTcp = Vector3::Zero();   // the TCP in the tip frame
  double inv_reach = 1.0;               // 1 / reach (1/m): the scale of the linear rows
  Vector6 V_scaled = Vector6::Zero();   // the TCP's twist with the linear rows times inv_reach
  Vector6 A = Vector6::Zero();          // the TCP's acceleration [linear; angular]
};

// One arm state's results. `data` (made for the arm) receives the poses of bodies 1 to 6 and the tip.
struct ArmEvaluation {
  KinematicsData* data = nullptr;
  Matrix6 J = Matrix6::Zero();      // the tip Jacobian at p_TipTcp, unscaled, where J_ready (arm_jacobian)
  bool J_ready = false;
  Matrix6 S_inv = Matrix6::Zero();  // S^-1 (valid where invertible)
  bool invertible = false;
  Vector6 residual = Vector6::Zero();  // [(p_tcp - TCP) * inv_reach; small rotation vector of R_tip R^T]
  Vector6 newton = Vector6::Zero();    // S^-1 residual: the Newton step in q (zero where not invertible)
  double newton_size = INFINITY;       // max |newton_j| (infinite where not invertible)
  double inv_sq_norm = INFINITY;       // |S^-1|_F^2 (infinite where not invertible)
  Vector6 rates = Vector6::Zero();     // S^-1 V_scaled = J^-1 V (zero where not invertible)
  // J^-1 (A - Jdot qdot) with qdot = rates: the joint accelerations (zero where not invertible; left as
  // they were where evaluate was asked for none)
  Vector6 accelerations = Vector6::Zero();
};

// The evaluation's Jacobian, made from its poses where it is first asked for (calc_tip_jacobian: the
// same bits as the kernel's own).
const Matrix6& arm_jacobian(ArmEvaluation& e, const Vector3& p_TipTcp);

// The evaluation of one arm's states (made once per arm, its target set at each sample).
class ArmLanes {
 public:
  // whether it takes the arm of `data` (6 joints, every one mapped)
  static bool supports(const KinematicsData& data);
  explicit ArmLanes(const KinematicsData& data);  // supports(data)
  void set_target(const ArmTarget& target);
  // evaluates `count` states: the cosines c[i] and sines s[i] of q into out[i]. S^-1 by 3 x 3 blocks
  // through the Schur complement of the wrist block (as invert6), with invert6 itself for a state
  // whose blocks are not well conditioned. `accelerations` false: ArmEvaluation::accelerations is left
  // as it was (the bias recursion skipped), where the caller will not read it.
  void evaluate(const Vector6* const* c, const Vector6* const* s, ArmEvaluation* const* out, int count, bool accelerations = true) const;

 private:
  void run(const Vector6* const* c, const Vector6* const* s, ArmEvaluation* const* out, int count, bool accelerations) const;
  void finish_by_invert6(ArmEvaluation& e) const;
  lanes::Layout layout_{};
  lanes::Target plain_{};
  ArmTarget target_;
};

}  // namespace wearplace
