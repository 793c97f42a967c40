#include "app/cli.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <ostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app/cell_command.hpp"
#include "app/compare_command.hpp"
#include "app/default_study.hpp"
#include "app/init_command.hpp"
#include "app/inspect_command.hpp"
#include "app/merge_command.hpp"
#include "app/path_command.hpp"
#include "app/report_command.hpp"
#include "app/run_command.hpp"
#include "app/robot_command.hpp"
#include "app/validate_command.hpp"
#include "app/torques_command.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "distributed/cluster.hpp"
#include "wearplace_version.hpp"

namespace wearplace::app {

namespace {

enum class LogLevel { kError, kWarn, kInfo, kDebug };
LogLevel g_level = LogLevel::kInfo;

// the warnings and notes gathered while loading, repeated at the end of the output (and in the report):
// notes at info and above, warnings at warn and above
void print_diagnostics(const Diagnostics& diagnostics, std::ostream& err) {
  for (const Diagnostic& d : diagnostics.items())
    if ((d.severity == Severity::kWarning && g_level >= LogLevel::kWarn) || g_level >= LogLevel::kInfo) err << d.to_string() << '\n';
}

// A run under mpirun: rank 0 prints and writes, the others are silent. A rank that fails ends every rank
// at once (MPI_Abort, after rank 0's message), so that none waits on it.
int run_on_cluster(const RunRequest& run, const distributed::Cluster& cluster, std::ostream& out, std::ostream& err, Diagnostics& diagnostics) {
  const bool speaks = cluster.rank() == 0;
  std::ostream silent(nullptr);
  RunRequest request = run;
  request.quiet = run.quiet || !speaks;
  int code = 0;
  try {
    code = run_study(request, speaks ? out : silent, speaks ? err : silent, diagnostics, cluster);
  } catch (const std::exception& e) {
    const ExitCode failed = exit_code_of(e);
    if (speaks) {
      print_diagnostics(diagnostics, err);
      err << (failed == ExitCode::kUnexpected ? "internal error: " : "error: ") << e.what() << '\n';
      err.flush();
      out.flush();
    }
    cluster.abort(static_cast<int>(failed));
  }
  if (speaks) print_diagnostics(diagnostics, err);
  return code;
}

// non-negative numbers, the placeholder alone in the help (no ":NONNEGATIVE" after it)
const CLI::Validator kNonNegative(
    [](std::string& text) {
      double v = 0.0;
      if (parse_decimal(text, v) != DecimalParse::kOk || !(v >= 0) || !std::isfinite(v)) return "'" + text + "' is not a number of 0 or more";
      return std::string();
    },
    "");

// positive numbers: a grid step, a sample step or a speed (0, negatives, inf and nan refused)
const CLI::Validator kPositive(
    [](std::string& text) {
      double v = 0.0;
      if (parse_decimal(text, v) != DecimalParse::kOk || !(v > 0) || !std::isfinite(v)) return "'" + text + "' is not a positive number";
      return std::string();
    },
    "");

// the report's options, for `run` and `report` alike
void add_report_flags(CLI::App* cmd, ReportFlags& flags, const std::string& prefix) {
  cmd->add_flag("--views-per-trajectory", flags.views_per_trajectory, prefix + "a 3-D view per trajectory too");
  cmd->add_flag("--all-joints", flags.all_joints, prefix + "time series of every joint, not only the most worn");
  cmd->add_flag("--pdf", flags.pdf, prefix + "also report.pdf, through headless Chromium");
}


// `wearplace` alone: what it does, its commands in one line each, and where to go next
std::string short_usage(const CLI::App& cli) {
  std::string s = "usage: wearplace COMMAND [OPTIONS]\n\n" + cli.get_description() + "\n\ncommands:\n";
  for (const CLI::App* sub : cli.get_subcommands({})) s += fmt::format("  {:<10} {}\n", sub->get_name(), sub->get_description());
  s += "\n`wearplace run` runs the paper's UR3 study (embedded) and writes its report; `wearplace help COMMAND` shows a command's options.\n";
  return s;
}

// `wearplace help [COMMAND]`
int print_help(const CLI::App& cli, int argc, char** argv, std::ostream& out) {
  if (argc < 3) {
    out << cli.help();
    return static_cast<int>(ExitCode::kSuccess);
  }
  std::vector<std::string> names;
  for (const CLI::App* sub : cli.get_subcommands({})) {
    names.push_back(sub->get_name());
    if (sub->get_name() == argv[2]) {
      out << sub->help();
      return static_cast<int>(ExitCode::kSuccess);
    }
  }
  throw InputError(fmt::format("no command '{}'{}", argv[2], did_you_mean(argv[2], names)), "commands: " + quoted_list(names));
}

// A parse error in our words: an unknown option with the nearest one of its command, else CLI11's
// message; and where the options are listed.
std::string option_error(const CLI::App& cli, const CLI::ParseError& e, int argc, char** argv) {
  const CLI::App* command = &cli;
  for (const CLI::App* sub : cli.get_subcommands({}))
    if (argc >= 2 && sub->get_name() == argv[1]) command = sub;
  const std::string where = command == &cli ? "wearplace" : "wearplace " + command->get_name();
  const std::string help = command == &cli ? "`wearplace help`" : "`wearplace help " + command->get_name() + "`";
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    std::vector<std::string> options;
    for (const CLI::App* app : {command, &cli})
      for (const CLI::Option* o : app->get_options()) {
        for (const std::string& l : o->get_lnames()) options.push_back("--" + l);
        for (const std::string& sn : o->get_snames()) options.push_back("-" + sn);
      }
    for (int i = command == &cli ? 1 : 2; i < argc; ++i) {
      std::string arg = argv[i];
      if (arg.size() < 2 || arg[0] != '-') continue;
      arg = arg.substr(0, arg.find('='));
      if (std::find(options.begin(), options.end(), arg) != options.end()) continue;
      return fmt::format("unknown option '{}' for `{}`{}; {} lists its options", arg, where, did_you_mean(arg, options), help);
    }
  }
  std::string what = e.what();
  if (!what.empty()) what[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(what[0])));
  return fmt::format("{} (`{}`); {} lists its options", what, where, help);
}

}  // namespace

