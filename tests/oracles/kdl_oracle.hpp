#pragma once
// KDL as an independent oracle (test-only): a KDL::Tree built directly from urdfdom's parse of a URDF,
// with KDL's own frame and inertia arithmetic, and KDL's recursive Newton-Euler on the whole tree
// (side branches and frames past the tip included).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wearplace::testing {

class KdlOracle {
 public:
  // `joint_names`: the order of q used by the caller (our chain order)
  KdlOracle(const std::string& urdf_text, const std::vector<std::string>& joint_names, const std::string& tip);
  ~KdlOracle();

  // tau for (q, qd, qdd) under gravity g (root frame); `wrench_tip` = (force, torque) acting on the
  // tip link, expressed in the tip frame, moment about the tip origin
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                   const Eigen::Vector3d& gravity, const Eigen::Matrix<double, 6, 1>& wrench_tip =
                                                                        Eigen::Matrix<double, 6, 1>::Zero()) const;
  // pose of the tip in the root frame
  Eigen::Isometry3d tip_pose(const Eigen::VectorXd& q) const;
  // 6 x n Jacobian of the tip origin, [linear; angular], root frame
  Eigen::MatrixXd tip_jacobian(const Eigen::VectorXd& q) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// KDL's chain recursive Newton-Euler with its buffers allocated once (for the benchmark). The chain
// root -> tip leaves out side branches: use it on robots whose side branches are massless (UR3).
class KdlChainRne {
 public:
  KdlChainRne(const KdlOracle& oracle, const Eigen::Vector3d& gravity);
  ~KdlChainRne();
  void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, Eigen::VectorXd& tau);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// KDL's Levenberg-Marquardt position IK on the chain root -> tip (for the benchmark), with equal weights
// on position and rotation and a tight tolerance (its default, 1e-5, is about 1 mrad).
class KdlLmaIk {
 public:
  KdlLmaIk(const KdlOracle& oracle, double eps = 1e-10, int max_iterations = 500);
  ~KdlLmaIk();
  // true when KDL reports convergence; q_out gets its answer either way
  bool solve(const Eigen::VectorXd& seed, const Eigen::Isometry3d& X_RTip, Eigen::VectorXd& q_out);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace wearplace::testing
