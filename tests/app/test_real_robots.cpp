// Real robots from public description packages (tests/data/robots/SOURCES.md), through the binary as a
// user runs them: each loads, a small study finds valid locations, and `inspect` at the best one
// recomputes its ff (exact dynamics at every sample) within 0.5 %. Masses and limits the files lack come
// from the study (robot.links, robot.limits); their values here are illustrative, not the vendors'.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <tuple>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/run_binary.hpp"
#include "real_robots.hpp"

namespace wearplace {
namespace {

using testing::run;
using testing::source_path;
using testing::TempDir;
using testing::write_text;

struct RobotCase {
  std::string name, robot, region;
  std::string simulation = "";
};

std::string study_of(const RobotCase& c) {
  return fmt::format(R"(name: {}
robot:
{}
cell:
  objects:
    - {{name: stand, plane: true, role: mount, follows_base: true}}
trajectories:
  - {{name: A1, path: {}, speed: 0.1}}
search:
  spacing: 0.1
  region: {}
{}
)",
                     c.name, c.robot, source_path("examples/paths/A.yaml"), c.region, c.simulation);
}

std::string robots(const std::string& file) { return source_path("tests/data/robots/" + file); }

// a robot section of tests/real_robots.hpp without its "robot:" line (study_of writes it)
std::string without_header(const std::string& section) {
  std::string body = section.substr(section.find('\n') + 1);
  while (!body.empty() && body.back() == '\n') body.pop_back();
  return body;
}

const std::vector<RobotCase>& cases() {
  static const std::vector<RobotCase> all = {
      {"ur5", fmt::format("  urdf: {}\n  package_paths: [{}]", robots("example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"), robots("")),
       "{min: [-0.4, -0.5, -0.7], max: [0.0, -0.1, -0.3]}"},
      {"irb2400",
       fmt::format("  urdf: {}\n  package_paths: [{}]\n"
                   "  limits: {{tau_max: {{joint_1: 1500, joint_2: 1500, joint_3: 700, joint_4: 150, joint_5: 150, joint_6: 80}}}}\n"
                   "  links:\n"
                   "    link_1: {{mass: 90, com: [0.05, 0, 0.3], inertia: [4, 4, 3, 0, 0, 0]}}\n"
                   "    link_2: {{mass: 40, com: [0, 0, 0.35], inertia: [2, 2, 0.3, 0, 0, 0]}}\n"
                   "    link_3: {{mass: 40, com: [0.1, 0, 0.1], inertia: [0.6, 0.8, 0.6, 0, 0, 0]}}\n"
                   "    link_4: {{mass: 15, com: [0.25, 0, 0], inertia: [0.05, 0.3, 0.3, 0, 0, 0]}}\n"
                   "    link_5: {{mass: 5, com: [0.02, 0, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0]}}\n"
                   "    link_6: {{mass: 1, com: [0.01, 0, 0], inertia: [0.001, 0.001, 0.001, 0, 0, 0]}}",
                   robots("abb_irb2400_support/urdf/irb2400.urdf"), robots("")),
       "{min: [-0.2, -0.7, -1.8], max: [0.2, -0.3, -1.4]}"},
      {"kr16",
       fmt::format("  urdf: {}\n  package_paths: [{}]\n"
                   "  limits: {{tau_max: {{joint_a1: 1000, joint_a2: 1000, joint_a3: 500, joint_a4: 100, joint_a5: 100, joint_a6: 60}}}}",
                   robots("kuka_kr16_support/urdf/kr16_2.urdf"), robots("")),
       "{min: [-0.6, 0.8, -0.4], max: [-0.2, 1.2, 0.0]}"},
      {"lrmate200id",
       fmt::format("  urdf: {}\n"
                   "  limits: {{tau_max: {{joint_1: 100, joint_2: 100, joint_3: 50, joint_4: 12, joint_5: 12, joint_6: 6}}}}\n"
                   "  links:\n"
                   "    link_1: {{mass: 8, com: [0, 0, -0.1], inertia: [0.1, 0.1, 0.08, 0, 0, 0]}}\n"
                   "    link_2: {{mass: 6, com: [0, 0, 0.16], inertia: [0.08, 0.08, 0.01, 0, 0, 0]}}\n"
                   "    link_3: {{mass: 3, com: [0.05, 0, 0.02], inertia: [0.01, 0.02, 0.02, 0, 0, 0]}}\n"
                   "    link_4: {{mass: 2, com: [0.15, 0, 0], inertia: [0.003, 0.02, 0.02, 0, 0, 0]}}\n"
                   "    link_5: {{mass: 0.8, com: [0.02, 0, 0], inertia: [0.001, 0.001, 0.001, 0, 0, 0]}}\n"
                   "    link_6: {{mass: 0.2, com: [0.01, 0, 0], inertia: [0.0002, 0.0002, 0.0002, 0, 0, 0]}}",
                   robots("fanuc_lrmate200id_support/urdf/lrmate200id.urdf")),
       "{min: [-0.2, 0.1, 0.0], max: [0.2, 0.5, 0.4]}", "simulation: {collisions: false}  # (no meshes kept for this arm)"},
      // 7-axis arms: the Panda with its redundancy's default (joint 3 at 7 values), the iiwa at given values
      {"panda", without_header(testing::panda_robot()), "{min: [-0.2, -0.1, -1.0], max: [0.2, 0.3, -0.6]}"},
      {"iiwa14", without_header(testing::iiwa14_robot("  redundancy: {free_joint: joint_a3, values_deg: [-30, 0, 30]}")),
       "{min: [-0.3, -0.1, -1.0], max: [0.3, 0.5, -0.5]}"},
  };
  return all;
}

TEST(RealRobots, EachFindsValidLocationsAndInspectReproducesTheBest) {
  for (const RobotCase& c : cases()) {
    SCOPED_TRACE(c.name);
    TempDir dir("robot");
    write_text(dir.file("study.yaml"), study_of(c));
    const testing::CommandResult r = run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " -q --no-report --threads 2");
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const nlohmann::json results = nlohmann::json::parse(testing::read_text(dir.file("out/results.json")));
    const nlohmann::json& t = results["trajectories"][0];
    ASSERT_GT(t["valid"].get<long>(), 0) << r.out;
    if (c.name == "iiwa14" || c.name == "panda") {
      // a 7-axis arm: its free joint and values in results.json, its best branch named with the value held
      const nlohmann::json& red = results["robot"]["redundancy"];
      EXPECT_EQ(red["joint"].get<int>(), 3);
      EXPECT_EQ(red["names"].size(), c.name == "iiwa14" ? 3u : 7u);
      EXPECT_EQ(t["best"]["branch"].get<std::string>().substr(0, 3), "j3=");
      EXPECT_EQ(t["best"]["w"].size(), 7u);
      EXPECT_EQ(t["best"]["w"][2].get<double>(), 0.0);
    } else {
      EXPECT_FALSE(results["robot"].contains("redundancy"));
    }
    const std::vector<double> p = t["best"]["position_m"].get<std::vector<double>>();
    const double ff = t["best"]["ff"].get<double>();
    const testing::CommandResult inspected =
        run(fmt::format("inspect {} --trajectory A1 --at {},{},{} --branch {}", dir.file("study.yaml"), p[0], p[1], p[2], t["best"]["branch"].get<std::string>()));
    ASSERT_EQ(inspected.exit_code, 0) << inspected.err;
    const std::size_t at = inspected.err.find(", ff ");
    ASSERT_NE(at, std::string::npos) << inspected.err;
    const double ff_inspect = std::stod(inspected.err.substr(at + 5));
    EXPECT_NEAR(ff_inspect, ff, 0.005 * ff) << inspected.err;
  }
}