int run_cli(int argc, char** argv, std::ostream& out, std::ostream& err) {
  CLI::App cli{"wearplace: find where to mount a robot arm so that its joints wear least along a tool path.",
               "wearplace"};
  cli.set_version_flag("--version", fmt::format("wearplace {} (git {})", WEARPLACE_VERSION, WEARPLACE_GIT_REVISION));
  cli.require_subcommand(0, 1);  // none: the short usage
  cli.footer("`wearplace help COMMAND` (or `wearplace COMMAND --help`) shows a command's options; `wearplace run` runs the paper's UR3 study.");
  cli.fallthrough();  // --log-level and -v also after the subcommand
  std::string log_level = "info";
  bool verbose = false;
  cli.add_option("--log-level", log_level, "error, warn, info (default: warnings and notes of loading) or debug (also the time per stage)")
      ->check(CLI::IsMember({"error", "warn", "info", "debug"}).description(""))
      ->type_name("LEVEL");
  cli.add_flag("-v,--verbose", verbose, "The same as --log-level debug");

  // torques
  TorquesRequest torques;
  std::string gravity_text, com_text;
  CLI::App* torques_cmd = cli.add_subcommand(
      "torques", "Joint torques by inverse dynamics for a CSV of joint states (q1..qN, qd1..qdN, qdd1..qddN).");
  torques_cmd->footer(
      "Example: wearplace torques --robot ur3 --states examples/torques/ur3_states.csv > tau.csv\n"
      "Output: CSV with header tau1..tauN (N m for revolute, N for prismatic joints), one row per input row.");
  torques_cmd->add_option("--robot", torques.robot, "URDF file, or a built-in robot name (ur3)")->required()->type_name("URDF");
  torques_cmd->add_option("--tip", torques.tip, "Tip frame (a URDF link) ending the chain")->capture_default_str()->type_name("FRAME");
  torques_cmd->add_option("--package-path", torques.package_paths,
                          "Directory searched for package:// mesh URIs (repeatable; ROS_PACKAGE_PATH is searched too)")
      ->type_name("DIR");
  std::vector<std::string> torques_xacro_args;
  torques_cmd->add_option("--xacro-arg", torques_xacro_args, "A xacro argument of the robot, as ROS's xacro takes it (repeatable)")->type_name("NAME:=VALUE");
  torques_cmd->add_option("--gravity", gravity_text, "Gravity in the robot's root frame, m/s^2 (default 0,0,-9.81)")->type_name("GX,GY,GZ");
  torques_cmd->add_option("--payload-mass", torques.payload_mass, "Payload mass at the tip, kg (default 0)")->type_name("KG");
  torques_cmd->add_option("--payload-com", com_text, "Payload centre of mass in the tip frame, m (default 0,0,0)")->type_name("X,Y,Z");
  torques_cmd->add_option("--states", torques.states_csv, "CSV of joint states, radians and SI units")->required()->type_name("CSV");
  std::string torque_kind = "gear";
  torques_cmd->add_option("--torque", torque_kind, "gear: the links' torque (default); motor: with the drives' armature and friction")
      ->check(CLI::IsMember({"gear", "motor"}))
      ->type_name("gear|motor");
  torques_cmd->add_option("--drives", torques.drives_file, "The drives, as robot.drives: {JOINT: {armature, viscous, coulomb, offset}}")->type_name("FILE.yaml");

  // robot
  RobotRequest robot_request;
  std::vector<std::string> robot_xacro_args;
  CLI::App* robot_cmd = cli.add_subcommand("robot", "Print what wearplace loads from a URDF or xacro file: the chain, limits, masses, collision geometry.");
  robot_cmd->footer(
      "Example: wearplace robot ur_description/urdf/ur.urdf.xacro --xacro-arg ur_type:=ur5e --xacro-arg name:=ur5e --package-path . --urdf ur5e.urdf");
  robot_cmd->add_option("file", robot_request.robot, "URDF or xacro file, or a built-in robot name")->required()->type_name("URDF");
  robot_cmd->add_option("--tip", robot_request.tip, "Tip frame (a URDF link) ending the chain")->capture_default_str()->type_name("FRAME");
  robot_cmd->add_option("--package-path", robot_request.package_paths, "Directory searched for packages: $(find PKG), package:// URIs (repeatable)")
      ->type_name("DIR");
  robot_cmd->add_option("--xacro-arg", robot_xacro_args, "A xacro argument, as ROS's xacro takes it (repeatable)")->type_name("NAME:=VALUE");
  robot_cmd->add_option("--urdf", robot_request.urdf_out, "Write the URDF (expanded from xacro) to this file")->type_name("OUT");

  // path
  PathRequest path;
  double speed = 0.0;
  CLI::App* path_cmd = cli.add_subcommand(
      "path", "Sample a tool path in time: TCP pose, twist and acceleration in the cell frame, as CSV.");
  path_cmd->footer(
      "Example: wearplace path examples/paths/A.yaml --speed 0.2 > A2.csv\n"
      "Output: CSV t,x,y,z,qx,qy,qz,qw,vx,vy,vz,wx,wy,wz,ax,ay,az,alx,aly,alz,s,sd,sdd (SI units); a summary on stderr.\n"
      "A .csv input (t,x,y,z,qx,qy,qz,qw or t,x,y,z,roll_deg,pitch_deg,yaw_deg) is imported as a timed pose list;\n"
      "a .script input is a URScript program's movel, movep and movec (docs/path-format.md).");
  path_cmd->add_option("file", path.file, "Path file (.yaml), timed pose list (.csv) or URScript program (.script)")->required()->type_name("PATH");
  CLI::Option* dt_option = path_cmd->add_option("--dt", path.dt, "Sample step, s (default 0.008)")->type_name("S");
  CLI::Option* speed_option = path_cmd->add_option("--speed", speed, "Nominal TCP speed, m/s (replaces the file's)")->check(kPositive)->type_name("M_S");

  // cell
  CellRequest cell;
  std::string base_text, base_rpy_text;
  CLI::App* cell_cmd = cli.add_subcommand(
      "cell", "Load a cell file and the robot's collision shapes, print them, and optionally check one pose.");
  cell_cmd->footer(
      "Example: wearplace cell assets/cells/workcell/cell.yaml --q 0,-1.57,0,-1.57,0,0 --base -0.3,0,0.8\n"
      "Exit code 0 when the pose (if given) is clear, 3 when it collides, 2 for bad input.");
  cell_cmd->add_option("file", cell.file, "Cell file (.yaml, docs/cell-format.md)")->required()->type_name("CELL");
  cell_cmd->add_option("--robot", cell.robot, "URDF file, or a built-in robot name")->capture_default_str()->type_name("URDF");
  cell_cmd->add_option("--tip", cell.tip, "Tip frame (a URDF link) ending the chain")->capture_default_str()->type_name("FRAME");
  cell_cmd->add_option("--package-path", cell.package_paths, "Directory searched for package:// mesh URIs (repeatable)")->type_name("DIR");
  std::vector<std::string> cell_xacro_args;
  cell_cmd->add_option("--xacro-arg", cell_xacro_args, "A xacro argument of the robot, as ROS's xacro takes it (repeatable)")->type_name("NAME:=VALUE");
  cell_cmd->add_option("--srdf", cell.srdf, "A MoveIt SRDF: its <disable_collisions> pairs are never checked")->type_name("SRDF");
  cell_cmd->add_option("--q", cell.q, "Joint angles to check, rad, comma separated")->delimiter(',')->type_name("Q1,...,QN");
  cell_cmd->add_option("--base", base_text, "Base origin in the cell frame, m (default 0,0,0)")->type_name("X,Y,Z");
  cell_cmd->add_option("--base-rpy-deg", base_rpy_text, "Base roll, pitch, yaw in the cell frame, degrees (default 0,0,0)")->type_name("R,P,Y");

  // run
  RunRequest run;
  CLI::App* run_cmd = cli.add_subcommand("run", "Search every candidate base location of a study and write the results.");
  run_cmd->footer(
      "Example: wearplace run examples/ur3-paper/study.yaml --threads 2\n"
      "Writes results.json, candidates.csv, task.csv, timeseries/, scene.json, run.json and the report index.html\n"
      "to --out (default reports/<study name>).\n"
      "Exit code 3 when a trajectory has no valid location (the results are still written).");
  run_cmd->add_option("study", run.study, "Study file (.yaml, docs/study-format.md); none: the embedded paper study")->type_name("STUDY");
  run_cmd->add_option("--out", run.out, "Output folder (default reports/<slug of the study name>)")->type_name("DIR");
  run_cmd->add_option("--threads", run.threads, "Worker threads (default: all cores)")->check(kNonNegative)->type_name("N");
  run_cmd->add_flag("--force", run.force, "Accept more candidates than search.max_candidates");
  run_cmd->add_flag("-q,--quiet", run.quiet, "No progress lines");
  run_cmd->add_option("--spacing", run.spacing, "Grid spacing, m: replaces search.spacing (e.g. 0.1 for a quick look)")->check(kPositive)->type_name("M");
  bool no_report = false;
  run_cmd->add_flag("--no-report", no_report, "Write the results only, no index.html");
  run_cmd->add_flag("--timestamped", run.timestamped, "Write to <out>/<UTC timestamp>/ and point <out>/latest at it (nightly runs)");
  run_cmd->add_option("--fail-on-change", run.fail_on_change,
                      "Exit code 5 when, since the previous run, a best location moved or ff_best or a valid count changed by more than PCT %")
      ->check(kNonNegative)
      ->type_name("PCT");
  run_cmd->add_option("--keep", run.keep, "With --timestamped: keep only the newest N runs (default: all)")->check(kNonNegative)->type_name("N");
  run_cmd->add_option("--shard", run.shard, "Only the i-th of N shares of the candidates, written as a part folder for `merge` (0 <= i < N)")
      ->type_name("I/N");
  add_report_flags(run_cmd, run.report_flags, "Report: ");

  // merge
  MergeRequest merge;
  CLI::App* merge_cmd = cli.add_subcommand("merge", "Put the part folders of `run --shard i/N` together into one run's output folder.");
  merge_cmd->footer(
      "Example: for i in 0 1 2; do wearplace run study.yaml --shard $i/3 --out parts/$i; done; wearplace merge parts/* --out out\n"
      "Writes what a single run writes, the same bytes (docs/scale-out.md). Exit code 2 for a missing, duplicate, foreign or damaged part.");
  merge_cmd->add_option("parts", merge.parts, "Part folders, one per shard")->required()->type_name("PART");
  merge_cmd->add_option("--out", merge.run.out, "Output folder (default reports/<slug of the study name>)")->type_name("DIR");
  merge_cmd->add_option("--study", merge.run.study, "The study (default: the one the parts name)")->type_name("STUDY");
  merge_cmd->add_option("--threads", merge.run.threads, "Worker threads of the refinement and the report (default: all cores)")->check(kNonNegative)->type_name("N");
  merge_cmd->add_flag("-q,--quiet", merge.run.quiet, "No progress lines");
  bool merge_no_report = false;
  merge_cmd->add_flag("--no-report", merge_no_report, "Write the results only, no index.html");
  merge_cmd->add_flag("--timestamped", merge.run.timestamped, "Write to <out>/<UTC timestamp>/ and point <out>/latest at it (nightly runs)");
  merge_cmd->add_option("--fail-on-change", merge.run.fail_on_change,
                        "Exit code 5 when, since the previous run, a best location moved or ff_best or a valid count changed by more than PCT %")
      ->check(kNonNegative)
      ->type_name("PCT");
  merge_cmd->add_option("--keep", merge.run.keep, "With --timestamped: keep only the newest N runs (default: all)")->check(kNonNegative)->type_name("N");
  add_report_flags(merge_cmd, merge.run.report_flags, "Report: ");

  // report
  ReportRequest report_request;
  CLI::App* report_cmd = cli.add_subcommand("report", "Rebuild the HTML report of a saved output folder, without recomputing.");
  report_cmd->footer("Example: wearplace report reports/ur3-paper-study --out /tmp/review\n"
                     "Reads results.json, candidates.csv, task.csv, timeseries/, scene.json and run.json; writes index.html.");
  report_cmd->add_option("folder", report_request.folder, "Output folder of `wearplace run`")->required()->type_name("DIR");
  report_cmd->add_option("--out", report_request.out, "Folder for index.html (default: the output folder itself)")->type_name("DIR");
  add_report_flags(report_cmd, report_request.flags, "");

  // diff
  DiffRequest diff;
  double diff_fail = -1;
  CLI::App* diff_cmd = cli.add_subcommand("diff", "What changed between two runs (two output folders): best locations, ff_best, valid counts, inputs.");
  diff_cmd->footer("Example: wearplace diff reports/my-cell/20261212T020000Z reports/my-cell/latest --fail-on-change 2");
  diff_cmd->add_option("old", diff.previous, "The earlier output folder")->required()->type_name("OLD");
  diff_cmd->add_option("new", diff.current, "The later output folder")->required()->type_name("NEW");
  diff_cmd->add_option("--threshold", diff.threshold_pct, "Mark ff and valid-count changes above PCT % (default 1)")->check(kNonNegative)->type_name("PCT");
  diff_cmd->add_option("--fail-on-change", diff_fail, "Exit code 5 when a best location moved or a change exceeds PCT % (sets --threshold)")
      ->check(kNonNegative)
      ->type_name("PCT");

  // init
  InitRequest init;
  CLI::App* init_cmd = cli.add_subcommand("init", "Write a commented starter study, path and cell that run as is.");
  init_cmd->footer("Example: wearplace init my-cell && wearplace run my-cell/study.yaml");
  init_cmd->add_option("dir", init.dir, "Folder for study.yaml, path.yaml and cell.yaml (made if missing)")->required()->type_name("DIR");
  init_cmd->add_option("--robot", init.robot, "URDF file or built-in robot written into the study")->capture_default_str()->type_name("URDF");
  std::vector<std::string> init_xacro_args;
  init_cmd->add_option("--xacro-arg", init_xacro_args, "A xacro argument of the robot, written into robot.xacro_args (repeatable)")->type_name("NAME:=VALUE");
  init_cmd->add_flag("--force", init.force, "Overwrite starter files that exist already");

  // validate
  ValidateRequest validate;
  CLI::App* validate_cmd = cli.add_subcommand("validate", "Load a study and print what it understood, with a time estimate; no search.");
  validate_cmd->footer("Example: wearplace validate examples/ur3-paper/study.yaml\n"
                       "Exit code 0 when the study loads, 2 with every problem listed.");
  validate_cmd->add_option("study", validate.study, "Study file (.yaml, docs/study-format.md)")->required()->type_name("STUDY");
  validate_cmd->add_option("--threads", validate.threads, "Threads the estimate assumes (default: all cores)")->type_name("N");
  bool no_estimate = false;
  validate_cmd->add_flag("--no-estimate", no_estimate, "Skip the time estimate (it evaluates up to 200 candidates)");

  // inspect
  InspectRequest inspect;
  std::string at_text;
  double inspect_yaw = 0.0;
  CLI::App* inspect_cmd = cli.add_subcommand("inspect", "One candidate along one trajectory: its time series as CSV, a summary on stderr.");
  inspect_cmd->footer(
      "Example: wearplace inspect examples/ur3-paper/study.yaml --trajectory A1 --at 0,0.3,-0.3 > A1.csv\n"
      "Output: CSV t,q1..qN,qd1..qdN,qdd1..qddN,tau1..tauN,p1..pN (p = tau * omega); exit 3 when the candidate is rejected.");
  inspect_cmd->add_option("study", inspect.study, "Study file (.yaml)")->required()->type_name("STUDY");
  inspect_cmd->add_option("--trajectory", inspect.trajectory, "Trajectory name")->required()->type_name("NAME");
  inspect_cmd->add_option("--at", at_text, "Base origin in the cell frame, m: x,y,z")->required()->type_name("X,Y,Z");
  inspect_cmd->add_option("--mounting", inspect.mounting, "One of the study's mountings (default its first)")->type_name("NAME");
  CLI::Option* yaw_option = inspect_cmd->add_option("--yaw", inspect_yaw, "One of the study's yaws, degrees (default its first)")->type_name("DEG");
  inspect_cmd->add_option("--branch", inspect.branch, "IK branch (LUF ...; default: the best valid one)")->type_name("BRANCH");
  double inspect_roll = 0.0;
  CLI::Option* roll_option =
      inspect_cmd->add_option("--roll", inspect_roll, "A free tool roll's angle, degrees (default: its best sample)")->type_name("DEG");

  // compare
  FolderCompareRequest compare;
  std::vector<std::string> compare_locations, compare_at;
  std::string torque_text = "target_moment", window_text;
  CLI::App* compare_cmd = cli.add_subcommand("compare", "Recordings of the real robot (UR RTDE logs) against a run's simulation: the paper's Tables 4 and 5.");
  compare_cmd->footer(
      "Example: wearplace compare reports/ur3-paper-study --trajectory B1 --log b1-best.csv --location B --log b1-worst.csv --location W\n"
      "Writes comparison.json and comparison/ into the folder and rebuilds its report (docs/measurement.md).\n"
      "One --location (or --at) for every log, or one for all of them.");
  compare_cmd->add_option("folder", compare.folder, "Output folder of `wearplace run`")->required()->type_name("DIR");
  compare_cmd->add_option("--trajectory", compare.trajectory, "Trajectory the logs recorded")->required()->type_name("NAME");
  std::vector<std::string> compare_logs;
  compare_cmd->add_option("--log", compare_logs, "RTDE recording: record example (spaces) or ur_rtde (commas); repeatable")->required()->type_name("FILE");
  compare_cmd->add_option("--location", compare_locations, "B, W, 1, 2 or 3: the run's location the log was recorded at; repeatable")->type_name("L");
  compare_cmd->add_option("--at", compare_at, "Base origin in the cell frame instead, m (the study's first mounting and yaw); repeatable")->type_name("X,Y,Z");
  compare_cmd->add_option("--torque", torque_text, "target_moment (the controller's model torque) or current (currents times measurement.torque_constants_Nm_per_A)")
      ->capture_default_str()
      ->type_name("SOURCE");
  compare_cmd->add_option("--repetitions", compare.options.repetitions, "Runs of the trajectory in each log (default: every run found)")
      ->check(kPositive)
      ->type_name("N");
  compare_cmd->add_option("--window", window_text, "Only this span of the log's clock, s")->type_name("T0,T1");
  compare_cmd->add_option("--study", compare.study, "The study of the run (default: the one run.json names)")->type_name("STUDY");

  Diagnostics diagnostics;
  try {
    std::vector<std::string> names;
    for (const CLI::App* sub : cli.get_subcommands({})) names.push_back(sub->get_name());
    if (argc >= 2 && std::string(argv[1]) == "help") return print_help(cli, argc, argv, out);
    // a misspelt command gets a suggestion (CLI11 would only say that one is required)
    if (argc >= 2 && argv[1][0] != '-' && std::find(names.begin(), names.end(), argv[1]) == names.end())
      throw InputError(fmt::format("unknown command '{}'{}", argv[1], did_you_mean(argv[1], names)),
                       "commands: " + quoted_list(names) + "; see `wearplace help`");
    try {
      cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == 0) {  // --help and --version: the selected command's help, exit 0
        cli.exit(e, out, err);
        return static_cast<int>(ExitCode::kSuccess);
      }
      err << "error: " << option_error(cli, e, argc, argv) << '\n';
      return static_cast<int>(ExitCode::kBadInput);
    }
    if (cli.get_subcommands().empty()) {
      out << short_usage(cli);
      return static_cast<int>(ExitCode::kSuccess);
    }
    g_level = verbose || log_level == "debug" ? LogLevel::kDebug
              : log_level == "error"        ? LogLevel::kError
              : log_level == "warn"         ? LogLevel::kWarn
                                            : LogLevel::kInfo;
    run.verbose = g_level == LogLevel::kDebug;
    if (robot_cmd->parsed()) {
      robot_request.xacro_args = parse_xacro_args(robot_xacro_args);
      run_robot(robot_request, out);
    }
    if (torques_cmd->parsed()) {
      torques.xacro_args = parse_xacro_args(torques_xacro_args);
      torques.motor = torque_kind == "motor";
      if (!gravity_text.empty()) torques.gravity = parse_vector3(gravity_text, "--gravity");
      if (!com_text.empty()) torques.payload_com = parse_vector3(com_text, "--payload-com");
      run_torques(torques, out, diagnostics);
    }
    if (path_cmd->parsed()) {
      if (speed_option->count() > 0) path.speed = speed;
      path.dt_given = dt_option->count() > 0;
      run_path(path, out, err, diagnostics);
    }
    if (run_cmd->parsed()) {
      for (int i = 0; i < argc; ++i) run.command_line += (i ? " " : "") + std::string(argv[i]);
      run.report = !no_report;
      std::optional<DefaultStudy> embedded;
      if (run.study.empty()) {
        embedded.emplace();
        run.study = embedded->study_file();
        run.embedded = true;
        err << "wearplace: no study given: running the embedded default, the paper's UR3 study (examples/ur3-paper/study.yaml;\n"
               "  under a minute on 2 cores; `wearplace run STUDY.yaml` runs yours, `wearplace help` lists the commands)\n";
      }
      const distributed::Cluster cluster;  // under mpirun: MPI for this run
      if (cluster.distributed()) return run_on_cluster(run, cluster, out, err, diagnostics);
      const int code = run_study(run, out, err, diagnostics, cluster);
      print_diagnostics(diagnostics, err);
      return code;
    }
    if (merge_cmd->parsed()) {
      for (int i = 0; i < argc; ++i) merge.run.command_line += (i ? " " : "") + std::string(argv[i]);
      merge.run.report = !merge_no_report;
      const int code = run_merge(merge, out, err, diagnostics);
      print_diagnostics(diagnostics, err);
      return code;
    }
    if (report_cmd->parsed()) return run_report(report_request, out, err);
    if (init_cmd->parsed()) {
      init.xacro_args = parse_xacro_args(init_xacro_args);
      return run_init(init, out);
    }
    if (diff_cmd->parsed()) {
      if (diff_fail >= 0) {
        diff.threshold_pct = diff_fail;
        diff.fail_on_change = true;
      }
      return run_diff(diff, out);
    }
    if (validate_cmd->parsed()) {
      validate.estimate = !no_estimate;
      const int code = run_validate(validate, out, diagnostics);
      print_diagnostics(diagnostics, err);
      return code;
    }
    if (inspect_cmd->parsed()) {
      inspect.at = parse_vector3(at_text, "--at");
      if (yaw_option->count() > 0) inspect.yaw_deg = inspect_yaw;
      if (roll_option->count() > 0) inspect.roll_deg = inspect_roll;
      const int code = run_inspect(inspect, out, err, diagnostics);
      print_diagnostics(diagnostics, err);
      return code;
    }
    if (compare_cmd->parsed()) {
      if (torque_text != "target_moment" && torque_text != "current")
        throw InputError(Problem{{"", 0, 0, "--torque"}, fmt::format("unknown torque source '{}'", torque_text), "target_moment or current"});
      compare.torque = torque_text == "current" ? TorqueSource::kCurrent : TorqueSource::kTargetMoment;
      if (!window_text.empty()) {
        const std::size_t comma = window_text.find(',');
        double from = NAN, to = NAN;
        if (comma == std::string::npos || parse_decimal(window_text.substr(0, comma), from) != DecimalParse::kOk ||
            parse_decimal(window_text.substr(comma + 1), to) != DecimalParse::kOk || !std::isfinite(from) || !std::isfinite(to) || !(to > from))
          throw InputError(Problem{{"", 0, 0, "--window"}, fmt::format("'{}' is not a span T0,T1 of seconds with T1 > T0", window_text),
                                   "e.g. --window 120.5,180"});
        compare.options.window_from = from;
        compare.options.window_to = to;
      }
      if (!compare_locations.empty() && !compare_at.empty())
        throw InputError(Problem{{"", 0, 0, "--at"}, "both --location and --at", "give one of them (once, or once per --log)"});
      const std::size_t given = compare_locations.size() + compare_at.size();
      if (given != 1 && given != compare_logs.size())
        throw InputError(Problem{{"", 0, 0, compare_at.empty() ? "--location" : "--at"},
                                 fmt::format("{} for {}", count_of(static_cast<long>(given), "location"), count_of(static_cast<long>(compare_logs.size()), "log")),
                                 "give one --location (or --at) for all the logs, or one per --log, in the same order"});
      for (std::size_t i = 0; i < compare_logs.size(); ++i) {
        LogToCompare l;
        l.file = compare_logs[i];
        const std::size_t k = given == 1 ? 0 : i;
        if (compare_at.empty()) l.location = compare_locations[k];
        else l.at = parse_vector3(compare_at[k], "--at");
        compare.logs.push_back(std::move(l));
      }
      const int code = run_compare(compare, out, diagnostics);
      print_diagnostics(diagnostics, err);
      return code;
    }
    if (cell_cmd->parsed()) {
      cell.xacro_args = parse_xacro_args(cell_xacro_args);
      if (!base_text.empty()) cell.base_xyz = parse_vector3(base_text, "--base");
      if (!base_rpy_text.empty()) cell.base_rpy = parse_vector3(base_rpy_text, "--base-rpy-deg") * (M_PI / 180.0);
      const bool clear = run_cell(cell, out, diagnostics);
      print_diagnostics(diagnostics, err);
      return static_cast<int>(clear ? ExitCode::kSuccess : ExitCode::kNoValidLocation);
    }
    print_diagnostics(diagnostics, err);
    return static_cast<int>(ExitCode::kSuccess);
  } catch (const Error& e) {
    print_diagnostics(diagnostics, err);
    err << "error: " << e.what() << '\n';
    return static_cast<int>(e.exit_code());
  } catch (const std::exception& e) {
    err << "internal error: " << e.what()
        << "\nThis is a bug in wearplace. Please report it with the command line and the input files.\n";
    return static_cast<int>(ExitCode::kUnexpected);
  }
}

}  // namespace wearplace::app
