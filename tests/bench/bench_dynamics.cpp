// Inverse dynamics per sample: wearplace's call against the bare Simbody sequence it wraps (same
// Simbody system and state) and against KDL's chain RNE on the same UR3; the search's path terms by
// our Newton-Euler against the same terms by Simbody. Also forward kinematics and
// the Jacobian. States are seeded random and cycled so the caches see realistic changes.
#include <benchmark/benchmark.h>

#include "dynamics/simbody_model.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "oracles/kdl_oracle.hpp"
#include "robot/urdf_loader.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

struct States {
  std::vector<VectorX> q, qd, qdd;
  explicit States(int n, int count = 256) {
    testing::RandomStates random(42);
    for (int i = 0; i < count; ++i) {
      q.push_back(random.uniform(n, M_PI));
      qd.push_back(random.uniform(n, 3.0));
      qdd.push_back(random.uniform(n, 10.0));
    }
  }
  std::size_t size() const { return q.size(); }
};

const RobotModel& ur3() {
  static const RobotModel model = load_robot("ur3");
  return model;
}

void BM_Wearplace_InverseDynamics(benchmark::State& state) {
  const DynamicsModel model(ur3());
  DynamicsData data(model);
  const States s(6);
  VectorX tau(6);
  std::size_t i = 0;
  for (auto _ : state) {
    calc_inverse_dynamics(model, data, s.q[i], s.qd[i], s.qdd[i], tau);
    benchmark::DoNotOptimize(tau.data());
    i = (i + 1) % s.size();
  }
}
BENCHMARK(BM_Wearplace_InverseDynamics);

void BM_Wearplace_InverseDynamicsWithWrench(benchmark::State& state) {
  const DynamicsModel model(ur3());
  DynamicsData data(model);
  const States s(6);
  VectorX tau(6);
  const Wrench W{Vector3(10, 0, -20), Vector3(0, 1, 0)};
  std::size_t i = 0;
  for (auto _ : state) {
    calc_inverse_dynamics(model, data, s.q[i], s.qd[i], s.qdd[i], tau, W);
    benchmark::DoNotOptimize(tau.data());
    i = (i + 1) % s.size();
  }
}
BENCHMARK(BM_Wearplace_InverseDynamicsWithWrench);

// the three terms of a path's dynamics (a, b, g: every timing of the path from one call), by `terms`
template <typename Terms>
void run_path_terms(benchmark::State& state, Terms terms) {
  const DynamicsModel model(ur3());
  DynamicsData data(model);
  const States s(6);
  VectorX a(6), b(6), g(6);
  std::size_t i = 0;
  for (auto _ : state) {
    terms(model, data, s.q[i], s.qd[i], s.qdd[i], a, b, g);
    benchmark::DoNotOptimize(a.data());
    benchmark::DoNotOptimize(b.data());
    benchmark::DoNotOptimize(g.data());
    i = (i + 1) % s.size();
  }
}

// ours: the recursive Newton-Euler
void BM_Wearplace_PathDynamicsTerms(benchmark::State& state) {
  run_path_terms(state, [](const DynamicsModel& model, DynamicsData& data, const VectorX& q, const VectorX& q_s,
                           const VectorX& q_ss, VectorX& a, VectorX& b, VectorX& g) {
    calc_path_dynamics_terms(model, data, q, q_s, q_ss, a, b, g);
  });
}
BENCHMARK(BM_Wearplace_PathDynamicsTerms);

// the same three terms by Simbody (the reference the Newton-Euler ones are checked against)
void BM_SimbodyBare_PathDynamicsTerms(benchmark::State& state) {
  run_path_terms(state, [](const DynamicsModel& model, DynamicsData& data, const VectorX& q, const VectorX& q_s,
                           const VectorX& q_ss, VectorX& a, VectorX& b, VectorX& g) {
    simbody_path_terms(model.impl(), data.impl(), q, q_s, q_ss, a, b, g);
  });
}
BENCHMARK(BM_SimbodyBare_PathDynamicsTerms);

// the bare Simbody recipe (docs/dependencies.md): Q, U into one state, realize Velocity, residual with gravity
void BM_SimbodyBare_InverseDynamics(benchmark::State& state) {
  const DynamicsModel model(ur3());
  DynamicsData data(model);
  const DynamicsModel::Impl& m = model.impl();
  DynamicsData::Impl& d = data.impl();
  const States s(6);
  std::vector<SimTK::Vector> Q, U, Udot;
  for (std::size_t k = 0; k < s.size(); ++k) {
    SimTK::Vector a(6), b(6), c(6);
    for (int j = 0; j < 6; ++j) {
      a[j] = s.q[k][j];
      b[j] = s.qd[k][j];
      c[j] = s.qdd[k][j];
    }
    Q.push_back(a);
    U.push_back(b);
    Udot.push_back(c);
  }
  SimTK::Vector tau(6);
  std::size_t i = 0;
  for (auto _ : state) {
    d.state.updQ() = Q[i];
    d.state.updU() = U[i];
    m.system.realize(d.state, SimTK::Stage::Velocity);
    m.matter.calcResidualForceIgnoringConstraints(d.state, SimTK::Vector(), m.gravity.getBodyForces(d.state), Udot[i],
                                                  tau);
    benchmark::DoNotOptimize(&tau[0]);
    i = (i + 1) % s.size();
  }
}
BENCHMARK(BM_SimbodyBare_InverseDynamics);

void BM_Kdl_ChainRne(benchmark::State& state) {
  const testing::KdlOracle oracle(builtin_robot_urdf("ur3"),
                                  {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                                   "wrist_2_joint", "wrist_3_joint"},
                                  "tool0");
  testing::KdlChainRne rne(oracle, Vector3(0, 0, -9.81));
  const States s(6);
  VectorX tau(6);
  std::size_t i = 0;
  for (auto _ : state) {
    rne.compute(s.q[i], s.qd[i], s.qdd[i], tau);
    benchmark::DoNotOptimize(tau.data());
    i = (i + 1) % s.size();
  }
}
BENCHMARK(BM_Kdl_ChainRne);

void BM_Wearplace_ForwardKinematicsAndJacobian(benchmark::State& state) {
  KinematicsData data(ur3());
  Jacobian J(6, 6);
  const States s(6);
  std::size_t i = 0;
  for (auto _ : state) {
    calc_forward_kinematics(ur3(), s.q[i], data);
    calc_tip_jacobian(ur3(), data, Vector3::Zero(), J);
    benchmark::DoNotOptimize(J.data());
    i = (i + 1) % s.size();
  }
}
BENCHMARK(BM_Wearplace_ForwardKinematicsAndJacobian);

}  // namespace
}  // namespace wearplace

BENCHMARK_MAIN();
