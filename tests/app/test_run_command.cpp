// `wearplace run` through the real binary: outputs, exit codes and the output folder's rules.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/run_binary.hpp"

namespace wearplace {
namespace {

using testing::run;
using testing::source_path;
using testing::TempDir;
using testing::write_text;

std::string study(const std::string& region) {
  return fmt::format(R"(name: run test
robot: {{urdf: ur3}}
cell:
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
trajectories:
  - {{name: A1, path: {}, speed: 0.1}}
search:
  spacing: 0.1
  region: {}
)",
                     source_path("examples/paths/A.yaml"), region);
}

TEST(RunCommand, WritesTheResultsAndSaysWhere) {
  TempDir dir("run");
  write_text(dir.file("study.yaml"), study("{min: [-0.1, 0.2, -0.4], max: [0.1, 0.4, -0.2]}"));
  const std::string out = dir.file("out");
  const testing::CommandResult r = run("run " + dir.file("study.yaml") + " --out " + out + " --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("A1: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("results: " + out), std::string::npos) << r.out;
  for (const char* f : {"results.json", "candidates.csv", "run.json", "timeseries/a1-best.csv", "timeseries/a1-worst.csv", ".wearplace-output"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  const std::string results = testing::read_text(out + "/results.json");
  EXPECT_NE(results.find("\"schema_version\": 1"), std::string::npos);
  EXPECT_EQ(results.find(dir.path().string()), std::string::npos) << "results.json holds an absolute path";
  EXPECT_NE(r.err.find("search: 27 of 27 (100 %)"), std::string::npos) << r.err;
  // run.json names the machine's CPU and its load, so that timings of runs on a shared machine can be
  // compared
  const nlohmann::json run_info = nlohmann::json::parse(testing::read_text(out + "/run.json"));
  const nlohmann::json& cpu = run_info["cpu"];
  EXPECT_EQ(cpu["logical_cpus"].get<long>(), sysconf(_SC_NPROCESSORS_CONF)) << run_info.dump();
  EXPECT_FALSE(cpu["model"].get<std::string>().empty()) << run_info.dump();
  EXPECT_TRUE(cpu["vector_extensions"].is_array()) << run_info.dump();
  EXPECT_GE(cpu["load_average_at_start"].get<double>(), 0.0) << run_info.dump();
  // a second run replaces the folder it wrote, and gives the same bytes (the time series too, made in
  // parallel)
  const std::string best = testing::read_text(out + "/timeseries/a1-best.csv"), worst = testing::read_text(out + "/timeseries/a1-worst.csv");
  const testing::CommandResult again = run("run " + dir.file("study.yaml") + " --out " + out + " --threads 1 --quiet");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(testing::read_text(out + "/results.json"), results);
  EXPECT_EQ(testing::read_text(out + "/timeseries/a1-best.csv"), best);
  EXPECT_EQ(testing::read_text(out + "/timeseries/a1-worst.csv"), worst);
  EXPECT_NE(best, worst);
  EXPECT_EQ(again.err.find("search:"), std::string::npos);
}

TEST(RunCommand, NoValidLocationExitsWithThreeAndStillWrites) {
  TempDir dir("run");
  write_text(dir.file("study.yaml"), study("{min: [3, 3, 0], max: [3.1, 3.1, 0.1]}"));
  const testing::CommandResult r = run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " --quiet");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.out.find("A1: no valid location"), std::string::npos) << r.out;
  const std::string results = testing::read_text(dir.file("out/results.json"));
  EXPECT_NE(results.find("\"valid\": 0"), std::string::npos);
  EXPECT_NE(results.find("\"unreachable\": 8"), std::string::npos) << results;
}

TEST(RunCommand, BadInputAndAForeignFolderExitWithTwoAndLeaveItAlone) {
  TempDir dir("run");
  write_text(dir.file("study.yaml"), study("{min: [-0.1, 0.2, -0.4], max: [0.1, 0.4, -0.2]}") + "simulaton: {dt: 0.01}\n");
  testing::CommandResult r = run("run " + dir.file("study.yaml") + " --out " + dir.file("out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("did you mean 'simulation'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
  // a folder of someone else's files is refused
  write_text(dir.file("study.yaml"), study("{min: [-0.1, 0.2, -0.4], max: [0.1, 0.4, -0.2]}"));
  std::filesystem::create_directories(dir.file("mine"));
  write_text(dir.file("mine/notes.txt"), "keep me");
  r = run("run " + dir.file("study.yaml") + " --out " + dir.file("mine") + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("was not written by wearplace"), std::string::npos) << r.err;
  EXPECT_EQ(testing::read_text(dir.file("mine/notes.txt")), "keep me");
  // no staging folder is left behind
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".writing"), std::string::npos) << e.path();
}

// The Newton-Euler terms are checked against Simbody's whenever a dynamics model is built: a wrong
// inertia in ours alone (an injected fault, core/fault.hpp) stops the run as a bug (exit 1), before any
// search, and the previous output stays
TEST(RunCommand, ANewtonEulerThatDisagreesWithSimbodyStopsTheRunAsABug) {
  TempDir dir("fault");
  write_text(dir.file("study.yaml"), study("{min: [-0.1, 0.2, -0.4], max: [0.1, 0.4, -0.2]}"));
  ASSERT_EQ(run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " -q --no-report").exit_code, 0);
  const std::string before = testing::read_text(dir.file("out/results.json"));
  const testing::CommandResult r =
      run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " -q --no-report", "WEARPLACE_FAULT=newton-euler-inertia");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("internal check failed: the dynamics term"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("by our Newton-Euler and"), std::string::npos) << r.err;
  EXPECT_EQ(testing::read_text(dir.file("out/results.json")), before);
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".writing"), std::string::npos) << e.path();
  // without the fault the same run passes the check
  EXPECT_EQ(run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " -q --no-report").exit_code, 0);
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

