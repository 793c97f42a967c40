// Recordings of the real robot against the simulation (the paper's section 4): logs written from a finer
// simulation at a known location, with a UR controller's flaws, must give ff back within 1 % (and a known
// torque scale as the ratio), the time shift within one sample, the ranking of three locations, and
// refusals that name the column or line of a bad log.

#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "measure/comparison.hpp"
#include "measure/comparison_file.hpp"
#include "measure/recording.hpp"
#include "search/evaluate.hpp"
#include "test_support.hpp"

namespace wearplace {
namespace {

using testing::input_error_message;
using testing::record;
using testing::Recording;
using testing::source_path;

// the small study's path A at 0.1 m/s; dt: the simulation's step
std::unique_ptr<PreparedProblem> problem_at(double dt, const std::string& path = "examples/paths/A.yaml") {
  return prepare_problem(parse_study(fmt::format(R"(name: compare test
robot: {{urdf: ur3}}
cell:
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
trajectories:
  - {{name: A1, path: {}, speed: 0.1}}
simulation: {{dt: {}}}
measurement: {{torque_constants_Nm_per_A: [0.125, 0.125, 0.125, 0.125, 0.125, 0.125]}}
)",
                                                 source_path(path), dt),
                                     "study.yaml", source_path(".")));
}

// the small study's B, its location 2 and W (tests/data/small_study.yaml's grid)
const Vector3 kB(0.0, -0.3, -0.3), kMid(0.2, -0.3, -0.2), kW(-0.3, 0.1, -0.2);

struct Simulated {
  Series series;
  WearMetrics wear;
  std::string branch;
};

Simulated simulate(const PreparedProblem& p, const Vector3& at, const std::string& branch = {}) {
  EvaluationScratch scratch(p);
  Candidate c;
  c.p = at;
  const Outcome o = evaluate_candidate(p, c, 0, scratch, nullptr, branch);
  EXPECT_EQ(o.status, Rejection::kValid) << at.transpose();
  Simulated s;
  s.wear = o.chosen()->wear;
  s.branch = o.chosen()->name;
  evaluate_candidate(p, c, 0, scratch, &s.series, s.branch);
  return s;
}

SimulatedMotion motion(const Simulated& s) {
  SimulatedMotion m;
  m.t = s.series.t;
  m.q = s.series.q;
  m.qd = s.series.qd;
  m.tau = s.series.tau;
  m.wear = s.wear;
  return m;
}

// the log of `recording` made from a 2 ms simulation at `at`, compared with the 8 ms one at `compared_at`
struct Case {
  Comparison c;
  double ff_sim = 0.0;
};
Case compare_case(const Vector3& at, const Recording& recording, const Vector3& compared_at, const CompareOptions& options = {},
                  TorqueSource torque = TorqueSource::kTargetMoment) {
  static const std::unique_ptr<PreparedProblem> coarse = problem_at(0.008), fine = problem_at(0.002);
  const Simulated sim = simulate(*coarse, compared_at);
  const Simulated truth = simulate(*fine, at, at == compared_at ? sim.branch : std::string());
  RtdeReadOptions read;
  read.torque = torque;
  read.torque_constants = coarse->study.measurement.torque_constants;
  const RtdeLog log = parse_rtde_log(record(truth.series, recording), "log.csv", read);
  Case out;
  out.ff_sim = sim.wear.ff;
  out.c = compare_with_log(coarse->model, coarse->X_TipTcp, motion(sim), log, coarse->tau_max, coarse->omega_max, options, "A1");
  return out;
}

TEST(Compare, FiveJitteredNoisyRunsGiveFfAndTheTimeShiftBack) {
  Recording r;
  r.tau_scale = 0.75;  // the paper's real robot: torques about a quarter below the model's
  const Case k = compare_case(kB, r, kB);
  ASSERT_EQ(k.c.runs.size(), 5u);
  // the ratio is the torque scale within 1 %: ff_real recovers the true 0.75 ff_sim within 1 %
  EXPECT_NEAR(k.c.real.ff / k.ff_sim / 0.75, 1.0, 0.01) << k.c.real.ff << " " << k.ff_sim;
  for (int i = 0; i < 5; ++i) {
    const double truth = r.first_run + i * (8.4 + r.pause);
    EXPECT_NEAR(k.c.runs[static_cast<std::size_t>(i)].start, truth, r.step) << "run " << i + 1;
    EXPECT_NEAR(k.c.runs[static_cast<std::size_t>(i)].wear.ff / (0.75 * k.ff_sim), 1.0, 0.02) << "run " << i + 1;
  }
  EXPECT_TRUE(k.c.same_location);
  EXPECT_LT(k.c.q_rms, 1e-3);
  EXPECT_GT(k.c.gaps, 0);  // the dropped samples are reported
  // the torque error is the scale's quarter of the torques, plus the noise
  EXPECT_GT(k.c.rms_tau_error.maxCoeff(), 0.1);
}

TEST(Compare, AnExactLogGivesFfWithinAPercentAndTheShiftWithinASample) {
  Recording r;
  r.runs = 1;
  r.tau_noise = r.qd_noise = r.q_noise = 0.0;
  r.first_run = 1000.5;
  const Case k = compare_case(kMid, r, kMid);
  ASSERT_EQ(k.c.runs.size(), 1u);
  EXPECT_NEAR(k.c.real.ff / k.ff_sim, 1.0, 0.01);
  EXPECT_NEAR(k.c.runs[0].start, r.first_run, r.step);
}

TEST(Compare, ThreeLocationsRankAsTheSimulationRanksThem) {
  std::vector<double> sim, real;
  Recording r;
  r.runs = 2;
  for (const Vector3& at : {kW, kB, kMid}) {
    r.seed += 1;
    const Case k = compare_case(at, r, at);
    sim.push_back(k.ff_sim);
    real.push_back(k.c.real.ff);
  }
  EXPECT_DOUBLE_EQ(rank_correlation(sim, real), 1.0);
  EXPECT_LT(real[1], real[2]);
  EXPECT_LT(real[2], real[0]);
}

TEST(Compare, ALogOfAnotherLocationGivesARatioFarFromOneAndSaysSo) {
  Recording r;
  r.runs = 2;
  const Case k = compare_case(kW, r, kB);  // recorded at W, compared as B
  ASSERT_FALSE(k.c.runs.empty());
  EXPECT_GT(k.c.real.ff / k.ff_sim, 3.0);  // ff_W / ff_B is 7.5
  EXPECT_FALSE(k.c.same_location);
  ASSERT_FALSE(k.c.warnings.empty());
  EXPECT_NE(k.c.warnings.front().find("another location"), std::string::npos) << k.c.warnings.front();
}

TEST(Compare, ALogOfAnotherPathIsRefused) {
  const std::unique_ptr<PreparedProblem> coarse = problem_at(0.008), other = problem_at(0.002, "examples/paths/C.yaml");
  const Simulated sim = simulate(*coarse, kB);
  EvaluationScratch scratch(*other);
  // a location from which path C is followed
  Series series;
  for (const Vector3& at : {Vector3(0.0, -0.3, -0.3), Vector3(0.0, 0.3, -0.3), Vector3(0.3, 0.0, -0.3), Vector3(-0.3, 0.0, -0.3)}) {
    Candidate c;
    c.p = at;
    if (evaluate_candidate(*other, c, 0, scratch, &series).status == Rejection::kValid) break;
    series = Series{};
  }
  ASSERT_FALSE(series.t.empty());
  Recording r;
  r.runs = 2;
  const RtdeLog log = parse_rtde_log(record(series, r), "c.csv", RtdeReadOptions{});
  const std::string m = input_error_message(
      [&] { compare_with_log(coarse->model, coarse->X_TipTcp, motion(sim), log, coarse->tau_max, coarse->omega_max, CompareOptions{}, "A1"); });
  EXPECT_NE(m.find("no stretch of the log follows A1"), std::string::npos) << m;
  EXPECT_NE(m.find("another path"), std::string::npos) << m;
}

TEST(Compare, RepetitionsAndAWindowPickTheRunsAsked) {
  Recording r;
  CompareOptions o;
  o.repetitions = 6;
  EXPECT_NE(input_error_message([&] { compare_case(kB, r, kB, o); }).find("--repetitions 6: the log holds 5 runs"), std::string::npos);
  o.repetitions = 2;
  o.window_from = r.first_run + 8.4 + r.pause - 0.5;  // from just before the second run
  o.window_to = 1e9;
  const Case k = compare_case(kB, r, kB, o);
  ASSERT_EQ(k.c.runs.size(), 2u);
  EXPECT_NEAR(k.c.runs[0].start, r.first_run + 8.4 + r.pause, r.step);
  o.window_to = o.window_from + 5;
  EXPECT_NE(input_error_message([&] { compare_case(kB, r, kB, o); }).find("the log's window spans 5.000 s, shorter than A1's 8.400 s"),
            std::string::npos);
}

TEST(Compare, TorquesFromCurrentsTimesTheTorqueConstants) {
  Recording r;
  r.runs = 1;
  const Case moment = compare_case(kB, r, kB), current = compare_case(kB, r, kB, {}, TorqueSource::kCurrent);
  EXPECT_NEAR(current.c.real.ff / moment.c.real.ff, 1.0, 1e-6);
}

TEST(RtdeLog, BothRecordersLayoutsAndAColumnMapReadTheSame) {
  const std::unique_ptr<PreparedProblem> p = problem_at(0.008);
  const Simulated s = simulate(*p, kB);
  Recording r;
  r.runs = 1;
  const RtdeLog commas = parse_rtde_log(record(s.series, r), "urrtde.csv", {});
  r.spaces = true;
  const RtdeLog spaces = parse_rtde_log(record(s.series, r), "robot_data.csv", {});
  ASSERT_EQ(commas.t.size(), spaces.t.size());
  EXPECT_EQ(commas.q_field, "actual_q");
  EXPECT_EQ(commas.tau_field, "target_moment");
  EXPECT_EQ(commas.tau.back(), spaces.tau.back());
  // another recorder's names through measurement.rtde_columns
  std::string text = record(s.series, r);
  const std::size_t eol = text.find('\n');
  std::string header = text.substr(0, eol);
  for (int j = 0; j < 6; ++j) {
    header.replace(header.find(fmt::format("actual_q_{}", j)), 10, fmt::format("pos{}", j + 1));
  }
  header.replace(header.find("timestamp"), 9, "time");
  RtdeReadOptions o;
  o.columns = {{"timestamp", "time"}, {"actual_q", "pos{J}"}};
  const RtdeLog mapped = parse_rtde_log(header + text.substr(eol), "other.txt", o);
  EXPECT_EQ(mapped.q.back(), spaces.q.back());
}

TEST(RtdeLog, BadLogsNameTheColumnOrLine) {
  const std::string head = "timestamp,actual_q_0,actual_q_1,actual_qd_0,actual_qd_1,target_moment_0,target_moment_1\n";
  RtdeReadOptions two;
  two.dof = 2;
  EXPECT_NE(input_error_message([&] { parse_rtde_log(head + "0,0,0,0,0,0,0\n0.008,0,0,0,0,0,0\n", "log.csv", RtdeReadOptions{}); })
                .find("missing column 'actual_q_2': the log has 2 joints of actual_q"),
            std::string::npos);
  const std::string no_torque = "timestamp,actual_q_0,actual_q_1,actual_qd_0,actual_qd_1\n0,0,0,0,0\n";
  const std::string m = input_error_message([&] { parse_rtde_log(no_torque, "log.csv", two); });
  EXPECT_NE(m.find("log.csv:1: 'target_moment_0': missing column 'target_moment_0'"), std::string::npos) << m;
  const std::string back = input_error_message([&] { parse_rtde_log(head + "0,0,0,0,0,0,0\n0.016,0,0,0,0,0,0\n0.008,0,0,0,0,0,0\n", "log.csv", two); });
  EXPECT_NE(back.find("log.csv:4: 'timestamp': time 0.008 s is not after the row before's 0.016 s (line 3): the times go back"), std::string::npos)
      << back;
  RtdeReadOptions one;
  one.dof = 1;
  EXPECT_NE(input_error_message([&] { parse_rtde_log(head + "0,0,0,0,0,0,0\n", "log.csv", one); }).find("the log has 2 joints of actual_q"),
            std::string::npos);
  RtdeReadOptions current = two;
  current.torque = TorqueSource::kCurrent;
  EXPECT_NE(input_error_message([&] { parse_rtde_log(head, "log.csv", current); }).find("missing column 'actual_current_0'"), std::string::npos);
  EXPECT_NE(input_error_message([&] { parse_rtde_log(head + "0,0,0,0,0,0,x\n", "log.csv", two); }).find("log.csv:2:"), std::string::npos);
}

TEST(RtdeLog, ALogShorterThanTheTrajectoryIsRefused) {
  const std::unique_ptr<PreparedProblem> p = problem_at(0.008);
  const Simulated s = simulate(*p, kB);
  Recording r;
  r.runs = 1;
  std::string text = record(s.series, r);
  text = text.substr(0, text.size() / 2);
  text = text.substr(0, text.rfind('\n') + 1);
  const RtdeLog log = parse_rtde_log(text, "half.csv", {});
  const std::string m = input_error_message(
      [&] { compare_with_log(p->model, p->X_TipTcp, motion(s), log, p->tau_max, p->omega_max, CompareOptions{}, "A1"); });
  EXPECT_NE(m.find("half.csv: the log spans"), std::string::npos) << m;
  EXPECT_NE(m.find("shorter than A1's 8.400 s"), std::string::npos) << m;
}

// A program already running on a real robot, studied at other placements: the log's TCP poses as a path
TEST(RecordedPath, AnRtdeLogsTcpPosesPlacedInTheCellGiveTheSimulationsFfBack) {
  const std::unique_ptr<PreparedProblem> coarse = problem_at(0.008), fine = problem_at(0.002);
  const Simulated sim = simulate(*coarse, kB);
  Recording r;
  r.runs = 1;
  r.q_noise = 0.0;
  r.model = &coarse->model;
  r.X_TipTcp = coarse->X_TipTcp;
  testing::TempDir dir("rtde-path");
  testing::write_text(dir.file("b.log"), record(simulate(*fine, kB, sim.branch).series, r));
  // the recording robot stood at B: its base frame is placed there in the cell
  const std::unique_ptr<PreparedProblem> replay = prepare_problem(parse_study(fmt::format(R"(name: replay
robot: {{urdf: ur3}}
cell:
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
trajectories:
  - {{name: A1-log, path: {{rtde_log: {}, placement: {{xyz: [0, -0.3, -0.3]}}}}}}
)",
                                                                              dir.file("b.log")),
                                                                  "study.yaml", source_path(".")));
  const PreparedTrajectory& t = replay->trajectories[0];
  EXPECT_NEAR(t.length, 0.8, 0.002);  // path A: 0.8 m
  EXPECT_NEAR(t.duration, 3.2117 + 8.4 + 1.0, 0.02);  // with the lead-in and the rest after the run
  // from B the replayed path is followed as the path was, and from the middle location too (the branch may
  // differ: at B the arm's LDN and RDF wear within 1 % of each other)
  for (const Vector3& at : {kB, kMid}) {
    const Simulated from_path = simulate(*coarse, at);
    EvaluationScratch scratch(*replay);
    Candidate c;
    c.p = at;
    const Outcome o = evaluate_candidate(*replay, c, 0, scratch);
    ASSERT_EQ(o.status, Rejection::kValid) << at.transpose();
    EXPECT_NEAR(o.chosen()->wear.ff / from_path.wear.ff, 1.0, 0.02) << at.transpose();
  }
}

