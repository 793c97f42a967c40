#include "measure/folder_comparison.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "core/text.hpp"
#include "io/json_reader.hpp"
#include "io/output_folder.hpp"
#include "search/evaluate.hpp"
#include "search/results_writer.hpp"

namespace wearplace {

namespace {

namespace fs = std::filesystem;

// the study that made the folder, refused when its inputs are no longer those of the run
StudySpec study_of_run(const FolderCompareRequest& r, const io::Json& results, std::string& file) {
  file = r.study;
  if (file.empty()) {
    const fs::path run = fs::path(r.folder) / "run.json";
    if (!fs::exists(run)) throw InputError(fmt::format("'{}' has no run.json to name its study", r.folder), "give the study with --study");
    const io::Json info = io::read_json_file(run.string());
    const io::Json* named = info.find("study_file");
    if (!named) throw InputError(fmt::format("{}: no study_file (a run of an older wearplace)", info.where()), "give the study with --study");
    file = named->str();
    if (file == "embedded") throw InputError("the folder is a run of the embedded paper study", "give --study examples/ur3-paper/study.yaml");
  }
  const StudySpec study = load_study_file(file);
  const std::string changed_hint = "rerun the study, or give --study with the study of the run, as it was";
  if (results["study"].str() != study.name)
    throw InputError(fmt::format("'{}' is the study '{}', the folder holds '{}'", file, study.name, results["study"].str()), changed_hint);
  if (results["robot"]["urdf_hash"].str() != urdf_hash(study))
    throw InputError(fmt::format("the robot's URDF ({}) changed since the run", study.robot_urdf), changed_hint);
  for (const io::Json& t : results["trajectories"].elements())
    for (const TrajectorySpec& ts : study.trajectories)
      if (ts.name == t["name"].str() && t.has("path_hash") && !ts.path.file.empty() && t["path_hash"].str() != io::file_hash(ts.path.file))
        throw InputError(fmt::format("the path of {} ({}) changed since the run", ts.name, ts.path.file), changed_hint);
  return study;
}

const io::Json& trajectory_results(const io::Json& results, const std::string& name) {
  std::vector<std::string> names;
  for (const io::Json& t : results["trajectories"].elements()) {
    if (t["name"].str() == name) return t;
    names.push_back(t["name"].str());
  }
  throw InputError(Problem{{"", 0, 0, "--trajectory"}, fmt::format("no trajectory '{}' in the results{}", name, did_you_mean(name, names)),
                           "trajectories: " + quoted_list(names)});
}

// the candidate and branch of a location: one of results.json's, or a position given
struct Located {
  Candidate candidate;
  std::string branch;  // empty: the policy branch
};
Located locate(const PreparedProblem& p, const io::Json& traj, const LogToCompare& l) {
  Located out;
  if (l.at) {
    out.candidate.p = *l.at;
    return out;
  }
  const io::Json* loc = nullptr;
  if (l.location == "B" || l.location == "W") loc = &traj[l.location == "B" ? "best" : "worst"];
  else if (l.location == "1" || l.location == "2" || l.location == "3") {
    const io::Json& q = traj["quantile_locations"];
    const std::size_t i = static_cast<std::size_t>(l.location[0] - '1');
    if (i < q.size()) loc = &q[i];
  } else
    throw InputError(Problem{{"", 0, 0, "--location"}, fmt::format("unknown location '{}'", l.location),
                             "B (best), W (worst), 1, 2, 3 (the paper's: 25, 50 and 75 % of the ff rank), or --at x,y,z"});
  if (!loc || loc->is_null())
    throw InputError(Problem{{"", 0, 0, "--location"}, fmt::format("{} has no location {}: it has no valid location", traj["name"].str(), l.location),
                             "compare at a position with --at x,y,z"});
  out.candidate = candidate_at(p, (*loc)["candidate"].integer());
  out.branch = (*loc)["branch"].str();
  if (p.rolls.free) out.candidate.roll = (*loc)["roll_rad"].number();
  return out;
}

SimulatedMotion to_motion(const Series& s, const WearMetrics& wear) {
  SimulatedMotion m;
  m.t = s.t;
  m.q = s.q;
  m.qd = s.qd;
  m.tau = s.tau;
  m.wear = wear;
  return m;
}

ComparisonSettings settings_of(const PreparedProblem& p, const RtdeLog& log, const FolderCompareRequest& r) {
  ComparisonSettings s;
  s.torque = to_string(r.torque);
  if (r.torque == TorqueSource::kCurrent) s.torque_constants = p.study.measurement.torque_constants;
  s.gravity = p.study.gravity;
  s.tool_mass = p.study.tool.mass;
  s.tool_com = p.study.tool.com;
  s.dynamics = p.study.simulation.simbody_dynamics ? "simbody" : "newton-euler";
  s.dt = p.study.simulation.dt;
  s.q_field = log.q_field;
  s.qd_field = log.qd_field;
  s.tau_field = log.tau_field;
  return s;
}

}  // namespace

FolderComparison compare_folder(const FolderCompareRequest& r, Diagnostics& diagnostics) {
  if (!fs::exists(fs::path(r.folder) / "results.json"))
    throw InputError(fmt::format("'{}' is not an output folder of `wearplace run` (no results.json)", r.folder), "give the folder `run` wrote");
  if (r.logs.empty()) throw InputError(Problem{{"", 0, 0, "--log"}, "no log to compare", "give --log FILE (repeatable)"});
  const io::Json results = io::read_json_file((fs::path(r.folder) / "results.json").string());
  const io::Json& traj = trajectory_results(results, r.trajectory);
  std::string study_file;
  const StudySpec study = study_of_run(r, results, study_file);
  const std::unique_ptr<PreparedProblem> problem = prepare_problem(study);
  diagnostics.append(problem->diagnostics);
  const PreparedProblem& p = *problem;
  std::size_t t = 0;
  while (t < p.trajectories.size() && p.trajectories[t].name != r.trajectory) ++t;

  FolderComparison out;
  const fs::path existing = fs::path(r.folder) / "comparison.json";
  if (fs::exists(existing)) out.all = read_comparison_json(existing.string());
  EvaluationScratch scratch(p);
  RtdeReadOptions read;
  read.dof = p.model.dof();
  read.torque = r.torque;
  read.torque_constants = study.measurement.torque_constants;
  read.columns = study.measurement.rtde_columns;
  read.columns_where = study.measurement.where;
  for (const LogToCompare& l : r.logs) {
    const Located at = locate(p, traj, l);
    const Outcome o = evaluate_candidate(p, at.candidate, t, scratch, nullptr, at.branch);
    if (o.status != Rejection::kValid)
      throw InputError(Problem{{"", 0, 0, l.at ? "--at" : "--location"},
                               fmt::format("{} at ({:.4f}, {:.4f}, {:.4f}) m is not valid: {} at t = {:.3g} s", r.trajectory, at.candidate.p.x(),
                                           at.candidate.p.y(), at.candidate.p.z(), to_string(o.status), o.failed_time),
                               "compare at a location the robot can follow the trajectory from"});
    const BranchOutcome& b = *o.chosen();
    Candidate exact = at.candidate;
    exact.roll = o.roll;
    Series series;
    evaluate_candidate(p, exact, t, scratch, &series, b.name);
    const SimulatedMotion sim = to_motion(series, b.wear);
    const RtdeLog log = read_rtde_log(l.file, read);
    const Comparison c = compare_with_log(p.model, rolled_tcp(p, roll_angle(p, exact)), sim, log, p.tau_max, p.omega_max, r.options, r.trajectory);
    ComparisonEntry e;
    e.trajectory = r.trajectory;
    e.location = l.at ? "at" : l.location;
    e.position = at.candidate.p;
    e.mounting = p.study.search.mountings[static_cast<std::size_t>(at.candidate.mounting)].name;
    e.yaw = p.study.search.yaw[static_cast<std::size_t>(at.candidate.yaw)];
    e.branch = b.name;
    e.log = l.file;
    e.log_hash = io::file_hash(l.file);
    e.runs_detected = r.options.repetitions == 0;
    e.runs = c.runs;
    e.time_shift = c.runs.front().start;
    e.sim = b.wear;
    e.real = c.real;
    e.rms_tau_error = c.rms_tau_error;
    e.rms_omega_error = c.rms_omega_error;
    e.q_rms = c.q_rms;
    e.same_location = c.same_location;
    e.log_step = c.log_step;
    e.warnings = c.warnings;
    e.settings = settings_of(p, log, r);
    e.series = comparison_series_file(e);
    for (const std::string& w : c.warnings) diagnostics.warn({l.file, 0, 0, {}}, w);
    out.files.emplace_back(e.series, comparison_series_csv(c));
    out.added.push_back(e);
    merge_entry(out.all, std::move(e));
  }
  std::vector<std::string> names;
  for (const PreparedTrajectory& pt : p.trajectories) names.push_back(pt.name);
  sort_entries(out.all, names);
  out.files.emplace_back("comparison.json", comparison_json(study.name, out.all));
  return out;
}

}  // namespace wearplace