TEST(InspectCommand, ItsColumnsReproduceTheSearchsFf) {
  TempDir dir("inspect");
  write_text(dir.file("study.yaml"), study("{min: [-0.1, 0.2, -0.4], max: [0.1, 0.4, -0.2]}"));
  ASSERT_EQ(run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " --quiet").exit_code, 0);
  const nlohmann::json results = nlohmann::json::parse(testing::read_text(dir.file("out/results.json")));
  const nlohmann::json& best = results["trajectories"][0]["best"];
  const std::vector<double> p = best["position_m"];
  const testing::CommandResult r = run(fmt::format("inspect {} --trajectory A1 --at {},{},{}", dir.file("study.yaml"), p[0], p[1], p[2]));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("branch " + best["branch"].get<std::string>()), std::string::npos) << r.err;
  // W_j by the trapezoid rule over the printed power columns, normalised by the limits in results.json
  std::istringstream csv(r.out);
  std::string line;
  std::getline(csv, line);
  std::vector<double> W(6, 0.0), last(7, 0.0);
  bool first = true;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 31u);
    if (!first)
      for (int j = 0; j < 6; ++j) W[j] += 0.5 * (v[0] - last[0]) * (std::abs(v[25 + j]) + std::abs(last[1 + j]));
    last[0] = v[0];
    for (int j = 0; j < 6; ++j) last[1 + j] = v[25 + j];
    first = false;
  }
  double sum = 0;
  for (int j = 0; j < 6; ++j) {
    const double w = W[j] / (results["robot"]["joints"][j]["tau_max"].get<double>() * results["robot"]["joints"][j]["omega_max"].get<double>());
    sum += w * w;
  }
  const double ff = std::sqrt(sum / 6);
  EXPECT_NEAR(ff, best["ff"].get<double>(), 0.005 * ff);
  // a location out of reach is rejected with its reason, exit code 3
  const testing::CommandResult far = run(fmt::format("inspect {} --trajectory A1 --at 2,2,0", dir.file("study.yaml")));
  EXPECT_EQ(far.exit_code, 3);
  EXPECT_NE(far.err.find("rejected, unreachable"), std::string::npos) << far.err;
  const testing::CommandResult typo = run(fmt::format("inspect {} --trajectory A2 --at 0,0,0", dir.file("study.yaml")));
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.err.find("did you mean 'A1'"), std::string::npos) << typo.err;
}

