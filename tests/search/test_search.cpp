#include "search/search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "oracles/kdl_oracle.hpp"
#include "real_robots.hpp"
#include "search/results_writer.hpp"
#include "test_arms.hpp"
#include "test_paths.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::source_path;

// a small study around locations known to be valid for path A
std::string study_text(const std::string& search, const std::string& simulation = "dt: 0.008",
                       const std::string& trajectories = "") {
  return fmt::format(R"(name: small test
robot: {{urdf: ur3}}
cell:
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
trajectories:
  - {{name: A1, path: {0}, speed: 0.1}}
{1}search:
{2}
simulation:
  {3}
)",
                     source_path("examples/paths/A.yaml"), trajectories, search, simulation);
}

StudySpec study(const std::string& search, const std::string& simulation = "dt: 0.008", const std::string& trajectories = "") {
  return parse_study(study_text(search, simulation, trajectories), "study.yaml", source_path("."));
}

// a 6 cm square post, 2 m tall, at (0, -0.25): an obstacle to part of the grid
void add_post(StudySpec& s) {
  CellObjectSpec post;
  post.name = "post";
  post.shape = ShapeKind::kBox;
  post.size = Vector3(0.06, 0.06, 2.0);
  post.X_PO = make_pose(Vector3(0.0, -0.25, 0.0));
  s.cell.objects.push_back(post);
}

const std::string kSmallGrid = "  spacing: 0.1\n  region: {min: [-0.1, 0.2, -0.4], max: [0.1, 0.4, -0.2]}";

// The search takes its candidates in chunks spread over the grid, so that the candidates done measure
// the work done (the progress's time left): every candidate once, and every first tenth, fifth, ...
// of the chunks taken holds about as many of each tenth of the grid as any other.
TEST(Search, CandidatesAreTakenInChunksSpreadEvenlyOverTheGrid) {
  for (const long n : {0L, 1L, 31L, 32L, 33L, 6840L, 226005L}) {
    const ChunkOrder order = make_chunk_order(n, kSearchChunk);
    ASSERT_EQ(order.chunks, (n + kSearchChunk - 1) / kSearchChunk) << n;
    std::vector<int> seen(static_cast<std::size_t>(n), 0);
    for (long i = 0; i < order.chunks; ++i) {
      const long first = order.first(i);
      ASSERT_EQ(first % kSearchChunk, 0) << n;
      for (long c = first; c < std::min(n, first + kSearchChunk); ++c) ++seen[static_cast<std::size_t>(c)];
    }
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int k) { return k == 1; })) << "n = " << n;
  }
  const long n = 226005;  // the example study's 3 cm grid
  const ChunkOrder order = make_chunk_order(n, kSearchChunk);
  for (int taken_tenths = 1; taken_tenths < 10; ++taken_tenths) {
    const long taken = order.chunks * taken_tenths / 10;
    std::array<long, 10> in_tenth{};
    for (long i = 0; i < taken; ++i) ++in_tenth[static_cast<std::size_t>(order.first(i) * 10 / n)];
    for (int t = 0; t < 10; ++t)
      EXPECT_NEAR(static_cast<double>(in_tenth[static_cast<std::size_t>(t)]), taken / 10.0, 0.02 * static_cast<double>(taken) / 10.0 + 2)
          << "after " << taken_tenths << " tenths of the chunks, tenth " << t << " of the grid";
  }
}

TEST(Search, ThreadCountDoesNotChangeAByte) {
  const StudySpec s = study("  spacing: 0.05\n  region: {min: [-0.2, 0.1, -0.4], max: [0.2, 0.4, -0.2]}", "dt: 0.008",
                            fmt::format("  - {{name: B2, path: {}, speed: 0.2, weight: 3}}\n", source_path("examples/paths/B.yaml")));
  SearchOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const SearchResults a = run_search(s, one), b = run_search(s, two);
  EXPECT_GT(a.trajectories[0].valid, 10);
  EXPECT_GT(a.trajectories[0].candidates - a.trajectories[0].valid, 10);
  EXPECT_EQ(results_json(a), results_json(b));
  EXPECT_EQ(candidates_csv(a), candidates_csv(b));
}

TEST(Search, EveryCandidateAgreesWithADirectEvaluationAtAFineStepWithKdlTorques) {
  // the search at dt 8 ms with its default dynamics sampling (Simbody at most 40 samples apart, either
  // side of every breakpoint and 5 to a smooth stretch, torques interpolated between by cubics); the
  // oracle at dt 1 ms, KDL's tree RNE
  // at every sample, trapezoid
  const StudySpec coarse = study(kSmallGrid, "dt: 0.008");
  const SearchResults r = run_search(coarse, {});
  StudySpec fine_study = study(kSmallGrid, "dt: 0.001");
  const std::unique_ptr<PreparedProblem> fine = prepare_problem(fine_study);
  const testing::Arm arm = testing::ur3_arm();
  const testing::KdlOracle kdl(arm.urdf_text, testing::joint_names(arm.model), "tool0");
  EvaluationScratch scratch(*fine);
  ASSERT_EQ(r.problem->candidate_count(), 27u);
  int valid = 0;
  for (long c = 0; c < 27; ++c) {
    const Record& rec = r.record(c, 0);
    Series series;
    const Outcome o = evaluate_candidate(*fine, r.candidate(c), 0, scratch, &series, rec.status == Rejection::kValid ? rec.branch : "");
    if (rec.status != Rejection::kValid) {
      EXPECT_NE(o.status, Rejection::kValid) << "candidate " << c << " rejected at 8 ms (" << to_string(rec.status) << ") is valid at 1 ms";
      continue;
    }
    ++valid;
    ASSERT_EQ(o.status, Rejection::kValid) << "candidate " << c << " valid at 8 ms is " << to_string(o.status) << " at 1 ms";
    // W_j from KDL torques along the fine joint trajectory
    VectorX W = VectorX::Zero(6);
    VectorX last_power;
    for (std::size_t k = 0; k < series.t.size(); ++k) {
      const VectorX tau = kdl.inverse_dynamics(series.q[k], series.qd[k], series.qdd[k], Vector3(0, 0, -9.81));
      const VectorX power = (tau.array() * series.qd[k].array()).abs().matrix();
      if (k > 0) W += 0.5 * (series.t[k] - series.t[k - 1]) * (power + last_power);
      last_power = power;
    }
    const VectorX w = W.array() / (r.problem->tau_max.array() * r.problem->omega_max.array());
    const double ff = std::sqrt(w.squaredNorm() / 6.0);
    EXPECT_NEAR(rec.wear.ff, ff, 0.005 * ff) << "candidate " << c;
  }
  EXPECT_GE(valid, 5);
  EXPECT_LT(valid, 27);
}