// A 7-axis arm under every branch policy: best, all, and a list of (held value, branch) names, each
// exit 0 with the same best location where the list holds its branch; inspect refuses a branch name
// that is none of the arm's, with the names it has
TEST(RealRobots, ASevenAxisArmRunsUnderEveryBranchPolicy) {
  const RobotCase& iiwa = cases()[5];
  ASSERT_EQ(iiwa.name, "iiwa14");
  TempDir dir("policies");
  std::map<std::string, nlohmann::json> best;
  for (const std::string policy : {"best", "all", "[j3=0/BDN, j3=+30/n0, j3=-30/n1]"}) {
    SCOPED_TRACE(policy);
    RobotCase c = iiwa;
    c.simulation = "  branches: " + policy;  // (the last lines of the search section)
    write_text(dir.file("study.yaml"), study_of(c));
    const testing::CommandResult r = run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " -q --no-report --threads 2");
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    best[policy] = nlohmann::json::parse(testing::read_text(dir.file("out/results.json")))["trajectories"][0]["best"];
  }
  EXPECT_EQ(best["best"], best["all"]);
  EXPECT_EQ(best["best"]["branch"], "j3=0/BDN");
  // (off the grid the list leaves out branches that win there: the refined points differ)
  for (auto* b : {&best["[j3=0/BDN, j3=+30/n0, j3=-30/n1]"], &best["best"]}) b->erase("refined");
  EXPECT_EQ(best["[j3=0/BDN, j3=+30/n0, j3=-30/n1]"], best["best"]);
  write_text(dir.file("study.yaml"), study_of(iiwa));
  const testing::CommandResult wrong = run("inspect " + dir.file("study.yaml") + " --trajectory A1 --at 0,0.2,-0.8 --branch j3=+45/n0");
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_NE(wrong.err.find("error: '--branch': no branch 'j3=+45/n0' for this robot: its names start with the held joint's value (the prefixes: "
                           "'j3=-30/', 'j3=0/', 'j3=+30/'"),
            std::string::npos)
      << wrong.err;
}

