// The refinement past the grid (search.refine): never worse than the grid, within 1 % of a brute-force
// fine grid of the same box, its starts in distinct basins, its budget and region honoured, its point
// giving its ff back, and the placement tolerance as defined.

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "search/results_writer.hpp"
#include "robot/urdf_loader.hpp"
#include "search/search.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::source_path;
using testing::TempDir;
using testing::write_text;

// path A at 0.1 m/s (and B at 0.2 m/s when asked) on a stand, with the search and refine keys given
StudySpec refine_study(const std::string& search, bool second_path = false) {
  const std::string b = second_path ? fmt::format("  - {{name: B2, path: {}, speed: 0.2}}\n", source_path("examples/paths/B.yaml")) : "";
  return parse_study(fmt::format(R"(name: refine test
robot: {{urdf: ur3}}
cell:
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
trajectories:
  - {{name: A1, path: {}, speed: 0.1}}
{}search:
{}
)",
                                 source_path("examples/paths/A.yaml"), b, search),
                     "study.yaml", source_path("."));
}

SearchResults search_of(const StudySpec& s, int threads = 2) {
  SearchOptions o;
  o.threads = threads;
  return run_search(s, o);
}

bool grid_neighbours(const PreparedProblem& p, long a, long b) {
  const long per_point = static_cast<long>(p.study.search.mountings.size() * p.study.search.yaw.size());
  if (a % per_point != b % per_point) return false;
  const auto& i = p.grid.points[static_cast<std::size_t>(a / per_point)].index;
  const auto& j = p.grid.points[static_cast<std::size_t>(b / per_point)].index;
  return std::abs(i[0] - j[0]) <= 1 && std::abs(i[1] - j[1]) <= 1 && std::abs(i[2] - j[2]) <= 1;
}

const std::string kGrid3d = "  spacing: 0.05\n  region: {min: [-0.2, 0.1, -0.45], max: [0.2, 0.4, -0.2]}";

TEST(Refine, NeverWorseThanTheGridAndItsPointGivesItsFfBack) {
  const SearchResults r = search_of(refine_study(kGrid3d, true));
  const PreparedProblem& p = *r.problem;
  EvaluationScratch scratch(p);
  for (std::size_t t = 0; t < r.trajectories.size(); ++t) {
    const Statistics& s = r.trajectories[t];
    ASSERT_TRUE(s.best && s.refined) << s.name;
    const Refinement& ref = *s.refined;
    EXPECT_EQ(ref.starts.front().start_candidate, s.best->candidate) << s.name;
    EXPECT_EQ(ref.grid_ff(), s.best->record->wear.ff) << s.name;
    for (const RefinedStart& st : ref.starts) {
      EXPECT_LE(st.wear.ff, st.start_ff) << s.name;
      EXPECT_LE(st.evaluations, p.study.search.refine.max_evaluations);
      EXPECT_GT(st.evaluations, 1);
      // within the cell of grid points around its start, and a point the grid could hold
      const Vector3 from = r.candidate(st.start_candidate).p;
      EXPECT_LE((st.at.p - from).cwiseAbs().maxCoeff(), p.grid.spacing + 1e-12) << s.name;
      EXPECT_TRUE(admits(p.study.search, p.grid, st.at.p)) << s.name;
    }
    const RefinedStart& b = ref.refined();
    EXPECT_LE(b.wear.ff, ref.grid_ff());
    for (const RefinedStart& st : ref.starts) EXPECT_GE(st.wear.ff, b.wear.ff);
    // the refined point evaluated again, as the grid's are: the same ff and branch to the bit
    const Outcome o = evaluate_candidate(p, b.at, t, scratch);
    ASSERT_EQ(o.status, Rejection::kValid) << s.name;
    EXPECT_EQ(o.chosen()->wear.ff, b.wear.ff) << s.name;
    EXPECT_EQ(o.chosen()->name, b.branch) << s.name;
    ASSERT_TRUE(ref.record);
    EXPECT_EQ(ref.record->wear.ff, b.wear.ff);
  }
  // the task: every trajectory valid at its refined point, with the combined work's ff
  ASSERT_TRUE(r.task.best && r.task.refined);
  const RefinedStart& tb = r.task.refined->refined();
  EXPECT_LE(tb.wear.ff, r.task.best->wear.ff);
  std::vector<WearMetrics> parts;
  for (std::size_t t = 0; t < r.trajectories.size(); ++t) {
    const Outcome o = evaluate_candidate(p, tb.at, t, scratch);
    ASSERT_EQ(o.status, Rejection::kValid);
    parts.push_back(o.chosen()->wear);
  }
  const WearMetrics combined = combine_work({&parts[0], &parts[1]}, {1.0, 1.0}, p.tau_max, p.omega_max);
  EXPECT_EQ(combined.ff, tb.wear.ff);
  // there is a gain on this coarse grid
  EXPECT_LT(r.trajectories[0].refined->refined().wear.ff, r.trajectories[0].refined->grid_ff());
}

