// `wearplace compare` end to end: a run of the small study, logs written from a 2 ms simulation of its
// locations (tests/measure/recording.hpp), and the folder after: comparison.json, its series, the
// report's section; the same log again replacing its entry; bad logs refused with the folder as it was.

#include <filesystem>
#include <map>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "app/run_binary.hpp"
#include "io/json_reader.hpp"
#include "path/path_file.hpp"
#include "measure/recording.hpp"
#include "search/evaluate.hpp"

namespace wearplace {
namespace {

namespace fs = std::filesystem;
using testing::record;
using testing::Recording;
using testing::run;
using testing::source_path;
using testing::TempDir;
using testing::write_text;

// the small study's trajectory (or another path) simulated at 2 ms (finer than the run's 8 ms) at `at`, on `branch`
Series fine_series(const Vector3& at, const std::string& branch, const std::string& other_path = {}) {
  StudySpec s = load_study_file(source_path("tests/data/small_study.yaml"));
  s.simulation.dt = 0.002;
  if (!other_path.empty()) {
    s.trajectories[0].path = load_path_file(source_path(other_path));
    s.trajectories[0].path.timing.speed = 0.1;
  }
  const std::unique_ptr<PreparedProblem> p = prepare_problem(s);
  EvaluationScratch scratch(*p);
  Candidate c;
  c.p = at;
  Series series;
  EXPECT_EQ(evaluate_candidate(*p, c, 0, scratch, &series, branch).status, Rejection::kValid);
  return series;
}

// every file of a folder by name, with its bytes
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = testing::read_text(e.path().string());
  return files;
}

class CompareCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("compare");
    const auto r = run(fmt::format("run {} --out {} -q --no-report", source_path("tests/data/small_study.yaml"), dir_->file("out")));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const io::Json results = io::read_json_file(dir_->file("out/results.json"));
    const io::Json& t = results["trajectories"][0];
    for (const auto& [name, loc] : {std::pair<std::string, const io::Json*>{"B", &t["best"]}, {"2", &t["quantile_locations"][1]}, {"W", &t["worst"]}}) {
      const std::vector<double> p = (*loc)["position_m"].numbers();
      Recording rec;
      rec.tau_scale = name == "B" ? 0.75 : name == "2" ? 0.8 : 0.7;
      rec.runs = 2;
      rec.seed = static_cast<unsigned>(name[0]);
      rec.spaces = name == "W";  // the RTDE record example's layout for one of them
      write_text(dir_->file(name + ".log"), record(fine_series(Vector3(p[0], p[1], p[2]), (*loc)["branch"].str()), rec));
      ff_[name] = (*loc)["ff"].number();
    }
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string out() { return dir_->file("out"); }
  static std::string log(const std::string& name) { return dir_->file(name + ".log"); }
  static TempDir* dir_;
  static std::map<std::string, double> ff_;
};
TempDir* CompareCommand::dir_ = nullptr;
std::map<std::string, double> CompareCommand::ff_;

