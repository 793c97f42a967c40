// Inputs a mutation campaign found crashing, hanging or misleading the binary (issue 29), each run under
// `timeout 30`: every one is exit 2 with a message that names the file (and the key where a study names
// it), never a signal, a hang (124) or exit 1.

#include <sys/stat.h>

#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "app/run_binary.hpp"

namespace wearplace {
namespace {

using testing::source_path;
using testing::TempDir;
using testing::write_text;

testing::CommandResult bounded(const std::string& args) { return testing::run(args, "timeout 30"); }

void expect_refused(const testing::CommandResult& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err.substr(0, 2000);
}

const std::string kStates = source_path("examples/torques/ur3_states.csv");

TEST(HostileInputs, AUrdfNested100000DeepIsRefusedBeforeItIsParsed) {
  TempDir dir("deep");
  std::string text = "<robot name=\"r\">";
  for (int i = 0; i < 100000; ++i) text += "<a>";
  for (int i = 0; i < 100000; ++i) text += "</a>";
  write_text(dir.file("deep.urdf"), text + "</robot>");
  expect_refused(bounded("torques --robot " + dir.file("deep.urdf") + " --states " + kStates),
                 "deep.urdf:1: elements nested 100001 deep (reached here), more than the 100 a URDF may be");
}

// a study or a results.json nested 100 000 deep: refused (the JSON parse stops at a depth, as
// yaml-cpp's does), never a stack overflow
TEST(HostileInputs, DeeplyNestedYamlAndJsonAreRefused) {
  TempDir dir("nested");
  write_text(dir.file("study.yaml"), "name: x\ntrajectories: " + std::string(100000, '[') + std::string(100000, ']') + "\n");
  expect_refused(bounded("validate " + dir.file("study.yaml") + " --no-estimate"), "study.yaml:2:");
  std::filesystem::create_directories(dir.file("out"));
  write_text(dir.file("out/.wearplace-output"), "");
  write_text(dir.file("out/results.json"), std::string(200000, '[') + std::string(200000, ']'));
  expect_refused(bounded("report " + dir.file("out")), "results.json: values nested more than 64 deep");
}

TEST(HostileInputs, FifosAndDevicesGivenAsFilesAreRefusedAtOnce) {
  TempDir dir("fifo");
  ASSERT_EQ(::mkfifo(dir.file("fifo.yaml").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo(dir.file("fifo.stl").c_str(), 0600), 0);
  const std::string not_regular = "is not a regular file but a FIFO, socket or device";
  expect_refused(bounded("path " + dir.file("fifo.yaml")), dir.file("fifo.yaml") + ": " + not_regular);
  expect_refused(bounded("path /dev/zero"), "/dev/zero: " + not_regular);
  expect_refused(bounded("torques --robot ur3 --states /dev/urandom"), "/dev/urandom: " + not_regular);
  expect_refused(bounded("torques --robot /dev/zero --states " + kStates), "/dev/zero: " + not_regular);
  write_text(dir.file("cell.yaml"), "objects:\n  - {name: x, mesh: fifo.stl, units: m}\n");
  expect_refused(bounded("cell " + dir.file("cell.yaml")), "'objects[0].mesh': mesh '" + dir.file("fifo.stl") + "': " + not_regular);
  expect_refused(bounded("path " + dir.path().string()), "is not a regular file but a folder");
}

// a PLY whose header declares more than the file holds (assimp believes it); face indices out of range
TEST(HostileInputs, BrokenPlyFilesAreRefused) {
  TempDir dir("ply");
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  write_text(dir.file("huge.ply"), "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nend_header\n0\n");
  write_text(dir.file("index.ply"), header + "3 0 1 7\n");
  write_text(dir.file("negative.ply"), header + "3 0 1 -1\n");
  write_text(dir.file("binary.ply"), "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nproperty float y\n"
                                     "property float z\nend_header\n" + std::string(100, '\0'));
  for (const char* name : {"huge", "index", "negative", "binary"}) {
    SCOPED_TRACE(name);
    write_text(dir.file("cell.yaml"), fmt::format("objects:\n  - {{name: x, mesh: {}.ply, units: m}}\n", name));
    const testing::CommandResult r = bounded("cell " + dir.file("cell.yaml"));
    expect_refused(r, fmt::format("'objects[0].mesh': mesh '{}': ", dir.file(std::string(name) + ".ply")));
  }
  write_text(dir.file("cell.yaml"), "objects:\n  - {name: x, mesh: huge.ply, units: m}\n");
  expect_refused(bounded("cell " + dir.file("cell.yaml")), "its PLY header declares elements that need at least 2e+11 bytes, and the file has 2 bytes");
  write_text(dir.file("cell.yaml"), "objects:\n  - {name: x, mesh: index.ply, units: m}\n");
  const testing::CommandResult index = bounded("cell " + dir.file("cell.yaml"));
  EXPECT_TRUE(index.err.find("1 face(s) refer to vertices the file does not have") != std::string::npos ||
              index.err.find("has only degenerate triangles") != std::string::npos)
      << index.err;  // (assimp may drop the face itself)
  write_text(dir.file("cell.yaml"), "objects:\n  - {name: x, mesh: binary.ply, units: m}\n");
  expect_refused(bounded("cell " + dir.file("cell.yaml")), "need at least 1.2e+04 bytes, and the file has 100 bytes");
}

// end_header where assimp's reader does not see one (found by tests/fuzz: it then reads past the end of
// the file until its CPU limit, 2 minutes); one it does see, after blanks and before CR LF, is taken
TEST(HostileInputs, APlyHeaderWithoutAnEndIsRefusedAtOnce) {
  TempDir dir("ply_end");
  const std::string start = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                            "element face 1\nproperty list uchar int vertex_indices\n";
  const std::string data = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  write_text(dir.file("glued.ply"), start + "end_header6 2\n" + data);
  write_text(dir.file("comment.ply"), start + "comment end_header\n" + data);
  write_text(dir.file("missing.ply"), start + data);
  for (const char* name : {"glued", "comment", "missing"}) {
    SCOPED_TRACE(name);
    write_text(dir.file("cell.yaml"), fmt::format("objects:\n  - {{name: x, mesh: {}.ply, units: m}}\n", name));
    expect_refused(bounded("cell " + dir.file("cell.yaml")), "PLY without an end_header line in its first 64 KiB");
  }
  std::string crlf = start + "  end_header \n" + data;
  for (std::size_t at = crlf.find('\n'); at != std::string::npos; at = crlf.find('\n', at + 2)) crlf.replace(at, 1, "\r\n");
  write_text(dir.file("crlf.ply"), crlf);
  write_text(dir.file("cell.yaml"), "objects:\n  - {name: x, mesh: crlf.ply, units: m}\n");
  const testing::CommandResult r = bounded("cell " + dir.file("cell.yaml"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// a STEP file whose DATA section begins twice (tests/data/fuzz/step_entity_defined_twice.step, found by
// tests/fuzz): OpenCASCADE read it, but a second such file in one run looped until the CPU limit
TEST(HostileInputs, AStepFileWithAnEntityDefinedTwiceIsRefusedAtOnce) {
  TempDir dir("step_twice");
  const std::string step = source_path("tests/data/fuzz/step_entity_defined_twice.step");
  write_text(dir.file("cell.yaml"), fmt::format("objects:\n  - {{name: x, mesh: {0}}}\n  - {{name: y, mesh: {0}, xyz: [1, 0, 0]}}\n", step));
  expect_refused(bounded("cell " + dir.file("cell.yaml")),
                 "'objects[0].mesh': mesh '" + step + "': STEP entity #1 is defined twice, on lines 10 and 23 (12 names are defined more than once) "
                 "(the file is corrupt, or two files joined into one: re-export it)");
}

// a 3MF whose zip entry fails its checksum (tests/data/meshes/broken_zip.3mf, found by tests/fuzz from
// box_mm.3mf): assimp asserts and aborts; its import runs in a child process, so the study is refused
TEST(HostileInputs, AMeshThatCrashesTheImporterIsRefused) {
  TempDir dir("3mf");
  write_text(dir.file("cell.yaml"), fmt::format("objects:\n  - {{name: x, mesh: {}}}\n", source_path("tests/data/meshes/broken_zip.3mf")));
  const testing::CommandResult r = bounded("cell " + dir.file("cell.yaml"));
  expect_refused(r, "broken_zip.3mf': the importer (assimp) crashed on it (Aborted) (the file is malformed: repair or re-export it)");
  EXPECT_EQ(r.err.find("ai_assert"), std::string::npos) << r.err;
}

// a PLY on which assimp overruns a heap block (tests/data/fuzz/ply_corrupts_assimps_heap.ply, found by
// tests/fuzz): glibc aborts the importer child when the scene is freed, and the cell is refused
TEST(HostileInputs, AMeshThatCorruptsTheImportersHeapIsRefused) {
  TempDir dir("heap");
  const std::string ply = source_path("tests/data/fuzz/ply_corrupts_assimps_heap.ply");
  write_text(dir.file("cell.yaml"), fmt::format("objects:\n  - {{name: x, mesh: {}, units: mm}}\n", ply));
  expect_refused(bounded("cell " + dir.file("cell.yaml")), "'objects[0].mesh': mesh '" + ply + "': the importer (assimp) crashed on it (Aborted)");
}

// a DAE two bytes away from a good one (tests/data/meshes/count_bomb.dae, found by tests/fuzz) on which
// assimp allocates without bound: the importer's memory limit refuses it in seconds (it took 2 minutes
// and all the memory it could get)
TEST(HostileInputs, AMeshThatWouldTakeAllTheMemoryIsRefused) {
  TempDir dir("bomb");
  write_text(dir.file("cell.yaml"), fmt::format("objects:\n  - {{name: x, mesh: {}}}\n", source_path("tests/data/meshes/count_bomb.dae")));
  const testing::CommandResult r = bounded("cell " + dir.file("cell.yaml"));
  expect_refused(r, "count_bomb.dae': the importer (assimp) needed more than 1.07 GB of memory for it");
}

// names and values far longer than any real one: refused, and cut in the message
TEST(HostileInputs, VeryLongNamesAndValuesAreRefusedAndCutInTheMessage) {
  TempDir dir("long");
  const std::string name(5000, 'a');
  write_text(dir.file("cell.yaml"), "objects:\n  - {name: x, mesh: " + name + ".stl, units: m}\n");
  testing::CommandResult r = bounded("cell " + dir.file("cell.yaml"));
  expect_refused(r, "File name too long");
  EXPECT_NE(r.err.find("characters cut]"), std::string::npos);
  EXPECT_LT(r.err.size(), 1500u);
  expect_refused(bounded("torques --robot " + dir.file(name + ".urdf") + " --states " + kStates), "cannot be read: File name too long");
  write_text(dir.file("study.yaml"), fmt::format("name: x\ntrajectories:\n  - {{name: A, path: {}, speed: {}x}}\n",
                                                 source_path("examples/paths/A.yaml"), std::string(2000000, '9')));
  r = bounded("validate " + dir.file("study.yaml") + " --no-estimate");
  expect_refused(r, "'trajectories[0].speed': expected a number, got '9999");
  EXPECT_LT(r.err.size(), 1500u);
}

// lines to 1e5 and 1e308 m (their samples beyond any memory), a tangent ramp of 3e-11 s: refused with
// the count, before a sample is made; non-finite numbers in a URDF are the parser's errors
TEST(HostileInputs, AbsurdPathsAndUrdfNumbersAreRefused) {
  TempDir dir("absurd");
  for (const char* far : {"1e5", "1e308"}) {
    write_text(dir.file("far.yaml"), fmt::format("name: x\nstart: [0, 0, 0]\norientation: {{rpy_deg: [180, 0, 0]}}\n"
                                                 "timing: {{speed: 0.1, accel: 1}}\nsegments:\n  - line: [{}, 0, 0]\n",
                                                 far));
    expect_refused(bounded("path " + dir.file("far.yaml")), "samples at dt 0.008 s, more than wearplace makes");
  }
  const std::string ur3 = testing::read_text(source_path("assets/robots/ur3/ur3.urdf"));
  for (const char* value : {"1e400", "nan", "inf"}) {
    std::string text = ur3;
    const std::size_t at = text.find("xyz=\"0 0 0.1519\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 17, fmt::format("xyz=\"{} 0 0.1519\"", value));
    write_text(dir.file("robot.urdf"), text);
    expect_refused(bounded("torques --robot " + dir.file("robot.urdf") + " --states " + kStates), "robot.urdf");
  }
}

// an allowed self-collision pair with an unknown link: named at its line in the cell file
TEST(HostileInputs, AnUnknownLinkOfAnAllowedPairIsNamedAtItsLine) {
  TempDir dir("pairs");
  write_text(dir.file("cell.yaml"), "allowed_self_collisions:\n  - [base_link, shoulder]\nobjects:\n  - {name: t, box: [0.1, 0.1, 0.1], xyz: [1, 1, 1]}\n");
  expect_refused(bounded("cell " + dir.file("cell.yaml") + " --q 0,-1.5708,0,-1.5708,0,0"),
                 "cell.yaml:2:5: 'allowed_self_collisions[0]': unknown link 'shoulder' (did you mean 'shoulder_link'?)");
}

// a finite state whose torques overflow: the row and the column named, no inf in the output
TEST(HostileInputs, AStateWhoseTorquesOverflowIsRefusedNamingTheRow) {
  TempDir dir("states");
  write_text(dir.file("states.csv"), "q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6\n"
                                     "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n0,0,0,0,0,0,1e308,0,0,0,0,0,0,0,0,0,0,0\n");
  const testing::CommandResult r = bounded("torques --robot ur3 --states " + dir.file("states.csv"));
  expect_refused(r, "states.csv:3: 'qd1': qd1 = 1e+308 gives torques beyond any number (not finite)");
  EXPECT_EQ(r.out.find("inf"), std::string::npos);
}

// a study's path and tool as the study names them: the key that names a missing path file, an empty
// file name, the tool's inertia under its own key (not 'payload')
TEST(HostileInputs, StudyErrorsNameTheStudysKey) {
  TempDir dir("study");
  const std::string path = source_path("examples/paths/A.yaml");
  write_text(dir.file("empty.yaml"), "name: x\ntrajectories:\n  - {name: A, path: \"\", speed: 0.1}\n");
  expect_refused(bounded("validate " + dir.file("empty.yaml") + " --no-estimate"), "empty.yaml:3:21: 'trajectories[0].path': an empty file name");
  write_text(dir.file("missing.yaml"), "name: x\ntrajectories:\n  - {name: A, path: nowhere.yaml, speed: 0.1}\n");
  expect_refused(bounded("validate " + dir.file("missing.yaml") + " --no-estimate"),
                 "missing.yaml:3:21: 'trajectories[0].path': path file '" + dir.file("nowhere.yaml") + "': cannot open the file");
  write_text(dir.file("inertia.yaml"), fmt::format("name: x\nrobot:\n  tool: {{mass: 1, inertia: [-1, 1, 1, 0, 0, 0]}}\n"
                                                   "trajectories:\n  - {{name: A, path: {}, speed: 0.1}}\n",
                                                   path));
  expect_refused(bounded("validate " + dir.file("inertia.yaml") + " --no-estimate"),
                 "inertia.yaml:3:28: 'robot.tool.inertia': payload inertia is not physically possible");
}

}  // namespace
}  // namespace wearplace