TEST(Search, BranchesTakeTheSmoothDynamicsLayoutWhereTheirAccelerationsFitItAndBothGiveTheExactWear) {
  // A at 0.1 and 0.2 m/s around (0.4, 0, -0.1), where the arm is nearly stretched at the path's far
  // corners and stops there: q'' grows fast near them. Every valid location's ff against the exact
  // dynamics at every sample (the series), whichever layout its branch took; both layouts are taken
  const std::string a2 = fmt::format("  - {{name: A2, path: {}, speed: 0.2}}\n", source_path("examples/paths/A.yaml"));
  const std::string grid = "  spacing: 0.05\n  region: {min: [0.3, -0.1, -0.2], max: [0.45, 0.1, -0.05]}";
  const SearchResults r = run_search(study(grid, "dt: 0.008", a2), {});
  const PreparedProblem& p = *r.problem;
  ASSERT_EQ(p.groups.size(), 1u);
  const PreparedGroup& g = p.groups[0];
  EXPECT_LT(g.smooth_samples.size(), g.dynamics_samples.size());
  EXPECT_EQ(g.check_samples.size() + std::count_if(g.dynamics_samples.begin(), g.dynamics_samples.end(), [&](int d) {
              return std::binary_search(g.smooth_samples.begin(), g.smooth_samples.end(), d);
            }),
            g.dynamics_samples.size());
  EXPECT_GT(r.times.layouts.smooth, 0);
  EXPECT_GT(r.times.layouts.breakpoints, 0) << "no branch here took the breakpoint layout";
  EvaluationScratch scratch(p);
  int valid = 0;
  double worst = 0.0;
  for (std::size_t t = 0; t < 2; ++t)
    for (long c = 0; c < static_cast<long>(p.candidate_count()); ++c) {
      const Record& rec = r.record(c, t);
      if (rec.status != Rejection::kValid) continue;
      ++valid;
      Series series;
      const Outcome exact = evaluate_candidate(p, r.candidate(c), t, scratch, &series, rec.branch);
      ASSERT_EQ(exact.status, Rejection::kValid) << c;
      const double ff = exact.chosen()->wear.ff;
      worst = std::max(worst, std::abs(rec.wear.ff - ff) / ff);
      EXPECT_NEAR(rec.wear.ff, ff, 0.002 * ff) << p.trajectories[t].name << " candidate " << c << " branch " << rec.branch;
    }
  EXPECT_GE(valid, 20);
  RecordProperty("worst_relative_ff_error", std::to_string(worst));
}

TEST(Search, StoppingTheDynamicsOfOutrankedBranchesChangesNoResult) {
  // policy best stops a branch's dynamics once its ff so far exceeds a complete branch's; `all` computes
  // every valid branch to the end: the same policy branch, the same ff to the bit, the same counts
  const std::string grid = "  spacing: 0.05\n  region: {min: [-0.2, 0.1, -0.4], max: [0.2, 0.4, -0.2]}";
  const std::string b2 = fmt::format("  - {{name: B2, path: {}, speed: 0.2}}\n", source_path("examples/paths/B.yaml"));
  const SearchResults best = run_search(study(grid, "dt: 0.008", b2), {});
  const SearchResults all = run_search(study(grid + "\n  branches: all", "dt: 0.008", b2), {});
  int several = 0;
  for (std::size_t t = 0; t < 2; ++t)
    for (long c = 0; c < static_cast<long>(best.problem->candidate_count()); ++c) {
      const Record &a = best.record(c, t), &b = all.record(c, t);
      ASSERT_EQ(a.status, b.status) << c;
      EXPECT_EQ(a.branch, b.branch) << c;
      EXPECT_EQ(a.valid_branches, b.valid_branches) << c;
      if (a.status != Rejection::kValid) continue;
      EXPECT_EQ(a.wear.ff, b.wear.ff) << c;
      EXPECT_EQ(a.wear.W, b.wear.W) << c;
      several += a.valid_branches > 1;
    }
  EXPECT_GT(several, 20) << "locations with more than one valid branch, where the early stop can act";
}

