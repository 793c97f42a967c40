// Inverse kinematics per pose on the UR3: the closed form (all 8 branches at once), our
// Levenberg-Marquardt from a nearby seed (as when tracking a path), and KDL's LMA from the same seed with
// the same tight tolerance. Poses come from forward kinematics of seeded random configurations.
#include <benchmark/benchmark.h>

#include "core/simd.hpp"
#include "kinematics/arm_lanes.hpp"
#include "kinematics/inverse_kinematics.hpp"
#include "kinematics/path_kinematics.hpp"
#include "kinematics/wrist_ik.hpp"
#include "path/path_file.hpp"
#include "path/timed_path.hpp"
#include "oracles/kdl_oracle.hpp"
#include "robot/urdf_loader.hpp"
#include "test_arms.hpp"
#include "test_paths.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

struct Poses {
  std::vector<Pose, Eigen::aligned_allocator<Pose>> X;
  std::vector<VectorX> seed;
  explicit Poses(const RobotModel& model) {
    testing::RandomStates random(3);
    KinematicsData data(model);
    while (X.size() < 256) {
      const VectorX q = random.uniform(6, M_PI);
      if (std::abs(std::sin(q[4])) < 0.1 || std::abs(std::sin(q[2])) < 0.1) continue;
      calc_forward_kinematics(model, q, data);
      X.push_back(data.X_RTip);
      seed.push_back(q + random.uniform(6, 0.02));  // one 125 Hz step away, roughly
    }
  }
};

void BM_UrClosedForm_AllBranches(benchmark::State& state) {
  const testing::Arm arm = testing::ur3_arm();
  const UrGeometry g = *detect_ur_geometry(arm.model);
  const Poses poses(arm.model);
  std::size_t i = 0, solutions = 0;
  for (auto _ : state) {
    const std::vector<IkSolution> s = solve_ur_ik(arm.model, g, poses.X[i], 0.0);
    solutions += s.size();
    benchmark::DoNotOptimize(s.data());
    i = (i + 1) % poses.X.size();
  }
  state.counters["branches"] = static_cast<double>(solutions) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_UrClosedForm_AllBranches);

