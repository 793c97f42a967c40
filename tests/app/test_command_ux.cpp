// The command a user meets, through the real binary: validate, init, the embedded default study,
// Ctrl-C, the progress on a terminal, the one-writer lock and nightly --timestamped --keep.

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "app/run_binary.hpp"
#include "io/json_reader.hpp"

namespace wearplace {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::run;
using testing::source_path;
using testing::TempDir;
using testing::write_text;

// a shell script in `cwd` with all its output captured; $W is the binary
testing::CommandResult run_script(const std::string& cwd, const std::string& script) {
  TempDir logs("script");
  const std::string cmd = fmt::format("cd '{}' && {{ W='{}'; {}; }} >{} 2>{}", cwd, WEARPLACE_BINARY, script, logs.file("out"), logs.file("err"));
  const int status = std::system(cmd.c_str());
  testing::CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(logs.file("out"));
  r.err = read_text(logs.file("err"));
  return r;
}

TEST(Validate, PrintsWhatItUnderstoodAndAnEstimate) {
  const testing::CommandResult r = run("validate " + source_path("examples/ur3-paper/study.yaml") + " --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* expected : {"robot: ur3 (builtin:ur3), 6 joints", "shoulder_pan_joint", "tau_max      56 N m", "stand", "A1         length 0.8 m",
                               "226005 points", "226005 candidates", "estimate: about", "on 2 threads", "valid: the study loads"})
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
}

TEST(Validate, ListsEveryProblemWithFileLineAndKey) {
  TempDir dir("validate");
  write_text(dir.file("study.yaml"), "name: broken\nrobot: {urdf: ur3}\ntrajectories:\n  - {name: A1, path: nowhere.yaml, speeed: 0.1}\nsearch: {spacing: -1}\n");
  const testing::CommandResult r = run("validate " + dir.file("study.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("study.yaml:4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("speeed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'speed'"), std::string::npos) << r.err;
}

TEST(Init, WritesAStarterThatRunsAndGivesAReport) {
  TempDir dir("init");
  const testing::CommandResult r = run("init " + dir.file("cell"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"study.yaml", "path.yaml", "cell.yaml"}) EXPECT_TRUE(fs::exists(dir.file(std::string("cell/") + f))) << f;
  EXPECT_NE(r.out.find("wearplace run"), std::string::npos);
  const testing::CommandResult again = run("init " + dir.file("cell"));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("exists already"), std::string::npos) << again.err;
  ASSERT_EQ(run("validate " + dir.file("cell/study.yaml") + " --no-estimate").exit_code, 0);
  const testing::CommandResult ran = run("run " + dir.file("cell/study.yaml") + " --out " + dir.file("out") + " --quiet --threads 2");
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_NE(ran.out.find("reference"), std::string::npos) << ran.out;
  EXPECT_TRUE(fs::exists(dir.file("out/index.html")));
  // --robot goes into the study
  ASSERT_EQ(run("init " + dir.file("other") + " --robot my_arm.urdf").exit_code, 0);
  EXPECT_NE(read_text(dir.file("other/study.yaml")).find("urdf: my_arm.urdf"), std::string::npos);
}

TEST(DefaultStudy, RunWithoutAStudyRunsThePaperStudyAndCtrlCStopsIt) {
  TempDir dir("default");
  // SIGINT once its progress shows (within 60 s; on a loaded machine a fixed delay could come before
  // the search starts): the embedded study takes minutes, and stops cleanly with 130
  const testing::CommandResult r = run_script(dir.path().string(),
                                              "$W run 2>err & pid=$!; for i in $(seq 600); do grep -q 226005 err && break; sleep 0.1; done; "
                                              "kill -INT $pid; wait $pid; code=$?; cat err >&2; exit $code");
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_NE(r.err.find("running the embedded default, the paper's UR3 study"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("226005"), std::string::npos) << r.err;  // its progress
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("reports/ur3-paper-study/results.json")));
  for (const auto& e : fs::directory_iterator("/tmp")) EXPECT_EQ(e.path().filename().string().rfind("wearplace-default-", 0) == 0 && fs::is_empty(e.path()), false);
}

