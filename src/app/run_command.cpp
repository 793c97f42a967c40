#include "app/run_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cctype>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>

#include <fmt/format.h>

#include "app/progress.hpp"
#include "core/fault.hpp"
#include "core/host.hpp"
#include "core/text.hpp"
#include "io/output_folder.hpp"
#include "io/output_series.hpp"
#include "distributed/cluster.hpp"
#include "distributed/parts.hpp"
#include "pdf/print_pdf.hpp"
#include "report/changes.hpp"
#include "search/results_writer.hpp"
#include "wearplace_version.hpp"

namespace wearplace::app {

namespace {

// report.pdf of a committed folder, printed under a temporary name and renamed into place; false (with
// a warning) when Chromium is missing or fails: the results and index.html stay as committed
bool print_committed_pdf(const std::string& target, Diagnostics& diagnostics) {
  namespace fs = std::filesystem;
  const fs::path dir(target), partial = dir / ".report.pdf.partial";
  std::string why;
  try {
    pdf::print_pdf((dir / "index.html").string(), partial.string());
    fs::rename(partial, dir / "report.pdf");
    return true;
  } catch (const Error& e) {
    why = e.what();
  } catch (const fs::filesystem_error& e) {
    why = e.what();
  }
  std::error_code ec;
  fs::remove(partial, ec);
  diagnostics.warn({"", 0, 0, "--pdf"}, fmt::format("no report.pdf: {}; the results and index.html are written (exit code 6)", why));
  return false;
}

std::string location_text(const LocationSummary& l) {
  return fmt::format("({:.3f}, {:.3f}, {:.3f}) m, {}, yaw {:.3g} deg", l.p.x(), l.p.y(), l.p.z(), l.mounting, l.yaw * 180 / M_PI);
}

// the line under a best location that says where the refinement took it
std::string refined_text(const Statistics& s) {
  if (!s.refined) return {};
  const RefinedStart& b = s.refined->refined();
  return fmt::format("    refined past the grid: ff {:.4g} ({:.1f} % below the grid's best) at ({:.4f}, {:.4f}, {:.4f}) m{}{}{}\n", b.wear.ff,
                     improvement_pct(b.wear.ff, s.refined->grid_ff()), b.at.p.x(), b.at.p.y(), b.at.p.z(), b.branch.empty() ? "" : " " + b.branch,
                     (std::isfinite(b.at.roll) ? fmt::format(", tool roll {:.4g} deg", b.at.roll * 180 / M_PI) : std::string()) +
                         (b.base ? fmt::format(", tilted {:.3g} deg about x and {:.3g} deg about y, yaw {:+.3g} deg", b.turn[0] * 180 / M_PI,
                                               b.turn[1] * 180 / M_PI, b.turn[2] * 180 / M_PI)
                                 : std::string()),
                     b.budget_spent ? ", stopped on its evaluation budget" : "");
}

}  // namespace

std::string program_version() { return fmt::format("{} ({})", WEARPLACE_VERSION, WEARPLACE_GIT_REVISION); }

RunStart RunStart::now() {
  RunStart s;
  s.t0 = std::chrono::steady_clock::now();
  s.started = utc_now();
  s.cpu = read_host_cpu();  // before the run loads the machine
  return s;
}

double RunStart::seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }

RunDestination::RunDestination(const RunRequest& request, const std::string& default_base) {
  base = request.out.empty() ? default_base : request.out;
  stamp = utc_stamp();
  // two runs in one second: the second gets a suffix rather than replacing the first
  for (int i = 1; request.timestamped && std::filesystem::exists(std::filesystem::path(base) / stamp); ++i) stamp = utc_stamp() + "-" + std::to_string(i);
  target = request.timestamped ? (std::filesystem::path(base) / stamp).string() : base;
  if (request.timestamped) {
    std::error_code ec;
    std::filesystem::create_directories(base, ec);
    if (ec) throw OutputError(fmt::format("cannot make '{}': {}", base, ec.message()));
  }
}