// best.refined is a point `inspect --at` takes: its exact dynamics at every sample give the refined ff
// back within the search's interpolation error (docs/PERFORMANCE.md, dynamics_every)
TEST(InspectCommand, AtTheRefinedPointItGivesTheRefinedFf) {
  TempDir dir("inspect-refined");
  write_text(dir.file("study.yaml"), study("{min: [-0.1, 0.2, -0.4], max: [0.1, 0.4, -0.2]}"));
  ASSERT_EQ(run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " --quiet --no-report").exit_code, 0);
  const nlohmann::json results = nlohmann::json::parse(testing::read_text(dir.file("out/results.json")));
  const nlohmann::json& refined = results["trajectories"][0]["best"]["refined"];
  const std::vector<double> p = refined["position_m"];
  const double ff = refined["ff"];
  EXPECT_LT(ff, results["trajectories"][0]["best"]["ff"].get<double>());
  const testing::CommandResult r = run(fmt::format("inspect {} --trajectory A1 --at {},{},{}", dir.file("study.yaml"), p[0], p[1], p[2]));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("branch " + refined["branch"].get<std::string>()), std::string::npos) << r.err;
  const std::size_t at = r.err.find(", ff ");
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_NEAR(std::stod(r.err.substr(at + 5)), ff, 0.002 * ff) << r.err;
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// `--out out/`, `--out out/.` and `--out ./out` are one folder: one lock beside it, one commit into it
TEST(RunCommand, EverySpellingOfTheOutputFolderIsTheSameFolder) {
  TempDir dir("spelling");
  testing::write_text(dir.file("study.yaml"), study("{min: [-0.1, 0.2, -0.4], max: [0.1, 0.4, -0.2]}"));
  for (const std::string out : {"out/", "out/.", "./out", "sub/../out"}) {
    SCOPED_TRACE(out);
    const testing::CommandResult r = testing::run_in(dir.path().string(), "run study.yaml --out " + out + " --threads 2 -q --no-report");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir.file("out/results.json")));
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{".out.lock", "out", "study.yaml"}));
  }
  // "." is the folder it stands for, by its name: refused here, since it holds files wearplace did not write
  const testing::CommandResult dot = testing::run_in(dir.path().string(), "run study.yaml --out . --threads 2 -q --no-report");
  EXPECT_EQ(dot.exit_code, 2) << dot.err;
  EXPECT_NE(dot.err.find("'" + dir.path().string() + "' is not empty and was not written by wearplace"), std::string::npos) << dot.err;
}