TEST(Search, TheSpeedsOfOnePathShareArcLengthsAndEachGetsWhatItWouldAlone) {
  // A at 0.1 and 0.2 m/s (one group) and B at 0.2 m/s (its own)
  const std::string more = fmt::format("  - {{name: A2, path: {}, speed: 0.2}}\n  - {{name: B2, path: {}, speed: 0.2}}\n",
                                       source_path("examples/paths/A.yaml"), source_path("examples/paths/B.yaml"));
  const StudySpec s = study("  spacing: 0.1\n  region: {min: [-0.2, 0.1, -0.4], max: [0.2, 0.4, -0.2]}", "dt: 0.008", more);
  const std::unique_ptr<PreparedProblem> p = prepare_problem(s);
  ASSERT_EQ(p->groups.size(), 2u);
  EXPECT_EQ(p->groups[0].trajectories, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(p->groups[1].trajectories, (std::vector<std::size_t>{2}));
  // the slowest keeps its own samples every dt; the faster one steps at most dt at the same arc lengths
  const TimedPath a1 = TimedPath::build(s.trajectories[0].path);
  const std::vector<PathSample> own = a1.sample(0.008);
  const PreparedTrajectory& slow = p->trajectories[0];
  const PreparedTrajectory& fast = p->trajectories[1];
  ASSERT_EQ(slow.samples.size(), own.size());
  ASSERT_EQ(fast.samples.size(), own.size());
  int finer = 0;
  for (std::size_t k = 0; k < own.size(); ++k) {
    EXPECT_EQ(slow.samples[k].t, own[k].t);
    EXPECT_EQ(slow.samples[k].s, own[k].s);
    EXPECT_EQ(fast.samples[k].s, own[k].s);
    EXPECT_EQ(fast.samples[k].p, own[k].p);
    if (k > 0) {
      EXPECT_LE(fast.samples[k].t - fast.samples[k - 1].t, 0.008 * (1 + 1e-9));
      finer += fast.samples[k].t - fast.samples[k - 1].t < 0.006;
    }
  }
  EXPECT_GT(finer, static_cast<int>(own.size()) / 2) << "at twice the speed most steps are near 4 ms";
  // followed together, each trajectory gets exactly what it gets followed alone
  EvaluationScratch scratch(*p);
  std::vector<Outcome> together;
  int valid = 0, rejected = 0;
  for (long c = 0; c < static_cast<long>(p->candidate_count()); ++c) {
    const Candidate cand = candidate_at(*p, c);
    evaluate_group(*p, cand, 0, scratch, together);
    ASSERT_EQ(together.size(), 2u);
    for (std::size_t m = 0; m < 2; ++m) {
      const Outcome alone = evaluate_candidate(*p, cand, m, scratch);
      const Outcome& o = together[m];
      ASSERT_EQ(o.status, alone.status) << c << " " << m;
      EXPECT_EQ(o.failed_sample, alone.failed_sample) << c;
      EXPECT_EQ(o.failed_time, alone.failed_time) << c;
      ASSERT_EQ(o.branches.size(), alone.branches.size()) << c;
      for (std::size_t i = 0; i < o.branches.size(); ++i) {
        EXPECT_EQ(o.branches[i].status, alone.branches[i].status) << c << " " << o.branches[i].name;
        EXPECT_EQ(o.branches[i].failed_sample, alone.branches[i].failed_sample) << c << " " << o.branches[i].name;
      }
      if (o.status == Rejection::kValid) {
        ++valid;
        EXPECT_EQ(o.chosen()->name, alone.chosen()->name) << c;
        EXPECT_EQ(o.chosen()->wear.ff, alone.chosen()->wear.ff) << c;
      } else {
        rejected += !o.screened;
      }
    }
  }
  EXPECT_GT(valid, 10);
  EXPECT_GT(rejected, 10);
}

TEST(Search, AProcessWrenchOnOneSpeedOfAPathActsOnThatOneOnly) {
  // A at 0.1 m/s bare and at 0.2 m/s pressed on segments 2 and 3: one group, one set of dynamics terms
  // per branch, the wrench's term only in A2's torques; each against exact dynamics at every sample
  const std::string pressed = fmt::format(
      "  - name: A2\n    path: {}\n    speed: 0.2\n    process_wrench:\n      - {{segments: [2, 3], force: [5, 0, -20], torque: [0, 0.5, 0]}}\n",
      source_path("examples/paths/A.yaml"));
  const std::string bare = fmt::format("  - {{name: A2, path: {}, speed: 0.2}}\n", source_path("examples/paths/A.yaml"));
  const std::unique_ptr<PreparedProblem> with = prepare_problem(study(kSmallGrid, "dt: 0.008", pressed));
  const std::unique_ptr<PreparedProblem> without = prepare_problem(study(kSmallGrid, "dt: 0.008", bare));
  ASSERT_EQ(with->groups.size(), 1u);
  EvaluationScratch scratch(*with), scratch_without(*without);
  int valid = 0;
  for (long c = 0; c < static_cast<long>(with->candidate_count()); ++c) {
    std::vector<Outcome> out, out_without;
    evaluate_group(*with, candidate_at(*with, c), 0, scratch, out);
    evaluate_group(*without, candidate_at(*without, c), 0, scratch_without, out_without);
    ASSERT_EQ(out.size(), 2u);
    if (out[1].status != Rejection::kValid || out_without[1].status != Rejection::kValid) continue;
    ++valid;
    EXPECT_EQ(out[0].chosen()->wear.ff, out_without[0].chosen()->wear.ff) << c;  // A1 untouched
    for (std::size_t t = 0; t < 2; ++t) {
      Series series;
      const Outcome exact = evaluate_candidate(*with, candidate_at(*with, c), t, scratch, &series, out[t].chosen()->name);
      EXPECT_NEAR(out[t].chosen()->wear.ff / exact.chosen()->wear.ff, 1.0, 2e-3) << c << " " << t;
    }
    // the wrench matters: more than the sampling's error
    EXPECT_GT(std::abs(out[1].chosen()->wear.ff / out_without[1].chosen()->wear.ff - 1.0), 1e-2) << c;
  }
  EXPECT_GT(valid, 3);
}

TEST(Search, TranslatingEverythingTogetherLeavesFfUnchanged) {
  const StudySpec base = study(kSmallGrid);
  StudySpec moved = base;
  const Vector3 v(7.3, -4.1, 2.5);
  for (TrajectorySpec& t : moved.trajectories) {
    t.path.start += v;
    for (SegmentSpec& seg : t.path.segments) {
      seg.to += v;
      seg.via += v;
      seg.center += v;
    }
  }
  moved.search.region->min += v;
  moved.search.region->max += v;
  moved.search.anchor += v;
  const SearchResults a = run_search(base, {}), b = run_search(moved, {});
  ASSERT_EQ(a.problem->candidate_count(), b.problem->candidate_count());
  int compared = 0;
  for (long c = 0; c < static_cast<long>(a.problem->candidate_count()); ++c) {
    const Record& ra = a.record(c, 0);
    const Record& rb = b.record(c, 0);
    EXPECT_LT((b.candidate(c).p - a.candidate(c).p - v).norm(), 1e-12);
    if (ra.status != Rejection::kValid || rb.status != Rejection::kValid) continue;
    EXPECT_EQ(ra.branch, rb.branch) << c;
    EXPECT_NEAR(ra.wear.ff, rb.wear.ff, 1e-9 * ra.wear.ff) << c;
    ++compared;
  }
  EXPECT_GE(compared, 5);
}

TEST(Search, StatisticsFollowTheirDefinitions) {
  const SearchResults r = run_search(study(kSmallGrid + "\n  reference: {xyz: [0.02, 0.31, -0.28]}"), {});
  const Statistics& s = r.trajectories[0];
  ASSERT_TRUE(s.best && s.worst);
  double lo = 1e300, hi = 0, sum = 0;
  long valid = 0;
  for (long c = 0; c < s.candidates; ++c) {
    const Record& rec = r.record(c, 0);
    if (rec.status != Rejection::kValid) continue;
    lo = std::min(lo, rec.wear.ff);
    hi = std::max(hi, rec.wear.ff);
    sum += rec.wear.ff;
    ++valid;
  }
  EXPECT_EQ(s.valid, valid);
  EXPECT_EQ(s.best->record->wear.ff, lo);
  EXPECT_EQ(s.worst->record->wear.ff, hi);
  EXPECT_NEAR(s.ff_mean, sum / valid, 1e-15);
  EXPECT_NEAR(s.imp_WB_pct, 100 * (1 - lo / hi), 1e-12);
  EXPECT_NEAR(s.imp_AB_pct, 100 * (1 - lo / (sum / valid)), 1e-12);
  long rejected = 0;
  for (const auto& [reason, count] : s.rejections) rejected += count;
  EXPECT_EQ(rejected + valid, s.candidates);
  // quantile locations are ordered by ff
  ASSERT_EQ(s.quantiles.size(), 3u);
  EXPECT_LE(s.quantiles[0].record->wear.ff, s.quantiles[1].record->wear.ff);
  EXPECT_LE(s.quantiles[1].record->wear.ff, s.quantiles[2].record->wear.ff);
  // the reference is evaluated and compared with the best
  ASSERT_TRUE(s.reference_record);
  ASSERT_EQ(s.reference_record->status, Rejection::kValid) << s.reference_record->detail;
  ASSERT_TRUE(s.imp_reference_pct);
  EXPECT_NEAR(*s.imp_reference_pct, 100 * (1 - lo / s.reference_record->wear.ff), 1e-12);
  EXPECT_GE(*s.imp_reference_pct, 0.0);
  // the task of one trajectory is that trajectory
  EXPECT_EQ(r.task.valid, s.valid);
  EXPECT_NEAR(r.task.best->wear.ff, lo, 1e-12 * lo);
}

// The robustness of B against a brute-force count over the grid: every point within one step on every
// axis (26 at most), at B's mounting and yaw, how many are not valid, and ff over B and the valid ones.
// The grid is chosen so that B has invalid neighbours and worse valid ones, so each count is tested.
TEST(Search, RobustnessCountsBsGridNeighboursByBruteForce) {
  StudySpec s = study("  spacing: 0.05\n  region: {min: [-0.2, -0.45, -0.45], max: [0.2, -0.05, -0.25]}\n  yaw_deg: [0, 20]");
  add_post(s);
  const SearchResults r = run_search(s, {});
  const PreparedProblem& p = *r.problem;
  auto check = [&](const Statistics& st, auto valid, auto ff) {
    ASSERT_TRUE(st.best);
    const Candidate b = r.candidate(st.best->candidate);
    const std::array<long, 3> bi = p.grid.points[static_cast<std::size_t>(b.point)].index;
    Robustness expected;
    expected.ff_min = expected.ff_max = ff(st.best->candidate);
    for (long c = 0; c < static_cast<long>(p.candidate_count()); ++c) {
      const Candidate other = r.candidate(c);
      const std::array<long, 3> oi = p.grid.points[static_cast<std::size_t>(other.point)].index;
      const bool near = std::abs(oi[0] - bi[0]) <= 1 && std::abs(oi[1] - bi[1]) <= 1 && std::abs(oi[2] - bi[2]) <= 1;
      if (!near || other.point == b.point || other.mounting != b.mounting || other.yaw != b.yaw) continue;
      ++expected.neighbours;
      if (!valid(c)) {
        ++expected.invalid;
        continue;
      }
      expected.ff_min = std::min(expected.ff_min, ff(c));
      expected.ff_max = std::max(expected.ff_max, ff(c));
    }
    EXPECT_EQ(st.robustness.neighbours, expected.neighbours) << st.name;
    EXPECT_EQ(st.robustness.invalid, expected.invalid) << st.name;
    EXPECT_EQ(st.robustness.ff_min, expected.ff_min) << st.name;
    EXPECT_EQ(st.robustness.ff_max, expected.ff_max) << st.name;
    // the grid makes every count matter
    EXPECT_GT(expected.invalid, 0) << st.name;
    EXPECT_GT(expected.neighbours - expected.invalid, 0) << st.name;
    EXPECT_GT(expected.ff_max, ff(st.best->candidate)) << st.name;
  };
  check(r.trajectories[0], [&](long c) { return r.record(c, 0).status == Rejection::kValid; }, [&](long c) { return r.record(c, 0).wear.ff; });
  check(r.task, [&](long c) { return r.record(c, 0).status == Rejection::kValid; },
        [&](long c) { return r.task_wear(c).ff; });
}

// A base yaw of the UR is an offset of q1 (docs/conventions.md, Frames and poses): with collisions off, every location
// valid at both yaws has the same wear at both, to rounding
TEST(Search, ABaseYawIsAnOffsetOfJointOne) {
  const SearchResults r = run_search(study("  spacing: 0.05\n  region: {min: [-0.2, -0.45, -0.45], max: [0.2, -0.05, -0.25]}\n  yaw_deg: [0, 40, -75]",
                                           "dt: 0.008\n  collisions: false"),
                                     {});
  const PreparedProblem& p = *r.problem;
  ASSERT_EQ(p.study.search.yaw.size(), 3u);
  long compared = 0;
  for (long c = 0; c + 2 < static_cast<long>(p.candidate_count()); c += 3) {
    const Record& at0 = r.record(c, 0);
    for (long y = 1; y < 3; ++y) {
      const Record& turned = r.record(c + y, 0);
      ASSERT_EQ(r.candidate(c + y).point, r.candidate(c).point);
      if (at0.status != Rejection::kValid || turned.status != Rejection::kValid) continue;
      ++compared;
      EXPECT_NEAR(turned.wear.ff, at0.wear.ff, 1e-9 * at0.wear.ff) << c;
      EXPECT_EQ(turned.branch, at0.branch) << c;
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(turned.wear.w[j], at0.wear.w[j], 1e-9 * at0.wear.ff + 1e-15) << c << " joint " << j + 1;
    }
  }
  EXPECT_GT(compared, 20);
}

TEST(Search, RejectionsAreMappedByReason) {
  // an obstacle post through part of the grid's reach, and a speed the wrist cannot follow on some spots
  const std::string trajectories = fmt::format("  - {{name: A5, path: {}, speed: 0.5}}\n", source_path("examples/paths/A.yaml"));
  StudySpec s = study("  spacing: 0.1\n  region: {min: [-0.8, -0.5, -0.4], max: [0.8, 0.5, -0.2]}", "dt: 0.008", trajectories);
  add_post(s);
  const SearchResults r = run_search(s, {});
  const Statistics& slow = r.trajectories[0];
  EXPECT_GT(slow.rejections.at(Rejection::kUnreachable), 0);
  EXPECT_GT(slow.rejections.at(Rejection::kCollision), 0);
  for (long c = 0; c < slow.candidates; ++c) {
    const Record& rec = r.record(c, 0);
    if (rec.status == Rejection::kCollision) {
      EXPECT_FALSE(rec.detail.find("'post'") == std::string::npos && rec.detail.find("'stand'") == std::string::npos &&
                   rec.detail.find("self-collision") == std::string::npos)
          << rec.detail;
      EXPECT_GE(rec.failed_time, 0.0);
    }
    // a location valid at 0.5 m/s is valid at 0.1 m/s (the same path, lower joint speeds)
    if (r.record(c, 1).status == Rejection::kValid) {
      EXPECT_EQ(rec.status, Rejection::kValid) << c;
    }
  }
  EXPECT_GT(r.trajectories[1].rejections.count(Rejection::kSpeedLimit), 0u);
}

TEST(Search, ClearanceWhileTrackingEqualsTheWholeTrajectoryCheck) {
  // the search checks clearance at every sample a branch passes, while tracking it; the oracle tracks the
  // kinematics alone, then checks the whole joint trajectory of each branch (CollisionWorld::check_trajectory,
  // up to the branch's kinematic failure): the first failure of each branch must be the earlier of the two
  StudySpec s = study("  spacing: 0.1\n  region: {min: [-0.6, -0.4, -0.4], max: [0.6, 0.4, -0.2]}");
  add_post(s);
  const std::unique_ptr<PreparedProblem> p = prepare_problem(s);
  ASSERT_TRUE(p->world);
  EvaluationScratch scratch(*p);
  int compared = 0, collided = 0, collided_before_kinematics_failed = 0;
  for (long c = 0; c < static_cast<long>(p->candidate_count()); ++c) {
    const Candidate cand = candidate_at(*p, c);
    const Outcome o = evaluate_candidate(*p, cand, 0, scratch);
    if (o.screened || o.branches.empty()) continue;
    const Pose X_CB = candidate_pose(*p, cand);
    const std::vector<BranchResult> plain =
        track_branches(p->model, p->arms[0].ur, p->X_TipTcp, testing::in_base_frame(p->trajectories[0].samples, X_CB), p->checks);
    ASSERT_EQ(plain.size(), o.branches.size());
    for (std::size_t i = 0; i < plain.size(); ++i) {
      const BranchResult& k = plain[i];
      const BranchOutcome& b = o.branches[i];
      ASSERT_EQ(k.name, b.name);
      // the samples the kinematics passed (with the failing sample itself when position limits may claim it)
      std::vector<JointVector> q(k.q.begin(), k.q.begin() + (k.status == Rejection::kValid ? k.q.size() : static_cast<std::size_t>(k.failed_sample)));
      const TrajectoryClearance oracle = p->world->check_trajectory(q, X_CB, *scratch.clearance);
      ++compared;
      if (oracle.first_collision >= 0 && (k.status == Rejection::kValid || oracle.first_collision < k.failed_sample)) {
        ++collided;
        if (k.status != Rejection::kValid) ++collided_before_kinematics_failed;
        EXPECT_EQ(b.status, Rejection::kCollision) << c << " " << b.name;
        EXPECT_EQ(b.failed_sample, oracle.first_collision) << c << " " << b.name;
        EXPECT_EQ(b.detail, oracle.what);
      } else if (k.status == Rejection::kValid) {
        EXPECT_EQ(b.status, Rejection::kValid) << c << " " << b.name;
        // the search follows the path by arc length from its exact geometry, the oracle by time from
        // the sampled poses (a quaternion round trip); and the search's clearance comes from the forward
        // kinematics at the Newton step's prediction, within 1e-7 rad per joint of q: a point of the arm
        // then moves at most 6 joints x 1e-7 rad x 0.7 m (the UR3's reach), about 4e-7 m
        EXPECT_NEAR(b.min_clearance, oracle.min_clearance, 5e-7) << c << " " << b.name;
      } else {
        EXPECT_EQ(b.status, k.status) << c << " " << b.name;
        EXPECT_EQ(b.failed_sample, k.failed_sample) << c << " " << b.name;
      }
    }
  }
  EXPECT_GT(compared, 100);
  EXPECT_GT(collided, 10);
  EXPECT_GT(collided_before_kinematics_failed, 0);  // the case the order of the checks decides
}

TEST(Search, TorqueLimitsRejectWhenTheStudyAsks) {
  // the shoulder needs about 12 N m to hold the arm: a 5 N m limit rejects every location, with the reason
  std::string text = study_text(kSmallGrid, "dt: 0.008\n  torque_limits: true");
  text.replace(text.find("robot: {urdf: ur3}"), std::string("robot: {urdf: ur3}").size(),
               "robot: {urdf: ur3, limits: {tau_max: {shoulder_lift_joint: 5}}}");
  const SearchResults r = run_search(parse_study(text, "study.yaml", source_path(".")), {});
  EXPECT_EQ(r.trajectories[0].valid, 0);
  EXPECT_GT(r.trajectories[0].rejections.at(Rejection::kTorqueLimit), 0);
  for (long c = 0; c < r.trajectories[0].candidates; ++c) {
    const Record& rec = r.record(c, 0);
    if (rec.status == Rejection::kTorqueLimit) {
      EXPECT_NE(rec.detail.find("joint 2 torque"), std::string::npos) << rec.detail;
    }
  }
  // checked at the exact samples: those of the breakpoint layout, with the profiles' phase changes
  EXPECT_EQ(r.times.layouts.smooth, 0);
  EXPECT_GT(r.times.layouts.breakpoints, 0);
  // off (the default), the same study has valid locations
  const SearchResults off = run_search(study(kSmallGrid), {});
  EXPECT_GT(off.trajectories[0].valid, 0);
  EXPECT_GT(off.times.layouts.smooth, 0);
}

TEST(Search, AnOversizedGridIsRefusedWithItsSize) {
  const StudySpec s = study("  spacing: 0.01\n  max_candidates: 1000");
  const std::string m = testing::input_error_message([&] { run_search(s, {}); });
  EXPECT_NE(m.find("is more than the limit of 1000"), std::string::npos) << m;
  EXPECT_NE(m.find("--force"), std::string::npos) << m;
}

TEST(StudyFile, MistakesAreReportedWithFileLineAndKey) {
  std::string m = testing::input_error_message([] { study("  spacng: 0.1"); });
  EXPECT_NE(m.find("study.yaml:9:3: 'search.spacng'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'spacing'"), std::string::npos) << m;
  m = testing::input_error_message([] { study("  mounting: [floor, roof]"); });
  EXPECT_NE(m.find("unknown mounting 'roof'"), std::string::npos) << m;
  m = testing::input_error_message([] { study("  spacing: -1"); });
  EXPECT_NE(m.find("positive"), std::string::npos) << m;
  m = testing::input_error_message([] { study(kSmallGrid, "dt: 0.008\n  torque_limit: true"); });
  EXPECT_NE(m.find("did you mean 'torque_limits'"), std::string::npos) << m;
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// The spherical wrist's closed form is a speed-up: a search with it and one with the numeric solver
// find the same status at every candidate and the same ff (an ABB IRB 2400 from its description
// package, its masses given by the study)
TEST(Search, TheSphericalWristsClosedFormAgreesWithTheNumericSolver) {
  const std::string text = fmt::format(R"(name: irb2400
robot:
  urdf: {0}/abb_irb2400_support/urdf/irb2400.urdf
  package_paths: [{0}]
  limits: {{tau_max: {{joint_1: 1500, joint_2: 1500, joint_3: 700, joint_4: 150, joint_5: 150, joint_6: 80}}}}
  links:
    link_1: {{mass: 90, com: [0.05, 0, 0.3], inertia: [4, 4, 3, 0, 0, 0]}}
    link_2: {{mass: 40, com: [0, 0, 0.35], inertia: [2, 2, 0.3, 0, 0, 0]}}
    link_3: {{mass: 40, com: [0.1, 0, 0.1], inertia: [0.6, 0.8, 0.6, 0, 0, 0]}}
    link_4: {{mass: 15, com: [0.25, 0, 0], inertia: [0.05, 0.3, 0.3, 0, 0, 0]}}
    link_5: {{mass: 5, com: [0.02, 0, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0]}}
    link_6: {{mass: 1, com: [0.01, 0, 0], inertia: [0.001, 0.001, 0.001, 0, 0, 0]}}
cell:
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
trajectories:
  - {{name: A1, path: {1}, speed: 0.1}}
search:
  spacing: 0.1
  region: {{min: [-0.3, -0.8, -1.8], max: [0.3, -0.2, -1.3]}}
)",
                                       source_path("tests/data/robots"), source_path("examples/paths/A.yaml"));
  const StudySpec s = parse_study(text, "study.yaml", source_path("."));
  std::unique_ptr<PreparedProblem> closed = prepare_problem(s), numeric = prepare_problem(s);
  ASSERT_TRUE(closed->arms[0].wrist.has_value());
  numeric->arms[0].wrist.reset();
  const SearchResults a = run_search(std::move(closed), {}), b = run_search(std::move(numeric), {});
  long valid = 0;
  double worst = 0.0;
  for (long c = 0; c < static_cast<long>(a.problem->candidate_count()); ++c) {
    const Record &x = a.record(c, 0), &y = b.record(c, 0);
    EXPECT_EQ(x.status, y.status) << c << ": " << x.detail << " / " << y.detail;
    if (x.status != Rejection::kValid || y.status != Rejection::kValid) continue;
    ++valid;
    worst = std::max(worst, std::abs(x.wear.ff - y.wear.ff) / x.wear.ff);
  }
  std::printf("[ figures  ] %ld valid locations, worst relative ff difference closed form / numeric %.2g\n", valid, worst);
  EXPECT_GT(valid, 20);
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(a.trajectories[0].best->branch.size(), 3u);  // a closed-form name (F/B, U/D, P/N)
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// an empty list where a value is needed, an absurd value, a branch the robot has not: errors that name
// the key, never a silent default
TEST(StudyFile, EmptyListsAbsurdValuesAndUnknownBranchesAreErrors) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"  mounting: []", "'search.mounting': an empty list of mountings"},
      {"  yaw_deg: []", "'search.yaw_deg': an empty list of yaws"},
      {"  yaw_deg: [1e308]", "'search.yaw_deg': yaw "},
      {"  branches: []", "'search.branches': an empty list of branches"},
      {"  max_candidates: -5", "'search.max_candidates': max_candidates -5 is not a positive count"},
  };
  for (const auto& [search, expected] : cases) {
    const std::string m = testing::input_error_message([&] { study(kSmallGrid + "\n" + search); });
    EXPECT_NE(m.find(expected), std::string::npos) << search << ": " << m;
  }
  const std::string m = testing::input_error_message([] { prepare_problem(study(kSmallGrid + "\n  branches: [LUF, XYZ, LDF]")); });
  EXPECT_NE(m.find("search.branches: no branch 'XYZ' for this robot"), std::string::npos) << m;
  EXPECT_EQ(m.find("'LUF'\n"), std::string::npos) << m;
  EXPECT_NO_THROW(prepare_problem(study(kSmallGrid + "\n  branches: [LUF, RDN]")));
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// (self-collision off: a locked joint merges the links either side of it into one body, and the
// search checks no pair of adjacent bodies, so a locked arm checks fewer link pairs than the whole arm)
std::string iiwa_study(const std::string& robot, bool self_collision = true) {
  return fmt::format(R"(name: iiwa
{}
cell:
  self_collision: {}
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
trajectories:
  - {{name: A1, path: {}, speed: 0.1}}
search:
  spacing: 0.1
  region: {{min: [-0.3, -0.1, -1.0], max: [0.3, 0.5, -0.5]}}
)",
                     robot, self_collision, source_path("examples/paths/A.yaml"));
}