// The UR5 on the paper's stand plane: its shoulder housing reaches below the base plane in every pose,
// so it may touch the stand (sampled as the self-collision list is); given, touch_links replaces that
TEST(RealRobots, TheMountCarriesTheLinksThatStandOnIt) {
  const RobotCase& ur5 = cases()[0];
  TempDir dir("mount");
  write_text(dir.file("study.yaml"), study_of(ur5));
  const testing::CommandResult v = run("validate " + dir.file("study.yaml") + " --no-estimate");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  // the base casting stands in the stand; the shoulder's mesh never reaches it (its capsule did, in
  // every pose, and took the shoulder off the stand's list)
  EXPECT_NE(v.out.find("may touch it: base_link (touching in every sampled pose)"), std::string::npos) << v.out;
  // the root link alone, given: the same, and the search finds valid locations
  std::string root_only = study_of(ur5);
  root_only.replace(root_only.find("follows_base: true}"), 19, "follows_base: true, touch_links: [base_link]}");
  write_text(dir.file("root_only.yaml"), root_only);
  const testing::CommandResult r = run("run " + dir.file("root_only.yaml") + " --out " + dir.file("out") + " -q --no-report --threads 2");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  // no link at all may touch it: the base casting collides with the stand at every candidate
  std::string none = study_of(ur5);
  none.replace(none.find("follows_base: true}"), 19, "follows_base: true, touch_links: []}");
  write_text(dir.file("none.yaml"), none);
  const testing::CommandResult n = run("run " + dir.file("none.yaml") + " --out " + dir.file("out_none") + " -q --no-report --threads 2");
  EXPECT_EQ(n.exit_code, 3) << n.out << n.err;
  EXPECT_NE(n.out.find("A1: no valid location"), std::string::npos) << n.out;
  // and the run says which link, with what to do
  EXPECT_NE(n.out.find("candidates rejected for a collision"), std::string::npos) << n.out;
  EXPECT_NE(n.out.find("collide the same way: base_link with 'stand'; if the link stands on that object by design, list it in the "
                       "object's touch_links"),
            std::string::npos)
      << n.out;
  // validate says so too, from the candidates of its estimate
  const testing::CommandResult nv = run("validate " + dir.file("none.yaml"));
  EXPECT_NE(nv.out.find("rejected for a collision, 115 collide the same way: base_link with 'stand'"), std::string::npos) << nv.out;
  std::string wrong = study_of(ur5);
  wrong.replace(wrong.find("follows_base: true}"), 19, "follows_base: true, touch_links: [shoulder]}");
  write_text(dir.file("wrong.yaml"), wrong);
  const testing::CommandResult w = run("validate " + dir.file("wrong.yaml") + " --no-estimate");
  EXPECT_EQ(w.exit_code, 2);
  EXPECT_NE(w.err.find("touch_links: no link 'shoulder' on the robot (did you mean 'shoulder_link'?)"), std::string::npos) << w.err;
}

