#pragma once
// Inverse and forward dynamics of a RobotModel, computed by Simbody (which stays inside this module),
// and the search's path terms by a recursive Newton-Euler of our own, checked against Simbody's on
// fixed states whenever a model is built (newton_euler.hpp).
//
// Model/data split: a DynamicsModel (the Simbody system, built once) is immutable and shared between
// threads; each thread owns a DynamicsData (a Simbody State and buffers) reused across samples without
// allocating. Frames: R is the robot's root frame (its base), Tip the model's tip frame, Tcp the tool
// centre point (X_TipTcp).

#include <memory>

#include "core/spatial.hpp"
#include "robot/robot_model.hpp"

namespace wearplace {

// A rigid payload (tool, workpiece) fixed to the tip frame.
struct Payload {
  double mass = 0.0;                  // kg
  Vector3 p_TipCom = Vector3::Zero(); // centre of mass in the tip frame (m)
  Matrix3 I_com = Matrix3::Zero();    // inertia about the centre of mass, tip axes (kg m^2)
  SourceLocation where{{}, 0, 0, "payload"};  // where it was given, for messages (a study's robot.tool)
};

// The engine of the search's path terms (calc_path_dynamics_terms, calc_wrench_term): our recursive
// Newton-Euler (checked against Simbody when the model is built), or Simbody itself at every call.
enum class DynamicsEngine { kNewtonEuler, kSimbody };

struct DynamicsOptions {
  Vector3 gravity_R = Vector3(0.0, 0.0, -9.81);  // gravity in the root frame (m/s^2)
  // kMotor: every torque below is the motor's, the links' plus each joint's drive (Joint::drive):
  // armature qdd + friction_force(qd). kGear: the links' alone.
  JointTorque torque = JointTorque::kGear;
  DynamicsEngine engine = DynamicsEngine::kNewtonEuler;
  Payload payload;
  Pose X_TipTcp = Pose::Identity();  // where a process wrench acts
};

class DynamicsModel {
 public:
  // Throws InputError for an invalid payload (negative mass, impossible inertia), and an Error with
  // exit code 1 (a bug) if the Newton-Euler path terms disagree with Simbody's on this model.
  explicit DynamicsModel(const RobotModel& robot, const DynamicsOptions& options = {});
  ~DynamicsModel();
  DynamicsModel(DynamicsModel&&) noexcept;
  DynamicsModel& operator=(DynamicsModel&&) noexcept;
  DynamicsModel(const DynamicsModel&) = delete;
  DynamicsModel& operator=(const DynamicsModel&) = delete;

  int dof() const;
  const DynamicsOptions& options() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// Per-thread workspace of one DynamicsModel.
class DynamicsData {
 public:
  explicit DynamicsData(const DynamicsModel& model);
  ~DynamicsData();
  DynamicsData(DynamicsData&&) noexcept;
  DynamicsData& operator=(DynamicsData&&) noexcept;
  DynamicsData(const DynamicsData&) = delete;
  DynamicsData& operator=(const DynamicsData&) = delete;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// Joint forces tau (N m, N) that give accelerations qdd at positions q and speeds qd, under gravity,
// with the payload, while the wrench W_Tcp (expressed in the TCP frame, moment about the TCP) acts on
// the tool. Vectors have dof() entries; no allocation.
void calc_inverse_dynamics(const DynamicsModel& model, DynamicsData& data, const Eigen::Ref<const VectorX>& q,
                           const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& qdd,
                           Eigen::Ref<VectorX> tau, const Wrench& W_Tcp = {});

// The inverse dynamics of a path q(s) for every timing s(t) at once. With qd = q_s s_dot and
// qdd = q_s s_ddot + q_ss s_dot^2 (q_s = dq/ds, q_ss = d2q/ds2), the joint forces are
//   tau = a s_ddot + b s_dot^2 + g,
// a = M(q) q_s, b = M(q) q_ss + c(q, q_s) (c: the Coriolis and centrifugal forces, quadratic in the speeds),
// g = the joint forces that hold gravity (with the payload). By our recursive Newton-Euler (one pose,
// a pass per term), checked against Simbody when the model is built. Vectors have dof() entries.
// `with_a` false: a is set to zero and its product (M q_s) is not made, for a sample where every
// timing has s_ddot = 0 (a s_ddot is then zero anyway).
void calc_path_dynamics_terms(const DynamicsModel& model, DynamicsData& data, const Eigen::Ref<const VectorX>& q,
                              const Eigen::Ref<const VectorX>& q_s, const Eigen::Ref<const VectorX>& q_ss,
                              Eigen::Ref<VectorX> a, Eigen::Ref<VectorX> b, Eigen::Ref<VectorX> g, bool with_a = true);
// With JointTorque::kMotor the drives' armature is in a and b (a += J_a q_s, b += J_a q_ss); their friction,
// which is not quadratic in s_dot, is calc_drive_friction's.

// The drives' friction at speeds qd (friction_force of each joint's drive) with JointTorque::kMotor,
// zero with kGear: what a motor's torque adds to a, b and g's.
void calc_drive_friction(const DynamicsModel& model, const Eigen::Ref<const VectorX>& qd, Eigen::Ref<VectorX> f);

// After calc_path_dynamics_terms at q: the joint forces that hold the wrench W_Tcp (TCP frame, moment
// about the TCP) acting on the tool, to add to g.
void calc_wrench_term(const DynamicsModel& model, DynamicsData& data, const Wrench& W_Tcp, Eigen::Ref<VectorX> w);

// Accelerations qdd produced by joint forces tau at (q, qd), same forces as above (articulated-body
// algorithm). Needs a positive-definite mass matrix: a massless last body makes it singular.
void calc_forward_dynamics(const DynamicsModel& model, DynamicsData& data, const Eigen::Ref<const VectorX>& q,
                           const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& tau,
                           Eigen::Ref<VectorX> qdd, const Wrench& W_Tcp = {});

}  // namespace wearplace