SearchSession::SearchSession(const RunRequest& request, std::ostream& err, const std::string& spool_dir)
    : progress_(err, isatty(STDERR_FILENO) != 0, "search") {
  options.threads = request.threads;
  if (!request.quiet) {
    options.progress = [this](long done, long total) { progress_.update(done, total); };
    options.refining = [this, &err](long starts) {
      progress_.finish();
      err << fmt::format("refining the best locations past the grid: {} ...\n", count_of(starts, "start"));
    };
  }
  options.stop = &InterruptGuard::stop_flag();
  options.spool_dir = spool_dir;
}

SearchSession::~SearchSession() { progress_.finish(); }

void SearchSession::finish() { progress_.finish(); }

namespace {

StudySpec load_run_study(const RunRequest& request) {
  StudySpec study = load_study_file(request.study);
  if (request.spacing > 0) {
    if (request.spacing < 0.001)
      throw InputError(Problem{{"", 0, 0, "--spacing"}, fmt::format("spacing {} m is below 1 mm", request.spacing), "the paper uses 0.03 m"});
    study.search.spacing = request.spacing;
  }
  return study;
}

// a rank other than 0: its share of the search, nothing written
int run_worker(const StudySpec& study, const RunRequest& request, const distributed::Cluster& cluster) {
  InterruptGuard interrupt;
  SearchOptions options;
  options.threads = request.threads;
  options.stop = &InterruptGuard::stop_flag();
  std::unique_ptr<PreparedProblem> problem = prepare_problem(study, options.stop);
  check_search_size(*problem, request.force);
  const std::unique_ptr<ChunkExchange> exchange = cluster.exchange(nullptr, {}, options.stop);
  StageTimes times;
  search_chunks(*problem, *exchange, options, times);
  return 0;
}

// --shard i/N: the shard's chunks searched, written to a part folder for `merge`
int write_part(const RunRequest& request, distributed::Shard shard, const StudySpec& study, io::OutputFolder& folder, const SearchOptions& options,
               const RunStart& start, std::ostream& out, Diagnostics& diagnostics) {
  std::unique_ptr<PreparedProblem> problem = prepare_problem(study, options.stop);
  check_search_size(*problem, request.force);
  diagnostics.append(problem->diagnostics);
  const CandidateSearch search = search_candidates(*problem, options, [&](CandidateResults& results) {
    return std::make_unique<LocalExchange>(results, options.progress, shard.index, shard.count);
  });
  const CandidateResults& candidates = *search.results;
  distributed::PartWriter writer(candidates, shard);
  folder.write_with(distributed::kChunksFile, [&](std::ostream& o) { writer.write_chunks(o); });
  const std::string study_file = request.embedded ? "embedded" : std::filesystem::absolute(request.study).lexically_normal().string();
  folder.write(distributed::kPartFile, writer.part_json(study.name, study_file, distributed::inputs_of(*problem, program_version())));
  if (InterruptGuard::stop_flag().load()) throw InterruptedError();
  folder.commit();
  out << fmt::format("study '{}': part {}/{}, {} of {}, {:.1f} s on {}\n", study.name, shard.index, shard.count, count_of(candidates.candidates_added(), "candidate"),
                     problem->candidate_count(), start.seconds(), count_of(search.threads, "thread"));
  out << fmt::format("part: {} (put every part together with `wearplace merge PART... --out DIR`)\n", folder.target());
  return 0;
}

void check_run_request(const RunRequest& request, const distributed::Cluster& cluster) {
  if (request.shard.empty()) return;
  std::vector<Problem> problems;
  if (cluster.distributed()) problems.push_back({{"", 0, 0, "--shard"}, "is given to a run that mpirun started", "use mpirun or shards, not both"});
  if (request.timestamped) problems.push_back({{"", 0, 0, "--timestamped"}, "does not go with --shard (a part is not a run)", "merge the parts into a --timestamped folder"});
  if (request.fail_on_change >= 0) problems.push_back({{"", 0, 0, "--fail-on-change"}, "does not go with --shard", "give it to merge instead"});
  if (request.report_flags.pdf) problems.push_back({{"", 0, 0, "--pdf"}, "does not go with --shard (a part has no report)", "give it to merge instead"});
  if (!problems.empty()) throw InputError(problems);
}

}  // namespace