// `wearplace` alone runs nothing: a short usage with every command, and where the paper study is
TEST(Usage, NoArgumentsPrintsTheCommandsAndHowToRunThePaperStudy) {
  const testing::CommandResult r = run("");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("usage: wearplace COMMAND", 0), 0u) << r.out;
  for (const char* command : {"torques", "path", "cell", "run", "report", "diff", "init", "validate", "inspect"})
    EXPECT_NE(r.out.find(fmt::format("\n  {} ", command)), std::string::npos) << command << "\n" << r.out;
  EXPECT_NE(r.out.find("`wearplace run` runs the paper's UR3 study"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");
}

TEST(Usage, HelpNamesACommandsOptionsWithPlaceholdersThatNameTheThing) {
  const testing::CommandResult r = run("help run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line : {"--out DIR", "--threads N", "--spacing M", "--fail-on-change PCT", "--keep N", "-q,--quiet"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  for (const char* type : {"TEXT", "FLOAT", "INT", "NONNEGATIVE"}) EXPECT_EQ(r.out.find(type), std::string::npos) << type << "\n" << r.out;
  EXPECT_EQ(run("help").exit_code, 0);
  const testing::CommandResult bad = run("help ruin");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("error: no command 'ruin' (did you mean 'run'?)"), std::string::npos) << bad.err;
}

TEST(Usage, OptionErrorsStartWithErrorAndSuggestTheNearestOption) {
  const testing::CommandResult r = run("run " + source_path("tests/data/small_study.yaml") + " --threds 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("error: unknown option '--threds' for `wearplace run` (did you mean '--threads'?)", 0), 0u) << r.err;
  const testing::CommandResult keep = run("run --keep -1");
  EXPECT_EQ(keep.exit_code, 2);
  EXPECT_EQ(keep.err.rfind("error: --keep: '-1' is not a number of 0 or more", 0), 0u) << keep.err;
  for (const char* spacing : {"0", "-0.1", "nan", "0.0001"}) {
    const testing::CommandResult bad = run("run " + source_path("tests/data/small_study.yaml") + " --spacing " + spacing + " -q --no-report");
    EXPECT_EQ(bad.exit_code, 2) << spacing;
    EXPECT_EQ(bad.err.rfind("error: ", 0), 0u) << bad.err;
    EXPECT_NE(bad.err.find("spacing"), std::string::npos) << bad.err;
  }
  const testing::CommandResult missing = run("inspect " + source_path("tests/data/small_study.yaml"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err.rfind("error: ", 0), 0u) << missing.err;
  EXPECT_NE(missing.err.find("`wearplace help inspect`"), std::string::npos) << missing.err;
}

// the run's lines as a log reads them: one thread in the singular, "done" at 100 % (never "? left"),
// imp_WB and imp_AB explained, each loading note once
TEST(Usage, ARunSaysOneThreadAndDoneAndExplainsTheImprovements) {
  TempDir dir("words");
  const testing::CommandResult r = run("run " + source_path("examples/workcell/study.yaml") + " -q --threads 1 --no-report --out " + dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("s on 1 thread\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  imp_WB: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  imp_AB: "), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("search:"), std::string::npos) << "-q shows no progress: " << r.err;
  const std::string note = "object 'fixture' (obstacle, stl)";
  const std::size_t first = r.err.find(note);
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(note, first + 1), std::string::npos) << "a loading note printed twice:\n" << r.err;
  const testing::CommandResult logged = run("run " + source_path("examples/workcell/study.yaml") + " --threads 2 --no-report --out " + dir.file("out"));
  ASSERT_EQ(logged.exit_code, 0) << logged.err;
  EXPECT_NE(logged.err.find("(100 %)"), std::string::npos) << logged.err;
  EXPECT_NE(logged.err.find(", done\n"), std::string::npos) << logged.err;
  EXPECT_EQ(logged.err.find("? left"), std::string::npos) << logged.err;
}

// On a terminal the progress is a bar redrawn in place on stderr; it ends its line before the summary
// (stdout, the same terminal) starts. `script` (util-linux, in every Debian) gives the run a terminal.
TEST(Progress, OnATerminalTheBarEndsItsLineBeforeTheSummary) {
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "SKIPPED: no `script` to give the run a terminal";
  TempDir dir("tty");
  const testing::CommandResult r = run_script(
      dir.path().string(), fmt::format("script -qec \"$W run {} --out out --no-report --threads 2\" /dev/null | tr '\\r' '\\n'",
                                       source_path("tests/data/small_study.yaml")));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  ASSERT_NE(r.out.find("search ["), std::string::npos) << "no progress bar: " << r.out;  // the terminal's bar
  const std::size_t summary = r.out.find("study '");
  ASSERT_NE(summary, std::string::npos) << r.out;
  EXPECT_TRUE(summary == 0 || r.out[summary - 1] == '\n') << "the summary shares the bar's line:\n" << r.out;
}

TEST(Interrupt, CtrlCDuringARunLeavesThePreviousOutput) {
  TempDir dir("interrupt");
  const std::string out = dir.file("out");
  ASSERT_EQ(run("run " + source_path("tests/data/small_study.yaml") + " --out " + out + " --quiet --threads 2").exit_code, 0);
  const std::string results = read_text(out + "/results.json"), report = read_text(out + "/index.html");
  const testing::CommandResult r = run_script(dir.path().string(), fmt::format("$W run {} --spacing 0.05 --out {} --threads 2 & pid=$!; sleep 2; kill -INT $pid; wait $pid",
                                                                  source_path("examples/ur3-paper/study.yaml"), out));
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_EQ(read_text(out + "/results.json"), results);
  EXPECT_EQ(read_text(out + "/index.html"), report);
  for (const auto& e : fs::directory_iterator(dir.path())) EXPECT_EQ(e.path().filename().string().find(".writing-"), std::string::npos) << e.path();
}

TEST(Lock, ASecondWriterOfOneFolderIsRefused) {
  TempDir dir("lock");
  const std::string out = dir.file("out");
  const testing::CommandResult r = run_script(
      dir.path().string(), fmt::format("$W run {0} --spacing 0.05 --out {1} --quiet & pid=$!; sleep 1; $W run {0} --spacing 0.1 --out {1} --quiet; code=$?; "
                              "kill -INT $pid; wait $pid; exit $code",
                              source_path("examples/ur3-paper/study.yaml"), out));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("another wearplace run (pid"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is writing"), std::string::npos) << r.err;
}

TEST(Nightly, TimestampedRunsKeepTheNewestN) {
  TempDir dir("keep");
  const std::string base = dir.file("nightly");
  for (int i = 0; i < 3; ++i) {
    const testing::CommandResult r = run("run " + source_path("tests/data/small_study.yaml") + " --out " + base + " --timestamped --keep 2 --no-report --threads 2");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    if (i == 2) {
      EXPECT_NE(r.err.find("removed the old run"), std::string::npos) << r.err;
    }
  }
  std::vector<std::string> runs;
  for (const auto& e : fs::directory_iterator(base))
    if (e.is_directory() && !e.is_symlink()) runs.push_back(e.path().filename().string());
  std::sort(runs.begin(), runs.end());
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(fs::read_symlink(fs::path(base) / "latest").string(), runs.back());
}

TEST(ExitCodes, AnOutputThatCannotBeWrittenIs4) {
  TempDir dir("exit4");
  write_text(dir.file("plain-file"), "not a folder\n");
  // a folder under a plain file cannot be made, whoever runs the test (root included)
  const std::string out = dir.file("plain-file/out");
  const testing::CommandResult r = run("run " + source_path("tests/data/small_study.yaml") + " --out " + out + " --quiet");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("plain-file"), std::string::npos) << r.err;
  ASSERT_EQ(run("run " + source_path("tests/data/small_study.yaml") + " --out " + dir.file("ok") + " --quiet --no-report").exit_code, 0);
  const testing::CommandResult rep = run("report " + dir.file("ok") + " --out " + out);
  EXPECT_EQ(rep.exit_code, 4) << rep.err;
  const testing::CommandResult in = run("init " + out);
  EXPECT_EQ(in.exit_code, 4) << in.err;
}

std::string study_with_post(const std::string& post_xyz) {
  return fmt::format(R"(name: moved post
robot: {{urdf: ur3}}
cell:
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
    - {{name: post, box: [0.12, 0.12, 2.0], xyz: {}}}
trajectories:
  - {{name: A1, path: {}, speed: 0.1}}
search:
  spacing: 0.1
  region: {{min: [-0.3, -0.3, -0.3], max: [0.3, 0.3, 0.0]}}
)",
                     post_xyz, source_path("examples/paths/A.yaml"));
}

TEST(Diff, AMovedObstacleMovesTheBestLocationAndSaysSo) {
  TempDir dir("diff");
  write_text(dir.file("far.yaml"), study_with_post("[3, 3, 0]"));
  ASSERT_EQ(run("run " + dir.file("far.yaml") + " --out " + dir.file("a") + " --quiet --threads 2").exit_code, 0);
  // the post moved to where the best location was (the region holds near-ties, so read it)
  const io::Json& best = io::read_json_file(dir.file("a/results.json"))["trajectories"][0]["best"];
  const std::vector<double> b = best["position_m"].numbers();
  ASSERT_EQ(b.size(), 3u);
  write_text(dir.file("near.yaml"), study_with_post(fmt::format("[{}, {}, {}]", b[0], b[1], b[2])));
  ASSERT_EQ(run("run " + dir.file("near.yaml") + " --out " + dir.file("b") + " --quiet --threads 2").exit_code, 0);
  const testing::CommandResult d = run("diff " + dir.file("a") + " " + dir.file("b"));
  EXPECT_EQ(d.exit_code, 0) << d.err;
  EXPECT_NE(d.out.find(fmt::format("* A1: best location moved: ({:.3f}, {:.3f}, {:.3f}) m floor {} -> ", b[0], b[1], b[2],
                                   best["branch"].str())),
            std::string::npos)
      << d.out;
  EXPECT_NE(d.out.find("* task: best location moved"), std::string::npos) << d.out;
  EXPECT_EQ(run("diff " + dir.file("a") + " " + dir.file("b") + " --fail-on-change 50").exit_code, 5);
  const testing::CommandResult same = run("diff " + dir.file("a") + " " + dir.file("a") + " --fail-on-change 0");
  EXPECT_EQ(same.exit_code, 0) << same.out;
  EXPECT_NE(same.out.find("nothing changed"), std::string::npos) << same.out;
  // a run that replaces a folder compares itself with it: exit 5 beyond --fail-on-change, and the report says what changed
  ASSERT_EQ(run("run " + dir.file("far.yaml") + " --out " + dir.file("c") + " --quiet --threads 2").exit_code, 0);
  const testing::CommandResult r = run("run " + dir.file("near.yaml") + " --out " + dir.file("c") + " --quiet --threads 2 --fail-on-change 1");
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.out.find("best location moved"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("--fail-on-change 1 %"), std::string::npos) << r.err;
  const std::string html = read_text(dir.file("c/index.html"));
  EXPECT_NE(html.find("Changes since the run of"), std::string::npos);
  EXPECT_NE(html.find("best location moved"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir.file("c/results.json")));  // written all the same
}

}  // namespace
}  // namespace wearplace