// The brute-force oracle: a grid 20 times finer over the refined start's own box (a 2-D search, so
// that it stays small). The local optimiser must come within 1 % of its best.
TEST(Refine, ComesWithinAPercentOfABruteForceFineGridOfItsBox) {
  const SearchResults r = search_of(refine_study("  spacing: 0.1\n  height: -0.35\n  region: {min: [-0.3, 0.0, -0.35], max: [0.3, 0.4, -0.35]}"));
  const PreparedProblem& p = *r.problem;
  ASSERT_TRUE(r.trajectories[0].refined);
  const RefinedStart& b = r.trajectories[0].refined->refined();
  const Vector3 from = r.candidate(b.start_candidate).p;
  EvaluationScratch scratch(p);
  double fine_best = INFINITY;
  int valid = 0;
  const int steps = 20;
  for (int iy = -steps; iy <= steps; ++iy)
    for (int ix = -steps; ix <= steps; ++ix) {
      Candidate c = r.candidate(b.start_candidate);
      c.point = -1;
      c.p = from + Vector3(ix, iy, 0) * (p.grid.spacing / steps);
      if (!admits(p.study.search, p.grid, c.p)) continue;
      const Outcome o = evaluate_candidate(p, c, 0, scratch);
      if (o.status != Rejection::kValid) continue;
      ++valid;
      fine_best = std::min(fine_best, o.chosen()->wear.ff);
    }
  ASSERT_GT(valid, 100);
  EXPECT_LE(b.wear.ff, 1.01 * fine_best) << "refined " << b.wear.ff << " in " << b.evaluations << " evaluations; the fine grid's best "
                                          << fine_best << " of " << valid << " valid points";
  EXPECT_LT(b.evaluations, valid / 2);
}

TEST(Refine, ItsStartsAreTheBestOfDistinctBasins) {
  const SearchResults r = search_of(refine_study(kGrid3d));
  const PreparedProblem& p = *r.problem;
  const Refinement& ref = *r.trajectories[0].refined;
  ASSERT_EQ(ref.starts.size(), 5u);
  std::vector<std::pair<double, long>> ranked;
  for (long c = 0; c < static_cast<long>(p.candidate_count()); ++c)
    if (r.record(c, 0).status == Rejection::kValid) ranked.emplace_back(r.record(c, 0).wear.ff, c);
  std::sort(ranked.begin(), ranked.end());
  // every valid candidate better than the k-th start either is a start or neighbours an earlier one
  std::size_t k = 0;
  for (const auto& [ff, c] : ranked) {
    if (k == ref.starts.size()) break;
    if (ref.starts[k].start_candidate == c) {
      EXPECT_EQ(ref.starts[k].start_ff, ff);
      for (std::size_t e = 0; e < k; ++e) EXPECT_FALSE(grid_neighbours(p, c, ref.starts[e].start_candidate));
      ++k;
      continue;
    }
    bool neighbour = false;
    for (std::size_t e = 0; e < k; ++e) neighbour = neighbour || grid_neighbours(p, c, ref.starts[e].start_candidate);
    EXPECT_TRUE(neighbour) << "candidate " << c << " (ff " << ff << ") is neither a start nor next to one";
  }
  EXPECT_EQ(k, ref.starts.size());
}

