#pragma once
// MuJoCo as a second independent dynamics oracle (test-only): the robot's URDF compiled by MuJoCo's
// own URDF importer (its frames, fused fixed links and inertias), and MuJoCo's inverse dynamics
// (mj_inverse) with constraints and passive forces off: pure rigid-body torques.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace wearplace::testing {

class MujocoOracle {
 public:
  // `joint_names`: the order of q used by the caller (our chain order). Throws std::runtime_error with
  // MuJoCo's message when it cannot compile the model.
  MujocoOracle(const std::string& urdf_text, const std::vector<std::string>& joint_names);
  ~MujocoOracle();
  MujocoOracle(const MujocoOracle&) = delete;
  MujocoOracle& operator=(const MujocoOracle&) = delete;

  // Each joint's armature (MuJoCo's dof_armature, in its mass matrix) and viscous damping (dof_damping, a
  // passive force), in the caller's joint order; passive forces are then on (MuJoCo's springs stay zero).
  void set_drives(const Eigen::VectorXd& armature, const Eigen::VectorXd& damping);

  // tau for (q, qd, qdd) under gravity g (root frame)
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                   const Eigen::Vector3d& gravity) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wearplace::testing