TEST(RankCorrelation, SpearmansRhoWithTies) {
  EXPECT_DOUBLE_EQ(rank_correlation({1, 2, 3}, {10, 20, 30}), 1.0);
  EXPECT_DOUBLE_EQ(rank_correlation({1, 2, 3}, {3, 2, 1}), -1.0);
  // ranks (1, 2, 3, 4) and (1, 3, 2, 4): 1 - 6 * 2 / (4 * 15) = 0.8
  EXPECT_NEAR(rank_correlation({1, 2, 3, 4}, {1, 3, 2, 4}), 0.8, 1e-12);
  EXPECT_TRUE(std::isnan(rank_correlation({1}, {2})));
  EXPECT_TRUE(std::isnan(rank_correlation({1, 1}, {2, 3})));
}

TEST(ComparisonFile, RoundTripsAndTheSameLogReplacesItsEntry) {
  ComparisonEntry a;
  a.trajectory = "A1";
  a.location = "W";
  a.log = "w.csv";
  a.log_hash = "00000000000000aa";
  a.sim.ff = 0.1, a.real.ff = 0.075;
  a.sim.w = a.real.w = a.sim.W = a.real.W = a.rms_tau_error = a.rms_omega_error = VectorX::Constant(6, 0.5);
  a.runs.push_back(MeasuredRun{1.0, 9.4, 0.01, 1e-4, 1000, {}});
  a.runs.back().wear.W = VectorX::Constant(6, 1.0);
  a.settings.torque = "target_moment";
  ComparisonEntry b = a;
  b.location = "B";
  b.log = "b.csv";
  b.log_hash = "00000000000000bb";
  b.sim.ff = 0.02, b.real.ff = 0.016;
  std::vector<ComparisonEntry> entries{a};
  merge_entry(entries, b);
  sort_entries(entries, {"A1"});
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].location, "B");  // B before W, whatever the order of the compares
  ComparisonEntry again = a;
  again.real.ff = 0.08;
  merge_entry(entries, again);
  ASSERT_EQ(entries.size(), 2u);
  const std::string text = comparison_json("s", entries);
  testing::TempDir dir("comparison");
  testing::write_text(dir.file("comparison.json"), text);
  const std::vector<ComparisonEntry> back = read_comparison_json(dir.file("comparison.json"));
  EXPECT_EQ(comparison_json("s", back), text);
  const ComparisonSummary s = summarise(back);
  EXPECT_NEAR(s.ratio_mean, (0.8 + 0.8) / 2, 1e-12);
  EXPECT_NEAR(s.ratio_std, 0.0, 1e-12);
  ASSERT_EQ(s.rankings.size(), 1u);
  EXPECT_TRUE(s.rankings[0].same_best && s.rankings[0].same_worst);
  EXPECT_TRUE(s.ranking_agrees);
}

}  // namespace
}  // namespace wearplace
