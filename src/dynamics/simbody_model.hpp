#pragma once
// Internal to src/dynamics (and its benchmark): the Simbody objects behind DynamicsModel and
// DynamicsData. Including this header means including Simbody: compile with NDEBUG undefined.
#ifdef NDEBUG
#error "Simbody headers need NDEBUG undefined (Debian's Simbody is built without it): compile with -UNDEBUG"
#endif

#include <optional>
#include <vector>

#include <Simbody.h>

#include "dynamics/inverse_dynamics.hpp"
#include "dynamics/newton_euler.hpp"

namespace wearplace {

struct DynamicsModel::Impl {
  DynamicsOptions options;
  int dof = 0;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::Gravity gravity;
  std::vector<SimTK::MobilizedBody> mobods;  // chain bodies 1..dof (index 0 of the chain is Ground)
  SimTK::MobilizedBodyIndex tool_index;
  SimTK::Transform X_ToolTcp;  // TCP in the last body's frame
  SimTK::State default_state;
  // the path terms of the search, checked against this Simbody system when the model is built
  std::optional<NewtonEuler> newton_euler;
  std::vector<Drive> drives;  // per joint; added to either engine's torques with JointTorque::kMotor
  bool motor = false;
};

struct DynamicsData::Impl {
  SimTK::State state;
  SimTK::Vector no_mobility_forces;           // empty: no forces applied at the joints
  SimTK::Vector udot;
  SimTK::Vector tau;
  SimTK::Vector_<SimTK::SpatialVec> body_forces;
  SimTK::Vector_<SimTK::SpatialVec> wrench_forces;      // the process wrench alone (calc_wrench_term)
  SimTK::Vector_<SimTK::SpatialVec> no_body_forces;     // empty: none
  SimTK::Vector_<SimTK::SpatialVec> body_accelerations;  // forward dynamics output
  // per chain body (DynamicsModel::Impl::mobods): its mass and centre of mass in its frame, read once
  // from the Instance stage (they never change after it) instead of at every sample
  std::vector<double> mass;
  std::vector<SimTK::Vec3> mass_center;
  std::optional<NewtonEuler::Data> newton_euler;
  VectorX terms[6];  // q, q_s, q_ss, a, b, g of the Simbody engine's path terms (no allocation per call)
};

// Simbody's own path terms (the reference of calc_path_dynamics_terms, which uses NewtonEuler): one
// state realized to velocity kinematics, the residual for b, M q_s for a, -J^T of gravity for g.
void simbody_path_terms(const DynamicsModel::Impl& m, DynamicsData::Impl& d, const VectorX& q, const VectorX& q_s,
                        const VectorX& q_ss, VectorX& a, VectorX& b, VectorX& g);
// after simbody_path_terms: Simbody's -J^T W for the wrench W_Tcp on the tool
void simbody_wrench_term(const DynamicsModel::Impl& m, DynamicsData::Impl& d, const Wrench& W_Tcp, VectorX& w);

}  // namespace wearplace
