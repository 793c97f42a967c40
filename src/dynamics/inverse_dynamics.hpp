#pragma once
// Inverse and forward dynamics of a RobotModel, computed by Simbody (which stays inside this module).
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
};

struct DynamicsOptions {
  Vector3 gravity_R = Vector3(0.0, 0.0, -9.81);  // gravity in the root frame (m/s^2)
  Payload payload;
  Pose X_TipTcp = Pose::Identity();  // where a process wrench acts
};

class DynamicsModel {
 public:
  // Throws InputError for an invalid payload (negative mass, impossible inertia).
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

// Accelerations qdd produced by joint forces tau at (q, qd), same forces as above (articulated-body
// algorithm). Needs a positive-definite mass matrix: a massless last body makes it singular.
void calc_forward_dynamics(const DynamicsModel& model, DynamicsData& data, const Eigen::Ref<const VectorX>& q,
                           const Eigen::Ref<const VectorX>& qd, const Eigen::Ref<const VectorX>& tau,
                           Eigen::Ref<VectorX> qdd, const Wrench& W_Tcp = {});

}  // namespace wearplace