// run --pdf where Chromium fails: the results and index.html are committed, the PDF's failure is a
// warning with exit code 6, and no partial PDF is left
TEST(RunCommand, APdfThatCannotBeMadeLosesNoResult) {
  TempDir dir("pdf");
  testing::write_text(dir.file("study.yaml"), study("{min: [-0.1, 0.2, -0.4], max: [0.1, 0.4, -0.2]}"));
  const testing::CommandResult r =
      testing::run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " --threads 2 -q --pdf", "WEARPLACE_CHROMIUM=/bin/false");
  EXPECT_EQ(r.exit_code, 6) << r.err;
  EXPECT_NE(r.err.find("'--pdf': no report.pdf: Chromium (/bin/false) could not print"), std::string::npos) << r.err;
  for (const char* f : {"results.json", "candidates.csv", "index.html"}) EXPECT_TRUE(std::filesystem::exists(dir.file(std::string("out/") + f))) << f;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/report.pdf")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/.report.pdf.partial")));
  const testing::CommandResult missing =
      testing::run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " --threads 2 -q --pdf", "WEARPLACE_CHROMIUM=/nowhere/chromium");
  EXPECT_EQ(missing.exit_code, 6) << missing.err;
  EXPECT_NE(missing.err.find("WEARPLACE_CHROMIUM=/nowhere/chromium is not an executable"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

std::vector<std::string> folder_names(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A kill at each step of the commit (WEARPLACE_FAULT, core/fault.hpp) leaves the folder's name holding
// the previous output or the new one, whole; the next run cleans up what the killed one left
TEST(RunCommand, AKillAtAnyStepOfTheCommitLeavesTheOldOrTheNewOutput) {
  TempDir dir("kill");
  testing::write_text(dir.file("study.yaml"), study("{min: [-0.1, 0.2, -0.4], max: [0.1, 0.4, -0.2]}"));
  const std::string base = "run " + dir.file("study.yaml") + " --threads 2 -q --no-report --out ";
  ASSERT_EQ(testing::run(base + dir.file("old") + " --spacing 0.2").exit_code, 0);
  ASSERT_EQ(testing::run(base + dir.file("new")).exit_code, 0);
  const std::string old_results = testing::read_text(dir.file("old/results.json")), new_results = testing::read_text(dir.file("new/results.json"));
  ASSERT_NE(old_results, new_results);
  const std::vector<std::pair<std::string, std::string>> steps = {
      {"kill-before-commit", old_results}, {"kill-after-swap", new_results}, {"kill-while-removing-the-previous", new_results}};
  for (const auto& [fault, expected] : steps) {
    SCOPED_TRACE(fault);
    std::filesystem::remove_all(dir.file("out"));
    ASSERT_EQ(testing::run(base + dir.file("out") + " --spacing 0.2").exit_code, 0);
    const testing::CommandResult killed = testing::run(base + dir.file("out"), "WEARPLACE_FAULT=" + fault);
    EXPECT_TRUE(killed.exit_code == -1 || killed.exit_code == 137) << killed.exit_code << killed.err;
    EXPECT_EQ(testing::read_text(dir.file("out/results.json")), expected);
    EXPECT_TRUE(std::filesystem::exists(dir.file("out/candidates.csv")));
    // the next run: the dead run's staging folder (the previous output, after the swap) is removed
    const testing::CommandResult next = testing::run(base + dir.file("out"));
    ASSERT_EQ(next.exit_code, 0) << next.err;
    EXPECT_EQ(testing::read_text(dir.file("out/results.json")), new_results);
    for (const std::string& name : folder_names(dir.path())) EXPECT_EQ(name.find(".writing"), std::string::npos) << name;
  }
}

// Ctrl-C after the search, before the report and the commit: exit 130, the previous output as it was
TEST(RunCommand, AnInterruptAfterTheSearchKeepsThePreviousOutput) {
  TempDir dir("interrupt");
  testing::write_text(dir.file("study.yaml"), study("{min: [-0.1, 0.2, -0.4], max: [0.1, 0.4, -0.2]}"));
  const std::string base = "run " + dir.file("study.yaml") + " --threads 2 -q --out " + dir.file("out");
  ASSERT_EQ(testing::run(base + " --spacing 0.2").exit_code, 0);
  const std::string before = testing::read_text(dir.file("out/results.json"));
  const testing::CommandResult r = testing::run(base, "WEARPLACE_FAULT=interrupt-before-report");
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted: nothing was written"), std::string::npos) << r.err;
  EXPECT_EQ(testing::read_text(dir.file("out/results.json")), before);
  EXPECT_EQ(folder_names(dir.path()), (std::vector<std::string>{".out.lock", "out", "study.yaml"}));
}

}  // namespace
}  // namespace wearplace