SearchResults search_of(const std::string& text) { return run_search(parse_study(text, "study.yaml", source_path(".")), {}); }

// A 7-axis arm over three values of its free joint is, at every candidate, the best of the three arms
// with that joint locked at each value (KUKA iiwa 14, collisions on): valid where one of them is, the
// moving joints' w the same, the held joint's 0, ff the lowest of theirs over 7 joints instead of 6
// (ff is the RMS of the w), its branch the locked arm's with the value in front
TEST(Search, ASevenAxisArmIsTheBestOfItsArmsWithTheFreeJointLocked) {
  const std::vector<int> values = {-30, 0, 30};
  const SearchResults whole =
      search_of(iiwa_study(testing::iiwa14_robot("  redundancy: {free_joint: joint_a3, values_deg: [-30, 0, 30]}"), false));
  std::vector<SearchResults> locked;
  for (const int v : values)
    locked.push_back(
        search_of(iiwa_study(testing::iiwa14_robot(fmt::format("  locked_joints: {{joint_a3: {{value_deg: {}}}}}", v), "joint_a3"), false)));
  const double scale = std::sqrt(6.0 / 7.0);
  long valid = 0, from[3] = {0, 0, 0};
  double worst = 0.0;
  for (long c = 0; c < static_cast<long>(whole.problem->candidate_count()); ++c) {
    SCOPED_TRACE(c);
    const Record& r = whole.record(c, 0);
    int best = -1;
    for (int i = 0; i < 3; ++i) {
      const Record& l = locked[static_cast<std::size_t>(i)].record(c, 0);
      if (l.status == Rejection::kValid && (best < 0 || l.wear.ff < locked[static_cast<std::size_t>(best)].record(c, 0).wear.ff)) best = i;
    }
    ASSERT_EQ(r.status == Rejection::kValid, best >= 0) << r.detail;
    if (best < 0) continue;
    ++valid;
    ++from[best];
    const Record& l = locked[static_cast<std::size_t>(best)].record(c, 0);
    EXPECT_EQ(r.branch, fmt::format("j3={}/", values[static_cast<std::size_t>(best)] == 0 ? std::string("0") : fmt::format("{:+d}", values[static_cast<std::size_t>(best)])) + l.branch);
    ASSERT_EQ(r.wear.w.size(), 7);
    EXPECT_EQ(r.wear.w[2], 0.0);
    for (int j = 0; j < 6; ++j) worst = std::max(worst, std::abs(r.wear.w[j < 2 ? j : j + 1] - l.wear.w[j]) / l.wear.ff);
    worst = std::max(worst, std::abs(r.wear.ff - scale * l.wear.ff) / r.wear.ff);
    EXPECT_NEAR(r.min_clearance, l.min_clearance, 1e-9);
  }
  std::printf("[ figures  ] %ld valid locations (best at j3 = -30 / 0 / +30: %ld / %ld / %ld), worst relative difference %.2g\n", valid, from[0],
              from[1], from[2], worst);
  EXPECT_GT(valid, 20);
  EXPECT_GT(std::min({from[0], from[1], from[2]}), 0);  // each value wins somewhere: the merge is exercised
  EXPECT_LT(worst, 1e-9);
}