// A rating far below what the path needs (the UR5's shoulder lift at 1 N m) is named after the search,
// with the joint and how many valid locations peak above it; the robot's data checks are in results.json
TEST(RealRobots, ATauMaxBelowWhatThePathNeedsIsAWarningAndTheDataChecksAreInTheResults) {
  RobotCase weak = cases()[0];
  weak.robot += "\n  limits: {tau_max: {shoulder_lift_joint: 1}}";
  TempDir dir("weak");
  write_text(dir.file("study.yaml"), study_of(weak));
  const testing::CommandResult r = run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " -q --no-report --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("'robot.limits.tau_max.shoulder_lift_joint': A1: joint shoulder_lift_joint's peak torque is above its tau_max "
                       "(1 N m) at 64 of 64 valid locations"),
            std::string::npos)
      << r.err;
  const nlohmann::json results = nlohmann::json::parse(testing::read_text(dir.file("out/results.json")));
  bool wrist = false, torque = false;
  for (const auto& w : results["robot"]["warnings"]) {
    wrist = wrist || w.get<std::string>().find("link 'wrist_1_link': its inertia") != std::string::npos;
    torque = torque || w.get<std::string>().find("joint shoulder_lift_joint's peak torque is above its tau_max") != std::string::npos;
  }
  EXPECT_TRUE(wrist) << results["robot"]["warnings"].dump();
  EXPECT_TRUE(torque) << results["robot"]["warnings"].dump();
  EXPECT_FALSE(results["robot"]["collision"]["unchecked_pairs"].empty());
}

// A robot file as ROS-Industrial ships it (no masses, effort="0", no meshes found): every problem in
// one run, each with the URDF's line; a chain of 8 joints is refused with the way to lock one
TEST(RealRobots, WhatARobotLacksIsListedAtOnceAndAnEightAxisChainIsRefusedCleanly) {
  TempDir dir("lacks");
  RobotCase bare{"bare", fmt::format("  urdf: {}", robots("abb_irb2400_support/urdf/irb2400.urdf")), "{min: [0, 0, 0], max: [0, 0, 0]}"};
  write_text(dir.file("study.yaml"), study_of(bare));
  const testing::CommandResult r = run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("error: 19 problems:"), std::string::npos) << r.err;  // 6 masses, 6 limits, 7 meshes
  EXPECT_NE(r.err.find("irb2400.urdf:46: 'link_1': the moving link 'link_1' carries no mass"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("irb2400.urdf:204: 'joint_6 <limit>': effort 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'link_2 <collision>': link 'link_2': collision mesh 'package://abb_irb2400_support/meshes/irb2400/collision/link_2_whole.stl' could not be found"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
  // the Panda to a finger: 8 movable joints, one more than a held joint can make 6
  RobotCase finger{"finger",
                   fmt::format("  urdf: {}\n  tip: panda_leftfinger\n  locked_joints: {{panda_finger_joint2: {{value_m: 0.02}}}}",
                               robots("example-robot-data/robots/panda_description/urdf/panda.urdf")),
                   "{min: [0, 0, 0], max: [0, 0, 0]}"};
  write_text(dir.file("finger.yaml"), study_of(finger));
  const testing::CommandResult eight = run("run " + dir.file("finger.yaml") + " --out " + dir.file("out") + " -q");
  EXPECT_EQ(eight.exit_code, 2) << eight.err;
  EXPECT_NE(eight.err.find("has 8 movable joints"), std::string::npos) << eight.err;
  EXPECT_NE(eight.err.find("lock the joints beyond 7 with robot.locked_joints"), std::string::npos) << eight.err;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".writing"), std::string::npos) << e.path();
}

// A run that died leaves its staging folder; the next run into the same folder removes it and says so
TEST(RunCommand, AStagingFolderOfADeadRunIsRemovedByTheNext) {
  TempDir dir("stale");
  const RobotCase& ur5 = cases()[0];
  write_text(dir.file("study.yaml"), study_of(ur5));
  std::filesystem::create_directories(dir.file(".out.writing-999999999-deadbeef/timeseries"));
  write_text(dir.file(".out.writing-999999999-deadbeef/results.json"), "half");
  const testing::CommandResult r = run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " -q --no-report --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file(".out.writing-999999999-deadbeef")));
  EXPECT_NE(r.err.find("removed '" + dir.file(".out.writing-999999999-deadbeef") + "', left by a run that did not finish"), std::string::npos) << r.err;
  // a previous output moved aside by a commit that was cut short comes back before the new run replaces it
  std::filesystem::rename(dir.file("out"), dir.file(".out.writing-999999998-cafe.old"));
  const testing::CommandResult again = run("run " + dir.file("study.yaml") + " --out " + dir.file("out") + " -q --no-report --threads 2");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("restored the previous output"), std::string::npos) << again.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/results.json")));
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".writing"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace wearplace