namespace {

// When most of a trajectory's candidates collide with the same thing, which, and what to do about it
std::string collision_cause_text(const SearchResults& results, std::size_t trajectory) {
  const CollisionCauses c = collision_causes(results, trajectory);
  if (c.causes.empty() || 2 * c.causes.front().count < c.evaluated) return {};
  const CollisionCause& top = c.causes.front();
  const bool self = top.what.find("self-collision") != std::string::npos;
  return fmt::format("    {} of {} candidates rejected for a collision (evaluated again, of {}) collide the same way: {}; {}\n",
                     top.count, c.evaluated, c.rejected, top.what,
                     self ? "if the real arm never does, give its MoveIt SRDF as robot.srdf or list the pair in cell.allowed_self_collisions"
                          : "if the link stands on that object by design, list it in the object's touch_links; else move or resize "
                            "the object, or the search region");
}

// A joint asked for more than its tau_max at most valid locations: the rating or the masses are off
void warn_of_torque_excess(SearchResults& results, Diagnostics& diagnostics) {
  const PreparedProblem& p = *results.problem;
  if (p.study.simulation.torque_limits) return;  // they reject such locations themselves
  for (std::size_t t = 0; t < p.trajectories.size(); ++t) {
    const TorqueExcess e = torque_excess(results, t);
    for (int j = 0; j < p.model.dof(); ++j) {
      const int over = e.over[static_cast<std::size_t>(j)];
      if (e.evaluated == 0 || 2 * over <= e.evaluated) continue;
      const Joint& joint = p.model.joints[static_cast<std::size_t>(j)];
      std::string message = fmt::format("{}: joint {}'s peak torque is above its tau_max ({:.4g} N m) at {} of {} valid locations "
                                        "evaluated again: its rating is below what the path needs, or the links' masses are too "
                                        "large; check robot.limits.tau_max against the datasheet, and the masses (robot.links)",
                                        p.trajectories[t].name, joint.name, joint.tau_max, over, e.evaluated);
      diagnostics.warn({p.study.file, 0, 0, "robot.limits.tau_max." + joint.name}, message);
      results.robot_warnings.push_back(std::move(message));
    }
  }
}

}  // namespace

int run_study(const RunRequest& request, std::ostream& out, std::ostream& err, Diagnostics& diagnostics, const distributed::Cluster& cluster) {
  const RunStart start = RunStart::now();
  check_run_request(request, cluster);
  StudySpec study = load_run_study(request);
  if (cluster.rank() != 0) return run_worker(study, request, cluster);
  const std::string default_base = (std::filesystem::path("reports") / slug(study.name)).string();
  const distributed::Shard shard = request.shard.empty() ? distributed::Shard{} : distributed::parse_shard(request.shard, "--shard");
  const RunDestination where(request, request.shard.empty() ? default_base : fmt::format("{}-part-{}-of-{}", default_base, shard.index, shard.count));
  // Ctrl-C or SIGTERM from here to the commit (loading, search, outputs, report): the work stops at its
  // next step, the staging folder goes, the previous output stays (exit code 130)
  InterruptGuard interrupt;
  io::OutputFolder folder(where.target);  // refuses a foreign folder before any work
  for (const std::string& note : folder.notes()) diagnostics.note({}, note);
  SearchSession session(request, err, folder.staging());
  if (!request.shard.empty()) return write_part(request, shard, study, folder, session.options, start, out, diagnostics);
  // under mpirun, the ranks share the chunks; rank 0 takes every rank's results
  MakeExchange shared;
  if (cluster.distributed())
    shared = [&](CandidateResults& results) { return cluster.exchange(&results, session.options.progress, session.options.stop); };
  SearchResults results = run_search(study, session.options, request.force, shared);
  session.finish();  // the bar's line ends before anything else is printed (the session's destructor: on an error)
  RunRequest published = request;
  published.ranks = cluster.size();
  return publish_results(published, where, results, folder, start, out, err, diagnostics);
}