// the spherical wrist's closed form, every branch of a pose, on the ABB IRB 2400 of tests/data/robots
void BM_WristClosedForm_AllBranches(benchmark::State& state) {
  RobotLoadOptions options;
  options.use_ros_package_path = false;
  const RobotModel model = load_robot(testing::source_path("tests/data/robots/abb_irb2400_support/urdf/irb2400.urdf"), options);
  const WristGeometry g = *detect_wrist_geometry(model);
  KinematicsData fk(model);
  testing::RandomStates random(3);
  std::vector<Pose> poses;
  for (int s = 0; s < 256; ++s) {
    calc_forward_kinematics(model, random.uniform(6, 1.5), fk);
    poses.push_back(fk.X_RTip);
  }
  std::vector<IkSolution> out;
  std::size_t i = 0;
  double branches = 0;
  for (auto _ : state) {
    solve_wrist_ik(g, poses[i++ % poses.size()], out);
    branches += static_cast<double>(out.size());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["branches"] = benchmark::Counter(branches, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_WristClosedForm_AllBranches);

void BM_NumericIk_FromNearbySeed(benchmark::State& state) {
  const testing::Arm arm = testing::ur3_arm();
  const Poses poses(arm.model);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::optional<VectorX> q = solve_numeric_ik(arm.model, poses.X[i], poses.seed[i]);
    benchmark::DoNotOptimize(q);
    i = (i + 1) % poses.X.size();
  }
}
BENCHMARK(BM_NumericIk_FromNearbySeed);

// Every seed of the numeric solver at a path's first sample (as the tracker starts a numeric arm),
// on a 7-axis arm held at one free value (the Panda, joint 3 at 0): poses it reaches (arg 1: from
// random configurations) and poses out of its reach (arg 0: the same moved 2 m away), where every seed
// fails, which is what most candidates of a search cost; arg stall 0: without the stop at a stalled seed
void BM_NumericIk_AllSeeds(benchmark::State& state) {
  RobotLoadOptions options;
  options.use_ros_package_path = false;
  options.tip = "panda_hand_tcp";
  options.locked_joints = {{"panda_joint3", {0.0, true}}, {"panda_finger_joint1", {0.02, false}}, {"panda_finger_joint2", {0.02, false}}};
  const RobotModel model = load_robot(testing::source_path("tests/data/robots/example-robot-data/robots/panda_description/urdf/panda.urdf"), options);
  KinematicsData fk(model);
  testing::RandomStates random(3);
  std::vector<Pose> poses;
  for (int s = 0; s < 64; ++s) {
    calc_forward_kinematics(model, random.uniform(6, 1.5), fk);
    poses.push_back(fk.X_RTip);
    if (state.range(0) == 0) poses.back().translation() += Vector3(2.0, 0.0, 0.0);
  }
  NumericIkOptions ik;
  ik.stop_when_stalled = state.range(1) != 0;
  std::size_t i = 0;
  double found = 0;
  for (auto _ : state) {
    const std::vector<IkSolution> solutions = solve_numeric_ik_all(model, poses[i++ % poses.size()], 32, ik);
    found += static_cast<double>(solutions.size());
    benchmark::DoNotOptimize(solutions.data());
  }
  state.counters["solutions"] = benchmark::Counter(found, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_NumericIk_AllSeeds)->ArgNames({"reachable", "stall"})->Args({1, 1})->Args({1, 0})->Args({0, 1})->Args({0, 0})->Unit(benchmark::kMicrosecond);

void BM_KdlLma_FromNearbySeed(benchmark::State& state) {
  const testing::Arm arm = testing::ur3_arm();
  const testing::KdlOracle oracle(arm.urdf_text, testing::joint_names(arm.model), "tool0");
  testing::KdlLmaIk lma(oracle, 1e-10);
  const Poses poses(arm.model);
  std::size_t i = 0, converged = 0;
  VectorX q(6);
  for (auto _ : state) {
    converged += lma.solve(poses.seed[i], poses.X[i], q) ? 1 : 0;
    benchmark::DoNotOptimize(q.data());
    i = (i + 1) % poses.X.size();
  }
  state.counters["converged"] = static_cast<double>(converged) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_KdlLma_FromNearbySeed);

// the whole kinematics of a path for one base pose, per sample and branch: IK (shared between branches),
// tracking, qdot and qddot, singularity measure and limit checks; path B at 0.1 m/s, dt = 0.008 s
void BM_TrackBranches_PerSamplePerBranch(benchmark::State& state) {
  const testing::Arm arm = testing::ur3_arm();
  const std::optional<UrGeometry> g = detect_ur_geometry(arm.model);
  PathSpec spec = load_path_file(testing::source_path("examples/paths/B.yaml"));
  const std::vector<PathSample> path = TimedPath::build(spec).sample(0.008);
  const std::vector<TcpSample> samples = testing::in_base_frame(path, make_pose(Vector3(0.0, -0.25, -0.05)));
  double branch_samples = 0;
  std::vector<BranchResult> r;  // reused, as the search reuses its buffers
  TrackerData data;
  for (auto _ : state) {
    track_branches(arm.model, g, Pose::Identity(), samples, {}, r, data);
    for (const BranchResult& b : r) branch_samples += b.samples_done;
    benchmark::DoNotOptimize(r.data());
  }
  state.counters["per_branch_sample"] =
      benchmark::Counter(branch_samples, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TrackBranches_PerSamplePerBranch)->Unit(benchmark::kMillisecond);

// The tracker's evaluation of one arm state (forward kinematics, S^-1, Newton step, rates and q''),
// per state: in the lanes, `count` states a call (1: the scalar kernel; 4 and 8: the 4-lane kernel,
// AVX2 where the CPU has it, or SSE2 pairs with baseline = 1), against the same work by the scalar
// Eigen functions the tracker uses for other arms
struct LaneStates {
  testing::Arm arm = testing::ur3_arm();
  KinematicsData layout{arm.model};
  std::vector<KinematicsData> data;
  std::vector<ArmEvaluation> eval;
  std::vector<Vector6> q, c, s;
  ArmTarget target;
  explicit LaneStates(int n) : data(static_cast<std::size_t>(n), layout), eval(static_cast<std::size_t>(n)) {
    testing::RandomStates random(17);
    for (int i = 0; i < n; ++i) {
      const Vector6 x = random.uniform(6, M_PI);
      q.push_back(x);
      c.push_back(x.array().cos().matrix());
      s.push_back(x.array().sin().matrix());
      eval[static_cast<std::size_t>(i)].data = &data[static_cast<std::size_t>(i)];
    }
    target.p_TipTcp = Vector3(0.0, 0.0, 0.1);
    target.inv_reach = 1.0 / 0.5;
    target.V_scaled << 0.2, -0.1, 0.05, 0.3, 0.1, -0.2;
    target.A << 0.5, 0.2, -0.1, 0.4, -0.3, 0.1;
  }
};

void BM_ArmLanes_PerState(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  if (state.range(1)) simd::set_isa(simd::Isa::kBaseline);
  LaneStates st(n);
  ArmLanes arms(st.layout);
  arms.set_target(st.target);
  std::vector<const Vector6*> c, s;
  std::vector<ArmEvaluation*> out;
  for (int i = 0; i < n; ++i) {
    c.push_back(&st.c[static_cast<std::size_t>(i)]);
    s.push_back(&st.s[static_cast<std::size_t>(i)]);
    out.push_back(&st.eval[static_cast<std::size_t>(i)]);
  }
  for (auto _ : state) {
    arms.evaluate(c.data(), s.data(), out.data(), n);
    benchmark::DoNotOptimize(st.eval.data());
  }
  simd::set_isa(simd::Isa::kBest);
  state.counters["per_state"] = benchmark::Counter(static_cast<double>(state.iterations()) * n,
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ArmLanes_PerState)->ArgNames({"states", "baseline"})->Args({1, 0})->Args({4, 0})->Args({8, 0})->Args({8, 1});

void BM_ScalarArmEvaluation_PerState(benchmark::State& state) {
  LaneStates st(8);
  const Vector3 p = st.target.p_TipTcp;
  Matrix6 J, S, S_inv;
  Vector6 e = Vector6::Constant(1e-8);
  for (auto _ : state) {
    for (int i = 0; i < 8; ++i) {
      KinematicsData& d = st.data[static_cast<std::size_t>(i)];
      calc_forward_kinematics(st.q[static_cast<std::size_t>(i)], st.c[static_cast<std::size_t>(i)], st.s[static_cast<std::size_t>(i)], d);
      calc_tip_jacobian(d, p, J);
      S.topRows<3>() = J.topRows<3>() * st.target.inv_reach;
      S.bottomRows<3>() = J.bottomRows<3>();
      invert6(S, S_inv);
      const Vector6 rates = S_inv * st.target.V_scaled;
      Vector6 x = st.target.A - calc_tip_bias_acceleration(d, rates, p);
      x.head<3>() *= st.target.inv_reach;
      const Vector6 ddq = S_inv * x, newton = S_inv * e;
      benchmark::DoNotOptimize(ddq.data());
      benchmark::DoNotOptimize(newton.data());
    }
  }
  state.counters["per_state"] = benchmark::Counter(static_cast<double>(state.iterations()) * 8,
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ScalarArmEvaluation_PerState);

}  // namespace
}  // namespace wearplace

BENCHMARK_MAIN();
