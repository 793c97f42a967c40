#pragma once
// Joint speeds and accelerations from the TCP's twist and acceleration, and the singularity measure.
//
//   qdot  = J^-1 V
//   qddot = J^-1 (A - Jdot qdot)
// with J the geometric Jacobian of the TCP point (rows: linear, angular; root frame) and Jdot qdot the
// TCP's acceleration at qddot = 0 (the bias acceleration), from a forward recursion over the bodies,
// not by differencing J or q.

#include <algorithm>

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

// Two-sided bounds on the smallest singular value of a 6 x 6 matrix S from its inverse: sigma_min(S) =
// 1 / sqrt(lambda_max(B)) with B = S^-T S^-1. One power step on B from the unit vector `v` (updated to
// the step's result, so that a path's next sample starts close) gives lambda_max >= |B v|, and the
// Kato-Temple inequality bounds it from above, lambda_max <= rho + |B v - rho v|^2 / (rho - alpha), with
// rho = v' B v and alpha >= lambda_2 (from the trace |S^-1|_F^2, or from |B|_F where that is too weak).
// Near a singular place, where one singular value is far below the others, the bounds are a few parts
// in a million apart; elsewhere they may fall back to 1 / |S^-1|_F <= sigma_min <= sqrt(6) / |S^-1|_F.
// `trace`: |S^-1|_F^2. `start`: v holds nothing yet (it is made from S^-1's largest row, with three
// power steps).
struct MeasureBounds {
  double lower = 0.0, upper = 0.0;
};
MeasureBounds bound_singularity_measure(const Matrix6& S_inv, double trace, Vector6& v, bool start);

// The least singularity measure over a path's samples: the value calc_singularity_measure gives at the
// sample where it is least (samples within 1e-9 of each other may swap), with that eigen solve made
// only for samples whose bounds do not rule them out. Keeps the one sample that may still be the least
// (its Jacobian) until a later sample's bounds overlap its own or the value is asked for.
class SingularityMinimum {
 public:
  void reset(double reach);
  void add_exact(double measure);                          // a sample whose measure is known
  // a sample whose measure lies within `bounds` (J: its Jacobian, unscaled)
  void add(const Matrix6& J, const MeasureBounds& bounds) {
    if (keeps(bounds)) add_candidate(J, bounds);
  }
  // whether add keeps a sample with these bounds (its Jacobian is needed only then)
  bool keeps(const MeasureBounds& bounds) const { return !(bounds.lower > bound()); }
  double value();                                          // the least so far (1e300 before any sample)
  // the least so far is at most this (without a solve): a sample surely above it cannot be the least
  double bound() const { return pending_ ? std::min(exact_, bounds_.upper) : exact_; }
  long solves() const { return solves_; }                  // eigen solves made here

 private:
  void add_candidate(const Matrix6& J, const MeasureBounds& bounds);
  void resolve();
  double reach_ = 1.0;
  double exact_ = 1e300;  // the least of the measures known
  bool pending_ = false;  // a sample that may be below every measure known
  Matrix6 J_ = Matrix6::Zero();
  MeasureBounds bounds_;
  long solves_ = 0;
};

// qdot and qddot of a 6-axis arm for the TCP twist V and acceleration A (root frame, [linear; angular],
// at the point p_TipP of the tip frame). Returns false if J is singular (no unique answer).
bool calc_joint_rates(const RobotModel& model, const KinematicsData& data, const Vector3& p_TipP, const Vector6& V,
                      const Vector6& A, Eigen::Ref<VectorX> qd, Eigen::Ref<VectorX> qdd);

}  // namespace wearplace
