#include "kinematics/joint_rates.hpp"

#include <cmath>

#include <Eigen/LU>
#include <Eigen/Eigenvalues>

namespace wearplace {

namespace {

// the bias acceleration over n joints (qd: a run-time or a fixed-size vector)
template <class Rates>
inline Vector6 tip_bias_acceleration(const KinematicsData& data, int n, const Rates& qd, const Vector3& p_TipP) {
  // forward recursion with qddot = 0: angular velocity w, angular acceleration al, acceleration a of
  // each body's origin; body i + 1 hangs on joint i, whose axis is fixed in both bodies
  Vector3 w = Vector3::Zero(), al = Vector3::Zero(), a = Vector3::Zero();
  Vector3 o_prev = data.X_RB[0].translation();
  int first = 0;
  if (n > 0 && data.links[0].revolute) {
    // the root is at rest: a revolute first joint adds only its angular velocity (the products with
    // the zeros of w and al are left out, which leaves every number as it was)
    const Pose& X = data.X_RB[1];
    w = joint_axis_in_root(data.links[0], X) * qd[0];
    o_prev = X.translation();
    first = 1;
  }
  for (int i = first; i < n; ++i) {
    const KinematicsData::Link& link = data.links[static_cast<std::size_t>(i)];
    const Pose& X = data.X_RB[static_cast<std::size_t>(i) + 1];
    const Vector3 axis = joint_axis_in_root(link, X);
    const Vector3 r = X.translation() - o_prev;
    // the child origin as a point of the parent body ...
    a += al.cross(r) + w.cross(w.cross(r));
    if (link.revolute) {
      // ... on the axis, so the joint adds no linear term; the axis turns with the parent
      al += w.cross(axis * qd[i]);
      w += axis * qd[i];
    } else {
      // ... sliding along an axis that turns with the parent: Coriolis
      a += 2.0 * w.cross(axis * qd[i]);
    }
    o_prev = X.translation();
  }
  const Vector3 r = data.X_RTip * p_TipP - o_prev;
  Vector6 bias;
  bias << a + al.cross(r) + w.cross(w.cross(r)), al;
  return bias;
}

}  // namespace

Vector6 calc_tip_bias_acceleration(const RobotModel& model, const KinematicsData& data,
                                   const Eigen::Ref<const VectorX>& qd, const Vector3& p_TipP) {
  return tip_bias_acceleration(data, model.dof(), qd, p_TipP);
}

Vector6 calc_tip_bias_acceleration(const KinematicsData& data, const Vector6& qd, const Vector3& p_TipP) {
  return tip_bias_acceleration(data, 6, qd, p_TipP);
}

namespace {

// Gauss-Jordan elimination with partial pivoting on [A | inv], row-major so that a row is contiguous
bool invert6_gauss_jordan(const Matrix6& A, Matrix6& inv) {
  Eigen::Matrix<double, 6, 6, Eigen::RowMajor> M = A;
  Eigen::Matrix<double, 6, 6, Eigen::RowMajor> R = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>::Identity();
  for (int c = 0; c < 6; ++c) {
    int p = c;
    for (int r = c + 1; r < 6; ++r)
      if (std::abs(M(r, c)) > std::abs(M(p, c))) p = r;
    const double pivot = M(p, c);
    if (!(std::abs(pivot) > 0.0) || !std::isfinite(pivot)) return false;
    if (p != c) {
      M.row(p).swap(M.row(c));
      R.row(p).swap(R.row(c));
    }
    const double s = 1.0 / pivot;
    M.row(c) *= s;
    R.row(c) *= s;
    for (int r = 0; r < 6; ++r) {
      if (r == c) continue;
      const double f = M(r, c);
      if (f == 0.0) continue;
      M.row(r) -= f * M.row(c);
      R.row(r) -= f * R.row(c);
    }
  }
  inv = R;
  return true;
}

// the inverse of a 3 x 3 matrix by its adjugate; false where the determinant is not at least
// `min_ratio` times the product of the column norms (then the columns are far from independent)
bool invert3(const Matrix3& M, double min_ratio, Matrix3& inv) {
  const Vector3 c0 = M.col(1).cross(M.col(2)), c1 = M.col(2).cross(M.col(0)), c2 = M.col(0).cross(M.col(1));
  const double det = M.col(0).dot(c0);
  // |det| >= min_ratio |c0| |c1| |c2|, squared: no square roots (their latency is most of this test)
  const double scale2 = M.col(0).squaredNorm() * M.col(1).squaredNorm() * M.col(2).squaredNorm();
  if (!(det * det >= min_ratio * min_ratio * scale2) || !(scale2 > 0.0) || !std::isfinite(det)) return false;
  const double s = 1.0 / det;
  inv.row(0) = s * c0.transpose();
  inv.row(1) = s * c1.transpose();
  inv.row(2) = s * c2.transpose();
  return true;
}

}  // namespace

bool invert6(const Matrix6& A, Matrix6& inv) {
  // by 3 x 3 blocks A = [P Q; R D] where D is well conditioned (a 6R arm's Jacobian: D holds the wrist
  // axes, independent away from the wrist singularity): with the Schur complement C = P - Q D^-1 R,
  // A^-1 = [C^-1, -C^-1 Q D^-1; -D^-1 R C^-1, D^-1 + D^-1 R C^-1 Q D^-1]. Its error is that of
  // elimination pivoted on D; C^-1 is the top-left block of A^-1, as well conditioned as A itself.
  // Elsewhere Gauss-Jordan with partial pivoting.
  Matrix3 Di, Ci;
  if (invert3(A.bottomRightCorner<3, 3>(), 0.05, Di)) {
    const Matrix3 X = A.topRightCorner<3, 3>() * Di;  // Q D^-1
    // An arm whose joints 2, 3 and 4 turn about parallel axes (the UR's shoulder, elbow and first
    // wrist joint) has one angular column for all three, bit for bit where the joint frames carry the
    // axis over unturned: R = [r, d, d] with d the first column of D. Then D^-1 R = [D^-1 r, e0, e0] and
    // Q D^-1 R = [X r, Q e0, Q e0] exactly, and a third of each product is left
    const auto d = A.block<3, 1>(3, 3);
    const bool shared_axis = A.block<3, 1>(3, 1) == d && A.block<3, 1>(3, 2) == d;
    Matrix3 C, lower;
    if (shared_axis) {
      const Vector3 u = Di * A.block<3, 1>(3, 0);  // D^-1 r: Y = D^-1 R = [u, e0, e0]
      C.col(0) = A.block<3, 1>(0, 0) - X * A.block<3, 1>(3, 0);
      C.col(1) = A.block<3, 1>(0, 1) - A.block<3, 1>(0, 3);
      C.col(2) = A.block<3, 1>(0, 2) - A.block<3, 1>(0, 3);
      if (!invert3(C, 1e-12, Ci)) return invert6_gauss_jordan(A, inv);
      // -Y C^-1: row i is u_i times C^-1's first row, plus its other two rows in row 0
      lower.row(0) = -(u[0] * Ci.row(0) + Ci.row(1) + Ci.row(2));
      lower.row(1) = -u[1] * Ci.row(0);
      lower.row(2) = -u[2] * Ci.row(0);
    } else {
      C = A.topLeftCorner<3, 3>() - X * A.bottomLeftCorner<3, 3>();
      if (!invert3(C, 1e-12, Ci)) return invert6_gauss_jordan(A, inv);
      lower = -(Di * A.bottomLeftCorner<3, 3>()) * Ci;  // -(D^-1 R) C^-1
    }
    inv.topLeftCorner<3, 3>() = Ci;
    inv.topRightCorner<3, 3>() = -Ci * X;
    inv.bottomLeftCorner<3, 3>() = lower;
    inv.bottomRightCorner<3, 3>() = Di - lower * X;
    return true;
  }
  return invert6_gauss_jordan(A, inv);
}

double calc_singularity_measure(const Matrix6& J, double reach) {
  Matrix6 scaled = J;
  scaled.topRows<3>() /= reach;
  // sigma_min = sqrt(lambda_min(J^T J)); the eigen solver of the normal matrix is several times
  // cheaper than an SVD and exact enough for thresholds far above sqrt(machine epsilon)
  const Matrix6 normal = scaled.transpose() * scaled;
  const double lambda = Eigen::SelfAdjointEigenSolver<Matrix6>(normal, Eigen::EigenvaluesOnly).eigenvalues()[0];
  return std::sqrt(std::max(0.0, lambda));
}

double calc_singularity_measure(const Jacobian& J, double reach) {
  if (J.cols() == 6) return calc_singularity_measure(Matrix6(J), reach);
  Eigen::Matrix<double, 6, Eigen::Dynamic> scaled = J;
  scaled.topRows<3>() /= reach;
  const Eigen::MatrixXd normal = scaled.transpose() * scaled;
  const double lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(normal, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
  return std::sqrt(std::max(0.0, lambda));
}

MeasureBounds bound_singularity_measure(const Matrix6& S_inv, double trace, Vector6& v, bool start) {
  // trace: the sum of B's eigenvalues
  auto power_step = [&](double& rho, Vector6& y) {
    const Vector6 x = S_inv * v;
    rho = x.squaredNorm();  // v' B v
    y = S_inv.transpose() * x;  // B v
  };
  double rho = 0.0;
  Vector6 y;
  if (start) {
    // the largest row of S^-1, whose direction S^-1 stretches at least by its norm
    Eigen::Index row = 0;
    S_inv.rowwise().squaredNorm().maxCoeff(&row);
    v = S_inv.row(row).transpose().normalized();
    for (int i = 0; i < 3; ++i) {
      power_step(rho, y);
      v = y.normalized();
    }
  }
  power_step(rho, y);
  const double by = y.norm();  // |B v| <= lambda_max
  const Vector6 r = y - rho * v;
  // alpha >= lambda_2: lambda_2 <= trace - lambda_max <= trace - |B v|; else from sum lambda_i^2 = |B|_F^2
  double lambda_max = trace;
  double alpha = trace - by;
  if (!(rho > alpha)) {
    const Matrix6 B = S_inv.transpose() * S_inv;
    const double b2 = B.squaredNorm();
    lambda_max = std::min(lambda_max, std::sqrt(b2));
    alpha = std::sqrt(std::max(0.0, b2 - by * by));
  }
  if (rho > alpha) lambda_max = std::min(lambda_max, rho + r.squaredNorm() / (rho - alpha));
  if (by > 0.0) v = y / by;
  // a margin for rounding, far above that of these sums and of S^-1 where the bounds are used
  MeasureBounds b;
  b.lower = (1.0 - 1e-9) / std::sqrt(lambda_max);
  b.upper = (1.0 + 1e-9) * std::min(1.0 / std::sqrt(std::max(by, rho)), std::sqrt(6.0 / trace));
  return b;
}

void SingularityMinimum::reset(double reach) {
  reach_ = reach;
  exact_ = 1e300;
  pending_ = false;
}

void SingularityMinimum::resolve() {
  if (!pending_) return;
  pending_ = false;
  ++solves_;
  exact_ = std::min(exact_, calc_singularity_measure(J_, reach_));
}

void SingularityMinimum::add_exact(double measure) {
  exact_ = std::min(exact_, measure);
  if (pending_ && bounds_.lower > exact_) pending_ = false;
}

void SingularityMinimum::add_candidate(const Matrix6& J, const MeasureBounds& bounds) {
  // (not above the least measure known, nor above all the pending sample may be): where the pending
  // sample is surely above this one, this one takes its place; else they overlap, and the pending one's
  // measure is solved for
  if (pending_ && !(bounds.upper < bounds_.lower)) {
    resolve();
    if (bounds.lower > exact_) return;
  }
  pending_ = true;
  J_ = J;
  bounds_ = bounds;
}

double SingularityMinimum::value() {
  resolve();
  return exact_;
}

bool calc_joint_rates(const RobotModel& model, const KinematicsData& data, const Vector3& p_TipP, const Vector6& V,
                      const Vector6& A, Eigen::Ref<VectorX> qd, Eigen::Ref<VectorX> qdd) {
  Jacobian J(6, model.dof());
  calc_tip_jacobian(model, data, p_TipP, J);
  const Eigen::Matrix<double, 6, 6> J6 = J;
  const Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>> lu(J6);
  if (!(lu.rcond() > 1e-12)) return false;
  qd = lu.solve(V);
  qdd = lu.solve(A - calc_tip_bias_acceleration(model, data, qd, p_TipP));
  return qd.allFinite() && qdd.allFinite();
}

}  // namespace wearplace