TEST(Refine, OnItsBudgetItSaysSoAndKeepsItsBestValidPoint) {
  const SearchResults r = search_of(refine_study(kGrid3d + "\n  refine: {starts: 2, max_evaluations: 4}"));
  const Refinement& ref = *r.trajectories[0].refined;
  ASSERT_EQ(ref.starts.size(), 2u);
  for (const RefinedStart& s : ref.starts) {
    EXPECT_TRUE(s.budget_spent);
    EXPECT_EQ(s.evaluations, 4);
    EXPECT_LE(s.wear.ff, s.start_ff);
  }
  const std::string json = results_json(r);
  EXPECT_NE(json.find("\"budget_spent\": true"), std::string::npos);
  EXPECT_NE(json.find("\"max_evaluations\": 4,"), std::string::npos);
}

// A keep-out box next to the best location and a polygon region: no refined point lies where the grid
// could hold none.
TEST(Refine, KeepOutBoxesAndPolygonsHoldTheRefinedPoints) {
  const SearchResults free_run = search_of(refine_study(kGrid3d));
  const Vector3 b = free_run.trajectories[0].best->p;
  const std::string keep_out = fmt::format("\n  keep_out:\n    - {{min: [{}, {}, -1], max: [{}, {}, 0]}}", b.x() - 0.06, b.y() + 0.01,
                                           b.x() + 0.06, b.y() + 0.1);
  const std::string polygon = fmt::format(
      "  spacing: 0.05\n  region: {{polygon: [[{0}, {1}], [{2}, {1}], [{0}, {3}]], z: [-0.45, -0.2]}}", b.x() - 0.1, b.y() - 0.2,
      b.x() + 0.25, b.y() + 0.15);
  for (const std::string& search : {kGrid3d + keep_out, polygon}) {
    const SearchResults r = search_of(refine_study(search));
    const PreparedProblem& p = *r.problem;
    for (const Statistics* s : {&r.trajectories[0], &r.task}) {
      ASSERT_TRUE(s->refined) << search;
      for (const RefinedStart& st : s->refined->starts) EXPECT_TRUE(admits(p.study.search, p.grid, st.at.p)) << search << ": " << st.at.p.transpose();
    }
  }
}

// The placement tolerance from its definition, by evaluating the ball's points anew: 26 directions at
// 1/4 .. 4/4 of a grid step; ff_min, ff_max over the refined point and the valid ones; the gain radius
// the largest with every point out to it valid and below the mean location's ff.
TEST(Refine, ThePlacementToleranceFollowsItsDefinition) {
  const SearchResults r = search_of(refine_study(kGrid3d));
  const PreparedProblem& p = *r.problem;
  const Refinement& ref = *r.trajectories[0].refined;
  const PlacementTolerance& tol = ref.tolerance;
  EvaluationScratch scratch(p);
  const double h = p.grid.spacing;
  double ff_min = ref.refined().wear.ff, ff_max = ff_min, keeps = 0.0;
  int points = 0, invalid = 0;
  bool kept = true;
  for (int q = 1; q <= 4; ++q) {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          Candidate c = ref.refined().at;
          c.p += Vector3(dx, dy, dz).normalized() * (h * q / 4);
          const Outcome o = evaluate_candidate(p, c, 0, scratch);
          ++points;
          if (o.status != Rejection::kValid) {
            ++invalid;
            kept = false;
            continue;
          }
          ff_min = std::min(ff_min, o.chosen()->wear.ff);
          ff_max = std::max(ff_max, o.chosen()->wear.ff);
          kept = kept && o.chosen()->wear.ff < r.trajectories[0].ff_mean;
        }
    if (kept) keeps = h * q / 4;
  }
  EXPECT_EQ(tol.points, 104);
  EXPECT_EQ(tol.points, points);
  EXPECT_EQ(tol.invalid, invalid);
  EXPECT_EQ(tol.ff_min, ff_min);
  EXPECT_EQ(tol.ff_max, ff_max);
  EXPECT_FALSE(tol.against_reference);
  EXPECT_EQ(tol.ff_lost, r.trajectories[0].ff_mean);
  EXPECT_NEAR(tol.keeps_gain, keeps, 1e-12);
  EXPECT_EQ(tol.radius, h);
}

