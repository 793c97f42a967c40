#pragma once
// Internal to src/dynamics: the path terms a, b, g of calc_path_dynamics_terms and the process wrench's
// term, by a recursive Newton-Euler of our own. No Simbody here, and this file is compiled as usual.
//
// Why: the search needs the terms at every dynamics sample of every branch it follows, where Simbody's
// general machinery costs many times the arithmetic of a 6-joint chain (docs/PERFORMANCE.md). Simbody
// stays the reference: every DynamicsModel compares these terms with Simbody's when it is built
// (inverse_dynamics.cpp) and refuses to run on a disagreement.
//
// Every vector is in the root frame R; body i + 1 is the child of joint i (the chain of RobotModel).

#include <vector>

#include "dynamics/inverse_dynamics.hpp"

namespace wearplace {

// The mass properties of the chain's bodies 1..dof (index i for body i + 1), each in its own frame, with
// the payload merged into the body that carries the tip frame: what both engines are built from.
std::vector<MassProperties> chain_mass_properties(const RobotModel& robot, const Payload& payload);

class NewtonEuler {
 public:
  // The payload merges into the body that carries the tip frame, as in the Simbody model.
  NewtonEuler(const RobotModel& robot, const DynamicsOptions& options);

  int dof() const { return static_cast<int>(joints_.size()); }

  // Per-thread workspace: the pose-dependent quantities of the last set_positions.
  struct Data {
    explicit Data(const NewtonEuler& model);
    std::vector<Vector3> z;  // joint axis
    std::vector<Vector3> o;  // child body origin
    std::vector<Vector3> c;  // child body centre of mass, from its origin
    std::vector<Matrix3> I;  // child body inertia about its centre of mass
    Matrix3 R_tool = Matrix3::Identity();  // the tool body's orientation (for the wrench term)
    // one pass's force and moment (about the centre of mass) on each body
    std::vector<Vector3> F, N;
  };

  // The terms at q (tau = a s_ddot + b s_dot^2 + g for qd = q_s s_dot, qdd = q_s s_ddot + q_ss s_dot^2).
  // `with_a` false: a is set to zero without its pass.
  void path_terms(Data& d, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& q_s,
                  const Eigen::Ref<const VectorX>& q_ss, Eigen::Ref<VectorX> a, Eigen::Ref<VectorX> b,
                  Eigen::Ref<VectorX> g, bool with_a) const;
  // After path_terms at q: the joint forces that hold the wrench W_Tcp (TCP frame, moment about the
  // TCP) acting on the tool, -J^T W.
  void wrench_term(const Data& d, const Wrench& W_Tcp, Eigen::Ref<VectorX> w) const;

 private:
  struct Link {
    Matrix3 R_PJ;    // joint frame in the parent body
    Vector3 p_PJ;
    Vector3 axis_J;  // unit
    bool revolute = true;
    double mass = 0.0;
    Vector3 p_BoBcm;  // child body's centre of mass in its frame
    Matrix3 I_Bcm;    // about it, the child body's axes
  };

  void set_positions(Data& d, const Eigen::Ref<const VectorX>& q) const;
  // the joint forces of speeds qd and accelerations qdd (nullptr: zero) without gravity
  void motion_pass(Data& d, const double* qd, const double* qdd, Eigen::Ref<VectorX> tau) const;
  // the joint forces that give each body the force d.F and moment d.N (about its centre of mass)
  void inward_pass(const Data& d, Eigen::Ref<VectorX> tau) const;

  std::vector<Link> joints_;
  Vector3 gravity_R_;
  int tool_body_ = 0;    // the body that carries the tip frame (1..dof)
  Pose X_ToolTcp_;       // the TCP in that body
};

}  // namespace wearplace