int publish_results(const RunRequest& request, const RunDestination& where, SearchResults& results, io::OutputFolder& folder, const RunStart& start,
                    std::ostream& out, std::ostream& err, Diagnostics& diagnostics) {
  const auto check_stop = [] {
    if (InterruptGuard::stop_flag().load()) throw InterruptedError();
  };
  diagnostics.append(results.problem->diagnostics);
  const PreparedProblem& p = *results.problem;
  warn_of_torque_excess(results, diagnostics);

  folder.write("results.json", results_json(results));
  folder.write_with("task.csv", [&](std::ostream& o) { write_task_csv(results, o); });
  for (const auto& [name, content] : scene_files(results)) folder.write(name, content);
  // time series of B and W per trajectory (the report's Figure 8)
  for (const LocationSeries& s : best_and_worst_series(results))
    folder.write(timeseries_file(p.trajectories[s.trajectory].name, s.which), series_csv(s.series, p.model.dof()));
  folder.write_with("candidates.csv", [&](std::ostream& o) { write_candidates_csv(results, o); });
  RunInfo info;
  info.version = WEARPLACE_VERSION;
  info.git_revision = WEARPLACE_GIT_REVISION;
  info.command_line = request.command_line;
  info.study_file = request.embedded ? "embedded" : std::filesystem::absolute(request.study).lexically_normal().string();
  info.host = host_name();
  info.cpu = start.cpu;
  info.started_utc = start.started;
  info.ranks = request.ranks;
  info.diagnostics = diagnostics.items();
  info.total_seconds = start.seconds();
  folder.write("run.json", run_json(results, info));
  // the run this one follows: the folder it replaces, or the latest of a --timestamped series
  namespace fs = std::filesystem;
  const fs::path previous = request.timestamped ? fs::path(where.base) / "latest" : fs::path(where.target);
  std::optional<report::Changes> changes;
  if (fs::exists(previous / "results.json")) {
    try {
      changes = report::compare_folders(previous.string(), folder.staging(), request.fail_on_change >= 0 ? request.fail_on_change : 1.0);
      changes->previous = previous.string();
      folder.write("changes.json", report::changes_json(*changes));
    } catch (const InputError& e) {
      diagnostics.warn({}, fmt::format("no comparison with the previous run in '{}': {}", previous.string(), e.what()));
    }
  }
  check_stop();
  if (fault_injected("interrupt-before-report")) std::raise(SIGINT);
  if (request.report) {
    // the report reads the staged folder, as `wearplace report` reads a saved one; its PDF is made
    // from the committed folder, so that a failing Chromium loses no result
    ReportFlags flags = request.report_flags;
    flags.pdf = false;
    info.report_seconds = write_report(folder.staging(), folder.staging(), flags, nullptr);
    info.total_seconds = start.seconds();
    folder.write("run.json", run_json(results, info));
  }
  check_stop();
  folder.commit();
  const bool pdf_failed = request.report && request.report_flags.pdf && !print_committed_pdf(folder.target(), diagnostics);
  if (request.timestamped) {
    io::point_latest(where.base, where.stamp);
    for (const std::string& gone : io::prune_stamped(where.base, request.keep))
      if (!request.quiet) err << fmt::format("removed the old run {} (--keep {})\n", (std::filesystem::path(where.base) / gone).string(), request.keep);
  }

  if (request.verbose) {
    const StageSeconds& c = results.times.cpu;
    err << fmt::format("debug: wall clock: set-up {:.2f} s, search {:.2f} s, statistics {:.2f} s, refinement {:.2f} s, report {:.2f} s, total {:.2f} s\n",
                       results.times.setup, results.times.search, results.times.statistics, results.times.refine, std::max(0.0, info.report_seconds),
                       info.total_seconds);
    err << fmt::format("debug: CPU of the search: reach screen {:.2f} s, kinematics {:.2f} s, clearance {:.2f} s, dynamics {:.2f} s on {}\n",
                       c.screen, c.kinematics, c.clearance, c.dynamics, count_of(results.threads, "thread"));
  }
  if (changes && (!request.quiet || request.fail_on_change >= 0) && !changes->items.empty()) {
    out << fmt::format("changes since the previous run ({}):\n", changes->previous);
    for (const report::Change& c : changes->items) out << fmt::format("  {}{}: {}\n", c.counts ? "* " : "  ", c.subject, c.what);
  }
  bool all_valid = true;
  out << fmt::format("study '{}': {} ({}), {}, {:.1f} s on {}{}\n", p.study.name, count_of(static_cast<long>(p.candidate_count()), "candidate"),
                     count_of(static_cast<long>(p.grid.points.size()), "grid point"), count_of(static_cast<long>(p.trajectories.size()), "trajectory", "trajectories"),
                     info.total_seconds, count_of(results.threads, "thread"), request.ranks > 1 ? fmt::format(" in each of {} processes", request.ranks) : std::string());
  for (const Statistics& s : results.trajectories) {
    if (!s.best) {
      all_valid = false;
      out << fmt::format("  {}: no valid location ({} screened out by reach)\n", s.name, s.screened);
      out << collision_cause_text(results, static_cast<std::size_t>(&s - results.trajectories.data()));
      continue;
    }
    out << fmt::format("  {}: {} valid, best ff {:.4g} at {} {}{}, imp_WB {:.1f} %, imp_AB {:.1f} %\n", s.name, s.valid,
                       s.best->record->wear.ff, location_text(*s.best), s.best->branch,
                       p.rolls.free ? fmt::format(", tool roll {:.4g} deg", s.best->record->roll * 180 / M_PI) : std::string(), s.imp_WB_pct, s.imp_AB_pct);
    out << refined_text(s);
    if (s.reference_record) {
      if (s.imp_reference_pct)
        out << fmt::format("    reference {}: ff {:.4g}; the best location improves on it by {:.1f} %\n", location_text(*s.reference),
                           s.reference_record->wear.ff, *s.imp_reference_pct);
      else
        out << fmt::format("    reference {}: not valid ({} at t = {:.3g} s)\n", location_text(*s.reference),
                           to_string(s.reference_record->status), s.reference_record->failed_time);
    }
  }
  if (results.task.best)
    out << fmt::format("  task: {} locations valid for every trajectory, best ff {:.4g} at {}\n", results.task.valid,
                       results.task.best->wear.ff, location_text(*results.task.best));
  out << refined_text(results.task);
  out << "  imp_WB: how much less the best location B wears the joints than the worst valid one W, 100 (1 - ff_B / ff_W)\n"
         "  imp_AB: the same against the average valid location of the searched region (so it grows with the region)\n";
  out << fmt::format("results: {}{}\n", folder.target(), request.report ? fmt::format(" (report: {})", (std::filesystem::path(folder.target()) / "index.html").string()) : "");
  if (request.fail_on_change >= 0 && changes && changes->any_counts()) {
    err << fmt::format("error: the results changed beyond --fail-on-change {} % since the previous run (marked * above)\n", request.fail_on_change);
    return static_cast<int>(ExitCode::kChangeDetected);
  }
  if (!all_valid) return static_cast<int>(ExitCode::kNoValidLocation);
  return pdf_failed ? static_cast<int>(ExitCode::kPdfFailed) : 0;
}

}  // namespace wearplace::app