TEST(Refine, OffItLeavesNoTrace) {
  const SearchResults r = search_of(refine_study(kGrid3d + "\n  refine: false"));
  EXPECT_FALSE(r.trajectories[0].refined);
  EXPECT_FALSE(r.task.refined);
  const std::string json = results_json(r);
  EXPECT_EQ(json.find("\"refined\""), std::string::npos);
  EXPECT_NE(json.find("\"refine\": false"), std::string::npos);
}

TEST(StudyFile, RefineKeysAreCheckedAtTheirLine) {
  struct Case {
    std::string refine, expect;
  };
  for (const Case& c : std::vector<Case>{{"{starts: 0}", "starts 0 is not a count from 1 to 100"},
                                         {"{max_evaluations: -3}", "max_evaluations -3 is not a count"},
                                         {"{tolerance_m: 0}", "tolerance_m"},
                                         {"{tolerance_m: 5}", "tolerance_m 5 m is not between"},
                                         {"{start: 5}", "start"},
                                         {"maybe", "maybe"}}) {
    try {
      refine_study(kGrid3d + "\n  refine: " + c.refine);
      ADD_FAILURE() << c.refine << " was accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.expect), std::string::npos) << c.refine << ": " << what;
      EXPECT_NE(what.find("study.yaml:11:"), std::string::npos) << c.refine << ": " << what;
    }
  }
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// path A with a tool whose mass sits off its axis, so that its roll matters; `tool_extra` adds keys
StudySpec roll_study(const std::string& tool_extra) {
  return parse_study(fmt::format(R"(name: roll test
robot:
  urdf: ur3
  tool: {{tcp_xyz: [0, 0, 0.12], mass: 1.5, com: [0.04, 0, 0.05], capsules: [{{from: [0, 0, 0], to: [0, 0, 0.12], radius: 0.02}}]{}}}
cell:
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
trajectories:
  - {{name: A1, path: {}, speed: 0.1, process_wrench: [{{force: [12, -4, -6], torque: [0.3, 0, 0.2]}}]}}
search:
  spacing: 0.1
  region: {{min: [-0.2, 0.1, -0.4], max: [0.2, 0.4, -0.2]}}
)",
                                 tool_extra, source_path("examples/paths/A.yaml")),
                     "study.yaml", source_path("."));
}

