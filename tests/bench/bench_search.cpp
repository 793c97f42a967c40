// The search's costs: the dynamics of one valid candidate as the search computes it (Simbody at the
// dynamics samples, torques interpolated between them) side by side with the naive pipeline (KDL's chain
// RNE at every 8 ms sample) on the same joint trajectory, and a whole small study.
#include <benchmark/benchmark.h>

#include "oracles/kdl_oracle.hpp"
#include "search/search.hpp"
#include "test_arms.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

struct ValidCandidate {
  std::unique_ptr<PreparedProblem> problem;
  Series series;  // the best branch's joint trajectory at every 8 ms sample
  ValidCandidate() {
    problem = prepare_problem(load_study_file(testing::source_path("tests/data/small_study.yaml")));
    EvaluationScratch scratch(*problem);
    Candidate c;
    c.p = Vector3(0.0, 0.3, -0.3);
    evaluate_candidate(*problem, c, 0, scratch, &series);
  }
};

void BM_ValidCandidateDynamics_SearchWay(benchmark::State& state) {
  ValidCandidate v;
  EvaluationScratch scratch(*v.problem);
  // the branch's joint trajectory against time (u = t: u_dot = 1, u_ddot = 0)
  SharedBranchResult b;
  PreparedTrajectory traj = v.problem->trajectories[0];
  traj.timing = {};
  const std::vector<char>& marked = v.problem->groups[traj.group].at_dynamics_sample;
  for (std::size_t k = 0; k < v.series.t.size(); ++k) {
    b.q.push_back(v.series.q[k]);
    b.dq.push_back(v.series.qd[k]);
    if (marked[k]) b.ddq.push_back(v.series.qdd[k]);  // q'' at the dynamics samples, as the search tracks it
    traj.timing.t.push_back(v.series.t[k]);
    traj.timing.ud.push_back(1.0);
    traj.timing.udd.push_back(0.0);
  }
  Candidate c;
  c.p = Vector3(0.0, 0.3, -0.3);
  for (auto _ : state) {
    BranchOutcome o;
    evaluate_branch_dynamics(*v.problem, traj, c, b, o, scratch);
    benchmark::DoNotOptimize(o.wear.ff);
  }
  state.counters["samples"] = static_cast<double>(v.series.t.size());
  state.counters["dynamics_samples"] = static_cast<double>(v.problem->groups[traj.group].dynamics_samples.size());
}
BENCHMARK(BM_ValidCandidateDynamics_SearchWay)->Unit(benchmark::kMicrosecond);

void BM_ValidCandidateDynamics_KdlEverySample(benchmark::State& state) {
  ValidCandidate v;
  const testing::Arm arm = testing::ur3_arm();
  const testing::KdlOracle oracle(arm.urdf_text, testing::joint_names(arm.model), "tool0");
  testing::KdlChainRne rne(oracle, Vector3(0, 0, -9.81));
  VectorX tau(6);
  const std::size_t n = v.series.t.size();
  for (auto _ : state) {
    WearIntegrator integ(v.problem->tau_max, v.problem->omega_max);
    for (std::size_t k = 0; k < n; ++k) {
      rne.compute(v.series.q[k], v.series.qd[k], v.series.qdd[k], tau);
      integ.add(v.series.t[k], tau, v.series.qd[k]);
    }
    benchmark::DoNotOptimize(integ.finish().ff);
  }
  state.counters["samples"] = static_cast<double>(n);
}
BENCHMARK(BM_ValidCandidateDynamics_KdlEverySample)->Unit(benchmark::kMicrosecond);

void BM_SmallStudy_WholeSearch(benchmark::State& state) {
  const StudySpec study = load_study_file(testing::source_path("tests/data/small_study.yaml"));
  SearchOptions options;
  options.threads = 1;
  long candidates = 0;
  for (auto _ : state) {
    const SearchResults r = run_search(study, options);
    candidates += static_cast<long>(r.problem->candidate_count());
  }
  state.counters["per_candidate"] = benchmark::Counter(static_cast<double>(candidates), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SmallStudy_WholeSearch)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace wearplace

BENCHMARK_MAIN();
