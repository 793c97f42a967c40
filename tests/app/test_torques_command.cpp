// End-to-end tests of `wearplace torques` through the real binary.
#include <gtest/gtest.h>

#include "dynamics/inverse_dynamics.hpp"
#include "io/csv.hpp"
#include "robot/urdf_loader.hpp"
#include "app/run_binary.hpp"

namespace wearplace {
namespace {

using testing::CommandResult;
using testing::run;
using testing::run_in;

const std::string kSample = testing::source_path("examples/torques/ur3_states.csv");

TEST(TorquesCommand, PrintsTorquesThatMatchTheLibraryToTheLastDigit) {
  const CommandResult r = run("torques --robot ur3 --states " + kSample + " --payload-mass 1.5 --payload-com 0,0,0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const io::CsvTable out = io::parse_numeric_csv(r.out, "stdout");
  EXPECT_EQ(out.header, (std::vector<std::string>{"tau1", "tau2", "tau3", "tau4", "tau5", "tau6"}));
  const io::CsvTable in = io::read_numeric_csv(kSample);
  ASSERT_EQ(out.rows.size(), in.rows.size());
  ASSERT_GE(in.rows.size(), 3u);

  DynamicsOptions options;
  options.payload.mass = 1.5;
  options.payload.p_TipCom = Vector3(0, 0, 0.05);
  const DynamicsModel model(load_robot("ur3"), options);
  DynamicsData data(model);
  VectorX tau(6);
  for (std::size_t r_i = 0; r_i < in.rows.size(); ++r_i) {
    const Eigen::Map<const VectorX> row(in.rows[r_i].data(), 18);
    calc_inverse_dynamics(model, data, row.segment(0, 6), row.segment(6, 6), row.segment(12, 6), tau);
    for (int j = 0; j < 6; ++j) EXPECT_EQ(out.rows[r_i][static_cast<std::size_t>(j)], tau[j]) << "row " << r_i;  // 17 digits round-trip
  }
}

TEST(TorquesCommand, BuiltinRobotWorksFromAnyWorkingDirectory) {
  testing::TempDir elsewhere("cwd");
  const CommandResult from_here = run("torques --robot ur3 --states " + kSample);
  const CommandResult from_there =
      run_in(elsewhere.path().string(), "torques --robot ur3 --states " + kSample);
  ASSERT_EQ(from_there.exit_code, 0) << from_there.err;
  EXPECT_EQ(from_there.out, from_here.out);
}

TEST(TorquesCommand, GravityOptionIsUsed) {
  const CommandResult down = run("torques --robot ur3 --states " + kSample);
  const CommandResult none = run("torques --robot ur3 --states " + kSample + " --gravity 0,0,0");
  ASSERT_EQ(down.exit_code, 0);
  ASSERT_EQ(none.exit_code, 0);
  EXPECT_NE(down.out, none.out);
}

TEST(TorquesCommand, HelpAndVersionExitZero) {
  const CommandResult help = run("torques --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--states"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("Example: wearplace torques"), std::string::npos) << help.out;
  const CommandResult version = run("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("wearplace 0."), std::string::npos) << version.out;
}

TEST(TorquesCommand, BadInputExitsTwoWithAClearMessage) {
  testing::TempDir dir("bad");
  testing::write_text(dir.file("short.csv"), "q1,q2,q3\n0,0,0\n");
  testing::write_text(dir.file("nan.csv"),
                      "q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6\n"
                      "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n"
                      "0,0,0,0,0,0,0,0,0,0,nan,0,0,0,0,0,0,0\n");
  struct Case {
    std::string args, expected;
  };
  const std::vector<Case> cases = {
      {"torques --robot ur3 --states " + dir.file("short.csv"),
       "robot 'ur3' has 6 joints, so the header needs 18 columns"},
      {"torques --robot ur3 --states " + dir.file("nan.csv"), dir.file("nan.csv") + ":3:21: 'qd5': 'nan' is not a number"},
      {"torques --robot ur3 --states /no/such.csv", "/no/such.csv: cannot open the file"},
      {"torques --robot /no/robot.urdf --states " + kSample, "/no/robot.urdf: no such file"},
      {"torques --robot ur3 --tip flange0 --states " + kSample, "tip frame 'flange0' is not a link of robot 'ur3'"},
      {"torques --robot ur3 --gravity 0,0 --states " + kSample, "'--gravity': expected 3 numbers, got 2"},
      {"torques --robot ur3 --payload-mass -2 --states " + kSample, "payload mass -2 kg"},
      {"torques --states " + kSample, "--robot is required"},
      {"torqes --robot ur3", "unknown command 'torqes' (did you mean 'torques'?)"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_EQ(r.out, "") << c.args;  // nothing half-written on stdout
  }
}

}  // namespace
}  // namespace wearplace