// The oracle: a fixed roll by an angle is the same tool with its TCP frame turned by minus that angle
// about its z axis (tcp_rpy_deg), searched on its own; its TCP frame is then the path's, in which the
// process wrench (off the tool's axis here) is given, as it stays in the path's frame under a free roll. A free roll's record is, at every candidate, the
// best of those searches (its angle the first of the best), and its refined point gives its ff back.
TEST(ToolRoll, EachLocationTakesTheBestOfTheFixedRollsSearchedAlone) {
  SearchOptions o;
  o.threads = 2;
  const SearchResults free_roll = run_search(roll_study(", roll: {free: true, samples: 4}"), o);
  std::vector<SearchResults> fixed;
  for (int k = 0; k < 4; ++k) fixed.push_back(run_search(roll_study(fmt::format(", tcp_rpy_deg: [0, 0, {}]", -90 * k)), o));
  const long n = static_cast<long>(free_roll.problem->candidate_count());
  int valid = 0, roll_matters = 0;
  for (long c = 0; c < n; ++c) {
    const Record& r = free_roll.record(c, 0);
    int best = -1;
    double ff_lo = INFINITY, ff_hi = 0.0;
    for (int k = 0; k < 4; ++k) {
      const Record& f = fixed[static_cast<std::size_t>(k)].record(c, 0);
      if (f.status != Rejection::kValid) continue;
      ff_hi = std::max(ff_hi, f.wear.ff);
      if (f.wear.ff < ff_lo * (1 - 1e-9)) ff_lo = f.wear.ff, best = k;
    }
    ASSERT_EQ(r.status == Rejection::kValid, best >= 0) << "candidate " << c;
    if (best < 0) continue;
    ++valid;
    roll_matters += ff_hi > 1.01 * ff_lo;
    EXPECT_NEAR(r.wear.ff, ff_lo, 1e-9 * ff_lo) << "candidate " << c;
    EXPECT_NEAR(r.roll, best * M_PI / 2, 1e-12) << "candidate " << c;
    EXPECT_EQ(r.branch, fixed[static_cast<std::size_t>(best)].record(c, 0).branch) << "candidate " << c;
  }
  EXPECT_GT(valid, 10);
  EXPECT_GT(roll_matters, 0) << "the tool's roll changes no location's ff by 1 %: the test shows nothing";
  // the refinement moves the roll with the position; its point, roll included, gives its ff back
  const RefinedStart& b = free_roll.trajectories[0].refined->refined();
  EXPECT_LE(b.wear.ff, free_roll.trajectories[0].refined->grid_ff());
  ASSERT_TRUE(std::isfinite(b.at.roll));
  EvaluationScratch scratch(*free_roll.problem);
  const Outcome again = evaluate_candidate(*free_roll.problem, b.at, 0, scratch);
  ASSERT_EQ(again.status, Rejection::kValid);
  EXPECT_EQ(again.chosen()->wear.ff, b.wear.ff);
  EXPECT_EQ(again.roll, b.at.roll);
  // results say the roll
  const std::string json = results_json(free_roll), csv = candidates_csv(free_roll);
  EXPECT_NE(json.find("\"roll_rad\""), std::string::npos);
  EXPECT_NE(csv.substr(0, csv.find('\n')).find(",roll_rad"), std::string::npos);
}

