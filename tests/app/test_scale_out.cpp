// One search over many processes, through the real binary: shards merged, and Open MPI's mpirun on the
// loopback interface, each giving a single run's bytes; merge refusing parts that do not belong.
#include <filesystem>
#include <fstream>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "app/run_binary.hpp"

namespace wearplace {
namespace {

namespace fs = std::filesystem;
using testing::run;
using testing::source_path;
using testing::TempDir;
using testing::write_text;

// two trajectories of one path, two yaws, a free tool roll and a reference: every kind of row and
// summary; 624 candidates, 20 chunks
std::string study_text(double spacing = 0.06) {
  return fmt::format(R"(name: scale-out test
robot:
  urdf: ur3
  tool:
    tcp_xyz: [0, 0, 0.10]
    mass: 0.4
    roll: {{free: true, samples: 6}}
cell: {}
trajectories:
  - {{name: slow, path: {}, speed: 0.05, weight: 3}}
  - {{name: fast, path: {}, speed: 0.1, weight: 1}}
search:
  region: {{min: [-0.57, -0.37, 0.8], max: [0.12, 0.37, 0.8]}}
  height: 0.8
  spacing: {}
  yaw_deg: [0, 90]
  mounting: [floor, {{wall: +x}}]
  reference: {{xyz: [-0.09, 0.0, 0.8]}}
  refine: {{starts: 2}}
)",
                     source_path("assets/cells/workcell/cell.yaml"), source_path("examples/workcell/edge.yaml"),
                     source_path("examples/workcell/edge.yaml"), spacing);
}

const std::vector<std::string> kSameFiles = {"results.json", "candidates.csv", "task.csv", "scene.json", "timeseries/slow-best.csv",
                                             "timeseries/fast-worst.csv"};

// index.html without what differs from run to run (run.json's: the time, the program's revision, threads
// and stage times, the command line)
std::string report_without_run_facts(const std::string& folder) {
  const std::string html = testing::read_text(folder + "/index.html");
  std::string out;
  std::size_t start = 0;
  while (start < html.size()) {
    std::size_t end = html.find('>', start);
    end = end == std::string::npos ? html.size() : end + 1;
    const std::string piece = html.substr(start, end - start);
    if (piece.find("Report generated") == std::string::npos && piece.find("set-up") == std::string::npos &&
        piece.find("wearplace run") == std::string::npos && piece.find("wearplace merge") == std::string::npos)
      out += piece;
    start = end;
  }
  return out;
}

void expect_same_outputs(const std::string& expected, const std::string& actual, const std::string& what) {
  for (const std::string& f : kSameFiles) {
    ASSERT_TRUE(fs::exists(actual + "/" + f)) << what << ": " << f;
    EXPECT_TRUE(testing::read_text(expected + "/" + f) == testing::read_text(actual + "/" + f)) << what << ": " << f << " differs";
  }
  EXPECT_TRUE(report_without_run_facts(expected) == report_without_run_facts(actual)) << what << ": index.html differs";
}

class ScaleOut : public ::testing::Test {
 protected:
  void SetUp() override {
    write_text(dir.file("study.yaml"), study_text());
    if (!fs::exists(single())) {
      const testing::CommandResult r = run(fmt::format("run {} --out {} --threads 2 --quiet", dir.file("study.yaml"), single()));
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
  }
  // the parts of an n-way split, each on one thread
  std::vector<std::string> make_parts(int n, const std::string& name) {
    std::vector<std::string> parts;
    for (int i = 0; i < n; ++i) {
      parts.push_back(dir.file(fmt::format("{}-{}", name, i)));
      const testing::CommandResult r = run(fmt::format("run {} --shard {}/{} --out {} --threads 1 --quiet", dir.file("study.yaml"), i, n, parts.back()));
      EXPECT_EQ(r.exit_code, 0) << r.err;
      EXPECT_NE(r.out.find(fmt::format("part {}/{}", i, n)), std::string::npos) << r.out;
    }
    return parts;
  }
  testing::CommandResult merge(const std::vector<std::string>& parts, const std::string& out) {
    std::string args = "merge";
    for (const std::string& p : parts) args += " " + p;
    return run(args + " --out " + out + " --threads 2 --quiet");
  }
  std::string single() { return dir.file("single"); }
  TempDir dir{"scale-out"};
};

TEST_F(ScaleOut, ShardsMergedGiveTheSingleRunsBytes) {
  for (int n : {1, 2, 5}) {
    const std::vector<std::string> parts = make_parts(n, fmt::format("split{}", n));
    // a part is marked as one, with the inputs' hashes, and is no output folder of its own
    const std::string part = testing::read_text(parts.front() + "/part.json");
    EXPECT_NE(part.find("\"format\": \"wearplace part\""), std::string::npos) << part;
    EXPECT_NE(part.find("\"path of slow\""), std::string::npos) << part;
    EXPECT_FALSE(fs::exists(parts.front() + "/results.json"));
    const testing::CommandResult report = run("report " + parts.front());
    EXPECT_EQ(report.exit_code, 2) << report.err;
    EXPECT_NE(report.err.find("is one shard's part folder"), std::string::npos) << report.err;
    const std::string out = dir.file(fmt::format("merged{}", n));
    const testing::CommandResult r = merge(parts, out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_same_outputs(single(), out, fmt::format("{} shards", n));
  }
}

TEST_F(ScaleOut, MergeRefusesMissingDuplicateAndForeignParts) {
  const std::vector<std::string> parts = make_parts(3, "p");
  const std::string out = dir.file("out");
  // missing
  testing::CommandResult r = merge({parts[0], parts[2]}, out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("a shard is missing: 1/3"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // duplicate
  r = merge({parts[0], parts[1], parts[2], parts[1]}, out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is shard 1/3 again"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(parts[1]), std::string::npos) << r.err;
  // another split's part
  const std::vector<std::string> halves = make_parts(2, "half");
  r = merge({parts[0], parts[1], halves[1]}, out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is a shard of 2 parts"), std::string::npos) << r.err;
  // another study's part: the same study at another spacing
  write_text(dir.file("other.yaml"), study_text(0.09));
  const std::string foreign = dir.file("foreign");
  ASSERT_EQ(run(fmt::format("run {} --shard 2/3 --out {} --quiet", dir.file("other.yaml"), foreign)).exit_code, 0);
  r = merge({parts[0], parts[1], foreign}, out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("'inputs.spacing_m': was made with spacing_m '0.09', the study here has '0.06'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(foreign), std::string::npos) << r.err;
  // an output folder of a whole run is no part
  r = merge({parts[0], parts[1], single()}, out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is the output folder of a whole run, not a part"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ScaleOut, MergeRefusesPartsOfInputsChangedSince) {
  // the study on a copy of its path file, which is edited after the parts were made
  const std::string path = dir.file("edge.yaml");
  fs::copy_file(source_path("examples/workcell/edge.yaml"), path);
  std::string text = study_text();
  for (std::size_t at = text.find(source_path("examples/workcell/edge.yaml")); at != std::string::npos; at = text.find(source_path("examples/workcell/edge.yaml")))
    text.replace(at, source_path("examples/workcell/edge.yaml").size(), path);
  write_text(dir.file("study.yaml"), text);
  const std::vector<std::string> parts = make_parts(2, "p");
  std::ofstream(path, std::ios::app) << "# edited\n";
  const testing::CommandResult r = merge(parts, dir.file("out"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("'inputs.path of slow': was made with path of slow '"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("make it again from this study"), std::string::npos) << r.err;
}

TEST_F(ScaleOut, MergeRefusesACutOrCorruptPart) {
  const std::vector<std::string> parts = make_parts(2, "p");
  const std::string out = dir.file("out"), chunks = parts[1] + "/chunks.bin";
  const std::string bytes = testing::read_text(chunks);
  // cut
  write_text(chunks, bytes.substr(0, bytes.size() / 2));
  testing::CommandResult r = merge(parts, out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("it is cut or was replaced"), std::string::npos) << r.err;
  // one byte changed inside a chunk's rows
  std::string corrupt = bytes;
  corrupt[corrupt.size() / 2] = static_cast<char>(corrupt[corrupt.size() / 2] ^ 0x20);
  write_text(chunks, corrupt);
  r = merge(parts, out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("corrupt (its hash does not match)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("make it again"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // mended, it merges
  write_text(chunks, bytes);
  r = merge(parts, out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_outputs(single(), out, "mended part");
}

// fuzz_part's finding through the binary: exit 2 naming the file, not exit 1
TEST_F(ScaleOut, AHostilePartJsonIsBadInput) {
  for (const char* input : {"part_number_overflow.json", "part_integer_beyond_long.json", "part_bad_hash.json"}) {
    const std::string part = dir.file(std::string("hostile-") + input);
    fs::create_directories(part);
    fs::copy_file(source_path(std::string("tests/data/fuzz/") + input), part + "/part.json");
    write_text(part + "/chunks.bin", "");
    const testing::CommandResult r = merge({part}, dir.file("out"));
    EXPECT_EQ(r.exit_code, 2) << input << ": " << r.err;
    EXPECT_NE(r.err.find(part + "/part.json"), std::string::npos) << input << ": " << r.err;
  }
}

TEST_F(ScaleOut, ShardOptionsAreChecked) {
  for (const char* bad : {"3/3", "-1/2", "1/0", "a/b", "1", "1/2/3"}) {
    const testing::CommandResult r = run(fmt::format("run {} --shard {} --out {}", dir.file("study.yaml"), bad, dir.file("x")));
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("'--shard'"), std::string::npos) << bad << ": " << r.err;
  }
  const testing::CommandResult r = run(fmt::format("run {} --shard 0/2 --pdf --out {}", dir.file("study.yaml"), dir.file("x")));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("'--pdf': does not go with --shard"), std::string::npos) << r.err;
}

// ---- Open MPI ----

bool have_mpirun() { return std::system("command -v mpirun >/dev/null 2>&1") == 0; }

// mpirun on this machine alone, over the loopback interface, as root if need be
std::string mpirun(int ranks) {
  return fmt::format("mpirun --allow-run-as-root --oversubscribe --mca btl self,tcp --mca btl_tcp_if_include lo --mca oob_tcp_if_include lo -np {} {}", ranks,
                     WEARPLACE_BINARY);
}

testing::CommandResult run_mpi(int ranks, const std::string& args, const std::string& env = "") {
  TempDir out_dir("mpi");
  const std::string cmd = env + (env.empty() ? "" : " ") + mpirun(ranks) + " " + args + " >" + out_dir.file("out") + " 2>" + out_dir.file("err");
  const int status = std::system(cmd.c_str());
  testing::CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = testing::read_text(out_dir.file("out"));
  r.err = testing::read_text(out_dir.file("err"));
  return r;
}

#ifdef WEARPLACE_HAVE_MPI
constexpr bool kBuiltWithMpi = true;
#else
constexpr bool kBuiltWithMpi = false;
#endif

TEST_F(ScaleOut, MpirunRanksGiveTheSingleRunsBytes) {
  if (!kBuiltWithMpi || !have_mpirun())
    GTEST_SKIP() << "SKIPPED LOUDLY: this build has no MPI or mpirun is missing (install openmpi-bin and libopenmpi-dev: scripts/install-deps.sh)";
  for (const auto& [ranks, threads] : {std::pair{2, 1}, {3, 1}, {2, 2}}) {
    const std::string out = dir.file(fmt::format("mpi-{}-{}", ranks, threads));
    const testing::CommandResult r = run_mpi(ranks, fmt::format("run {} --out {} --threads {}", dir.file("study.yaml"), out, threads));
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    // rank 0 alone speaks: one summary, one progress
    EXPECT_NE(r.out.find(fmt::format("in each of {} processes", ranks)), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("study '"), r.out.rfind("study '")) << r.out;
    EXPECT_EQ(r.err.find("100 %"), r.err.rfind("100 %")) << r.err;
    expect_same_outputs(single(), out, fmt::format("{} ranks of {} threads", ranks, threads));
  }
}

TEST_F(ScaleOut, ARankThatDiesFailsTheRunAndKeepsThePreviousOutput) {
  if (!kBuiltWithMpi || !have_mpirun())
    GTEST_SKIP() << "SKIPPED LOUDLY: this build has no MPI or mpirun is missing (install openmpi-bin and libopenmpi-dev: scripts/install-deps.sh)";
  const std::string out = dir.file("kept");
  fs::copy(single(), out, fs::copy_options::recursive);
  const std::string before = testing::read_text(out + "/results.json");
  const testing::CommandResult r =
      run_mpi(2, fmt::format("run {} --out {} --threads 1 --quiet", dir.file("study.yaml"), out), "WEARPLACE_FAULT=kill-rank-during-search");
  EXPECT_NE(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("signal 9"), std::string::npos) << r.err;  // mpirun names the rank that died
  EXPECT_EQ(testing::read_text(out + "/results.json"), before);
  // a bad study: every rank refuses it, rank 0 alone says so, exit 2
  write_text(dir.file("bad.yaml"), "name: bad\nrobot: {urdf: ur3}\ntrajectories: []\n");
  const testing::CommandResult bad = run_mpi(2, fmt::format("run {} --out {} --quiet", dir.file("bad.yaml"), out));
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_EQ(bad.err.find("error: "), bad.err.rfind("error: ")) << bad.err;
  EXPECT_EQ(testing::read_text(out + "/results.json"), before);
}

}  // namespace
}  // namespace wearplace