// The closed form of a held chain (the iiwa with joint 3 at 0 has the industrial structure) is a
// speed-up: at every candidate the numeric solver with the free joint fixed gives the same status, and
// each valid branch it finds is one of the closed form's with the same ff (its seeds may miss a branch
// the closed form has: it finds a subset)
TEST(Search, AHeldChainsClosedFormAgreesWithTheNumericSolver) {
  std::string text = iiwa_study(testing::iiwa14_robot("  redundancy: {free_joint: joint_a3, values_deg: [0]}"));
  text += "  branches: all\n";  // (every valid branch's ff computed to the end)
  const StudySpec s = parse_study(text, "study.yaml", source_path("."));
  std::unique_ptr<PreparedProblem> closed = prepare_problem(s), numeric = prepare_problem(s);
  ASSERT_TRUE(closed->arms[0].wrist.has_value());
  numeric->arms[0].wrist.reset();
  EvaluationScratch closed_scratch(*closed), numeric_scratch(*numeric);
  long valid = 0, branches = 0, missed = 0;
  double worst = 0.0;
  for (long c = 0; c < static_cast<long>(closed->candidate_count()); ++c) {
    const Candidate cand = candidate_at(*closed, c);
    const Outcome x = evaluate_candidate(*closed, cand, 0, closed_scratch), y = evaluate_candidate(*numeric, cand, 0, numeric_scratch);
    EXPECT_EQ(x.status, y.status) << c;
    if (x.status != Rejection::kValid) continue;
    ++valid;
    std::vector<double> closed_ff;
    for (const BranchOutcome& b : x.branches)
      if (b.status == Rejection::kValid) closed_ff.push_back(b.wear.ff);
    long found = 0;
    for (const BranchOutcome& b : y.branches) {
      if (b.status != Rejection::kValid) continue;
      ++found;
      double nearest = INFINITY;
      for (const double ff : closed_ff) nearest = std::min(nearest, std::abs(ff - b.wear.ff) / ff);
      worst = std::max(worst, nearest);
    }
    branches += found;
    missed += static_cast<long>(closed_ff.size()) - found;
    EXPECT_LE(found, static_cast<long>(closed_ff.size())) << c;
  }
  std::printf("[ figures  ] %ld valid locations, %ld valid numeric branches, each a closed-form one's ff to %.2g; %ld closed-form branches the "
              "numeric seeds missed\n",
              valid, branches, worst, missed);
  EXPECT_GT(valid, 20);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(missed, branches / 10);
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// What the search keeps of a candidate is small; everything else is evaluated again when asked for.
// Evaluated again alone, with a fresh scratch, every candidate's record gives the row the search made
// in its chunk (a thread's earlier candidates change nothing), and the table holds its status and ff.
TEST(SearchTable, RecordsEvaluatedAgainMatchTheSearchsRowsAndTable) {
  StudySpec s = study("  spacing: 0.1\n  region: {min: [-0.3, -0.3, -0.4], max: [0.3, 0.3, -0.2]}\n  yaw_deg: [0, 45]", "dt: 0.008",
                      "  - {name: A2, path: " + source_path("examples/paths/A.yaml") + ", speed: 0.2}\n");
  add_post(s);
  SearchOptions options;
  options.threads = 2;
  const SearchResults r = run_search(s, options);
  const PreparedProblem& p = *r.problem;
  const long n = static_cast<long>(p.candidate_count());
  ASSERT_GT(n, 64);  // several chunks
  const std::string csv = candidates_csv(r), task = task_csv(r);
  long valid = 0, task_valid = 0;
  std::string rows, task_rows;
  std::vector<std::string> by_trajectory(p.trajectories.size());
  for (long c = 0; c < n; ++c) {
    EvaluationScratch fresh(p);
    const CandidateDetail d = evaluate_in_full(p, c, fresh);
    for (std::size_t t = 0; t < p.trajectories.size(); ++t) {
      const Record& rec = d.records[t];
      EXPECT_EQ(rec.status, r.candidates->status(c, t)) << c;
      EXPECT_EQ(rec.screened, r.candidates->screened(c, t)) << c;
      if (rec.status == Rejection::kValid) {
        EXPECT_EQ(rec.wear.ff, r.candidates->ff(c, t)) << c;
        EXPECT_EQ(rec.wear.ff, r.record(c, t).wear.ff) << c;
        ++valid;
      }
      if (!rec.screened) append_candidate_row(by_trajectory[t], p, c, t, rec);
    }
    EXPECT_EQ(d.task.W.size() != 0, r.candidates->task_valid(c)) << c;
    if (d.task.W.size() != 0) {
      EXPECT_EQ(d.task.ff, r.candidates->task_ff(c)) << c;
      append_task_row(task_rows, p, c, d.task);
      ++task_valid;
    }
  }
  for (const std::string& t : by_trajectory) rows += t;
  EXPECT_GT(valid, 10);
  EXPECT_GT(task_valid, 5);
  EXPECT_EQ(csv.substr(csv.find('\n') + 1), rows);
  EXPECT_EQ(task.substr(task.find('\n') + 1), task_rows);
}

ChunkResult made_chunk(long k, long size, long n, std::size_t T) {
  ChunkResult c;
  c.chunk = k;
  const long m = std::min(n, (k + 1) * size) - k * size;
  for (long i = 0; i < m * static_cast<long>(T); ++i) {
    c.status.push_back(static_cast<std::uint8_t>(i % 3 == 0 ? 0 : (i % 7) | (i % 2 ? ChunkResult::kScreened : 0)));
    c.ff.push_back(i % 3 == 0 ? 0.25 + static_cast<double>(i) * 1e-3 : 0.0);
  }
  for (long i = 0; i < m; ++i) c.task_ff.push_back(i % 2 ? std::nan("") : 0.5 + static_cast<double>(k));
  for (std::size_t t = 0; t <= T; ++t) c.rows.push_back(fmt::format("rows of chunk {} part {}\n", k, t));
  return c;
}

// The spool: chunks given in any order come out in candidate order; their binary form reads back the
// same, and a cut or foreign form, a chunk given twice, or one out of range is refused.
TEST(SearchTable, ChunksSpoolAndReadBack) {
  const long n = 100, size = 32;
  const std::size_t T = 2;
  CandidateResults results(n, T, size);
  ASSERT_EQ(results.chunks(), 4);
  for (long k : {2L, 0L, 3L, 1L}) results.add(made_chunk(k, size, n, T));
  EXPECT_THROW(results.add(made_chunk(1, size, n, T)), Error);
  EXPECT_THROW(results.add(made_chunk(4, size, n, T)), Error);
  std::ostringstream part1, task;
  results.write_rows(1, part1);
  results.write_rows(T, task);
  EXPECT_EQ(part1.str(), "rows of chunk 0 part 1\nrows of chunk 1 part 1\nrows of chunk 2 part 1\nrows of chunk 3 part 1\n");
  EXPECT_EQ(task.str(), "rows of chunk 0 part 2\nrows of chunk 1 part 2\nrows of chunk 2 part 2\nrows of chunk 3 part 2\n");
  const ChunkResult three = made_chunk(3, size, n, T);  // the short last chunk: 4 candidates
  for (long c = 96; c < n; ++c)
    for (std::size_t t = 0; t < T; ++t) {
      const std::size_t i = static_cast<std::size_t>(c - 96) * T + t;
      EXPECT_EQ(static_cast<std::uint8_t>(results.status(c, t)) | (results.screened(c, t) ? ChunkResult::kScreened : 0), three.status[i]);
      EXPECT_EQ(results.ff(c, t), three.ff[i]);
    }
  // the binary form
  const std::string bytes = results.chunk_bytes(3);
  std::string_view view(bytes);
  const ChunkResult back = read_chunk(view, T, size, n);
  EXPECT_TRUE(view.empty());
  EXPECT_EQ(back.status, three.status);
  EXPECT_EQ(back.rows, three.rows);
  EXPECT_EQ(back.task_ff.size(), three.task_ff.size());
  for (std::size_t cut : {std::size_t{0}, std::size_t{3}, std::size_t{20}, bytes.size() - 1}) {
    std::string_view part(bytes.data(), cut);
    EXPECT_THROW(read_chunk(part, T, size, n), std::runtime_error) << cut;
  }
  std::string_view other(bytes);
  EXPECT_THROW(read_chunk(other, T + 1, size, n), std::runtime_error);
}

}  // namespace
}  // namespace wearplace