TEST(ToolRoll, ItsKeysAreChecked) {
  for (const auto& [extra, expect] : std::vector<std::pair<std::string, std::string>>{
           {", roll: {free: true, samples: 1}", "samples 1 is not a count from 2 to 72"},
           {", roll: {free: true, samples: 100}", "samples 100 is not a count"},
           {", roll: {free: maybe}", "maybe"},
           {", roll: {fre: true}", "fre"}}) {
    try {
      roll_study(extra);
      ADD_FAILURE() << extra << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << extra << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// An orientation off the study's lists that equals a listed mounting gives that mounting's ff: the
// turned base's own dynamics (its gravity) are the listed ones'.
TEST(RefineTurn, ABaseTurnedOntoAListedMountingGivesItsFf) {
  const SearchResults r =
      search_of(refine_study("  spacing: 0.1\n  region: {min: [-0.2, 0.1, -0.45], max: [0.2, 0.4, -0.2]}\n  mounting: [floor, {rpy_deg: [12, -7, 0]}]"));
  const PreparedProblem& p = *r.problem;
  EvaluationScratch scratch(p);
  int compared = 0;
  for (long c = 0; c < static_cast<long>(p.candidate_count()); ++c) {
    const Record& rec = r.record(c, 0);
    if (rec.status != Rejection::kValid) continue;
    Candidate cand = r.candidate(c);
    const BaseOrientation base(p, candidate_pose(p, cand).linear());
    cand.base = &base;
    cand.mounting = 0;  // (the turned base's orientation, not the mounting's, is what counts)
    const Outcome o = evaluate_candidate(p, cand, 0, scratch);
    ASSERT_EQ(o.status, Rejection::kValid) << c;
    EXPECT_NEAR(o.chosen()->wear.ff, rec.wear.ff, 1e-12 * rec.wear.ff) << c;
    ++compared;
  }
  EXPECT_GT(compared, 20);
}

// With tilted mountings searched, the refinement tilts the base too, within half the gap to the next
// mounting; its point, orientation included, gives its ff back
TEST(RefineTurn, TiltedMountingsAreRefinedInTilt) {
  const SearchResults r = search_of(refine_study(
      "  spacing: 0.1\n  region: {min: [-0.2, 0.1, -0.45], max: [0.2, 0.4, -0.2]}\n  mounting: [floor, {rpy_deg: [10, 0, 0]}, {rpy_deg: [0, 10, 0]}]"));
  const PreparedProblem& p = *r.problem;
  const RefinedStart& b = r.trajectories[0].refined->refined();
  EXPECT_LE(b.wear.ff, r.trajectories[0].refined->grid_ff());
  ASSERT_TRUE(b.base) << "the refinement did not tilt the base";
  const double bound = 0.5 * 10.0 * M_PI / 180;  // half the 10 degrees between floor and each tilt
  EXPECT_LE(std::abs(b.turn[0]), bound + 1e-12);
  EXPECT_LE(std::abs(b.turn[1]), bound + 1e-12);
  EXPECT_EQ(b.turn[2], 0.0);  // the UR3's yaw is a q1 offset (and one yaw is searched)
  EvaluationScratch scratch(p);
  const Outcome again = evaluate_candidate(p, b.at, 0, scratch);
  ASSERT_EQ(again.status, Rejection::kValid);
  EXPECT_EQ(again.chosen()->wear.ff, b.wear.ff);
  EXPECT_NE(results_json(r).find("\"tilt_rad\""), std::string::npos);
}

// A yaw is a q1 offset for the UR3 (its first joint about the base's z through its origin), not for the
// same arm with that joint moved 5 cm off the axis; only there the refinement turns the yaw
TEST(RefineTurn, TheYawIsRefinedWhereItIsNoOffsetOfJointOne) {
  TempDir dir("yaw");
  std::string urdf = testing::read_text(source_path("assets/robots/ur3/ur3.urdf"));
  const std::string pan = "<origin xyz=\"0 0 0.1519\" rpy=\"0 0 0\"/>";
  ASSERT_NE(urdf.find(pan), std::string::npos);
  urdf.replace(urdf.find(pan), pan.size(), "<origin xyz=\"0.05 0 0.1519\" rpy=\"0 0 0\"/>");
  write_text(dir.file("offset.urdf"), urdf);
  EXPECT_TRUE(yaw_is_q1_offset(load_robot("ur3")));
  EXPECT_FALSE(yaw_is_q1_offset(load_robot(dir.file("offset.urdf"))));
  const std::string search = "  spacing: 0.1\n  region: {min: [-0.2, 0.1, -0.45], max: [0.2, 0.4, -0.2]}\n  yaw_deg: [0, 20]";
  const SearchResults ur3 = search_of(refine_study(search));
  EXPECT_EQ(ur3.trajectories[0].refined->refined().turn[2], 0.0);
  StudySpec offset = refine_study(search);
  offset.robot_urdf = dir.file("offset.urdf");
  const SearchResults r = search_of(offset);
  ASSERT_TRUE(r.trajectories[0].refined);
  const RefinedStart& b = r.trajectories[0].refined->refined();
  EXPECT_LE(std::abs(b.turn[2]), 10.0 * M_PI / 180 + 1e-12);
  EXPECT_NE(b.turn[2], 0.0) << "the refinement left the offset arm's yaw as it was";
  EXPECT_LE(b.wear.ff, r.trajectories[0].refined->grid_ff());
  {
    ASSERT_TRUE(b.base);
    EvaluationScratch scratch(*r.problem);
    const Outcome again = evaluate_candidate(*r.problem, b.at, 0, scratch);
    ASSERT_EQ(again.status, Rejection::kValid);
    EXPECT_EQ(again.chosen()->wear.ff, b.wear.ff);
  }
}

}  // namespace
}  // namespace wearplace