TEST_F(CompareCommand, WritesTheComparisonAndTheReportsSection) {
  const auto r = run(fmt::format("compare {} --trajectory A1 --log {} --location B --log {} --location W --log {} --location 2", out(), log("B"), log("W"),
                                 log("2")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("A1 at B (0.0000, -0.3000, -0.3000) m, branch RDF: 2 runs of 8.400 s"), std::string::npos) << r.out;
  const io::Json c = io::read_json_file(out() + "/comparison.json");
  ASSERT_EQ(c["comparisons"].size(), 3u);
  // in the results' order, whatever the order of the logs
  EXPECT_EQ(c["comparisons"][0]["location"].str(), "B");
  EXPECT_EQ(c["comparisons"][1]["location"].str(), "2");
  EXPECT_EQ(c["comparisons"][2]["location"].str(), "W");
  const std::map<std::string, double> scale{{"B", 0.75}, {"2", 0.8}, {"W", 0.7}};
  for (const io::Json& e : c["comparisons"].elements()) {
    const std::string l = e["location"].str();
    EXPECT_NEAR(e["ratio"].number() / scale.at(l), 1.0, 0.01) << l;
    EXPECT_DOUBLE_EQ(e["ff_sim"].number(), ff_.at(l)) << "the search's own ff at " << l;
    EXPECT_EQ(e["runs"].size(), 2u);
    EXPECT_TRUE(e["same_location"].boolean());
    EXPECT_EQ(e["settings"]["controller_gravity_m_s2"].number(), 9.82);
    EXPECT_TRUE(fs::exists(out() + "/" + e["series"].str())) << e["series"].str();
  }
  EXPECT_NEAR(c["summary"]["ratio_mean"].number(), 0.75, 0.01);
  EXPECT_TRUE(c["summary"]["ranking_agrees"].boolean());
  EXPECT_DOUBLE_EQ(c["summary"]["rankings"][0]["rank_correlation"].number(), 1.0);
  const std::string html = testing::read_text(out() + "/index.html");
  EXPECT_NE(html.find("9. Predicted and measured (Tables 4 and 5, Figure 9)"), std::string::npos);
  EXPECT_NE(html.find("10. Inputs and reproducibility"), std::string::npos);
  EXPECT_NE(html.find("A1 at W: torques of the first run"), std::string::npos);

  // the same log again replaces its entry; another log adds one
  ASSERT_EQ(run(fmt::format("compare {} --trajectory A1 --log {} --location B", out(), log("B"))).exit_code, 0);
  EXPECT_EQ(io::read_json_file(out() + "/comparison.json")["comparisons"].size(), 3u);
  write_text(dir_->file("B-again.log"), testing::read_text(log("B")) + "\n");
  ASSERT_EQ(run(fmt::format("compare {} --trajectory A1 --log {} --location B", out(), dir_->file("B-again.log"))).exit_code, 0);
  EXPECT_EQ(io::read_json_file(out() + "/comparison.json")["comparisons"].size(), 4u);
}

TEST_F(CompareCommand, ALogOfAnotherLocationIsComparedAndWarnedOf) {
  TempDir copy("compare-other");
  fs::copy(out(), copy.file("out"), fs::copy_options::recursive);
  const auto r = run(fmt::format("compare {} --trajectory A1 --log {} --location B", copy.file("out"), log("W")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("is it a recording of another location or branch?"), std::string::npos) << r.err;
  // W's log compared as B's: its entry (the log's, moved from W to B) is the one with that log
  const io::Json c = io::read_json_file(copy.file("out/comparison.json"));
  const io::Json* entry = nullptr;
  for (const io::Json& e : c["comparisons"].elements())
    if (e["log"].str() == log("W")) entry = &e;
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ((*entry)["location"].str(), "B");
  EXPECT_GT((*entry)["ratio"].number(), 3.0);
  EXPECT_FALSE((*entry)["same_location"].boolean());
}

TEST_F(CompareCommand, ThroughALatestLinkTheRunItPointsAtGetsTheComparisonAndAStalePdfGoes) {
  TempDir series("compare-series");
  fs::copy(out(), series.file("20261222T020000Z"), fs::copy_options::recursive);
  write_text(series.file("20261222T020000Z/report.pdf"), "%PDF- an older report");
  fs::create_directory_symlink("20261222T020000Z", series.file("latest"));
  const auto r = run(fmt::format("compare {} --trajectory A1 --log {} --location B", series.file("latest"), log("B")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(series.file("latest")));
  EXPECT_TRUE(fs::exists(series.file("20261222T020000Z/comparison.json")));
  EXPECT_FALSE(fs::exists(series.file("20261222T020000Z/report.pdf")));
  EXPECT_NE(r.err.find("report.pdf removed"), std::string::npos) << r.err;
}

TEST_F(CompareCommand, BadLogsAndRequestsLeaveTheFolderAsItWas) {
  const std::map<std::string, std::string> before = snapshot(out());
  const std::string good = testing::read_text(log("B"));
  const auto drop_column = [](std::string text, const std::string& name) {
    std::string h = text.substr(0, text.find('\n'));
    const std::size_t at = h.find("," + name);
    h.replace(at, name.size() + 1, ",unused_" + name);
    return h + text.substr(text.find('\n'));
  };
  std::string back = good;  // the fourth row's time before the third's
  {
    std::vector<std::string> lines;
    std::size_t from = 0;
    for (std::size_t at; (at = back.find('\n', from)) != std::string::npos; from = at + 1) lines.push_back(back.substr(from, at - from));
    std::swap(lines[3], lines[4]);
    back.clear();
    for (const std::string& l : lines) back += l + "\n";
  }
  const std::string half = good.substr(0, good.find('\n', good.size() / 6) + 1);
  Recording c;
  c.runs = 2;
  const std::string path_c = record(fine_series(Vector3(0.0, -0.3, -0.3), "", "examples/paths/C.yaml"), c);
  struct Bad {
    std::string name, text, args, message;
  };
  const std::vector<Bad> cases{
      {"missing.log", drop_column(good, "target_moment_0"), "", "'target_moment_0': missing column 'target_moment_0'"},
      {"back.log", back, "", ":5: 'timestamp': time"},
      {"half.log", half, "", "shorter than A1's 8.400 s"},
      {"path-c.log", path_c, "", "no stretch of the log follows A1"},
      {"good.log", good, "--location X", "unknown location 'X'"},
      {"good.log", good, "--location B --torque current", "--torque current needs 6 torque constants"},
      {"good.log", good, "--location B --repetitions 3", "--repetitions 3: the log holds 2 runs"},
  };
  for (const Bad& b : cases) {
    write_text(dir_->file(b.name), b.text);
    const auto r = run(fmt::format("compare {} --trajectory A1 --log {} {}", out(), dir_->file(b.name), b.args.empty() ? "--location B" : b.args));
    EXPECT_EQ(r.exit_code, 2) << b.name << ": " << r.err;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << b.name << ": " << r.err;
    EXPECT_EQ(snapshot(out()), before) << b.name;
  }
  // a log of another joint count: the sixth joint's columns renamed away
  std::string five = good;
  for (const char* field : {"actual_q_5", "actual_qd_5", "target_moment_5", "actual_current_5"}) five = drop_column(five, field);
  write_text(dir_->file("five.log"), five);
  const auto r = run(fmt::format("compare {} --trajectory A1 --log {} --location B", out(), dir_->file("five.log")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing column 'actual_q_5': the log has 5 joints of actual_q (actual_q_0 to actual_q_4), the robot 6"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(out()), before);
}

TEST_F(CompareCommand, AStudyWhosePathChangedSinceTheRunIsRefused) {
  TempDir d("compare-changed");
  fs::create_directories(d.file("paths"));
  fs::copy_file(source_path("examples/paths/A.yaml"), d.file("paths/A.yaml"));
  std::string study = testing::read_text(source_path("tests/data/small_study.yaml"));
  study.replace(study.find("../../examples/paths/A.yaml"), 27, "paths/A.yaml");
  write_text(d.file("study.yaml"), study);
  ASSERT_EQ(run(fmt::format("run {} --out {} -q --no-report", d.file("study.yaml"), d.file("out"))).exit_code, 0);
  write_text(d.file("paths/A.yaml"), testing::read_text(d.file("paths/A.yaml")) + "\n# edited\n");
  const auto r = run(fmt::format("compare {} --trajectory A1 --log {} --location B", d.file("out"), log("B")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("changed since the run"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d.file("out/comparison.json")));
}

}  // namespace
}  // namespace wearplace
