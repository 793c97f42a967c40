// Convergence of ff with the dynamics sampling (issue 6; docs/PERFORMANCE.md): valid locations of a
// study on a coarse grid, each evaluated with the study's dt and dynamics at most n samples apart, against the
// dt -> 0 limit (dt = 0.5 ms, exact dynamics at every sample) on the same branch.
//
//   dynamics_convergence [STUDY.yaml] [--spacing M] [--per-trajectory K]
//
// Prints, per n, the dynamics samples of all the paths (both layouts, PreparedGroup), and per trajectory
// and n, the largest and the mean |relative error| of ff over the locations.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "search/evaluate.hpp"
#include "study/study.hpp"

using namespace wearplace;

int main(int argc, char** argv) {
  std::string file = std::string(WEARPLACE_SOURCE_DIR) + "/examples/ur3-paper/study.yaml";
  double spacing = 0.1;
  int per_trajectory = 8;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--spacing" && i + 1 < argc) spacing = std::atof(argv[++i]);
    else if (a == "--per-trajectory" && i + 1 < argc) per_trajectory = std::atoi(argv[++i]);
    else file = a;
  }
  StudySpec study = load_study_file(file);
  study.search.spacing = spacing;
  const std::vector<int> every = {1, 15, 30, 40, 60, 80};  // n
  std::vector<std::unique_ptr<PreparedProblem>> coarse;
  for (const int n : every) {
    StudySpec s = study;
    s.simulation.dynamics_every = n;
    coarse.push_back(prepare_problem(s));
  }
  StudySpec fine_study = study;
  fine_study.simulation.dt = 0.0005;
  fine_study.simulation.dynamics_every = 1;
  const auto fine = prepare_problem(fine_study);
  EvaluationScratch scratch(*coarse[0]), fine_scratch(*fine);

  const PreparedProblem& p = *coarse[0];
  const long count = static_cast<long>(p.candidate_count());
  std::printf("%s, spacing %.3g m, dt %.4g s against dt 0.0005 s with dynamics at every sample\n", file.c_str(), spacing,
              study.simulation.dt);
  // a row of the paths' sample counts of one layout, per n
  auto sample_row = [&](const char* label, std::vector<int> PreparedGroup::*layout) {
    std::printf("%-6s %9s", label, "");
    for (const auto& c : coarse) {
      std::size_t total = 0;
      for (const PreparedGroup& g : c->groups) total += (g.*layout).size();
      std::printf("   %-17zu", total);
    }
    std::printf("\n");
  };
  sample_row("samples", &PreparedGroup::dynamics_samples);
  sample_row("smooth", &PreparedGroup::smooth_samples);
  std::printf("%-6s %9s", "traj", "locations");
  for (const int n : every) std::printf("   n=%-2d max/mean %%", n);
  std::printf("\n");
  for (std::size_t t = 0; t < p.trajectories.size(); ++t) {
    std::vector<long> valid;
    for (long c = 0; c < count; ++c)
      if (evaluate_candidate(p, candidate_at(p, c), t, scratch).status == Rejection::kValid) valid.push_back(c);
    const std::size_t step = std::max<std::size_t>(1, valid.size() / static_cast<std::size_t>(per_trajectory));
    std::map<int, std::pair<double, double>> err;  // n -> (max, sum)
    int used = 0;
    for (std::size_t i = 0; i < valid.size() && used < per_trajectory; i += step) {
      const Candidate c = candidate_at(p, valid[i]);
      const Outcome o = evaluate_candidate(p, c, t, scratch);
      const std::string branch = o.chosen()->name;
      const Outcome limit = evaluate_candidate(*fine, c, t, fine_scratch, nullptr, branch);
      if (limit.status != Rejection::kValid) continue;  // fails a check only at the fine dt
      ++used;
      for (std::size_t m = 0; m < every.size(); ++m) {
        const Outcome e = evaluate_candidate(*coarse[m], c, t, scratch, nullptr, branch);
        const double rel = std::abs(e.chosen()->wear.ff / limit.chosen()->wear.ff - 1.0);
        auto& [mx, sum] = err[every[m]];
        mx = std::max(mx, rel);
        sum += rel;
      }
    }
    std::printf("%-6s %9d", p.trajectories[t].name.c_str(), used);
    for (const int n : every) std::printf("   %6.3f / %6.3f  ", 100 * err[n].first, used ? 100 * err[n].second / used : 0.0);
    std::printf("\n");
    std::fflush(stdout);
  }
  return 0;
}
