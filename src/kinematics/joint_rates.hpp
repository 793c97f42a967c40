#pragma once
// Joint speeds and accelerations from the TCP's twist and acceleration, and the singularity measure.
//
//   qdot  = J^-1 V
//   qddot = J^-1 (A - Jdot qdot)
// with J the geometric Jacobian of the TCP point (rows: linear, angular; root frame) and Jdot qdot the
// TCP's acceleration at qddot = 0 (the bias acceleration), from a forward recursion over the bodies,
// not by differencing J or q.

#include "kinematics/forward_kinematics.hpp"

namespace wearplace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// Jdot qdot of the point p_TipP (tip frame): [linear; angular] acceleration at qddot = 0, root frame.
// Needs calc_forward_kinematics at the same q first.
Vector6 calc_tip_bias_acceleration(const RobotModel& model, const KinematicsData& data,
                                   const Eigen::Ref<const VectorX>& qd, const Vector3& p_TipP);
// The same for an arm of 6 joints (`data` made for it): the loop unrolled, the same numbers.
Vector6 calc_tip_bias_acceleration(const KinematicsData& data, const Vector6& qd, const Vector3& p_TipP);

using Matrix6 = Eigen::Matrix<double, 6, 6>;

// Inverse of a 6 x 6 matrix: by 3 x 3 blocks through the Schur complement of the bottom-right block
// where that block's columns are far from dependent (a 6R arm's Jacobian: its wrist axes, away from the
// wrist singularity), else by Gauss-Jordan elimination with partial pivoting in fixed-size loops
// (Eigen's PartialPivLU::inverse() goes through its general blocked triangular solves, several times
// slower at this size). Returns false, leaving `inv` unspecified, when a pivot is zero or not finite.
bool invert6(const Matrix6& A, Matrix6& inv);

// Smallest singular value of J with its linear rows divided by `reach` (m), so that both halves are
// dimensionless; 0 at a singularity.
double calc_singularity_measure(const Jacobian& J, double reach);
double calc_singularity_measure(const Matrix6& J, double reach);

// qdot and qddot of a 6-axis arm for the TCP twist V and acceleration A (root frame, [linear; angular],
// at the point p_TipP of the tip frame). Returns false if J is singular (no unique answer).
bool calc_joint_rates(const RobotModel& model, const KinematicsData& data, const Vector3& p_TipP, const Vector6& V,
                      const Vector6& A, Eigen::Ref<VectorX> qd, Eigen::Ref<VectorX> qdd);

}  // namespace wearplace