namespace wearplace {
namespace {

// rows of candidates.csv by (trajectory, candidate): status, branch and ff
std::map<std::pair<std::string, std::string>, std::tuple<std::string, std::string, double>> candidate_rows(const std::string& file) {
  std::istringstream in(testing::read_text(file));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  auto col = [&](const char* name) { return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin()); };
  const std::size_t ct = col("trajectory"), cc = col("candidate"), cs = col("status"), cb = col("branch"), cf = col("ff");
  std::map<std::pair<std::string, std::string>, std::tuple<std::string, std::string, double>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    for (std::stringstream r(line); std::getline(r, line, ',');) cells.push_back(line);
    if (cells.size() < header.size()) cells.resize(header.size());
    rows[{cells[ct], cells[cc]}] = {cells[cs], cells[cb], cells[cs] == "valid" ? std::stod(cells[cf]) : 0.0};
  }
  return rows;
}

// simulation.dynamics: simbody computes every dynamics sample's terms through Simbody itself: the same
// statuses and branches, ff within 1e-9 relative of the checked Newton-Euler's, on the example studies
// and on every real robot
TEST(DynamicsEngine, SimbodyInTheSearchGivesTheNewtonEulersWear) {
  std::vector<std::pair<std::string, std::string>> studies;  // name, text (absolute paths)
  std::string paper = testing::read_text(source_path("examples/ur3-paper/study.yaml"));
  for (std::size_t at = paper.find("../paths/"); at != std::string::npos; at = paper.find("../paths/")) paper.replace(at, 9, source_path("examples/paths/"));
  paper.replace(paper.find("spacing: 0.03"), 13, "spacing: 0.1");
  studies.push_back({"paper", paper});
  std::string cell = testing::read_text(source_path("examples/workcell/study.yaml"));
  cell.replace(cell.find("../../assets/"), 13, source_path("assets/"));
  for (std::size_t at = cell.find("path: edge.yaml"); at != std::string::npos; at = cell.find("path: edge.yaml")) cell.replace(at, 15, "path: " + source_path("examples/workcell/edge.yaml"));
  studies.push_back({"workcell", cell});
  for (const RobotCase& c : cases()) studies.push_back({c.name, study_of(c)});
  for (const auto& [name, text] : studies) {
    SCOPED_TRACE(name);
    TempDir dir("engine");
    write_text(dir.file("newton-euler.yaml"), text);
    std::string simbody = text;
    if (const std::size_t at = simbody.find("simulation: {"); at != std::string::npos)
      simbody.insert(at + 13, "dynamics: simbody, ");
    else if (const std::size_t block = simbody.find("\nsimulation:\n"); block != std::string::npos)
      simbody.insert(block + 13, "  dynamics: simbody\n");
    else
      simbody += "\nsimulation: {dynamics: simbody}\n";
    write_text(dir.file("simbody.yaml"), simbody);
    for (const char* engine : {"newton-euler", "simbody"})
      ASSERT_EQ(run(fmt::format("run {}/{}.yaml --out {}/{} -q --no-report --threads 2", dir.path().string(), engine, dir.path().string(), engine)).exit_code, 0);
    EXPECT_NE(testing::read_text(dir.file("simbody/results.json")).find("\"dynamics\": \"simbody\""), std::string::npos);
    const auto a = candidate_rows(dir.file("newton-euler/candidates.csv")), b = candidate_rows(dir.file("simbody/candidates.csv"));
    ASSERT_EQ(a.size(), b.size());
    long valid = 0;
    double worst = 0.0;
    for (const auto& [key, row] : a) {
      const auto& other = b.at(key);
      EXPECT_EQ(std::get<0>(row), std::get<0>(other)) << key.first << " " << key.second;
      // (branches that tie in ff may swap as the policy branch: the numeric solver's nN that found one
      // solution twice, and the wrist flips of arms whose test masses are symmetric about axes 4 to 6;
      // the UR3 and UR5 have neither)
      if (name == "paper" || name == "workcell" || name == "ur5") {
        EXPECT_EQ(std::get<1>(row), std::get<1>(other)) << key.first << " " << key.second;
      }
      if (std::get<0>(row) != "valid") continue;
      ++valid;
      worst = std::max(worst, std::abs(std::get<2>(row) - std::get<2>(other)) / std::get<2>(row));
    }
    EXPECT_GT(valid, 0);
    EXPECT_LT(worst, 1e-9);
    std::printf("[ figures  ] %s: %ld valid rows, worst relative ff difference Simbody / Newton-Euler %.2g\n", name.c_str(), valid, worst);
  }
}

}  // namespace
}  // namespace wearplace
