// What the refinement past the grid is worth (issue 31; docs/PERFORMANCE.md, "Refinement"): the paper
// study on its 3 cm grid with the refinement, against a 1 cm grid over the same basin (the box of
// +-HALF m around the 3 cm grid's best, refinement off), per trajectory and for the task.
//
//   refine_value [STUDY.yaml] [--spacing M] [--fine M] [--half M] [--threads N]
//
// Prints, per trajectory and the task: the grid's best ff, the refined ff and its evaluations, the fine
// grid's best ff and its candidates, the refined ff's gap to the fine grid's best, and the wall clock of
// the refinement stage against the fine grids'.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "search/search.hpp"
#include "study/study.hpp"

using namespace wearplace;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string file = std::string(WEARPLACE_SOURCE_DIR) + "/examples/ur3-paper/study.yaml";
  double spacing = 0.03, fine = 0.01, half = 0.03;
  int threads = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--spacing" && i + 1 < argc) spacing = std::atof(argv[++i]);
    else if (a == "--fine" && i + 1 < argc) fine = std::atof(argv[++i]);
    else if (a == "--half" && i + 1 < argc) half = std::atof(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else file = a;
  }
  StudySpec study = load_study_file(file);
  study.search.spacing = spacing;
  SearchOptions options;
  options.threads = threads;
  const SearchResults coarse = run_search(study, options, true);
  std::printf("%s: %.3g m grid, %ld candidates, search %.1f s, refinement %.1f s (%d starts, at most %d evaluations each)\n", file.c_str(),
              spacing, static_cast<long>(coarse.problem->candidate_count()), coarse.times.search, coarse.times.refine,
              study.search.refine.starts, study.search.refine.max_evaluations);
  std::printf("%-6s %11s %11s %6s %6s %11s %7s %9s %9s\n", "", "grid ff", "refined ff", "evals", "(1st)", "fine ff", "fine n", "gap %",
              "fine s");
  double fine_seconds = 0.0;
  std::vector<std::pair<std::size_t, double>> fine_best;  // (statistics index, the fine grid's best ff)
  long refine_evaluations = 0, fine_candidates = 0;
  const std::size_t T = coarse.trajectories.size();
  for (std::size_t t = 0; t <= T; ++t) {
    const Statistics& s = t < T ? coarse.trajectories[t] : coarse.task;
    if (!s.best || !s.refined) continue;
    StudySpec f = study;
    f.search.spacing = fine;
    f.search.refine.enabled = false;
    f.search.region = BoxRegion{s.best->p - Vector3::Constant(half), s.best->p + Vector3::Constant(half)};
    if (t < T) f.trajectories = {study.trajectories[t]};
    const auto t0 = std::chrono::steady_clock::now();
    const SearchResults r = run_search(f, options, true);
    const double sec = seconds_since(t0);
    fine_seconds += sec;
    const Statistics& fs = t < T ? r.trajectories[0] : r.task;
    const double fine_ff = fs.best ? (t < T ? fs.best->record->wear.ff : fs.best->wear.ff) : NAN;
    int evals = 0;
    for (const RefinedStart& st : s.refined->starts) evals += st.evaluations;
    refine_evaluations += evals;
    fine_candidates += static_cast<long>(r.problem->candidate_count());
    const double refined = s.refined->refined().wear.ff;
    fine_best.emplace_back(t, fine_ff);
    std::printf("%-6s %11.6g %11.6g %6d %6d %11.6g %7zu %9.2f %9.1f\n", s.name.c_str(), s.refined->grid_ff(), refined, evals,
                s.refined->starts.front().evaluations, fine_ff, r.problem->candidate_count(), 100.0 * (refined / fine_ff - 1.0), sec);
  }
  std::printf("refinement: %ld evaluations in %.1f s (%.1f s of them the placement-tolerance balls); fine grids over the basins: %ld "
              "candidates in %.1f s (ratio of time %.2f, without the balls %.2f)\n",
              refine_evaluations, coarse.times.refine, coarse.times.tolerance, fine_candidates, fine_seconds, coarse.times.refine / fine_seconds,
              (coarse.times.refine - coarse.times.tolerance) / fine_seconds);
  // the best basin alone: the refinement from one start per trajectory against the same fine grids
  StudySpec one = study;
  one.search.refine.starts = 1;
  const SearchResults single = run_search(one, options, true);
  double worst_gap = -INFINITY;
  for (const auto& [t, fine_ff] : fine_best) {
    const Statistics& s = t < T ? single.trajectories[t] : single.task;
    worst_gap = std::max(worst_gap, 100.0 * (s.refined->refined().wear.ff / fine_ff - 1.0));
  }
  std::printf("one start each: refinement %.1f s, %.1f s without the balls (ratio of time to the fine grids %.2f); the refined ff at most "
              "%.2f %% above the fine grids' best\n",
              single.times.refine, single.times.refine - single.times.tolerance, (single.times.refine - single.times.tolerance) / fine_seconds,
              worst_gap);
  return 0;
}
